#include "lang/lexer.h"

#include <cctype>
#include <cfloat>
#include <cstdio>
#include <cstdlib>
#include <iostream>

#include "lang/budget.h"

namespace eomgen {

std::string format_error(const std::string &file, const SourceError &e)
{
    if (e.pos().line == 0) return file + ": " + e.what();
    return file + ":" + std::to_string(e.pos().line) + ":" + std::to_string(e.pos().col) + ": " + e.what();
}

std::string base_name(const std::string &path)
{
    const size_t slash = path.find_last_of('/');
    return slash == std::string::npos ? path : path.substr(slash + 1);
}

int run_reporting_errors(const std::string &command, const std::string &input, const std::function<int()> &body)
{
    try {
        return body();
    } catch (const SourceError &e) {
        std::cerr << format_error(input, e) << "\n";
        return 1;
    } catch (const std::exception &e) {
        std::cerr << "eomgen " << command << ": " << e.what() << "\n";
        return 2;
    }
}

namespace {

bool is_ident_start(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool is_ident_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }
bool is_digit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }
// Bytes the emitted C cannot carry in a comment or a string literal as they are (tab is fine).
bool is_control(char c)
{
    const unsigned char u = static_cast<unsigned char>(c);
    return (u < 0x20 && c != '\t') || u == 0x7f;
}

// The first byte of a Unicode bidirectional control in src[from, to) in UTF-8 (U+061C,
// U+200E-200F, U+202A-202E, U+2066-2069), or npos: a description carrying one would reorder
// how the emitted C reads, which gcc's -Wbidi-chars refuses.
size_t bidi_control_at(const std::string &src, size_t from, size_t to)
{
    for (size_t k = from; k + 1 < to; ++k) {
        const unsigned char a = static_cast<unsigned char>(src[k]), b = static_cast<unsigned char>(src[k + 1]);
        if (a == 0xd8 && b == 0x9c) return k;
        if (a != 0xe2 || k + 2 >= to) continue;
        const unsigned char c = static_cast<unsigned char>(src[k + 2]);
        if (b == 0x80 && (c == 0x8e || c == 0x8f || (c >= 0xaa && c <= 0xae))) return k;
        if (b == 0x81 && c >= 0xa6 && c <= 0xa9) return k;
    }
    return std::string::npos;
}

std::string shown_char(char c)
{
    if (std::isprint(static_cast<unsigned char>(c))) return std::string(1, c);
    char hex[8];
    std::snprintf(hex, sizeof hex, "\\x%02x", static_cast<unsigned>(static_cast<unsigned char>(c)));
    return hex;
}

// A literal's value must be a normal, finite double: the emitted C computes in doubles, and the
// exact value GiNaC makes of it (mantissa * 10^exponent) stays small. The exponent is read with
// saturation and the magnitude is judged from the spelling, so no huge power is ever computed.
void check_number(const std::string &s, SourcePos pos)
{
    if (s.size() > kMaxNumberChars)
        throw SourceError(pos, "number literal of " + std::to_string(s.size()) + " characters: at most " +
                                   std::to_string(kMaxNumberChars) + " are allowed");
    size_t e = s.find_first_of("eE");
    if (e != std::string::npos) {
        size_t k = e + 1;
        if (s[k] == '+' || s[k] == '-') ++k;
        while (k + 1 < s.size() && s[k] == '0') ++k;
        if (s.size() - k > 4)
            throw SourceError(pos, "number literal '" + s.substr(0, 40) + (s.size() > 40 ? "...'" : "'") +
                                       ": the exponent has more than 4 digits");
    }
    const double v = std::strtod(s.c_str(), nullptr);
    bool nonzero = false;
    for (size_t i = 0; i < s.size() && i != e; ++i) nonzero |= s[i] >= '1' && s[i] <= '9';
    if (v > DBL_MAX)
        throw SourceError(pos, "number literal '" + s + "' is too large for a double (at most about 1.797e308)");
    if (nonzero && v < DBL_MIN)
        throw SourceError(pos, "number literal '" + s +
                                   "' is smaller than the smallest normal double (about 2.225e-308); write 0 if zero is meant");
}

// A CR that does not begin a CRLF line end: the language reads LF and CRLF line ends, and a
// file with CR-only ends (classic Mac OS) would otherwise read as one line.
[[noreturn]] void lone_carriage_return(SourcePos pos)
{
    throw SourceError(pos, "carriage return (\\r) not followed by a line feed: line ends are LF or CRLF, not CR "
                           "alone (convert the file, e.g. tr '\\r' '\\n')");
}

}  // namespace

