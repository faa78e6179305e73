/* Dense solve, characteristic polynomial and eigenvalues for the gyrocompass reference. */
#include "gyro_linalg.h"

#include <complex.h>
#include <math.h>
#include <string.h>

/* the permutations of 0..n-1 with their signs, by recursion on the first free position */
static void leibniz(int n, int depth, int *perm, int *used, int sign, const double (*ent)[3], double *coef)
{
    int i, j, k;
    if (depth >= n || depth >= 4) {
        double prod[9] = { 1.0 }, next[9];
        int deg = 0;
        for (i = 0; i < n; ++i) {
            const double *e = ent[i * n + perm[i]];
            memset(next, 0, sizeof next);
            for (j = 0; j <= deg; ++j)
                for (k = 0; k < 3; ++k)
                    next[j + k] += prod[j] * e[k];
            deg += 2;
            memcpy(prod, next, sizeof next);
        }
        for (j = 0; j <= 2 * n; ++j)
            coef[j] += sign * prod[j];
        return;
    }
    for (i = 0; i < n; ++i) {
        int inversions = 0;
        if (used[i])
            continue;
        for (j = 0; j < depth; ++j)
            if (perm[j] > i)
                ++inversions;
        used[i] = 1;
        perm[depth] = i;
        leibniz(n, depth + 1, perm, used, inversions % 2 ? -sign : sign, ent, coef);
        used[i] = 0;
    }
}

void gyro_charpoly(int n, const double *M, const double *C, const double *K, double *coef)
{
    double ent[16][3];
    int perm[GYRO_LA_MAX], used[GYRO_LA_MAX] = { 0 }, i;
    for (i = 0; i <= 2 * n && i < 9; ++i)
        coef[i] = 0.0;
    if (n < 1 || n > 4)
        return;
    for (i = 0; i < n * n; ++i) {
        ent[i][0] = K[i];
        ent[i][1] = C[i];
        ent[i][2] = M[i];
    }
    leibniz(n, 0, perm, used, 1, (const double (*)[3])ent, coef);
}

/* Parlett-Reinsch balancing by powers of 2 (exact scaling: the eigenvalues do not change) */
static void balance(int n, double *A)
{
    int done = 0, i, j;
    while (!done) {
        done = 1;
        for (i = 0; i < n; ++i) {
            double c = 0.0, r = 0.0, f = 1.0, s;
            for (j = 0; j < n; ++j)
                if (j != i) {
                    c += fabs(A[j * n + i]);
                    r += fabs(A[i * n + j]);
                }
            if (c == 0.0 || r == 0.0)
                continue;
            s = c + r;
            while (c < r / 2.0) {
                c *= 4.0;
                f *= 2.0;
            }
            while (c >= 2.0 * r) {
                c /= 4.0;
                f /= 2.0;
            }
            /* c is the column sum times f^2: the scaled column and row sums are c / f and r / f */
            if ((c + r) / f < 0.95 * s) {
                done = 0;
                for (j = 0; j < n; ++j) {
                    A[i * n + j] /= f;
                    A[j * n + i] *= f;
                }
            }
        }
    }
}

/* upper Hessenberg form by elimination with row/column interchanges (similarity transforms) */
static void hessenberg(int n, double *A)
{
    int m, i, j;
    for (m = 1; m < n - 1; ++m) {
        int piv = m;
        for (i = m + 1; i < n; ++i)
            if (fabs(A[i * n + m - 1]) > fabs(A[piv * n + m - 1]))
                piv = i;
        if (A[piv * n + m - 1] == 0.0)
            continue;
        if (piv != m) {
            for (j = 0; j < n; ++j) {
                double t = A[piv * n + j];
                A[piv * n + j] = A[m * n + j];
                A[m * n + j] = t;
            }
            for (j = 0; j < n; ++j) {
                double t = A[j * n + piv];
                A[j * n + piv] = A[j * n + m];
                A[j * n + m] = t;
            }
        }
        for (i = m + 1; i < n; ++i) {
            double y = A[i * n + m - 1] / A[m * n + m - 1];
            if (y == 0.0)
                continue;
            for (j = 0; j < n; ++j)
                A[i * n + j] -= y * A[m * n + j];
            for (j = 0; j < n; ++j)
                A[j * n + m] += y * A[j * n + i];
        }
    }
}

/* eigenvalues of an upper Hessenberg matrix by single-shift complex QR (Givens rotations) with
 * the Wilkinson shift of the trailing 2 x 2 block and an exceptional shift every 10 iterations */
