/* Eqs (2) and (22) of the paper, as printed (gyro_printed.h). */
#include "gyro_printed.h"
#include "gyro_paper_values.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

/* C and K from the printed upper triangles: C skew (its printed lower triangle is minus the
 * upper), K symmetric */
static void fill(double C[16], double K[16], const double c[6], const double k[10])
{
    int i, j, n = 0, m = 0;
    for (i = 0; i < 4; ++i) {
        C[i * 4 + i] = 0.0;
        for (j = i; j < 4; ++j) {
            if (j > i) {
                C[i * 4 + j] = c[n];
                C[j * 4 + i] = -c[n];
                ++n;
            }
            K[i * 4 + j] = K[j * 4 + i] = k[m++];
        }
    }
}

static void masses(const gyro_printed_in *p, double M[16])
{
    double co = cos(p->e0), s = sin(p->e0);
    memset(M, 0, 16 * sizeof M[0]);
    M[0] = p->J + 2.0 * p->Jy1 * co * co;
    M[5] = p->J + 2.0 * p->Jy1 * s * s;
    M[10] = p->J + 2.0 * p->Jy1;
    M[15] = 2.0 * p->Jy1;
}

void gyro_printed_eq2(const gyro_printed_in *p, double M[16], double C[16], double K[16], double Q[4])
{
    double co = cos(p->e0), s = sin(p->e0), J = p->J, Jy = p->Jy1, H = p->H;
    double a = p->a, b = p->b, c = p->c, mv2R = p->m * p->v * p->v / p->R;
    double cc[6], kk[10];
    masses(p, M);
    cc[0] = J * b;                                          /* C12 */
    cc[1] = 2.0 * H * co - (J + 4.0 * Jy * co * co) * a;    /* C13 */
    cc[2] = -4.0 * Jy * co * s * c;                         /* C14 */
    cc[3] = (J + 4.0 * Jy * s * s) * c;                     /* C23 */
    cc[4] = -2.0 * H * s + 4.0 * Jy * co * a;               /* C24 */
    cc[5] = 0.0;                                            /* C34 */
    kk[0] = p->lp + 2.0 * H * co * a + 2.0 * Jy * co * co * (b * b - a * a) - mv2R;   /* K11 */
    kk[1] = 2.0 * Jy * s * s * c * a;                                                 /* K12 */
    kk[2] = -2.0 * Jy * co * co * b * c - p->m * p->omega * p->vY0;                   /* K13 */
    kk[3] = -2.0 * H * s * b + 4.0 * Jy * co * s * b * a;                             /* K14 */
    kk[4] = p->lp + 2.0 * Jy * s * s * (b * b - c * c) - mv2R;                        /* K22 */
    kk[5] = -2.0 * Jy * s * s * (p->omega + (a - p->w1)) * b + p->m * p->omega * p->vX0; /* K23: omega + v sinK/R */
    kk[6] = 4.0 * Jy * co * s * b * c;                                                /* K24 */
    kk[7] = 2.0 * H * co * a + 2.0 * Jy * (a * a - c * c) * (s * s - co * co);        /* K33 */
    kk[8] = (-8.0 * Jy * co * s * a + 2.0 * H * s) * c;                               /* K34 */
    kk[9] = p->H44 + 2.0 * H * co * a + 2.0 * Jy * (co * co - s * s) * (c * c - a * a); /* K44 */
    fill(C, K, cc, kk);
    Q[0] = 2.0 * H * s * b - 2.0 * Jy * co * co * a * b;
    Q[1] = -2.0 * Jy * s * s * b * c;
    Q[2] = -2.0 * H * co * c - 2.0 * Jy * (s * s - co * co) * c * a;
    Q[3] = 2.0 * H * s * a - 2.0 * Jy * co * s * (a * a - c * c);
}

