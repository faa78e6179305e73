#include "jacobians.h"

#include "derivative.h"

namespace eomgen {

OdeJacobians derive_jacobians(const OdeSystem &m)
{
    OdeJacobians j;
    // one memoizing differentiator per variable, shared by all equations: their common
    // subexpressions are differentiated once
    for (const auto &s : m.states) {
        Differentiator d(s.sym);
        for (const auto &f : m.rhs) j.jac_x.push_back(d(f));
    }
    for (const auto &in : m.inputs) {
        Differentiator d(in.sym);
        for (const auto &f : m.rhs) j.jac_u.push_back(d(f));
    }
    // the loops above fill column-major; reorder to row-major
    const size_t nx = m.states.size(), nu = m.inputs.size();
    std::vector<GiNaC::ex> jx(nx * nx), ju(nx * nu);
    for (size_t c = 0; c < nx; ++c)
        for (size_t r = 0; r < nx; ++r) jx[r * nx + c] = j.jac_x[c * nx + r];
    for (size_t c = 0; c < nu; ++c)
        for (size_t r = 0; r < nx; ++r) ju[r * nu + c] = j.jac_u[c * nx + r];
    j.jac_x = jx;
    j.jac_u = ju;
    return j;
}

}  // namespace eomgen
