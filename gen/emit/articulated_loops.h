// articulated_loops.h - jac_x of the articulated spelling (articulated_jacobian.h) with its
// per-column work emitted as loops over the state columns: code of O(n) size doing O(n^2) work.
//
// Route (3) prints every column of G and its solve as straight-line code: n x 2n entries of about
// 40 operations, and gcc's time is linear in the operations (bench/compile.md). Here everything
// per joint stays in the workspace a (X, U/D, 1/D, Y, Z, the vectors psi, w, u a column starts
// from, the loads), and each joint's part of every column is one small loop whose body is
// specialized to that joint (its X, S, U/D entries as workspace leaves or constants, zeros
// dropped and unit entries folded by the DAG), over arrays whose column index c is innermost and
// contiguous. Per link, in this order:
//   1. outward, parents first: P, W of the ancestors' columns carried into the link's frame by X
//      (P' = X P, W' = X W), and the joint force b[c] = Y.P' + Z.W' (columns by a coordinate) or
//      2 Y.W' - Z.P' (by a rate) into J's row of the joint; the joint's own two columns start
//      from its workspace P, W (straight-line). One loop per kind and run of consecutive
//      ancestor coordinates (a chain: one run).
//   then the loads' and tau's own dependence (DAG derivatives, sparse: straight-line, per row);
//   2. inward, children first, over all 2n columns: p = (children's) + the link's loads,
//      u[c] = b[c] - S.p (kept in J's row), p_parent += X^T (p + (U/D) u);
//   3. outward over all columns: a' = X a_parent, z = u (1/D) - (U/D).a', a = a' + S z, z into
//      J's row.
// The vectors live in a scratch array s of slots of 12 x nx reals (P and W, or p, or a, entry k
// of column c at (slot 12 + k) nx + c). A link whose values only its last child reads hands its
// slot to that child (outward), a first child to its parent (inward), so a chain needs one slot;
// a tree as many as the branches live at once. Only the entries that can be nonzero (by the
// structure of X, S and U/D: three of six on a planar chain) are read or written. Each loop reads
// the entries it needs into locals first, so that a slot may be overwritten in place.
#ifndef EOMGEN_ARTICULATED_LOOPS_H
#define EOMGEN_ARTICULATED_LOOPS_H

#include <set>
#include <string>
#include <vector>

#include "emit/articulated_jacobian.h"
#include "emit/print_context.h"

namespace eomgen {

// eomgen --jac-x-form: how jac_x by the closed-form derivatives prints its columns: straight-line
// code per column (route (3) as articulated_jacobian.h prints it), the loops above, or by
// jac_x_loops' rule (automatic).
enum class JacXForm { automatic, straight_line, loops };

// Whether jac_x of a model of `speeds` speeds takes the loops: from kLoopsFromSpeeds speeds on,
// where automatic (bench/aba.md, "jac_x as loops over the state columns": the loops ran 0.88 of the
// straight-line time at planar 5, 0.82 to 0.87 at 10, 0.46 to 0.48 at 30, level at 3-D 5).
const size_t kLoopsFromSpeeds = 8;
inline bool jac_x_loops(JacXForm form, size_t speeds)
{
    return form == JacXForm::loops || (form == JacXForm::automatic && speeds >= kLoopsFromSpeeds);
}

struct JacobianLoops {
    std::vector<std::string> pieces;  // bodies of piece functions (parameters a, s, J), called in order
    std::vector<long> piece_operations;
    long operations = 0;  // as printed
    long executed = 0;    // as run: each loop body's operations times its trip count
    long scratch = 0;     // reals of s
    long temporaries = 0; // of the largest piece
    std::set<std::string> helpers;
};

// The column part of jac_x (writes J's rows nq .. nx - 1; a and the pivots computed before, as
// route (3)'s workspace), in pieces of about max_operations printed operations each.
JacobianLoops articulated_jacobian_loops(EmissionDag &e, const ArticulatedDynamics &aba, const ArticulatedJacobian &jac, size_t nq,
                                         const PrintContext &ctx, long max_operations);

}  // namespace eomgen

#endif
