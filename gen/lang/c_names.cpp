#include "lang/c_names.h"

#include <set>

namespace eomgen {

namespace {

bool starts_with(const std::string &s, const char *prefix)
{
    return s.rfind(prefix, 0) == 0;
}

}  // namespace

const char *reserved_c_name(const std::string &name)
{
    static const std::set<std::string> keywords = {
        "auto", "break", "case", "char", "const", "continue", "default", "do", "double", "else", "enum", "extern",
        "float", "for", "goto", "if", "inline", "int", "long", "register", "restrict", "return", "short", "signed",
        "sizeof", "static", "struct", "switch", "typedef", "union", "unsigned", "void", "volatile", "while",
        "_Bool", "_Complex", "_Imaginary", "bool", "true", "false", "NULL"};
    // The macros of <math.h>, <stddef.h> and <float.h> (which the emitted code and eom_config.h
    // include; FLT_, DBL_, LDBL_ and FP_ below), with those of <errno.h> and <stdio.h> that a
    // libm may pull in, GNU <math.h>'s M_ constants, and gcc's predefined names in its GNU modes.
    // A parameter is the member p->NAME, so an object-like macro of that name breaks the build.
    static const std::set<std::string> macros = {
        "NAN", "INFINITY", "HUGE_VAL", "HUGE_VALF", "HUGE_VALL", "MATH_ERRNO", "MATH_ERREXCEPT",
        "math_errhandling", "isfinite", "isnan", "isinf", "isnormal", "fpclassify", "signbit", "isgreater",
        "isgreaterequal", "isless", "islessequal", "islessgreater", "isunordered", "offsetof", "DECIMAL_DIG",
        "errno", "EDOM", "ERANGE", "EILSEQ", "EOF", "M_E", "M_LOG2E", "M_LOG10E", "M_LN2", "M_LN10", "M_PI",
        "M_PI_2", "M_PI_4", "M_1_PI", "M_2_PI", "M_2_SQRTPI", "M_SQRT2", "M_SQRT1_2", "linux", "unix", "i386"};
    if (keywords.count(name) > 0 || starts_with(name, "eom_") || starts_with(name, "EOM_"))
        return "a C keyword or the eom_ prefix";
    if (macros.count(name) > 0 || starts_with(name, "FLT_") || starts_with(name, "DBL_") || starts_with(name, "LDBL_") ||
        starts_with(name, "FP_"))
        return "a macro of the C compiler or of the headers the emitted code includes";
    // the include guard of an emitted header (model.h.in's {{GUARD}}: emit.cpp), of this model's
    // or of another one included beside it
    if (starts_with(name, "EOMGEN_") && name.size() > 9 && name.compare(name.size() - 2, 2, "_H") == 0)
        return "the pattern EOMGEN_<MODEL>_H of an emitted header's include guard";
    // C99 7.1.3: reserved for any use (__LINE__, _X)
    if (starts_with(name, "__") || (name.size() > 1 && name[0] == '_' && name[1] >= 'A' && name[1] <= 'Z'))
        return "reserved to the C implementation: a leading __ or _ and a capital";
    return nullptr;
}

const char *reserved_model_name(const std::string &name)
{
    static const std::set<std::string> files = {
        "assert", "complex", "ctype", "errno", "fenv", "float", "inttypes", "iso646", "limits", "locale",
        "math", "setjmp", "signal", "stdarg", "stdbool", "stddef", "stdint", "stdio", "stdlib", "string",
        "tgmath", "time", "wchar", "wctype", "eomsim", "eomsim_progress"};
    if (const char *why = reserved_c_name(name)) return why;
    if (files.count(name) > 0) return "the name of a C standard header or a runtime file, which the model's files would hide";
    return nullptr;
}

}  // namespace eomgen
