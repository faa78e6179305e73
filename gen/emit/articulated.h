// articulated.h - the articulated-body algorithm (Featherstone's ABA) for a tree of frames, built
// node by node on the emission DAG: udot without M, f or a factorization, O(n) nodes on an n-link
// chain.
//
// Every factor of the chains that carry a mass, force or torque is a link of the tree: the frame
// after that factor, with spatial vectors (angular; linear) in its own axes about its origin. A
// factor that depends on one coordinate q_i is the joint of q_i (rotation by a*q_i + b(t) about
// its axis, or translation by d*q_i + b(t), with a and d constant), one that depends on none is a
// fixed or prescribed (time-dependent) transform. Three passes:
//   out:  v_i = X_i v_parent + v_J,  c_i = c_J + v_i x v_J,  I^A_i = sum of the link's masses,
//         p^A_i = v_i x* I_i v_i - (applied forces and torques on the link)
//   in:   U = I^A S, D = S.U, w = tau - S.p^A;  I^a = I^A - U U^T / D,  p^a = p^A + I^a c + U w / D
//         (no joint: I^a = I^A, p^a = p^A + I^A c), added to the parent as X^T I^a X, X^T p^a;
//         the composite inertia I^C (the link's and its descendants' masses, added to the parent
//         as X^T I^C X) gives M_ii = S.I^C S
//   out:  a_0 = (0, -gravity),  a'_i = X_i a_parent + c_i,  udot_i = (w - U.a'_i) / D,
//         a_i = a'_i + S udot_i
// with tau_i the coordinate's genforce, -dU/dq_i of the potentials and -dD/dqdot_i of the
// dissipation. Zero entries are never built (the DAG drops exact zeros), so a joint about a frame
// axis makes S a unit vector, D one entry of I^A and U one of its columns.
//
// A candidate only where this is right by construction: speeds that are the coordinate rates,
// an inertial base, no orientation states, masses, inertias and points of application constant in
// q and t, every coordinate the joint of exactly one link and in no other kinematic quantity.
#ifndef EOMGEN_ARTICULATED_H
#define EOMGEN_ARTICULATED_H

#include <optional>
#include <vector>

#include "emit/emission_dag.h"
#include "emit/spatial_algebra.h"
#include "mechanics/equations_of_motion.h"

namespace eomgen {

// A link of the recursion as the Jacobian's solves need it (articulated_jacobian.h).
struct ArticulatedLink {
    int parent;  // index into the links, -1: the base
    int coord;   // the coordinate whose joint this is, -1: none
    spatial::M6 X;
    spatial::V6 S, Ud;  // U / D, U = I^A S
    Scaled Dinv;        // 1 / D
    spatial::M6 inertia;                // the link's own masses
    spatial::V6 applied, v, c;          // its loads, velocity and bias acceleration
    spatial::V6 vJ;                     // the joint's velocity: S times the rate, plus the prescribed motion
};

struct ArticulatedDynamics {
    std::vector<Scaled> udot;    // one per speed
    std::vector<Scaled> pivots;    // D of each joint, per speed
    std::vector<Scaled> diagonal;  // M_ii = S.I^C S of each joint, per speed
    // udot needs D > ldlt_pivot_threshold M_ii, the LDL^T factorization's test: D is the joint's
    // inertia with the joints of its subtree b free, M_ii - M_ib M_bb^-1 M_bi (the pivot of an
    // LDL^T that eliminates b first), so 0 < D <= M_ii where M is positive definite, and D is
    // rounding noise of about eps M_ii, of either sign, where M is singular in exact arithmetic.
    std::vector<ArticulatedLink> links;  // parents before children
    std::vector<Scaled> tau;             // per coordinate: genforce, -dU/dq, -dD/dqdot
    spatial::V6 base;                    // the base's acceleration, against gravity
    // B_i >= M_ii per speed for every value of the parameters, from them alone where the joint's
    // subtree has bounded distances from its axis (a rotation with no translation by a coordinate
    // or by a function of t below it; every translation joint), else M_ii itself: d > thr B_i
    // proves d > thr M_ii, so rhs computes M_ii only where that fails (docs/generator.md).
    std::vector<Scaled> diagonal_bound;
};

// The recursion on e's DAG, or nothing when the model is not a candidate (see above).
std::optional<ArticulatedDynamics> articulated_dynamics(EmissionDag &e, const MechModel &m, const EquationsOfMotion &s);

}  // namespace eomgen

#endif
