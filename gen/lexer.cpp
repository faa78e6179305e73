#include "lexer.h"

#include <cctype>
#include <cstdio>

namespace eomgen {

std::string format_error(const std::string &file, const SourceError &e)
{
    if (e.pos().line == 0) return file + ": " + e.what();
    return file + ":" + std::to_string(e.pos().line) + ":" + std::to_string(e.pos().col) + ": " + e.what();
}

namespace {

bool is_ident_start(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool is_ident_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }
bool is_digit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }

}  // namespace

std::vector<Token> tokenize(const std::string &src)
{
    std::vector<Token> out;
    int line = 1, col = 1;
    size_t i = 0;
    auto advance = [&](size_t n) { i += n; col += static_cast<int>(n); };
    while (i < src.size()) {
        char c = src[i];
        SourcePos pos{line, col};
        if (c == '\n') {
            out.push_back({Tok::Newline, "\n", pos});
            ++i, ++line, col = 1;
        } else if (c == ' ' || c == '\t' || c == '\r') {
            advance(1);
        } else if (c == '#') {
            while (i < src.size() && src[i] != '\n') advance(1);
        } else if (c == '\\' && (src.compare(i + 1, 1, "\n") == 0 || src.compare(i + 1, 2, "\r\n") == 0)) {
            // line continuation: the next line belongs to this statement
            i += src[i + 1] == '\r' ? 3 : 2, ++line, col = 1;
        } else if (is_ident_start(c)) {
            size_t j = i;
            while (j < src.size() && is_ident_char(src[j])) ++j;
            out.push_back({Tok::Ident, src.substr(i, j - i), pos});
            advance(j - i);
        } else if (is_digit(c) || (c == '.' && i + 1 < src.size() && is_digit(src[i + 1]))) {
            size_t j = i;
            while (j < src.size() && is_digit(src[j])) ++j;
            if (j < src.size() && src[j] == '.') {
                ++j;
                while (j < src.size() && is_digit(src[j])) ++j;
            }
            if (j < src.size() && (src[j] == 'e' || src[j] == 'E')) {
                size_t k = j + 1;
                if (k < src.size() && (src[k] == '+' || src[k] == '-')) ++k;
                if (k >= src.size() || !is_digit(src[k]))
                    throw SourceError(pos, "malformed number '" + src.substr(i, k - i) + "': exponent has no digits");
                while (k < src.size() && is_digit(src[k])) ++k;
                j = k;
            }
            if (j < src.size() && (is_ident_char(src[j]) || src[j] == '.'))
                throw SourceError(pos, "malformed number starting '" + src.substr(i, j - i + 1) + "'");
            out.push_back({Tok::Number, src.substr(i, j - i), pos});
            advance(j - i);
        } else if (c == '"') {
            size_t j = i + 1;
            while (j < src.size() && src[j] != '"' && src[j] != '\n') ++j;
            if (j >= src.size() || src[j] != '"') throw SourceError(pos, "unterminated string");
            out.push_back({Tok::String, src.substr(i + 1, j - i - 1), pos});
            advance(j + 1 - i);
        } else {
            static const char *const two_char[] = {"==", "!=", "<=", ">=", "&&", "||"};
            std::string op(1, c);
            for (const char *t : two_char)
                if (src.compare(i, 2, t) == 0) op = t;
            if (op.size() == 1 && std::string("+-*/^(),=[]<>;:").find(c) == std::string::npos) {
                char hex[8];
                std::snprintf(hex, sizeof hex, "\\x%02x", static_cast<unsigned>(static_cast<unsigned char>(c)));
                std::string shown = std::isprint(static_cast<unsigned char>(c)) ? std::string(1, c) : std::string(hex);
                throw SourceError(pos, "unexpected character '" + shown + "'");
            }
            out.push_back({Tok::Op, op, pos});
            advance(op.size());
        }
    }
    out.push_back({Tok::Newline, "\n", {line, col}});
    out.push_back({Tok::End, "", {line, col}});
    return out;
}

}  // namespace eomgen
