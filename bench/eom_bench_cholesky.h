/* eom_bench_cholesky.h - the benchmarks' dense Cholesky solve (the solve of SymPy's M, f in
 * bench/peer_timing.c, as sympy_nlink.py's harness does it, and of the hand-written CRBA in
 * bench/aba_*.c). */
#ifndef EOM_BENCH_CHOLESKY_H
#define EOM_BENCH_CHOLESKY_H

#include <math.h>

/* Solves M a = f for a symmetric positive definite M of order n (row-major), in place: M becomes
 * its Cholesky factor L (lower triangle). a may be f. Returns 1 when M is not positive definite. */
static inline int eom_bench_cholesky_solve(double *M, const double *f, double *a, int n)
{
    int i, j, k;
    for (j = 0; j < n; ++j) {
        double d = M[j * n + j];
        for (k = 0; k < j; ++k)
            d -= M[j * n + k] * M[j * n + k];
        if (!(d > 0.0))
            return 1;
        d = sqrt(d);
        M[j * n + j] = d;
        for (i = j + 1; i < n; ++i) {
            double s = M[i * n + j];
            for (k = 0; k < j; ++k)
                s -= M[i * n + k] * M[j * n + k];
            M[i * n + j] = s / d;
        }
    }
    for (i = 0; i < n; ++i) {
        double s = f[i];
        for (k = 0; k < i; ++k)
            s -= M[i * n + k] * a[k];
        a[i] = s / M[i * n + i];
    }
    for (i = n - 1; i >= 0; --i) {
        double s = a[i];
        for (k = i + 1; k < n; ++k)
            s -= M[k * n + i] * a[k];
        a[i] = s / M[i * n + i];
    }
    return 0;
}

#endif
