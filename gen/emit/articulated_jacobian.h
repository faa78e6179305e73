// articulated_jacobian.h - jac_x of the articulated spelling in pieces, with M^-1 applied by the
// recursion's own factors (no M, no LDL^T factorization).
//
// d udot/dx = M^-1 G, G = d(f - M a)/dx at a = udot fixed: G's column j is the derivative of the
// model's Newton-Euler residual by x_j (state_bracket, dag_jacobians.h), and M^-1 b is the
// articulated-body recursion with no velocities, gravity or loads and the joint forces b: one
// inward pass over force vectors, one outward pass over accelerations,
//   in:   u_i = b_i - S_i.p_i,  p_parent += X_i^T (p_i + (U_i/D_i) u_i)
//   out:  a'_i = X_i a_parent,  z_i = u_i/D_i - (U_i/D_i).a'_i,  a_i = a'_i + S_i z_i
// with the X, S, U and D of the recursion that computed udot (articulated.h): O(n) operations
// per column where an LDL^T solve takes 2n^2. The factors U/D and 1/D, which the rhs computes
// in its inward pass, are computed once into a workspace the column pieces read; the transforms,
// sines and cosines of the coordinates that the residual's derivative needs as well, are
// recomputed in each piece.
#ifndef EOMGEN_ARTICULATED_JACOBIAN_H
#define EOMGEN_ARTICULATED_JACOBIAN_H

#include <vector>

#include "emit/articulated.h"

namespace eomgen {

struct ArticulatedJacobian {
    // a[i] = udot_i (i < n), then a[n + k] = the factors the pieces read
    std::vector<Assignment> workspace;
    // per state column j: G[(nq + i) * nx + j] = d udot_i / dx_j (the emitted piece writes J)
    std::vector<std::vector<Assignment>> columns;
    bool recursive = false;                      // G of recursive_residual (below), not the model's residual
};

// The workspace and the columns of jac_x on e's DAG: residual is the Newton-Euler residual with
// the accelerations e.a, aba the recursion built on the same DAG. Column j's derivatives are
// one piece function each (emit.cpp).
ArticulatedJacobian articulated_jacobian(EmissionDag &e, const ArticulatedDynamics &aba, const std::vector<Scaled> &residual,
                                         size_t nq);

// The residual tau - (M a + h) by the recursive Newton-Euler algorithm on the recursion's links,
// with the accelerations the variable nodes a (one per coordinate):
//   out:  a_i = X_i a_parent + c_i + S_i a_(coord i),  a_0 = the base's acceleration
//         f_i = I_i a_i + v_i x* I_i v_i - (the link's loads)
//   in:   f_parent += X_i^T f_i;  residual_(coord i) = tau_i - S_i.f_i
// It equals the model's own Newton-Euler residual; its derivative by a state is O(n) nodes (only
// the links below a joint move with its coordinate), where that of the derived residual grows
// faster on a long chain.
std::vector<Scaled> recursive_residual(Dag &dag, const ArticulatedDynamics &aba, const std::vector<int> &a);

// M^-1 b by the recursion (see above), b indexed by coordinate.
std::vector<Scaled> articulated_solve(Dag &dag, const std::vector<ArticulatedLink> &links, const std::vector<Scaled> &b);

}  // namespace eomgen

#endif
