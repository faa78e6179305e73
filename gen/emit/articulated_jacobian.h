// articulated_jacobian.h - jac_x of the articulated spelling in pieces: the bracket G by the
// closed-form derivatives of the recursive Newton-Euler algorithm, M^-1 applied by the
// recursion's own factors (no M, no LDL^T factorization, no DAG derivative of a residual).
//
// d udot/dx = M^-1 G, G = d(tau - M a - h)/dx at a = udot fixed. The residual is the recursive
// Newton-Euler algorithm on the recursion's links (articulated.h), at a = udot:
//   out:  v_i = X_i v_p + vJ_i,  a_i = X_i a_p + c_J + v_i x vJ_i + S_i udot_i  (a_0 = the base's)
//         f_i = I_i a_i + v_i x* I_i v_i - (the link's loads)
//   in:   F_i = f_i + sum over the children k of X_k^T F_k;  residual_i = tau_i - S_i.F_i
// A joint transform X(q) = X_J(a q + b(t)) about or along its axis has dX/dq = -(S x) X: moving
// q_j turns (or shifts) the subtree of link j rigidly about S_j, and the spatial quantities of
// that subtree change by S_j x (motions) and S_j x* (forces) in any common frame, apart from
// what the subtree's velocities and accelerations gain relative to j's parent (velocity v_p and
// acceleration a_p of the parent, in j's frame): with u = S_j, w = u x v_p, psi = u x a_p - w x v_p,
//   by q_j:     dF_i = u x* F_i - I^C_i psi - B^C_i w          (i in the subtree of j)
//   by qdot_j:  dF_i = B^C_i u - 2 I^C_i w,  u = dvJ_j/dqdot_j
// where I^C_i is the composite inertia of i's subtree and B^C_i the composite of
// B_k x = I_k (x x v_k) + x x* (I_k v_k) + v_k x* (I_k x) (both added to the parent as X^T . X).
// For a joint i below j the pairing S_i.F_i is invariant under the rigid turn, so
//   by q_j:     G_i = Y_i.psi + Z_i.w,     by qdot_j:  G_i = 2 Y_i.w - Z_i.u,
// Y_i = I^C_i S_i, Z_i = (B^C_i)^T S_i, with psi, w, u carried into i's frame by the X of the
// links between; j and its ancestors see the load dF_j at link j (G_i = -S_i.(dF_j moved to i)),
// which the solve below carries inward. The loads' and tau's own dependence on the state (a load
// in inertial axes or another link's, genforces, potentials, dissipation) enters as their DAG
// derivatives, link loads and joint forces. Per column: one load, and two dot products per joint
// below j (zeros dropped: a joint about a frame axis makes S a unit vector).
// M^-1 (b - S^T of link loads phi summed over each joint's subtree) is the articulated-body
// recursion with no velocities or gravity, the joint forces b and the link loads phi, one inward
// pass over force vectors and one outward pass over accelerations:
//   in:   p_i = phi_i + sum over the children,  u_i = b_i - S_i.p_i,  p_parent += X_i^T (p_i + (U_i/D_i) u_i)
//   out:  a'_i = X_i a_parent,  z_i = u_i/D_i - (U_i/D_i).a'_i,  a_i = a'_i + S_i z_i
// (O(n) per column where an LDL^T solve takes 2n^2). Everything the columns share (X, X v_p,
// X a_p, F, I^C, B^C, Y, Z at each joint, and the factors U/D, 1/D) is computed once into a
// workspace the column pieces read; the loads' and tau's derivatives are computed in the pieces.
#ifndef EOMGEN_ARTICULATED_JACOBIAN_H
#define EOMGEN_ARTICULATED_JACOBIAN_H

#include <vector>

#include "emit/articulated.h"

namespace eomgen {

// What every column reads at a link, as workspace leaves: X at every link; at a joint, per column
// kind (0: by its coordinate, 1: by its rate) the load at the joint and the two vectors carried to
// the joints below (by q: P = psi, W = w; by the rate: P = u, W = w), and Y = I^C S, Z = (B^C)^T S.
struct JacobianLink {
    spatial::M6 X;
    std::array<spatial::V6, 2> load, P, W;
    spatial::V6 Y, Z;
};

struct ArticulatedJacobian {
    // a[k] = the shared quantities the pieces read, in order
    std::vector<Assignment> workspace;
    std::vector<JacobianLink> shared;       // per link, the leaves above
    std::vector<ArticulatedLink> factored;  // the recursion's links with X, U/D and 1/D as leaves
    // per state column j: G[(nq + i) * nx + j] = d udot_i / dx_j (the emitted piece writes J);
    // empty where not asked for (the loop form, articulated_loops.h, builds none)
    std::vector<std::vector<Assignment>> columns;
};

// The workspace and, where columns, the columns of jac_x on e's DAG, aba the recursion built on
// the same DAG. Column j's derivatives are one piece function each (emit.cpp).
ArticulatedJacobian articulated_jacobian(EmissionDag &e, const ArticulatedDynamics &aba, size_t nq, bool columns = true);

// The loads' and tau's own dependence on the state node var (a load in inertial axes or another
// link's, genforces, potentials, dissipation), as their DAG derivatives: b per coordinate, the
// link loads phi per link (G = b - S^T of phi summed over each joint's subtree).
struct BracketColumn {
    std::vector<Scaled> b;
    std::vector<spatial::V6> phi;
};
BracketColumn own_dependence(Dag &dag, const ArticulatedDynamics &aba, int var);

// M^-1 (b - S^T of the loads summed over each joint's subtree) by the recursion (see above):
// b indexed by coordinate, loads (none, or one force per link) the p_i the inward pass starts from.
std::vector<Scaled> articulated_solve(Dag &dag, const std::vector<ArticulatedLink> &links, const std::vector<Scaled> &b,
                                      const std::vector<spatial::V6> &loads = {});

}  // namespace eomgen

#endif