std::vector<Token> tokenize(const std::string &src)
{
    std::vector<Token> out;
    int line = 1, col = 1;
    size_t i = 0;
    if (src.compare(0, 3, "\xef\xbb\xbf") == 0) i = 3;  // a UTF-8 byte-order mark is not text
    if (src.size() > kMaxFileBytes)
        throw SourceError({1, 1}, "model file of " + std::to_string(src.size()) + " bytes: at most " +
                                      std::to_string(kMaxFileBytes) + " are read");
    auto advance = [&](size_t n) { i += n; col += static_cast<int>(n); };
    while (i < src.size()) {
        char c = src[i];
        SourcePos pos{line, col};
        if (c == '\n' || (c == '\r' && src.compare(i + 1, 1, "\n") == 0)) {
            // a CRLF line end is one end of line, at the column of its CR
            out.push_back({Tok::Newline, "\n", pos});
            i += c == '\r' ? 2 : 1, ++line, col = 1;
        } else if (c == '\r') {
            lone_carriage_return(pos);
        } else if (c == ' ' || c == '\t') {
            advance(1);
        } else if (c == '#') {
            while (i < src.size() && src[i] != '\n' && src[i] != '\r') advance(1);
        } else if (c == '\\' && (src.compare(i + 1, 1, "\n") == 0 || src.compare(i + 1, 2, "\r\n") == 0)) {
            // line continuation: the next line belongs to this statement
            i += src[i + 1] == '\r' ? 3 : 2, ++line, col = 1;
        } else if (is_ident_start(c)) {
            size_t j = i;
            while (j < src.size() && is_ident_char(src[j])) ++j;
            if (j - i > kMaxNameChars)
                throw SourceError(pos, "name of " + std::to_string(j - i) + " characters: at most " +
                                           std::to_string(kMaxNameChars) + " are allowed");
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
                throw SourceError(pos, "malformed number starting '" + src.substr(i, std::min<size_t>(j - i + 1, 40)) + "'");
            check_number(src.substr(i, j - i), pos);
            out.push_back({Tok::Number, src.substr(i, j - i), pos});
            advance(j - i);
        } else if (c == '"') {
            size_t j = i + 1;
            while (j < src.size() && src[j] != '"' && src[j] != '\n' && !is_control(src[j])) ++j;
            if (j < src.size() && src[j] == '\r' && src.compare(j, 2, "\r\n") != 0)
                lone_carriage_return({line, col + static_cast<int>(j - i)});
            if (j < src.size() && src[j] != '\n' && is_control(src[j]) && src.compare(j, 2, "\r\n") != 0)
                throw SourceError({line, col + static_cast<int>(j - i)},
                                  "control character '" + shown_char(src[j]) + "' in a string");
            if (j >= src.size() || src[j] != '"') throw SourceError(pos, "unterminated string");
            if (size_t b = bidi_control_at(src, i + 1, j); b != std::string::npos)
                throw SourceError({line, col + static_cast<int>(b - i)},
                                  "Unicode bidirectional control character in a string (it would reorder how the emitted C "
                                  "reads, which gcc's -Wbidi-chars refuses)");
            if (j - i - 1 > kMaxStringChars)
                throw SourceError(pos, "string of " + std::to_string(j - i - 1) + " characters: at most " +
                                           std::to_string(kMaxStringChars) + " are allowed");
            out.push_back({Tok::String, src.substr(i + 1, j - i - 1), pos});
            advance(j + 1 - i);
        } else {
            static const char *const two_char[] = {"==", "!=", "<=", ">=", "&&", "||"};
            std::string op(1, c);
            for (const char *t : two_char)
                if (src.compare(i, 2, t) == 0) op = t;
            if (op.size() == 1 && std::string("+-*/^(),=[]<>;:").find(c) == std::string::npos)
                throw SourceError(pos, "unexpected character '" + shown_char(c) + "'");
            out.push_back({Tok::Op, op, pos});
            advance(op.size());
        }
    }
    out.push_back({Tok::Newline, "\n", {line, col}});
    out.push_back({Tok::End, "", {line, col}});
    return out;
}

}  // namespace eomgen
