/* `eomgen linearize --model gyrocompass --format csv` (run by linearize_test.sh for the paper's
 * cases, one CSV each in DIR) against the reference (gyro_ref.h) and the printed numbers of
 * sections 3.1.3 and 3.2.3 of "Dynamic analysis of a two-gyro Anschuetz compass".
 *
 *  1. The characteristic polynomial det(M s^2 + C s + K) of the generator (the rhs Jacobian at the
 *     operating point, whose K holds the -dM/dq qdd0 terms of a point that is no equilibrium)
 *     against det M det(s^2 I - A22 s - A21) of the reference's Jacobian gyro_state_jacobian
 *     (Leibniz expansion, no eigenvalues): 1e-9 of each coefficient (odd ones of the undamped
 *     compass, zero but for rounding: 1e-12 of the largest).
 *  2. The same coefficients in lambda = -s (times det M for (32), (34)) against the printed
 *     (15), (17), (19), (20), (32), (34) within one unit of the last printed digit
 *     (gyro_printed_coefficients; (34)'s lambda^2 known bad).
 *  3. The eigenvalues against those of the reference's Jacobian (1e-8 (1 + |s|)), and as
 *     lambda = -s against the printed roots (16), (18), (33), (35) within one unit of their last
 *     digit; the known-bad ones (the paper's roots are those of its rounded polynomials,
 *     test_gyro_paper.c) listed with the exact value.
 *  4. The verdict: undamped marginally stable, damped asymptotically stable. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "gyro_linalg.h"
#include "gyro_paper_values.h"
#include "gyro_ref.h"

#define PI 3.14159265358979323846

static int failures;

static void check(int ok, const char *what, double got, double want, double tol)
{
    failures += !ok;
    printf("%s %s: %.10g vs %.10g (tol %.3g)\n", ok ? "ok  " : "FAIL", what, got, want, tol);
}

typedef struct {
    double coef[9]; /* ascending powers of s */
    double re[8], im[8];
    int neig;
    char verdict[64];
} generated;

static int read_csv(const char *path, generated *g)
{
    char line[256];
    FILE *f = fopen(path, "r");
    memset(g, 0, sizeof *g);
    if (!f) {
        printf("FAIL cannot open %s\n", path);
        return -1;
    }
    while (fgets(line, sizeof line, f)) {
        char *sec = strtok(line, ","), *row = strtok(NULL, ","), *rest = strtok(NULL, "\n");
        char *col, *val;
        if (!sec || !row || !rest)
            continue;
        /* rest is "column,value" or ",value" */
        if (rest[0] == ',') {
            col = "";
            val = rest + 1;
        } else {
            col = strtok(rest, ",");
            val = strtok(NULL, ",");
        }
        if (!val)
            continue;
        if (strcmp(sec, "characteristic") == 0) {
            int k = atoi(row);
            if (k >= 0 && k <= 8)
                g->coef[k] = strtod(val, NULL);
        } else if (strcmp(sec, "eigenvalue") == 0) {
            int k = atoi(row) - 1;
            if (k >= 0 && k < 8) {
                if (strcmp(col, "re") == 0)
                    g->re[k] = strtod(val, NULL);
                if (strcmp(col, "im") == 0)
                    g->im[k] = strtod(val, NULL);
                if (k + 1 > g->neig)
                    g->neig = k + 1;
            }
        } else if (strcmp(sec, "stability") == 0 && strcmp(row, "verdict") == 0) {
            strncpy(g->verdict, val, sizeof g->verdict - 1);
        }
    }
    fclose(f);
    return 0;
}

/* a printed root (re = printed lambda's real part, im its imaginary part >= 0) and the unit of
 * its last digit; bad: why it is not within one unit of the exact eigenvalue */
typedef struct { double re, im, unit; const char *bad; } printed_root;

#define RBAD "the paper's roots are those of its rounded polynomial (test_gyro_paper)"

