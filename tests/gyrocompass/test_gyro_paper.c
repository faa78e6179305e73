/* The numbers of sections 3.1.3 and 3.2.3 of "Dynamic analysis of a two-gyro Anschuetz compass"
 * reproduced from the reference (gyro_ref.h) with the paper's constants (gyro_paper_params):
 * the characteristic polynomials (15), (17), (19), (20), (32), (34) and the roots (16), (18),
 * (33), (35), (14), (31). docs/gyrocompass.md has the analysis.
 *
 * Convention: the paper writes solutions a e^{-lambda t}, so lambda = -s for the s of e^{s t},
 * and its polynomials are det(M s^2 + C s + K) at s = -lambda. (15)-(20) are that determinant;
 * (32), (34) are it times det M (= det of the first-order form (3), A lambda + B), the 3.62e14
 * leading coefficient being det(M)^2.
 *
 * Tolerances follow the printed precision: a printed number must lie within one unit of its
 * last printed digit of the value it stands for (the paper truncates as often as it rounds:
 * 2.19e14 for 2.1971e14, 3.62e14 for 3.6264e14). The printed roots are those of the printed
 * 3-digit polynomials (eigenvalues of their companion matrices), not of the exact polynomials:
 * the large pairs are ill-conditioned (the quadratic in lambda^2 that gives them has a nearly
 * zero discriminant: (15)'s exact 2324.27 and 2476.93 become 2388.37 and 2412.88 with the
 * coefficients rounded). The printed values that fail are listed below with the reason. */
#include "gyro_ref.h"
#include "gyro_linalg.h"
#include "gyro_paper_values.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#define PI 3.14159265358979323846

static int failures;

static void check(int ok, const char *what, double got, double want, double tol)
{
    if (!ok)
        ++failures;
    printf("%s %s: %.10g vs %.10g (tol %.3g)\n", ok ? "ok  " : "FAIL", what, got, want, tol);
}

/* the exact polynomial in lambda (ascending powers), times det M when scaled; lp > 0 in place
 * of the paper's l P */
static void exact_poly(double xi, double v, double K, int damped, int scaled, double lp, double lam[9],
                       double re[8], double im[8])
{
    gyro_params p;
    double M[16], C[16], Kk[16], Q[4], q0[4] = { 0.0 }, c[9];
    int i;
    gyro_paper_params(&p, xi, v, K, damped);
    if (lp > 0.0)
        p.Pl = lp;
    gyro_linearize(&p, q0, M, C, Kk, Q);
    gyro_charpoly(4, M, C, Kk, c);
    for (i = 0; i <= 8; ++i)
        lam[i] = c[i] * (i % 2 ? -1.0 : 1.0) * (scaled ? c[8] : 1.0);
    {
        gyro_state_eigenvalues(4, M, C, Kk, re, im);
        for (i = 0; i < 8; ++i) {
            re[i] = -re[i];
            im[i] = -im[i];
        }
    }
}

/* printed roots: the one of the companion roots nearest to it within one unit (real and
 * imaginary parts); printed conjugate pairs are given once, with the positive part */
typedef struct { double re, im, unit; const char *bad; } printed_root;

static void roots(const char *eq, const double coef[9], const printed_root *pr, int n)
{
    double re[8], im[8];
    int i, j;
    char what[128];
    check(gyro_poly_roots(8, coef, re, im) == 0, "companion QR converged", 0.0, 0.0, 0.0);
    for (i = 0; i < n; ++i) {
        double best = INFINITY, bre = 0.0, bim = 0.0;
        for (j = 0; j < 8; ++j) {
            double d = fmax(fabs(re[j] - pr[i].re), fabs(fabs(im[j]) - pr[i].im));
            if (d < best) {
                best = d;
                bre = re[j];
                bim = fabs(im[j]);
            }
        }
        snprintf(what, sizeof what, "(%s) root %.6g%+.6gi%s%s", eq, pr[i].re, pr[i].im,
                 pr[i].bad ? " KNOWN BAD: " : "", pr[i].bad ? pr[i].bad : "");
        check(pr[i].bad ? best > pr[i].unit : best <= pr[i].unit, what, pr[i].im != 0.0 ? bim : bre,
              pr[i].im != 0.0 ? pr[i].im : pr[i].re, pr[i].unit);
    }
}

