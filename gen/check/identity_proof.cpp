#include "check/identity_proof.h"

namespace eomgen {

std::string IdentityProof::unproved(const std::string &holds, const std::string &claim) const
{
    return holds + " at the random points of the check, but it holds " + restricted.what + ", which " + restricted.why + ": the points do not prove " + claim + " elsewhere, and simplification does not";
}

IdentityProof prove_identity(const GiNaC::ex &a, const GiNaC::ex &b, const std::vector<ExpectVariable> &vars,
                             bool branches)
{
    IdentityProof p{check_expect(a, b, vars), {}};
    if (p.r.equal && p.r.points > 0) {
        p.restricted = restricted_function_in(a, branches);
        if (!p.restricted.why) p.restricted = restricted_function_in(b, branches);
    }
    return p;
}

}  // namespace eomgen
