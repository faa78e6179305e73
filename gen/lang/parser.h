// parser.h - models.def text to FileAst. Throws SourceError at the first problem.
#ifndef EOMGEN_PARSER_H
#define EOMGEN_PARSER_H

#include <string>

#include "lang/ast.h"

namespace eomgen {

FileAst parse_models(const std::string &path, const std::string &source);

}  // namespace eomgen

#endif
