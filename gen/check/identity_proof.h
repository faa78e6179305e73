// identity_proof.h - two expressions proved equal everywhere, not only on the box the random
// points of expect_check.h are drawn from.
//
// Random points prove an analytic identity: vanishing on the open box, a - b vanishes wherever
// it is defined. They do not prove one holding a piecewise function (BuiltinFunction::piecewise:
// abs, sign, step, min, max, atan2), a principal branch (asin, acos, atan) or a root (a power
// with a non-integer exponent and a base that holds a symbol), which may vanish on the box and
// not beyond it (step(t - 20) for t in [0, 10], atan2(sin(x), cos(x)) - x for x in [-3, 3],
// asin(sin(x)) - x beyond pi/2, sqrt((x - 5)^2) - (5 - x) beyond 5). Such an identity must be
// proved by simplification, except for square roots (exponents odd multiples of 1/2): an
// identity that holds at the points with every choice of the signs of its square roots holds
// wherever it is defined (prove_identity); roots of parameters alone with a positive base hold on
// the parameters' orthant (parameter_signs.h). Every proof whose result the generator reports or
// relies on (expect lines, kinematic lines, cyclic coordinates, the cyclic coordinates of
// eomgen linearize) goes through here.
#ifndef EOMGEN_IDENTITY_PROOF_H
#define EOMGEN_IDENTITY_PROOF_H

#include <string>
#include <vector>

#include "check/expect_check.h"
#include "check/parameter_signs.h"
#include "symbolic/builtin_functions.h"

namespace eomgen {

struct IdentityProof {
    ExpectResult r;
    // Where only the random points hold the identity and a side holds a restricted part they do
    // not prove it for: the first one (restricted.why non-null).
    RestrictedPart restricted;
    bool holds() const { return r.equal && restricted.why == nullptr; }
    // With `restricted`: "<holds> at the random points of the check, but it holds step(), which is
    // defined by cases: the points do not prove <claim> elsewhere, and simplification does not"
    std::string unproved(const std::string &holds, const std::string &claim) const;
};

// With `parameters`, the identity is claimed for every value of each of these parameters of its
// sign (parameter_signs.h) and every value of the other symbols: a root (or exp of a log) of
// these parameters alone whose base (the log's argument) is analytic and positive on that
// orthant is analytic there, so the points prove it and it counts as no root (sqrt(l^2) = l for
// a positive parameter l). Without, and for every other root, the identity is claimed wherever
// it is defined.
IdentityProof prove_identity(const GiNaC::ex &a, const GiNaC::ex &b, const std::vector<ExpectVariable> &vars,
                             const ParameterSigns *parameters = nullptr);

}  // namespace eomgen

#endif
