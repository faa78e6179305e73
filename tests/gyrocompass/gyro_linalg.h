/* Small dense linear algebra for the gyrocompass reference (n <= GYRO_LA_MAX), libm only. */
#ifndef GYRO_LINALG_H
#define GYRO_LINALG_H

#define GYRO_LA_MAX 8

/* Linear solves: mech_solve (tests/mech/mech_solve.h). */
#include "mech_solve.h"

/* coef[0..2n] (ascending powers of s) of det(M s^2 + C s + K), n <= 4, by the Leibniz expansion
 * over the permutations with polynomial entries (no eigenvalues involved). */
void gyro_charpoly(int n, const double *M, const double *C, const double *K, double *coef);

/* The eigenvalues of a real N x N matrix (row-major): balancing, Hessenberg form by stabilized
 * elimination, complex shifted QR; sorted by modulus, then by imaginary part. Returns 0, or -2
 * without convergence. */
int gyro_eigenvalues(int N, const double *A, double *re, double *im);

/* The roots of sum coef[i] s^i (degree deg <= GYRO_LA_MAX) as the eigenvalues of its companion
 * matrix. */
int gyro_poly_roots(int deg, const double *coef, double *re, double *im);

/* The eigenvalues (re[i], im[i], i < 2n) of the state matrix [[0, I], [-M^-1 K, -M^-1 C]] of
 * M xdd + C xd + K x = 0, that is the s of solutions x = a e^{s t}, by gyro_eigenvalues.
 * Returns 0, -1 for a singular M, -2 without convergence. */
int gyro_state_eigenvalues(int n, const double *M, const double *C, const double *K, double *re, double *im);

#endif
