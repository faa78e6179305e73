/* ldlt_test.c - the emitted LDL^T factor and solve (gen/emit/ldlt.h; n = 1..12, straight-line and
 * loops, written by ldlt_print.cpp) against Gaussian elimination with partial pivoting written
 * here.
 *
 * Symmetric positive definite M (random A A^T + I/10; a prescribed spectrum of condition 1e8;
 * rows and columns scaled by 10^-3..10^3): the factorization succeeds, reading only the lower
 * triangle (the upper one holds NaN); the residual of the solve is at rounding level (normwise
 * backward error under 4 n^2 eps: |L| D |L^T| has the diagonal of M, so its norm is at most n
 * |M|); the solution agrees with elimination's to 8 n^2 eps times the condition number; and both
 * forms give the same bits. M = L D L^T of small integers (every operation exact): the factor holds
 * L, 1 / d_j and L_ij d_j bit for bit. Indefinite (one eigenvalue -1/2; a pivot of -1), singular
 * (a pivot of exactly 0, all ones, a zero row and column), a zero or negative diagonal entry and
 * NaN entries: both forms return EOM_ERR_SINGULAR_MASS. */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "eom_model.h"
#include "ldlt_cases.h"

#define NMAX 12

static int failures;
static double worst_backward, worst_forward; /* relative to their tolerances */

static unsigned long long rng = 0x9e3779b97f4a7c15ULL;

/* uniform in [-1, 1) */
static double uniform(void)
{
    rng ^= rng << 13;
    rng ^= rng >> 7;
    rng ^= rng << 17;
    return (double)(rng >> 11) * (2.0 / 9007199254740992.0) - 1.0;
}

static double norm_inf(int n, const double *v)
{
    double s = 0.0;
    int i;
    for (i = 0; i < n; ++i)
        if (fabs(v[i]) > s) s = fabs(v[i]);
    return s;
}

static double matrix_norm_inf(int n, const double *M)
{
    double s = 0.0;
    int i, j;
    for (i = 0; i < n; ++i) {
        double r = 0.0;
        for (j = 0; j < n; ++j) r += fabs(M[i * n + j]);
        if (r > s) s = r;
    }
    return s;
}

/* x = M^-1 b by Gaussian elimination with partial pivoting on the full M */
static void gauss_solve(int n, const double *M, const double *b, double *x)
{
    double A[NMAX * NMAX], y[NMAX];
    int i, j, k;
    memcpy(A, M, sizeof(double) * (size_t)(n * n));
    memcpy(y, b, sizeof(double) * (size_t)n);
    for (k = 0; k < n; ++k) {
        int p = k;
        for (i = k + 1; i < n; ++i)
            if (fabs(A[i * n + k]) > fabs(A[p * n + k])) p = i;
        if (p != k) {
            double t;
            for (j = 0; j < n; ++j) t = A[k * n + j], A[k * n + j] = A[p * n + j], A[p * n + j] = t;
            t = y[k], y[k] = y[p], y[p] = t;
        }
        for (i = k + 1; i < n; ++i) {
            double l = A[i * n + k] / A[k * n + k];
            for (j = k; j < n; ++j) A[i * n + j] -= l * A[k * n + j];
            y[i] -= l * y[k];
        }
    }
    for (i = n - 1; i >= 0; --i) {
        double s = y[i];
        for (j = i + 1; j < n; ++j) s -= A[i * n + j] * x[j];
        x[i] = s / A[i * n + i];
    }
}

/* |M|_inf |M^-1|_inf, the inverse by elimination */
static double condition(int n, const double *M)
{
    double Minv[NMAX * NMAX], e[NMAX], c[NMAX];
    int i, j;
    for (j = 0; j < n; ++j) {
        for (i = 0; i < n; ++i) e[i] = i == j ? 1.0 : 0.0;
        gauss_solve(n, M, e, c);
        for (i = 0; i < n; ++i) Minv[i * n + j] = c[i];
    }
    return matrix_norm_inf(n, M) * matrix_norm_inf(n, Minv);
}

/* M = A A^T (+ shift I) with A n x cols, entries uniform in [-1, 1) */
static void gram(int n, int cols, double shift, double *M)
{
    double A[NMAX * NMAX];
    int i, j, k;
    for (i = 0; i < n * cols; ++i) A[i] = uniform();
    for (i = 0; i < n; ++i)
        for (j = 0; j < n; ++j) {
            double s = i == j ? shift : 0.0;
            for (k = 0; k < cols; ++k) s += A[i * cols + k] * A[j * cols + k];
            M[i * n + j] = s;
        }
}

