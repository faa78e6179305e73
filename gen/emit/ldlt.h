// ldlt.h - the emitted factorization M = L D L^T of the mass matrix and its solve: the bodies of
// <model>_factor and <model>_solve.
//
// In place in the n x n row-major M, of which the factorization reads the lower triangle: the unit
// lower triangular L below the diagonal, 1 / d_j on it, and L_ij d_j above it. No square roots and
// one division per pivot (both sit on the dependency chain from M to the accelerations). A pivot
// d_j that is not greater than 1e-13 M_jj returns EOM_ERR_SINGULAR_MASS: d_j = M_jj - sum_k
// L_jk^2 d_k never exceeds M_jj while the earlier pivots are positive, so the same test rejects
// M_jj <= 0, and NaN.
//
// The algorithm is written once (ldlt.cpp) and rendered in either form: straight-line code with
// every index a constant, or loops over the constant <UPPER>_NSPEEDS. Both forms do the same
// operations in the same order.
#ifndef EOMGEN_LDLT_H
#define EOMGEN_LDLT_H

#include <string>

namespace eomgen {

enum class LdltForm { StraightLine, Loops };

// The form the generator emits for n speeds (bench/ldlt.md has the measurements behind it).
LdltForm ldlt_form(int n);

// Body of `static int <model>_factor(double *M)`: returns EOM_OK or EOM_ERR_SINGULAR_MASS. `size`
// is the C spelling of n in the loop form (e.g. "PEND_NSPEEDS"). Indented by 4 spaces, no final
// newline.
std::string ldlt_factor_body(int n, LdltForm form, const std::string &size);

// The arithmetic operations of the factorization and of one solve, as the loops of ldlt.cpp do them
// (for the choice between the mass-matrix and the articulated spelling, spelling.h).
long ldlt_factor_operations(int n);
long ldlt_solve_operations(int n);

// Body of `static void <model>_solve(const double *L, double *b)`: b := (L D L^T)^-1 b.
std::string ldlt_solve_body(int n, LdltForm form, const std::string &size);

}  // namespace eomgen

#endif
