// parameter_signs.h - where an expression of parameters alone is analytic and positive.
//
// An expect line claims its identity for every value of each parameter of the sign of its
// default (a zero default: every value), an open orthant. A root of a base that is analytic and
// positive on the whole orthant is analytic there, so an identity that the random points prove
// on the parameters' sample box holds on all of the orthant: sqrt(l^2) is l for every l > 0.
// A base that reaches zero or a pole there is not (sqrt((l - 1)^2) is |l - 1|).
#ifndef EOMGEN_PARAMETER_SIGNS_H
#define EOMGEN_PARAMETER_SIGNS_H

#include <ginac/ginac.h>

#include <map>

namespace eomgen {

// The sign each parameter keeps: 1, -1, or 0 for any real value.
using ParameterSigns = std::map<GiNaC::ex, int, GiNaC::ex_is_less>;

// Whether e is finite and positive at every point of the orthant, by its form: sums and products
// of terms of known sign, integer powers, powers of positive bases, exp and cosh of analytic
// arguments. False where the form does not show it (also for a symbol that is no parameter).
bool positive_on_orthant(const GiNaC::ex &e, const ParameterSigns &signs);

}  // namespace eomgen

#endif
