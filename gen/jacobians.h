// jacobians.h - the state and input Jacobians of an explicit system, symbolically.
#ifndef EOMGEN_JACOBIANS_H
#define EOMGEN_JACOBIANS_H

#include <ginac/ginac.h>

#include <vector>

#include "ode_model.h"

namespace eomgen {

struct OdeJacobians {
    std::vector<GiNaC::ex> jac_x;  // nx*nx row-major: d rhs_i / d x_j
    std::vector<GiNaC::ex> jac_u;  // nx*nu row-major: d rhs_i / d u_j
};

OdeJacobians derive_jacobians(const OdeSystem &m);

}  // namespace eomgen

#endif