typedef struct {
    const char *file, *eq, *roots_eq;
    double v, K;
    int damped, scaled;
    const printed *poly;
    const printed_root *roots;
    int nroots;
} gyro_case;

static void run(const char *dir, const gyro_case *c)
{
    char path[512], what[256];
    generated g;
    gyro_params p;
    double A[64], M[16], Cm[16], Km[16], Q[4], q0[4] = { 0.0 }, I[16], mA22[16], mA21[16], ref[9], detM[9];
    double lam[9], big = 0.0, rre[8], rim[8], Z[16] = { 0.0 };
    int i, j;
    snprintf(path, sizeof path, "%s/%s", dir, c->file);
    if (read_csv(path, &g) != 0) {
        ++failures;
        return;
    }
    gyro_paper_params(&p, 30.0 * PI / 180.0, c->v, c->K, c->damped);
    gyro_state_jacobian(&p, q0, A);
    gyro_linearize(&p, q0, M, Cm, Km, Q);
    for (i = 0; i < 4; ++i)
        for (j = 0; j < 4; ++j) {
            I[i * 4 + j] = i == j;
            mA22[i * 4 + j] = -A[(4 + i) * 8 + 4 + j];
            mA21[i * 4 + j] = -A[(4 + i) * 8 + j];
        }
    gyro_charpoly(4, I, mA22, mA21, ref);
    gyro_charpoly(4, Z, Z, M, detM); /* detM[0] = det M */
    for (i = 0; i <= 8; ++i) {
        ref[i] *= detM[0];
        big = fmax(big, fabs(ref[i]));
    }
    /* 1. against the reference's polynomial */
    for (i = 8; i >= 0; --i) {
        double tol = fmax(1e-9 * fabs(ref[i]), 1e-12 * big);
        snprintf(what, sizeof what, "%s: coefficient of s^%d against the reference", c->file, i);
        check(fabs(g.coef[i] - ref[i]) <= tol, what, g.coef[i], ref[i], tol);
    }
    /* 2. against the printed polynomial, in lambda = -s */
    for (i = 0; i <= 8; ++i)
        lam[i] = g.coef[i] * (i % 2 ? -1.0 : 1.0) * (c->scaled ? g.coef[8] : 1.0);
    failures += gyro_printed_coefficients(c->eq, lam, c->poly);
    /* 3. eigenvalues */
    check(g.neig == 8, "eight eigenvalues", g.neig, 8, 0);
    check(gyro_eigenvalues(8, A, rre, rim) == 0, "reference eigenvalues converged", 0, 0, 0);
    for (i = 0; i < g.neig; ++i) {
        double best = INFINITY;
        for (j = 0; j < 8; ++j)
            best = fmin(best, hypot(g.re[i] - rre[j], g.im[i] - rim[j]));
        snprintf(what, sizeof what, "%s: eigenvalue %.10g%+.10gi, distance to the reference's", c->file, g.re[i],
                 g.im[i]);
        check(best <= 1e-8 * (1.0 + hypot(g.re[i], g.im[i])), what, best, 0.0, 1e-8 * (1.0 + hypot(g.re[i], g.im[i])));
    }
    for (i = 0; i < c->nroots; ++i) {
        const printed_root *r = &c->roots[i];
        double best = INFINITY, bre = 0.0, bim = 0.0;
        for (j = 0; j < g.neig; ++j) {
            double d = fmax(fabs(-g.re[j] - r->re), fabs(fabs(g.im[j]) - r->im));
            if (d < best) {
                best = d;
                bre = -g.re[j];
                bim = fabs(g.im[j]);
            }
        }
        snprintf(what, sizeof what, "(%s) root %.6g%+.6gi against the generator's%s%s", c->roots_eq, r->re, r->im,
                 r->bad ? " KNOWN BAD: " : "", r->bad ? r->bad : "");
        check(r->bad ? best > r->unit : best <= r->unit, what, r->im != 0.0 ? bim : bre, r->im != 0.0 ? r->im : r->re,
              r->unit);
    }
    /* 4. verdict */
    {
        const char *want = c->damped ? "asymptotically stable" : "marginally stable";
        int ok = strcmp(g.verdict, want) == 0;
        failures += !ok;
        printf("%s %s: verdict '%s' (want '%s')\n", ok ? "ok  " : "FAIL", c->file, g.verdict, want);
    }
}

