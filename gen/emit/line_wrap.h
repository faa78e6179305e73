// line_wrap.h - the emitted files' lines kept within about 100 columns.
//
// The printer wraps the statements it writes itself (c_printer.h); this pass wraps the template's
// long lines: code after a ", " with the continuation aligned after the innermost open '(' or
// '{ ', a comment at a space with a " * " continuation. A line holding a string literal, and a
// line without a break point, stays as it is.
#ifndef EOMGEN_LINE_WRAP_H
#define EOMGEN_LINE_WRAP_H

#include <string>

namespace eomgen {

constexpr size_t kEmittedLineWidth = 100;

std::string wrap_long_lines(const std::string &text);

}  // namespace eomgen

#endif
