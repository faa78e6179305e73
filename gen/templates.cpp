#include "templates.h"

#include <sstream>
#include <stdexcept>
#include <vector>

namespace eomgen {

namespace {

std::string trim(const std::string &s)
{
    size_t b = s.find_first_not_of(" \t"), e = s.find_last_not_of(" \t\r");
    return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

}  // namespace

std::string fill_template(const std::string &name, const std::string &text, const TemplateValues &values)
{
    auto fail = [&](int line, const std::string &msg) {
        throw std::runtime_error("template " + name + ":" + std::to_string(line) + ": " + msg);
    };
    auto lookup = [&](int line, const std::string &key) -> const std::string & {
        auto it = values.find(key);
        if (it == values.end()) fail(line, "unknown placeholder '" + key + "'");
        return it->second;
    };
    std::vector<bool> keep{true};
    std::string out;
    std::istringstream in(text);
    std::string line;
    int lineno = 0;
    while (std::getline(in, line)) {
        ++lineno;
        std::string t = trim(line);
        if (t.rfind("{{#if ", 0) == 0 && t.size() > 8 && t.compare(t.size() - 2, 2, "}}") == 0) {
            std::string key = trim(t.substr(6, t.size() - 8));
            keep.push_back(keep.back() && !lookup(lineno, key).empty());
            continue;
        }
        if (t == "{{/if}}") {
            if (keep.size() == 1) fail(lineno, "{{/if}} without {{#if}}");
            keep.pop_back();
            continue;
        }
        if (!keep.back()) continue;
        std::string filled;
        size_t pos = 0;
        for (;;) {
            size_t open = line.find("{{", pos);
            if (open == std::string::npos) {
                filled += line.substr(pos);
                break;
            }
            size_t close = line.find("}}", open);
            if (close == std::string::npos) fail(lineno, "'{{' without '}}'");
            filled += line.substr(pos, open - pos);
            std::string value = lookup(lineno, trim(line.substr(open + 2, close - open - 2)));
            while (!value.empty() && value.back() == '\n') value.pop_back();
            filled += value;
            pos = close + 2;
        }
        out += filled + "\n";
    }
    if (keep.size() != 1) fail(lineno, "{{#if}} without {{/if}}");
    return out;
}

}  // namespace eomgen