int main(int argc, char **argv)
{
    static const printed_root r16[4] = { { 0, 0.0016, 1e-4, 0 },
        { 0, 0.0062, 1e-4, "exact 0.0063134; " RBAD }, { 0, 2387.46, 0.01, "exact 2324.27; " RBAD },
        { 0, 2412.88, 0.01, "exact 2476.93; " RBAD } };
    static const printed_root r18[6] = { { 0.0001, 0, 1e-4, 0 }, { 0.00159, 0, 1e-5, 0 },
        { 0.0173, 0, 1e-4, "exact 0.017832; " RBAD }, { 0.0195, 0, 1e-4, "exact 0.018962; " RBAD },
        { 1557.71, 2239.37, 0.01, "exact 1528.54 +- 2283.86i; " RBAD },
        { 1573.85, 2429.49, 0.01, "exact 1602.97 +- 2451.06i; " RBAD } };
    static const printed_root r33[4] = { { 0, 0.0016, 1e-4, 0 }, { 0, 0.0063, 1e-4, 0 },
        { 0, 2311.85, 0.01, "exact 2324.27; " RBAD }, { 0, 2490.45, 0.01, "exact 2476.93; " RBAD } };
    static const printed_root r35[6] = { { 0.0001, 0, 1e-4, 0 }, { 0.0016, 0, 1e-4, 0 }, { 0.017, 0, 1e-3, 0 },
        { 0.019, 0, 1e-3, 0 }, { 1434.71, 2243.09, 0.01, "exact 1528.54 +- 2283.86i; " RBAD },
        { 1700.63, 2429.99, 0.01, "exact 1602.97 +- 2451.06i; " RBAD } };
    /* (19) = (15): at K = 45 deg (c != 0) the rhs Jacobian at the point, which is no equilibrium,
     * has circulatory terms -M^-1 (dM/dq) qdd0 that give odd powers (lambda^3: 5.4e13, lambda:
     * -3.5e9); the paper's form M, C, K has none (test_gyro_paper checks (19) with it) */
    printed p19[9];
    const gyro_case cases[] = {
        { "undamped.csv", "15", "16", 0.67, PI / 2.0, 0, 0, gyro_p15, r16, 4 },
        { "damped.csv", "17", "18", 0.67, PI / 2.0, 1, 0, gyro_p17, r18, 6 },
        { "k45_undamped.csv", "19", "", 0.67, PI / 4.0, 0, 0, p19, NULL, 0 },
        { "k45.csv", "20", "", 0.67, PI / 4.0, 1, 0, gyro_p17, NULL, 0 },
        { "v0_undamped.csv", "32", "33", 0.0, PI / 2.0, 0, 1, gyro_p32, r33, 4 },
        { "v0.csv", "34", "35", 0.0, PI / 2.0, 1, 1, gyro_p34, r35, 6 } };
    size_t i;
    if (argc != 2) {
        fprintf(stderr, "usage: gyro_linearize DIR\n");
        return 2;
    }
    memcpy(p19, gyro_p15, sizeof p19);
    p19[1].bad = p19[3].bad = "odd powers of the rhs Jacobian at K = 45 deg (circulatory terms of the non-equilibrium point)";
    for (i = 0; i < sizeof cases / sizeof cases[0]; ++i)
        run(argv[1], &cases[i]);
    if (failures)
        printf("%d failure(s)\n", failures);
    return failures ? 1 : 0;
}
