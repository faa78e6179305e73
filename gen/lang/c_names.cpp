#include "lang/c_names.h"

#include <set>

namespace eomgen {

bool is_reserved_c_name(const std::string &name)
{
    static const std::set<std::string> reserved = {
        "auto", "break", "case", "char", "const", "continue", "default", "do", "double", "else", "enum", "extern",
        "float", "for", "goto", "if", "inline", "int", "long", "register", "restrict", "return", "short", "signed",
        "sizeof", "static", "struct", "switch", "typedef", "union", "unsigned", "void", "volatile", "while",
        "_Bool", "_Complex", "_Imaginary", "bool", "true", "false", "NULL"};
    return reserved.count(name) > 0 || name.rfind("eom_", 0) == 0 || name.rfind("EOM_", 0) == 0;
}

}  // namespace eomgen
