// c_names.h - the names a model cannot give its parts because the emitted C could not use them.
#ifndef EOMGEN_C_NAMES_H
#define EOMGEN_C_NAMES_H

#include <string>

namespace eomgen {

// Why the emitted C cannot use name as an identifier ("a C keyword or the eom_ prefix", "a
// macro of the C headers the emitted code includes", ...), or nullptr if it can.
const char *reserved_c_name(const std::string &name);

// Why a model cannot be named name: reserved_c_name's reasons, and the names of the C99
// standard headers and the runtime's own files, which the model's NAME.h and NAME.c would hide
// (the emitted code includes <math.h>, found first in the output folder); nullptr if it can.
const char *reserved_model_name(const std::string &name);

}  // namespace eomgen

#endif
