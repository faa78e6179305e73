/* eom_linalg.h - small dense LU factorizations for the implicit integrators (no allocation).
 *
 * Real: A = P L U with partial pivoting, in place (row-major n*n); the pivots are stored as
 * doubles holding small integers so that a whole workspace can be one array of doubles.
 * Complex: the same for (ar + i ai), for the complex stage block of Radau IIA.
 */
#ifndef EOM_LINALG_H
#define EOM_LINALG_H

#include "eom_config.h"

/* Factor a (n*n, row-major) in place; piv gets n entries. Returns 0, or EOM_ERR_NEWTON when a
 * pivot is exactly zero or not finite (the iteration matrix is singular). */
int eom_lu_factor(int n, eom_real *a, eom_real *piv);
/* Solve (P L U) x = b in place (b has n entries). */
void eom_lu_solve(int n, const eom_real *lu, const eom_real *piv, eom_real *b);

/* Complex versions: the matrix is (ar + i ai), the right-hand side (br + i bi). */
int eom_lu_factor_complex(int n, eom_real *ar, eom_real *ai, eom_real *piv);
void eom_lu_solve_complex(int n, const eom_real *ar, const eom_real *ai, const eom_real *piv,
                          eom_real *br, eom_real *bi);

#endif
