// expects.h - the `expect` lines of a mechanical model: each query (position(P), mass(q1, q2),
// genforce(q), eom(q), ...) is resolved against the derivation and proved equal to the user's
// expression (expect_check.h), or reported as a SourceError at the expect line.
#ifndef EOMGEN_EXPECTS_H
#define EOMGEN_EXPECTS_H

#include <string>
#include <vector>

#include "check/expect_check.h"
#include "mechanics/lagrange.h"

namespace eomgen {

struct RouthReduction;

struct ExpectSummary {
    size_t lines = 0, by_simplification = 0, by_sampling = 0;
};

// The ranges the random points of the expect checks are drawn from, one per symbol of the model.
std::vector<ExpectVariable> sample_ranges(const MechModel &m);

// Throws SourceError (with the component, both sides and the residual) at the first failing line.
// With a Routh reduction (routh.h) of m: mass, forcing and eom are the reduced equations,
// routhian() its Routhian, and both sides of every line have the cyclic rates substituted.
ExpectSummary check_expects(const MechModel &m, const EquationsOfMotion &s, const RouthReduction *routh = nullptr);

}  // namespace eomgen

#endif
