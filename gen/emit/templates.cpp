#include "emit/templates.h"

#include <stdexcept>
#include <string_view>
#include <vector>

namespace eomgen {

namespace {

std::string_view trim(std::string_view s)
{
    size_t b = s.find_first_not_of(" \t"), e = s.find_last_not_of(" \t\r");
    return b == std::string_view::npos ? std::string_view() : s.substr(b, e - b + 1);
}

bool starts_with(std::string_view s, std::string_view prefix) { return s.substr(0, prefix.size()) == prefix; }

}  // namespace

// One pass over the text on views: no line, key or value is copied before it goes into the output.
std::string fill_template(const std::string &name, const std::string &text, const TemplateValues &values)
{
    auto fail = [&](int line, const std::string &msg) {
        throw std::runtime_error("template " + name + ":" + std::to_string(line) + ": " + msg);
    };
    auto lookup = [&](int line, std::string_view key) -> const std::string & {
        auto it = values.find(key);
        if (it == values.end()) fail(line, "unknown placeholder '" + std::string(key) + "'");
        return it->second;
    };
    std::vector<bool> keep{true};
    std::string out;
    out.reserve(text.size() * 2);
    const std::string_view all(text);
    int lineno = 0;
    for (size_t start = 0; start < all.size();) {
        size_t end = all.find('\n', start);
        if (end == std::string_view::npos) end = all.size();
        const std::string_view line = all.substr(start, end - start);
        start = end + 1;
        ++lineno;
        const std::string_view t = trim(line);
        if (starts_with(t, "{{#if ") && t.size() > 8 && t.substr(t.size() - 2) == "}}") {
            keep.push_back(keep.back() && !lookup(lineno, trim(t.substr(6, t.size() - 8))).empty());
            continue;
        }
        if (t == "{{/if}}") {
            if (keep.size() == 1) fail(lineno, "{{/if}} without {{#if}}");
            keep.pop_back();
            continue;
        }
        if (!keep.back()) continue;
        size_t pos = 0;
        for (;;) {
            size_t open = line.find("{{", pos);
            if (open == std::string_view::npos) {
                out.append(line.substr(pos));
                break;
            }
            size_t close = line.find("}}", open);
            if (close == std::string_view::npos) fail(lineno, "'{{' without '}}'");
            out.append(line.substr(pos, open - pos));
            const std::string &value = lookup(lineno, trim(line.substr(open + 2, close - open - 2)));
            size_t len = value.size();
            while (len > 0 && value[len - 1] == '\n') --len;  // the template's line break ends it
            out.append(value, 0, len);
            pos = close + 2;
        }
        out += '\n';
    }
    if (keep.size() != 1) fail(lineno, "{{#if}} without {{/if}}");
    return out;
}

}  // namespace eomgen
