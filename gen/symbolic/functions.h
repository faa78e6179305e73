// functions.h - the functions the modelling language offers: the scalar ones of the table in
// builtin_functions.h, and the kinematic ones that build 4x4 homogeneous transforms, vectors and
// matrices (GiNaC matrices held in an ex).
#ifndef EOMGEN_FUNCTIONS_H
#define EOMGEN_FUNCTIONS_H

#include <ginac/ginac.h>

#include "symbolic/builtin_functions.h"

#include <stdexcept>
#include <string>
#include <vector>

namespace eomgen {

// eom_group(e) for a sum, e itself otherwise; entry by entry for a matrix.
GiNaC::ex grouped(const GiNaC::ex &e);
// e with every eom_group(x) replaced by x: for symbolic comparison (expect checks), where the
// grouping would hide cancellations.
GiNaC::ex without_groups(const GiNaC::ex &e);

// Thrown by a builder when its arguments have the wrong shape; the caller adds the position.
class ShapeError : public std::invalid_argument {
public:
    using std::invalid_argument::invalid_argument;
};

// Whether `name` is a language function, and how many arguments it takes.
bool is_language_function(const std::string &name, size_t *min_arity, size_t *max_arity);
// Throws ShapeError on wrongly shaped arguments.
GiNaC::ex apply_language_function(const std::string &name, const std::vector<GiNaC::ex> &args);
std::string language_function_list();

// Shapes: a scalar is any ex that is not a GiNaC matrix.
bool is_matrix(const GiNaC::ex &e, unsigned rows = 0, unsigned cols = 0);
bool is_scalar(const GiNaC::ex &e);
bool is_transform(const GiNaC::ex &e);  // 4x4
bool is_vector3(const GiNaC::ex &e);    // 3x1
std::string shape_name(const GiNaC::ex &e);

// Parts of a homogeneous transform.
GiNaC::matrix rotation_of(const GiNaC::ex &transform);  // 3x3
GiNaC::matrix origin_of(const GiNaC::ex &transform);    // 3x1

}  // namespace eomgen

#endif