static int hessenberg_qr(int n, double complex *H, double complex *ev)
{
    double complex cs[GYRO_LA_MAX], sn[GYRO_LA_MAX];
    int hi = n - 1, iter = 0, lo, i, j, k;
    while (hi >= 0) {
        for (lo = hi; lo > 0; --lo)
            if (cabs(H[lo * n + lo - 1]) <= 1e-15 * (cabs(H[lo * n + lo]) + cabs(H[(lo - 1) * n + lo - 1]))) {
                H[lo * n + lo - 1] = 0.0;
                break;
            }
        if (lo == hi) {
            ev[hi] = H[hi * n + hi];
            --hi;
            iter = 0;
            continue;
        }
        if (++iter > 200)
            return -2;
        {
            double complex a = H[(hi - 1) * n + hi - 1], b = H[(hi - 1) * n + hi];
            double complex c = H[hi * n + hi - 1], d = H[hi * n + hi];
            double complex tr = a + d, disc = csqrt((a - d) * (a - d) / 4.0 + b * c);
            double complex mu1 = tr / 2.0 + disc, mu2 = tr / 2.0 - disc;
            double complex mu = cabs(mu1 - d) < cabs(mu2 - d) ? mu1 : mu2;
            if (iter % 10 == 0)
                mu = d + cabs(H[hi * n + hi - 1]);
            for (i = lo; i <= hi; ++i)
                H[i * n + i] -= mu;
            for (k = lo; k < hi; ++k) {
                double complex x = H[k * n + k], y = H[(k + 1) * n + k];
                double r = sqrt(creal(x * conj(x)) + creal(y * conj(y)));
                cs[k] = r > 0.0 ? x / r : 1.0;
                sn[k] = r > 0.0 ? y / r : 0.0;
                for (j = k; j <= hi; ++j) {
                    x = H[k * n + j];
                    y = H[(k + 1) * n + j];
                    H[k * n + j] = conj(cs[k]) * x + conj(sn[k]) * y;
                    H[(k + 1) * n + j] = -sn[k] * x + cs[k] * y;
                }
            }
            for (k = lo; k < hi; ++k) {
                int top = k + 2 < hi ? k + 2 : hi;
                for (i = lo; i <= top; ++i) {
                    double complex x = H[i * n + k], y = H[i * n + k + 1];
                    H[i * n + k] = x * cs[k] + y * sn[k];
                    H[i * n + k + 1] = -x * conj(sn[k]) + y * conj(cs[k]);
                }
            }
            for (i = lo; i <= hi; ++i)
                H[i * n + i] += mu;
        }
    }
    return 0;
}

int gyro_eigenvalues(int N, const double *A0, double *re, double *im)
{
    double A[GYRO_LA_MAX * GYRO_LA_MAX];
    double complex H[GYRO_LA_MAX * GYRO_LA_MAX], ev[GYRO_LA_MAX];
    int i, j, rc;
    for (i = 0; i < N * N; ++i)
        A[i] = A0[i];
    balance(N, A);
    hessenberg(N, A);
    for (i = 0; i < N * N; ++i)
        H[i] = A[i];
    rc = hessenberg_qr(N, H, ev);
    if (rc != 0)
        return rc;
    /* insertion sort by modulus, then imaginary part */
    for (i = 1; i < N; ++i) {
        double complex x = ev[i];
        for (j = i - 1; j >= 0 && (cabs(ev[j]) > cabs(x) * (1.0 + 1e-9) ||
                                   (fabs(cabs(ev[j]) - cabs(x)) <= 1e-9 * cabs(x) && cimag(ev[j]) > cimag(x))); --j)
            ev[j + 1] = ev[j];
        ev[j + 1] = x;
    }
    for (i = 0; i < N; ++i) {
        re[i] = creal(ev[i]);
        im[i] = cimag(ev[i]);
    }
    return 0;
}

int gyro_state_eigenvalues(int n, const double *M, const double *C, const double *K, double *re, double *im)
{
    double A[GYRO_LA_MAX * GYRO_LA_MAX] = { 0.0 };
    int N = 2 * n, i, j, k;
    for (j = 0; j < n; ++j)
        for (k = 0; k < 2; ++k) {
            double Mw[16], col[4];
            for (i = 0; i < n * n; ++i)
                Mw[i] = M[i];
            for (i = 0; i < n; ++i)
                col[i] = -(k == 0 ? K : C)[i * n + j];
            if (mech_solve(n, Mw, col) != 0)
                return -1;
            for (i = 0; i < n; ++i)
                A[(n + i) * N + k * n + j] = col[i];
        }
    for (j = 0; j < n; ++j)
        A[j * N + n + j] = 1.0;
    return gyro_eigenvalues(N, A, re, im);
}

int gyro_poly_roots(int deg, const double *coef, double *re, double *im)
{
    double A[GYRO_LA_MAX * GYRO_LA_MAX] = { 0.0 };
    int i;
    /* companion matrix: last row -coef[0..deg-1] / coef[deg], ones on the superdiagonal */
    for (i = 0; i + 1 < deg; ++i)
        A[i * deg + i + 1] = 1.0;
    for (i = 0; i < deg; ++i)
        A[(deg - 1) * deg + i] = -coef[i] / coef[deg];
    return gyro_eigenvalues(deg, A, re, im);
}
