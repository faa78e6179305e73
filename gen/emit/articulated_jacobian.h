// articulated_jacobian.h - jac_x of the articulated spelling in pieces: the bracket G by the
// analytic derivatives of the recursive Newton-Euler algorithm, M^-1 applied by the recursion's
// own factors (no M, no LDL^T factorization, no DAG derivative of a residual).
//
// d udot/dx = M^-1 G, G = d(tau - M a - h)/dx at a = udot fixed. The residual is the recursive
// Newton-Euler algorithm on the recursion's links (articulated.h), at a = udot:
//   out:  v_i = X_i v_p + vJ_i,  a_i = X_i a_p + c_J + v_i x vJ_i + S_i udot_i  (a_0 = the base's)
//         f_i = I_i a_i + v_i x* I_i v_i - (the link's loads)
//   in:   F_i = f_i + sum over the children k of X_k^T F_k;  residual_i = tau_i - S_i.F_i
// A joint transform X(q) = X_J(a q + b(t)) about or along its axis has dX/dq = -(S x) X, so by a
// state x (a primed quantity is its derivative, q' = dq_i/dx is 1 at the column's own joint):
//   out:  v'_i = X_i v'_p + q' (X_i v_p) x S_i + vJ'_i
//         a'_i = X_i a'_p + q' (X_i a_p) x S_i + v'_i x vJ_i + v_i x vJ'_i
//         f'_i = I_i a'_i + v'_i x* I_i v_i + v_i x* I_i v'_i - (the loads)'
//   in:   F'_i = f'_i + sum over the children k of X_k^T (F'_k + q'_k S_k x* F_k)
//         G_i = tau'_i - S_i.F'_i
// with vJ' = S (the rate)' and the loads' and tau's derivatives (genforces, potentials,
// dissipation: local expressions) taken on the DAG. By q_k only the links below joint k move and
// only the links on its path to the base collect forces; by a rate only those below it: O(n)
// nodes per column, zeros dropped (a joint about a frame axis makes (X v) x S a permutation).
// M^-1 b is the articulated-body recursion with no velocities, gravity or loads and the joint
// forces b, one inward pass over force vectors, one outward pass over accelerations:
//   in:   u_i = b_i - S_i.p_i,  p_parent += X_i^T (p_i + (U_i/D_i) u_i)
//   out:  a'_i = X_i a_parent,  z_i = u_i/D_i - (U_i/D_i).a'_i,  a_i = a'_i + S_i z_i
// (O(n) per column where an LDL^T solve takes 2n^2). Everything the columns share (X, v, vJ,
// X v_p, X a_p, I v, F and the factors U/D, 1/D) is computed once into a workspace the column
// pieces read; only the loads' and tau's derivatives are computed in the pieces.
#ifndef EOMGEN_ARTICULATED_JACOBIAN_H
#define EOMGEN_ARTICULATED_JACOBIAN_H

#include <vector>

#include "emit/articulated.h"

namespace eomgen {

struct ArticulatedJacobian {
    // a[k] = the shared quantities the pieces read, in order
    std::vector<Assignment> workspace;
    // per state column j: G[(nq + i) * nx + j] = d udot_i / dx_j (the emitted piece writes J)
    std::vector<std::vector<Assignment>> columns;
};

// The workspace and the columns of jac_x on e's DAG, aba the recursion built on the same DAG.
// Column j's derivatives are one piece function each (emit.cpp).
ArticulatedJacobian articulated_jacobian(EmissionDag &e, const ArticulatedDynamics &aba, size_t nq);

// M^-1 (b - S^T of the loads summed over each joint's subtree) by the recursion (see above):
// b indexed by coordinate, loads (none, or one force per link) the p_i the inward pass starts from.
std::vector<Scaled> articulated_solve(Dag &dag, const std::vector<ArticulatedLink> &links, const std::vector<Scaled> &b,
                                      const std::vector<spatial::V6> &loads = {});

}  // namespace eomgen

#endif
