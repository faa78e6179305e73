#include "check/identity_proof.h"

#include <algorithm>

namespace eomgen {

namespace {

// More distinct square roots than this are not tried with every choice of signs (2^n checks).
constexpr size_t kMaxSignedRoots = 5;

bool half_integer(const GiNaC::ex &n)
{
    return GiNaC::is_a<GiNaC::numeric>(n) && GiNaC::ex_to<GiNaC::numeric>(n).is_rational() &&
           GiNaC::ex_to<GiNaC::numeric>(n).denom() == 2;
}

// e with every square root of one of `bases` negated: B^(p/2) -> -B^(p/2), p odd (the other
// root, r -> -r with r = sqrt(B)); bases are matched before their own roots are negated.
struct NegatedRoots : GiNaC::map_function {
    GiNaC::exvector bases;
    GiNaC::ex operator()(const GiNaC::ex &e) override
    {
        if (!GiNaC::is_a<GiNaC::power>(e)) return e.map(*this);
        const GiNaC::ex p = GiNaC::pow((*this)(e.op(0)), (*this)(e.op(1)));
        if (!half_integer(e.op(1))) return p;
        for (const GiNaC::ex &b : bases)
            if (b.is_equal(e.op(0))) return -p;
        return p;
    }
};

// A root (or exp of a log) of the parameters alone whose base (every log's argument) is analytic
// and positive on their orthant: analytic there.
bool analytic_on_orthant(const GiNaC::ex &part, const ParameterSigns &signs)
{
    for (GiNaC::const_preorder_iterator it = part.preorder_begin(); it != part.preorder_end(); ++it)
        if (GiNaC::is_a<GiNaC::symbol>(*it) && !signs.count(*it)) return false;
    if (GiNaC::is_a<GiNaC::power>(part)) return positive_on_orthant(part.op(0), signs);
    for (GiNaC::const_preorder_iterator it = part.preorder_begin(); it != part.preorder_end(); ++it)
        if (const BuiltinFunction *f = builtin_of(*it); f && f->id == Builtin::log && !positive_on_orthant(it->op(0), signs))
            return false;
    return true;
}

}  // namespace

std::string IdentityProof::unproved(const std::string &holds, const std::string &claim) const
{
    return holds + " at the random points of the check, but it holds " + restricted.what + ", which " + restricted.why + ": the points do not prove " + claim + " elsewhere, and simplification does not";
}

IdentityProof prove_identity(const GiNaC::ex &a, const GiNaC::ex &b, const std::vector<ExpectVariable> &vars,
                             const ParameterSigns *parameters)
{
    RestrictedFilter counts;
    if (parameters) counts = [parameters](const GiNaC::ex &part) { return !analytic_on_orthant(part, *parameters); };
    IdentityProof p{check_expect(a, b, vars), {}};
    if (!p.r.equal || p.r.points == 0) return p;
    const GiNaC::lst sides{a, b};
    p.restricted = restricted_function_in(sides, kRestrictPiecewise | kRestrictPrincipal);
    if (!p.restricted.why) p.restricted = restricted_function_in(sides, kRestrictRoots, counts);
    if (p.restricted.why) return p;
    // Square roots: a - b with r_i = sqrt(B_i) is analytic in x and the r_i, and its continuation
    // from the box reaches every real point with each r_i either sign. So the identity holds
    // wherever it is defined when it holds on the box with every choice of the roots' signs.
    const std::vector<RestrictedPart> roots = restricted_parts_in(sides, kRestrictSquareRoots, counts);
    if (roots.size() > kMaxSignedRoots) {
        p.restricted = roots.front();
        p.restricted.why = "takes the principal root (never negative), and the line holds more than 5 distinct roots, "
                           "too many to try with either sign";
        return p;
    }
    for (size_t signs = 1; signs < (size_t{1} << roots.size()); ++signs) {
        NegatedRoots negated;
        size_t first = roots.size();
        for (size_t i = 0; i < roots.size(); ++i)
            if (signs >> i & 1) negated.bases.push_back(roots[i].base), first = std::min(first, i);
        if (check_expect(negated(a), negated(b), vars).equal) continue;
        p.restricted = roots[first];
        p.restricted.why = "takes the principal root (never negative), and the line does not hold with its negative root";
        return p;
    }
    return p;
}

}  // namespace eomgen
