/* mech_solve.h - a small dense linear solve for the tests' hand-written references (libm only,
 * no generated code: the gyrocompass reference uses it too). */
#ifndef MECH_SOLVE_H
#define MECH_SOLVE_H

/* Solves the n x n system A z = b (row-major A, n <= 8) by Gaussian elimination with partial
 * pivoting, in place (A and b are overwritten, z in b). Returns 0, or 1 for a zero pivot. */
int mech_solve(int n, double *A, double *b);

#endif
