#include "check/identity_proof.h"

namespace eomgen {

std::string IdentityProof::unproved(const std::string &holds, const std::string &claim) const
{
    return holds + " at the random points of the check, but it holds " + std::string(piecewise->name) + "(), which " +
           piecewise->piecewise + ": the points do not prove " + claim + " elsewhere, and simplification does not";
}

IdentityProof prove_identity(const GiNaC::ex &a, const GiNaC::ex &b, const std::vector<ExpectVariable> &vars)
{
    IdentityProof p{check_expect(a, b, vars), nullptr};
    if (p.r.equal && p.r.points > 0) {
        p.piecewise = piecewise_function_in(a);
        if (!p.piecewise) p.piecewise = piecewise_function_in(b);
    }
    return p;
}

}  // namespace eomgen