/* M = Q diag(lambda) Q^T, Q orthogonal (Gram-Schmidt, twice, on random columns) */
static void with_spectrum(int n, const double *lambda, double *M)
{
    double Q[NMAX * NMAX];
    int i, j, k, pass;
    for (i = 0; i < n * n; ++i) Q[i] = uniform();
    for (j = 0; j < n; ++j) {
        double len = 0.0;
        for (pass = 0; pass < 2; ++pass)
            for (k = 0; k < j; ++k) {
                double d = 0.0;
                for (i = 0; i < n; ++i) d += Q[i * n + k] * Q[i * n + j];
                for (i = 0; i < n; ++i) Q[i * n + j] -= d * Q[i * n + k];
            }
        for (i = 0; i < n; ++i) len += Q[i * n + j] * Q[i * n + j];
        len = sqrt(len);
        for (i = 0; i < n; ++i) Q[i * n + j] /= len;
    }
    for (i = 0; i < n; ++i)
        for (j = 0; j < n; ++j) {
            double s = 0.0;
            for (k = 0; k < n; ++k) s += Q[i * n + k] * lambda[k] * Q[j * n + k];
            M[i * n + j] = s;
        }
    for (i = 0; i < n; ++i) /* exactly symmetric */
        for (j = i + 1; j < n; ++j) M[i * n + j] = M[j * n + i];
}

/* M = L D L^T with L unit lower triangular of integers in -2..2 and D = diag(d): with small
 * integers and d_j in {1, 2, 4} every operation of the factorization is exact */
static void integer_ldlt(int n, const double *d, double *L, double *M)
{
    int i, j, k;
    for (i = 0; i < n; ++i)
        for (j = 0; j < n; ++j) L[i * n + j] = j < i ? floor(2.5 * uniform() + 0.5) : (i == j ? 1.0 : 0.0);
    for (i = 0; i < n; ++i)
        for (j = 0; j < n; ++j) {
            double s = 0.0;
            for (k = 0; k < n; ++k) s += L[i * n + k] * d[k] * L[j * n + k];
            M[i * n + j] = s;
        }
}

/* the factor of M with NaN in its upper triangle, which the factorization must not read */
static int factor_lower(const ldlt_case *c, const double *M, double *F)
{
    int i, j, n = c->n;
    for (i = 0; i < n; ++i)
        for (j = 0; j < n; ++j) F[i * n + j] = j > i ? (double)NAN : M[i * n + j];
    return c->factor(F);
}

static void positive_definite(const char *kind, int n, const double *M)
{
    double b[NMAX], xg[NMAX], x[2][NMAX], F[2][NMAX * NMAX], r[NMAX];
    const double kappa = condition(n, M), eps = DBL_EPSILON;
    const double backward_tol = 4.0 * n * n * eps, forward_tol = 8.0 * n * n * eps * kappa;
    int i, j, form = 0, k;
    for (i = 0; i < n; ++i) b[i] = uniform();
    gauss_solve(n, M, b, xg);
    for (k = 0; k < ldlt_case_count; ++k) {
        const ldlt_case *c = &ldlt_cases[k];
        double backward, forward, dx[NMAX];
        if (c->n != n) continue;
        if (factor_lower(c, M, F[form]) != EOM_OK) {
            printf("FAIL %s n = %d, %s: factor of a positive definite M (condition %.1e) failed\n", kind, n, c->form,
                   kappa);
            ++failures;
            return;
        }
        memcpy(x[form], b, sizeof b);
        c->solve(F[form], x[form]);
        for (i = 0; i < n; ++i) {
            double s = -b[i];
            for (j = 0; j < n; ++j) s += M[i * n + j] * x[form][j];
            r[i] = s;
            dx[i] = x[form][i] - xg[i];
        }
        backward = norm_inf(n, r) / (matrix_norm_inf(n, M) * norm_inf(n, x[form]) + norm_inf(n, b));
        forward = norm_inf(n, dx) / norm_inf(n, xg);
        if (backward / backward_tol > worst_backward) worst_backward = backward / backward_tol;
        if (forward / forward_tol > worst_forward) worst_forward = forward / forward_tol;
        if (!(backward <= backward_tol) || !(forward <= forward_tol)) {
            printf("FAIL %s n = %d, %s: backward error %.2e (tolerance %.2e), difference from elimination %.2e "
                   "(tolerance %.2e)\n", kind, n, c->form, backward, backward_tol, forward, forward_tol);
            ++failures;
        }
        ++form;
    }
    if (form != 2) {
        printf("FAIL n = %d: %d forms instead of 2\n", n, form);
        ++failures;
    } else if (memcmp(F[0], F[1], sizeof(double) * (size_t)(n * n)) != 0 || memcmp(x[0], x[1], sizeof(double) * (size_t)n) != 0) {
        printf("FAIL %s n = %d: the two forms give different bits\n", kind, n);
        ++failures;
    }
}

