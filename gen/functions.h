// functions.h - the functions the modelling language offers, and the two GiNaC lacks (min, max).
#ifndef EOMGEN_FUNCTIONS_H
#define EOMGEN_FUNCTIONS_H

#include <ginac/ginac.h>

#include <string>
#include <vector>

namespace eomgen {

DECLARE_FUNCTION_2P(eom_min)
DECLARE_FUNCTION_2P(eom_max)

// Builds f(args) for a language function; returns false if `name` is not one. `arity` is set to
// the number of arguments the function takes (so the caller can report a wrong count).
bool is_language_function(const std::string &name, size_t *arity);
GiNaC::ex apply_language_function(const std::string &name, const std::vector<GiNaC::ex> &args);
std::string language_function_list();

}  // namespace eomgen

#endif
