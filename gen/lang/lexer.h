// lexer.h - splits models.def into tokens with positions. Newlines are tokens: the language is
// line oriented (one declaration per line).
#ifndef EOMGEN_LEXER_H
#define EOMGEN_LEXER_H

#include <string>
#include <vector>

#include "lang/diagnostics.h"

namespace eomgen {

enum class Tok { Ident, Number, String, Op, Newline, End };

struct Token {
    Tok kind;
    std::string text;  // identifier, number spelling, string contents, or operator characters
    SourcePos pos;
};

// Throws SourceError on an invalid character, an unterminated string or a malformed number.
std::vector<Token> tokenize(const std::string &source);

}  // namespace eomgen

#endif
