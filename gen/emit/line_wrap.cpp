#include "emit/line_wrap.h"

#include <vector>

namespace eomgen {

namespace {

bool is_comment(const std::string &line)
{
    const size_t b = line.find_first_not_of(' ');
    return b != std::string::npos && (line.compare(b, 2, "/*") == 0 || line.compare(b, 2, "* ") == 0 || line.compare(b, 2, "*/") == 0);
}

// A comment line at its last space within the width; continuations start " * ".
std::string wrap_comment(const std::string &line)
{
    std::string out, rest = line;
    while (rest.size() > kEmittedLineWidth) {
        const size_t cut = rest.rfind(' ', kEmittedLineWidth);
        if (cut == std::string::npos || cut <= 3) break;
        out += rest.substr(0, cut) + "\n";
        rest = " *" + rest.substr(cut);
    }
    return out + rest;
}

// A code line after its last ", " within the width, each continuation aligned after the innermost
// '(' or '{ ' open at the cut (or indented by 4 more spaces than the line).
std::string wrap_code(const std::string &line)
{
    const size_t lead = line.find_first_not_of(' ');
    std::string out, rest = line;
    while (rest.size() > kEmittedLineWidth) {
        std::vector<size_t> open;
        size_t cut = std::string::npos, align = 0;
        for (size_t i = 0; i + 1 < rest.size(); ++i) {
            const char c = rest[i];
            if (c == '(' || c == '{') open.push_back(rest[i + 1] == ' ' ? i + 2 : i + 1);
            if ((c == ')' || c == '}') && !open.empty()) open.pop_back();
            if (c == ',' && rest[i + 1] == ' ') {
                if (i + 1 > kEmittedLineWidth && cut != std::string::npos) break;
                cut = i + 1;
                align = open.empty() ? lead + 4 : open.back();
            }
        }
        if (cut == std::string::npos || align >= cut) break;
        out += rest.substr(0, cut) + "\n";
        rest = std::string(align, ' ') + rest.substr(cut + 1);
    }
    return out + rest;
}

}  // namespace

std::string wrap_long_lines(const std::string &text)
{
    std::string out;
    out.reserve(text.size() + text.size() / 50);
    size_t start = 0;
    while (start < text.size()) {
        size_t end = text.find('\n', start);
        if (end == std::string::npos) end = text.size();
        const std::string line = text.substr(start, end - start);
        if (line.size() <= kEmittedLineWidth || line.find('"') != std::string::npos)
            out += line;
        else
            out += is_comment(line) ? wrap_comment(line) : wrap_code(line);
        if (end < text.size()) out += '\n';
        start = end + 1;
    }
    return out;
}

}  // namespace eomgen