/* Vieta: the state-matrix eigenvalues (QR) against the Leibniz-expanded polynomial */
static void vieta(const char *eq, const double lam[9], const double re[8], const double im[8])
{
    double sum = 0.0, prod_mod = 1.0, e2 = 0.0;
    int i, j;
    char what[96];
    for (i = 0; i < 8; ++i) {
        sum += re[i];
        prod_mod *= hypot(re[i], im[i]);
        for (j = i + 1; j < 8; ++j)
            e2 += re[i] * re[j] - im[i] * im[j];
    }
    snprintf(what, sizeof what, "(%s) exact: sum of eigenvalues = -c7/c8", eq);
    check(fabs(sum + lam[7] / lam[8]) <= 1e-9 * (1.0 + fabs(lam[7] / lam[8])), what, sum, -lam[7] / lam[8], 1e-9);
    snprintf(what, sizeof what, "(%s) exact: e2(eigenvalues) = c6/c8", eq);
    check(fabs(e2 - lam[6] / lam[8]) <= 1e-9 * fabs(lam[6] / lam[8]), what, e2, lam[6] / lam[8], 1e-9);
    snprintf(what, sizeof what, "(%s) exact: |product of eigenvalues| = c0/c8", eq);
    check(fabs(prod_mod - lam[0] / lam[8]) <= 1e-7 * lam[0] / lam[8], what, prod_mod, lam[0] / lam[8], 1e-7);
}

static void test_solver(void)
{
    /* (s - 1e-3)(s + 2e-4)(s^2 + 2000^2)(s^2 + 2 s 1500 + 1500^2 + 2200^2)(s - 0.02)(s + 0.019) */
    double r[8][2] = { { 1e-3, 0 }, { -2e-4, 0 }, { 0, 2000 }, { 0, -2000 }, { -1500, 2200 }, { -1500, -2200 },
                       { 0.02, 0 }, { -0.019, 0 } };
    double c[9] = { 1.0 }, ci[9] = { 0.0 }, re[8], im[8], worst = 0.0;
    int k, i, j;
    for (k = 0; k < 8; ++k) { /* c <- c (s - r_k), ascending powers, complex */
        c[k + 1] = c[k];
        ci[k + 1] = ci[k];
        for (i = k; i >= 0; --i) {
            double lo = i > 0 ? c[i - 1] : 0.0, loi = i > 0 ? ci[i - 1] : 0.0;
            double nr = lo - (r[k][0] * c[i] - r[k][1] * ci[i]);
            double ni = loi - (r[k][0] * ci[i] + r[k][1] * c[i]);
            c[i] = nr;
            ci[i] = ni;
        }
    }
    gyro_poly_roots(8, c, re, im);
    for (k = 0; k < 8; ++k) {
        double best = INFINITY;
        for (j = 0; j < 8; ++j)
            best = fmin(best, hypot(re[j] - r[k][0], im[j] - r[k][1]) / hypot(r[k][0], r[k][1]));
        worst = fmax(worst, best);
    }
    check(worst < 1e-8, "companion QR on known roots 2e-4 .. 2700 (relative error)", worst, 0.0, 1e-8);
}

