// identity_proof_test.cpp - unit test of gen/check/identity_proof: which identities the random
// points prove everywhere. Each case is true or false by a hand derivation, stated beside it;
// a false one is shown false at a point outside the sample box.
// Plain main(): prints every failed check and returns nonzero if any failed.
#include "check/identity_proof.h"

#include <cmath>
#include <iostream>
#include <string>

using namespace GiNaC;
using eomgen::ExpectVariable;
using eomgen::IdentityProof;
using eomgen::prove_identity;

namespace {

int failures = 0;

symbol x("x"), y("y"), l("l");
const std::vector<ExpectVariable> vars = {{x, -3, 3}, {y, -3, 3}, {l, 0.5, 1.5}};

double at(const ex &e, double xv, double lv = 1)
{
    return ex_to<numeric>(e.subs(lst{x == xv, y == 0.5, l == lv}).evalf()).to_double();
}

// `truth`: the hand derivation's verdict; `beyond`: for a false identity, a point outside the box
// where the two sides differ (checked here, so the case is false for the reason stated).
void expect(const char *name, const ex &a, const ex &b, bool truth, double beyond = 0,
            const eomgen::ParameterSigns *parameters = nullptr, double l_beyond = 1)
{
    const IdentityProof p = prove_identity(a, b, vars, parameters);
    if (!p.r.equal) {
        ++failures;
        std::cerr << "FAILED " << name << ": the points do not even hold it\n";
        return;
    }
    if (p.r.points == 0) {
        ++failures;
        std::cerr << "FAILED " << name << ": proved by simplification, so the case tests nothing here\n";
    }
    if (!truth && !(std::fabs(at(a, beyond, l_beyond) - at(b, beyond, l_beyond)) > 1e-6)) {
        ++failures;
        std::cerr << "FAILED " << name << ": the case is not false at x = " << beyond << "\n";
    }
    if (p.holds() != truth) {
        ++failures;
        std::cerr << "FAILED " << name << ": " << (truth ? "refused: " + p.unproved("true", "it") : std::string("reported as holding"))
                  << "\n";
    }
}

}  // namespace

int main()
{
    const ex r = sqrt(1 + x * x);
    // sqrt((x - 5)^2) = |x - 5|: -|x - 5| is x - 5 for x < 5 only (at x = 6: -1 against 1)
    expect("negated root of a square", -sqrt(pow(x - 5, 2)), x - 5, false, 6);
    // sqrt((1 + x/1000)^2) is 1 + x/1000 only for x >= -1000
    expect("root of a square far out", sqrt(pow(1 + x / 1000, 2)) * y, (1 + x / 1000) * y, false, -2000);
    // sin(2x) = 2 sin(x) cos(x), times r = sqrt(1 + x^2) of either sign: true everywhere
    // (simplification does not expand sin(2x))
    expect("a root times an identity", r * sin(2 * x), 2 * r * sin(x) * cos(x), true);
    // a root and its powers, one base: B^(-3/2) (2 + 2x^2) = 2/sqrt(B), B = 1 + x^2, for either
    // sign of sqrt(B)
    expect("powers of one root", pow(1 + x * x, numeric(-3, 2)) * (2 + 2 * x * x) * sin(2 * x),
           4 * sin(x) * cos(x) / sqrt(1 + x * x), true);
    // the same with the root's sign wrong on one side: -2/sqrt(B) differs from 2/sqrt(B)
    // everywhere, so the points refute it (no case here); with a root of a square instead,
    // -sqrt((x - 5)^2) sin(2x) = (x - 5) sin(2x) only for x < 5
    expect("root of a square times an identity", -sqrt(pow(x - 5, 2)) * sin(2 * x), 2 * (x - 5) * sin(x) * cos(x),
           false, 6);
    // asin(sin(x/2)) = x/2 for |x| <= pi only (at x = 4: asin(sin 2) = pi - 2)
    expect("principal branch", 2 * asin(sin(x / 2)), x, false, 4);
    // sqrt(l^2) = l for l > 0: true for every positive l (an expect line's claim for a parameter
    // of positive default), false for l = -1 (a kinematic line's claim: every l)
    const eomgen::ParameterSigns positive_l{{l, 1}}, any_l{{l, 0}};
    expect("root of a parameter, positive", sqrt(l * l) * x, l * x, true, 0, &positive_l);
    expect("root of a parameter, any value", sqrt(l * l) * x, l * x, false, 1, nullptr, -1);
    expect("root of a parameter of either sign", sqrt(l * l) * x, l * x, false, 1, &any_l, -1);
    // sqrt((l - 2)^2) = |l - 2| is 2 - l on the sample box [0.5, 1.5] and l - 2 at the positive l = 3
    expect("root of a parameter reaching zero", sqrt(pow(l - 2, 2)) * x, (2 - l) * x, false, 1, &positive_l, 3);
    // l^(1/3) (1 + l^2)^(1/2) with l > 0: both bases positive, so analytic for every l > 0;
    // (l^(1/3))^3 = l there
    expect("roots of positive bases", pow(pow(l, numeric(1, 3)), 3) * sqrt(1 + l * l) * sin(2 * x),
           2 * l * sqrt(1 + l * l) * sin(x) * cos(x), true, 0, &positive_l);
    // the same root of a coordinate is refused whatever the parameters' signs
    expect("negated root of a square, positive parameter", -sqrt(pow(x - 5, 2)) * l, (x - 5) * l, false, 6, &positive_l);
    // exp(log(B)/2) is sqrt(B): exp(log((x - 5)^2)/2) = |x - 5| is 5 - x for x <= 5 only
    expect("a root as exp of a log", exp(log(pow(x - 5, 2)) / 2), 5 - x, false, 6);
    expect("a root as cosh of a log", 2 * cosh(log(pow(x - 5, 2)) / 2), 5 - x + 1 / (5 - x), false, 6);
    // exp(log(l^2)/2) = l for every l > 0
    expect("exp of a log of a positive parameter", exp(log(l * l) / 2) * x, l * x, true, 0, &positive_l);
    if (failures) std::cerr << failures << " failed\n";
    return failures ? 1 : 0;
}