/* M = L D L^T exactly (integer_ldlt, d_j in {1, 2, 4}): the factor is L below the diagonal, 1 / d_j
 * on it and L_ij d_j above it, bit for bit */
static void exact_layout(int n)
{
    double d[NMAX], L[NMAX * NMAX], M[NMAX * NMAX], F[NMAX * NMAX];
    int i, j, k;
    for (i = 0; i < n; ++i) d[i] = pow(2.0, floor(1.5 * uniform() + 1.5));
    integer_ldlt(n, d, L, M);
    for (k = 0; k < ldlt_case_count; ++k) {
        const ldlt_case *c = &ldlt_cases[k];
        int status, wrong = 0;
        if (c->n != n) continue;
        status = factor_lower(c, M, F);
        for (i = 0; i < n; ++i)
            for (j = 0; j < n; ++j) {
                double want = j < i ? L[i * n + j] : (i == j ? 1.0 / d[i] : L[j * n + i] * d[i]);
                if (F[i * n + j] != want) ++wrong;
            }
        if (status != EOM_OK || wrong) {
            printf("FAIL exact L D L^T n = %d, %s: status %d, %d entries not in the documented layout\n", n, c->form,
                   status, wrong);
            ++failures;
        }
    }
}

static void rejected(const char *kind, int n, const double *M)
{
    double F[NMAX * NMAX];
    int k;
    for (k = 0; k < ldlt_case_count; ++k) {
        const ldlt_case *c = &ldlt_cases[k];
        int status;
        if (c->n != n) continue;
        status = factor_lower(c, M, F);
        if (status != EOM_ERR_SINGULAR_MASS) {
            printf("FAIL %s n = %d, %s: factor returned %d, not EOM_ERR_SINGULAR_MASS\n", kind, n, c->form, status);
            ++failures;
        }
    }
}

int main(void)
{
    double M[NMAX * NMAX], lambda[NMAX];
    int n, trial, i, j;
    for (n = 1; n <= NMAX; ++n) {
        for (trial = 0; trial < 10; ++trial) {
            gram(n, n, 0.1, M);
            positive_definite("A A^T + I/10", n, M);
            for (i = 0; i < n; ++i) lambda[i] = pow(10.0, -8.0 * (n == 1 ? 1.0 : (double)i / (n - 1)));
            with_spectrum(n, lambda, M);
            positive_definite("condition 1e8", n, M);
            gram(n, n, 0.1, M);
            {
                double s[NMAX];
                for (i = 0; i < n; ++i) s[i] = pow(10.0, 3.0 * uniform());
                for (i = 0; i < n; ++i)
                    for (j = 0; j < n; ++j) M[i * n + j] *= s[i] * s[j];
            }
            positive_definite("scaled rows and columns", n, M);

            for (i = 0; i < n; ++i) lambda[i] = 0.5 + 0.5 * fabs(uniform());
            lambda[trial % n] = -0.5;
            with_spectrum(n, lambda, M);
            rejected("indefinite", n, M);
            exact_layout(n);
            {  /* an exactly zero or negative pivot d_p, computed exactly */
                double d[NMAX], L[NMAX * NMAX];
                for (i = 0; i < n; ++i) d[i] = pow(2.0, floor(1.5 * uniform() + 1.5));
                d[trial % n] = 0.0;
                integer_ldlt(n, d, L, M);
                rejected("exactly singular L D L^T", n, M);
                d[trial % n] = -1.0;
                integer_ldlt(n, d, L, M);
                rejected("L D L^T with a negative pivot", n, M);
            }
        }
        for (i = 0; i < n * n; ++i) M[i] = n > 1 ? 1.0 : 0.0;
        rejected(n > 1 ? "all ones" : "zero", n, M);
        for (j = 0; j < n; ++j) {
            gram(n, n, 0.1, M);
            for (i = 0; i < n; ++i) M[i * n + j] = M[j * n + i] = 0.0;
            rejected("zero row and column", n, M);
            gram(n, n, 0.1, M);
            M[j * n + j] = -M[j * n + j];
            rejected("negative diagonal entry", n, M);
            gram(n, n, 0.1, M);
            M[j * n + j] = (double)NAN;
            rejected("NaN on the diagonal", n, M);
            if (j > 0) {
                gram(n, n, 0.1, M);
                M[j * n + 0] = M[0 * n + j] = (double)NAN;
                rejected("NaN below the diagonal", n, M);
            }
        }
    }
    printf("largest backward error %.3f of its tolerance, largest difference from elimination %.3f of its tolerance\n",
           worst_backward, worst_forward);
    if (failures) printf("%d failures\n", failures);
    return failures ? 1 : 0;
}
