/* ldlt_bench.c - one model emitted with both forms of its LDL^T factorization and solve
 * (straight-line and loops, gen/emit/ldlt.h), linked into one binary: checks that the two give
 * the same rhs and jac_x, then times them in paired, interleaved rounds (bench/ldlt.md).
 * Built by bench/ldlt_bench.sh with -DEOM_BENCH_STRAIGHT=<descriptor> -DEOM_BENCH_LOOPS=<descriptor>.
 *   ldlt_bench [ROUNDS]        (default 61)
 * Each round times one batch (>= 0.5 ms) of each form, odd rounds the loops first. Prints, for rhs
 * and jac_x: the median ns per call of each form, and the median and quartiles of the per-round
 * ratio loops / straight-line. Not a test: figures only. */
#define _POSIX_C_SOURCE 199309L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "eom_bench_clock.h"

#include "eom_model.h"

extern const eom_model EOM_BENCH_STRAIGHT, EOM_BENCH_LOOPS;

#define MAX_ROUNDS 201

/* ns per call over `calls` evaluations of rhs (which == 0) or jac_x (which == 1) */
static double batch(const eom_model *m, int which, const double *x, const double *u, const void *p, double *out,
                    long calls)
{
    double t0 = eom_bench_now();
    long i;
    for (i = 0; i < calls; ++i) {
        int status = which == 0 ? m->rhs(0.0, x, u, p, out) : m->jac_x(0.0, x, u, p, out);
        if (status != EOM_OK) {
            fprintf(stderr, "%s: evaluation failed (%d)\n", m->name, status);
            exit(1);
        }
    }
    return (eom_bench_now() - t0) / (double)calls * 1e9;
}

static int by_value(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* the q-quantile of v[0..n-1] (sorts v), interpolated between order statistics */
static double quantile(double *v, int n, double q)
{
    double at = q * (double)(n - 1);
    int i = (int)at;
    qsort(v, (size_t)n, sizeof *v, by_value);
    return i + 1 < n ? v[i] + (at - (double)i) * (v[i + 1] - v[i]) : v[n - 1];
}

/* largest |a - b| / (1 + |a|) over the outputs of both forms */
static double difference(int which, const double *x, const double *u, const void *p, double *oa, double *ob, int size)
{
    const eom_model *a = &EOM_BENCH_STRAIGHT, *b = &EOM_BENCH_LOOPS;
    double worst = 0.0;
    int i;
    batch(a, which, x, u, p, oa, 1);
    batch(b, which, x, u, p, ob, 1);
    for (i = 0; i < size; ++i) {
        double d = fabs(oa[i] - ob[i]) / (1.0 + fabs(oa[i]));
        if (!(d <= worst)) worst = d;
    }
    return worst;
}

int main(int argc, char **argv)
{
    const eom_model *forms[2] = {&EOM_BENCH_STRAIGHT, &EOM_BENCH_LOOPS};
    const eom_model *m = forms[0];
    int rounds = argc > 1 ? atoi(argv[1]) : 61;
    double *x = malloc(sizeof(double) * (size_t)m->nx), *u = malloc(sizeof(double) * (size_t)(m->nu + 1));
    double *oa = malloc(sizeof(double) * (size_t)(m->nx * m->nx)), *ob = malloc(sizeof(double) * (size_t)(m->nx * m->nx));
    void *p = malloc(m->params_size);
    static double t[2][MAX_ROUNDS], ratio[MAX_ROUNDS];
    const char *names[2] = {"rhs", "jac_x"};
    unsigned s = 12345u;
    int i, which;
    if (rounds < 1 || rounds > MAX_ROUNDS) rounds = 61;
    m->default_params(p);
    for (i = 0; i < m->nx; ++i) {
        s = s * 1103515245u + 12345u;
        x[i] = m->x0[i] + 0.2 * ((double)(s >> 8 & 0xffff) / 65535.0 - 0.5);
    }
    for (i = 0; i < m->nu; ++i) u[i] = m->u0[i];
    printf("# %s, %d speeds: max |straight - loops| / (1 + |straight|): rhs %.1e, jac_x %.1e\n", m->name, m->nspeeds,
           difference(0, x, u, p, oa, ob, m->nx), difference(1, x, u, p, oa, ob, m->nx * m->nx));
    printf("# function: straight_median loops_median (ns per call), ratio loops / straight-line per round: "
           "median q1 q3 (%d rounds)\n", rounds);
    for (which = 0; which < 2; ++which) {
        long calls = 1;
        int r;
        while (batch(forms[0], which, x, u, p, oa, calls) * (double)calls < 5e5 && calls < (1L << 30)) calls *= 2;
        for (r = 0; r < rounds; ++r) {
            int first = r % 2; /* odd rounds time the loops first */
            t[first][r] = batch(forms[first], which, x, u, p, oa, calls);
            t[1 - first][r] = batch(forms[1 - first], which, x, u, p, oa, calls);
            ratio[r] = t[1][r] / t[0][r];
        }
        printf("%s %.1f %.1f %.3f %.3f %.3f\n", names[which], quantile(t[0], rounds, 0.5), quantile(t[1], rounds, 0.5),
               quantile(ratio, rounds, 0.5), quantile(ratio, rounds, 0.25), quantile(ratio, rounds, 0.75));
    }
    free(x), free(u), free(oa), free(ob), free(p);
    return 0;
}
