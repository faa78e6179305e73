/* jac_x_pair.c - times the emitted jac_x of one model spelled by two eomgen runs (MA and MB, their
 * upper-case prefixes MAU and MBU) and MA's rhs, in one binary: interleaved rounds, paired median
 * ratios jac_x(A)/rhs(A) and jac_x(A)/jac_x(B), after checking that the two jac_x agree. Built and
 * run by bench/jac_x_pair.sh (not a test). */
#define _POSIX_C_SOURCE 199309L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include HA
#include HB

#define CAT(a, b) a##b
#define F(m, s) CAT(m, s)
#define NX F(MAU, _NX)

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int by_value(const void *a, const void *b)
{
    const double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static double sink;

int main(int argc, char **argv)
{
    static double JA[NX * NX], JB[NX * NX], xdot[NX], ra[101], rb[101], ta[101];
    F(MA, _params) pa;
    F(MB, _params) pb;
    const int rounds = argc > 1 ? atoi(argv[1]) : 31;
    int r, k, calls = 1;
    double worst = 0.0, scale = 0.0, t0, t_rhs, t_a, t_b;
    F(MA, _default_params)(&pa);
    F(MB, _default_params)(&pb);
    if (F(MA, _jac_x)(0.3, F(MA, _x0), NULL, &pa, JA) || F(MB, _jac_x)(0.3, F(MB, _x0), NULL, &pb, JB)) return 1;
    for (k = 0; k < NX * NX; ++k) {
        scale = fmax(scale, fabs(JB[k]));
        worst = fmax(worst, fabs(JA[k] - JB[k]));
    }
    if (!(worst <= 1e-10 * fmax(scale, 1.0))) {
        fprintf(stderr, "jac_x_pair: the two jac_x differ by %g (scale %g)\n", worst, scale);
        return 1;
    }
    for (;;) { /* calls of jac_x per round: about 20 ms */
        t0 = now();
        for (k = 0; k < calls; ++k) F(MA, _jac_x)(0.3, F(MA, _x0), NULL, &pa, JA), sink += JA[NX * NX - 1];
        if (now() - t0 > 0.02 || calls > 1 << 20) break;
        calls *= 2;
    }
    for (r = 0; r < rounds && r < 101; ++r) {
        t0 = now();
        for (k = 0; k < calls; ++k) F(MA, _rhs)(0.3, F(MA, _x0), NULL, &pa, xdot), sink += xdot[NX - 1];
        t_rhs = now() - t0, t0 = now();
        for (k = 0; k < calls; ++k) F(MA, _jac_x)(0.3, F(MA, _x0), NULL, &pa, JA), sink += JA[NX * NX - 1];
        t_a = now() - t0, t0 = now();
        for (k = 0; k < calls; ++k) F(MB, _jac_x)(0.3, F(MB, _x0), NULL, &pb, JB), sink += JB[NX * NX - 1];
        t_b = now() - t0;
        ra[r] = t_a / t_rhs, rb[r] = t_a / t_b, ta[r] = 1e9 * t_a / calls;
    }
    qsort(ra, (size_t)r, sizeof ra[0], by_value);
    qsort(rb, (size_t)r, sizeof rb[0], by_value);
    qsort(ta, (size_t)r, sizeof ta[0], by_value);
    printf("jac_x(A) %.0f ns, jac_x(A)/rhs(A) %.2f (%.2f-%.2f), jac_x(A)/jac_x(B) %.3f (%.3f-%.3f), agree %.2g%s\n", ta[r / 2],
           ra[r / 2], ra[r / 4], ra[3 * r / 4], rb[r / 2], rb[r / 4], rb[3 * r / 4], worst, sink == 12345.678 ? " " : "");
    return 0;
}
