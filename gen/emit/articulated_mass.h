// articulated_mass.h - M and f of M udot = f on the links of the articulated-body recursion
// (articulated.h): M by the composite-rigid-body algorithm, f by the recursive Newton-Euler
// algorithm at udot = 0, node by node on the DAG.
//
//   in:   I^C_i = I_i + sum over the children c of X_c^T I^C_c X_c
//   M:    per joint i: F = I^C_i S_i, M_ii = S_i.F; walking to the base, F = X_k^T F at each link
//         k passed, M_ij = M_ji = S_j.F at each joint j on the way; zero between joints of which
//         neither is the other's ancestor (branches of a tree)
//   out:  a_0 = the base's acceleration (against gravity), a_i = X_i a_parent + c_i,
//         F_i = I_i a_i + v_i x* I_i v_i - (the link's loads)
//   in:   F_parent += X_i^T F_i;  f_i = tau_i - S_i.F_i
// M has one dot product per pair of a joint and its ancestors, each after the transforms between
// them: O(n^2) operations on an n-link chain (about 9 per entry on a planar one), where the
// derived M's entry (i, j) sums over the links below both; f is O(n).
#ifndef EOMGEN_ARTICULATED_MASS_H
#define EOMGEN_ARTICULATED_MASS_H

#include "emit/articulated.h"
#include "emit/spelling.h"

namespace eomgen {

// M (n x n row-major, both triangles) and f, n the number of speeds, per coordinate of d's links.
SpelledSystem composite_mass_forcing(Dag &dag, const ArticulatedDynamics &d, size_t n);

}  // namespace eomgen

#endif