void gyro_printed_eq22(const gyro_printed_in *p, double M[16], double C[16], double K[16], double Q[4])
{
    double co = cos(p->e0), s = sin(p->e0), J = p->J, Jy = p->Jy1, H = p->H;
    double w1 = p->w1, w2 = p->w2;
    double cc[6] = { 0.0 }, kk[10] = { 0.0 };
    masses(p, M);
    cc[0] = J * w2;                                          /* C12 */
    cc[1] = 2.0 * H * co - (J + 4.0 * Jy * co * co) * w1;    /* C13 */
    cc[4] = -2.0 * H * s + 4.0 * Jy * co * s * w1;           /* C24 */
    kk[0] = p->lp + 2.0 * H * co * w1 + 2.0 * Jy * co * co * (w2 * w2 - w1 * w1); /* K11 */
    kk[3] = -2.0 * H * s * w2 + 4.0 * Jy * co * s * w2 * w1;                       /* K14 */
    kk[4] = p->lp + 2.0 * Jy * s * s * w2 * w2;                                    /* K22 */
    kk[5] = -2.0 * Jy * s * s * w1 * w2;                                           /* K23 */
    kk[7] = 2.0 * H * co * w1 + 2.0 * Jy * w1 * w1 * (s * s - co * co);            /* K33 */
    kk[9] = p->H44 + 2.0 * H * co * w1 - 2.0 * Jy * (co * co - s * s) * w1 * w1;   /* K44 */
    fill(C, K, cc, kk);
    Q[0] = 2.0 * H * s * w2 - 2.0 * Jy * s * s * w1 * w2;
    Q[1] = 0.0;
    Q[2] = 0.0;
    Q[3] = 2.0 * H * s * w1 - 2.0 * Jy * co * s * w2 * w2;
}

void gyro_corrected_eq2(const gyro_printed_in *p, const double ab[3], double ml, double M[16], double C[16],
                        double K[16], double Q[4])
{
    double co = cos(p->e0), s = sin(p->e0), J = p->J, Jy = p->Jy1, H = p->H;
    double a = p->a, b = p->b, c = p->c;
    double cc[6], kk[10];
    masses(p, M);
    cc[0] = J * b;
    cc[1] = 2.0 * H * co - (J + 4.0 * Jy * co * co) * a;
    cc[2] = -4.0 * Jy * co * s * c;
    cc[3] = (J + 4.0 * Jy * s * s) * c;
    cc[4] = -2.0 * H * s + 4.0 * Jy * co * s * a;
    cc[5] = 0.0;
    kk[0] = p->lp + 2.0 * H * co * a + 2.0 * Jy * co * co * (b * b - a * a) + ml * ab[2];
    kk[1] = 2.0 * Jy * s * s * c * a;
    kk[2] = -2.0 * Jy * co * co * b * c - ml * ab[1];
    kk[3] = -2.0 * H * s * b + 4.0 * Jy * co * s * b * a;
    kk[4] = p->lp + 2.0 * Jy * s * s * (b * b - c * c) + ml * ab[2];
    kk[5] = -2.0 * Jy * s * s * a * b - ml * ab[0];
    kk[6] = 4.0 * Jy * co * s * b * c;
    kk[7] = 2.0 * H * co * a + 2.0 * Jy * (a * a - c * c) * (s * s - co * co);
    kk[8] = (-8.0 * Jy * co * s * a + 2.0 * H * s) * c;
    kk[9] = p->H44 + 2.0 * H * co * a + 2.0 * Jy * (co * co - s * s) * (c * c - a * a);
    fill(C, K, cc, kk);
    Q[0] = -2.0 * H * co * b + 2.0 * Jy * co * co * a * b + ml * ab[0];
    Q[1] = -2.0 * Jy * s * s * b * c - ml * ab[1];
    Q[2] = 2.0 * H * co * c + 2.0 * Jy * (s * s - co * co) * c * a;
    Q[3] = -2.0 * H * s * a + 2.0 * Jy * co * s * (a * a - c * c);
}

int gyro_printed_coefficients(const char *eq, const double exact[9], const printed pr[9])
{
    int i, failures = 0;
    double big = 0.0;
    for (i = 0; i <= 8; ++i)
        big = fmax(big, fabs(exact[i]));
    for (i = 8; i >= 0; --i) {
        double d = fabs(exact[i] - pr[i].value), unit = pr[i].value == 0.0 ? 1e-12 * big : pr[i].unit;
        int ok = pr[i].bad ? d > unit : d <= unit;
        failures += !ok;
        printf("%s (%s) coefficient of lambda^%d%s%s: %.10g vs %.10g (tol %.3g)\n", ok ? "ok  " : "FAIL", eq, i,
               pr[i].bad ? " KNOWN BAD: " : "", pr[i].bad ? pr[i].bad : "", exact[i], pr[i].value, unit);
    }
    return failures;
}
