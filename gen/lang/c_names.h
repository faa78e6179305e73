// c_names.h - the names a model cannot give its parts because the emitted C could not use them.
#ifndef EOMGEN_C_NAMES_H
#define EOMGEN_C_NAMES_H

#include <string>

namespace eomgen {

// C keywords and the runtime's eom_ prefix: names the emitted C cannot use.
bool is_reserved_c_name(const std::string &name);

}  // namespace eomgen

#endif