int main(void)
{
    double xi = 30.0 * PI / 180.0, lam[9], re[8], im[8];
    /* (15) = (19) and (17) = (20), ascending powers of lambda */
    /* the printed polynomials as the paper's root finder saw them */
    double c15[9], c17[9], c32[9], c34[9];
    static const printed_root r16[4] = { { 0, 0.0016, 1e-4, NULL },
        { 0, 2387.46, 0.01, "the printed (15) gives 2388.37 (exact polynomial: 2324.27): an unprinted digit" },
        { 0, 0.0062, 1e-4, "the printed (15) gives 0.0063091, the exact one 0.0063136" },
        { 0, 2412.88, 0.01, NULL } };
    static const printed_root r18[6] = { { 0.0001, 0, 1e-4, NULL }, { 0.00159, 0, 1e-5, NULL },
        { 0.0173, 0, 1e-4, NULL }, { 0.0195, 0, 1e-4, NULL }, { 1557.71, 2239.37, 0.01, NULL },
        { 1573.85, 2429.49, 0.01, "digits transposed: the printed (17) gives 2494.49, as (14) prints" } };
    static const printed_root r14[2] = { { 1557.71, 2239.37, 0.01, NULL }, { 1573.85, 2494.49, 0.01, NULL } };
    static const printed_root r33[4] = { { 0, 0.0016, 1e-4, NULL }, { 0, 2490.45, 0.01, NULL },
        { 0, 0.0063, 1e-4, NULL }, { 0, 2311.85, 0.01, NULL } };
    static const printed_root r35[6] = { { 0.0001, 0, 1e-4, NULL }, { 0.0016, 0, 1e-4, NULL },
        { 0.017, 0, 1e-3, NULL }, { 0.019, 0, 1e-3, NULL }, { 1434.71, 2243.09, 0.01, NULL },
        { 1700.63, 2429.99, 0.01, "the printed (34) gives 1700.63 +- 2494.99i: 94 printed as 29" } };
    static const printed_root r31[2] = { { 1434.71, 2243.09, 0.01, NULL },
        { 700.63, 2494.49, 0.01, "leading 1 of 1700.63 lost, 2494.49 is (14)'s; (34) gives 1700.63 +- 2494.99i" } };
    int i;

    test_solver();
    for (i = 0; i <= 8; ++i) {
        c15[i] = gyro_p15[i].value;
        c17[i] = gyro_p17[i].value;
        c32[i] = gyro_p32[i].value;
        c34[i] = gyro_p34[i].value;
    }
    /* section 3.1.3: xi = 30 deg, v = 0.67 m/s, K = 90 deg and 45 deg; section 3.2.3: v = 0, the
     * polynomial times det M; then with l P = 6680 instead of 6675 (or K22 larger by
     * 2 C1 cos(e0) w1, as K11), where every printed coefficient of (15), (17), (32), (34),
     * (34)'s lambda^2 included, is within one unit */
    {
        printed p34_all[9];
        const struct { const char *eq; double v, K; int damped, scaled, vieta; double lp; const printed *pr; } cases[] = {
            { "15", 0.67, PI / 2.0, 0, 0, 1, 0.0, gyro_p15 }, { "17", 0.67, PI / 2.0, 1, 0, 1, 0.0, gyro_p17 },
            { "19", 0.67, PI / 4.0, 0, 0, 0, 0.0, gyro_p15 }, { "20", 0.67, PI / 4.0, 1, 0, 0, 0.0, gyro_p17 },
            { "32", 0.0, 0.0, 0, 1, 0, 0.0, gyro_p32 }, { "34", 0.0, 0.0, 1, 1, 0, 0.0, gyro_p34 },
            { "15, lP = 6680", 0.67, PI / 2.0, 0, 0, 0, 6680.0, gyro_p15 },
            { "17, lP = 6680", 0.67, PI / 2.0, 1, 0, 0, 6680.0, gyro_p17 },
            { "32, lP = 6680", 0.0, 0.0, 0, 1, 0, 6680.0, gyro_p32 },
            { "34, lP = 6680", 0.0, 0.0, 1, 1, 0, 6680.0, p34_all } };
        memcpy(p34_all, gyro_p34, sizeof p34_all);
        p34_all[2].bad = NULL;
        for (i = 0; i < (int)(sizeof cases / sizeof cases[0]); ++i) {
            exact_poly(xi, cases[i].v, cases[i].K, cases[i].damped, cases[i].scaled, cases[i].lp, lam, re, im);
            failures += gyro_printed_coefficients(cases[i].eq, lam, cases[i].pr);
            if (cases[i].vieta)
                vieta(cases[i].eq, lam, re, im);
        }
    }
    /* the printed roots from the printed polynomials */
    roots("16 of 15", c15, r16, 4);
    roots("18 of 17", c17, r18, 6);
    roots("14 of 17", c17, r14, 2);
    roots("33 of 32", c32, r33, 4);
    roots("35 of 34", c34, r35, 6);
    roots("31 of 34", c34, r31, 2);
    if (failures)
        printf("%d failure(s)\n", failures);
    return failures ? 1 : 0;
}
