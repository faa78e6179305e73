/* peer_timing.c - eomgen's emitted rhs against SymPy's emitted M, f (plus the Cholesky solve that
 * bench/sympy_nlink.py's own harness uses), in one binary, at one state, with one method of
 * timing, so that the ratio compares the emitted code and nothing else. Not a test: figures only.
 *
 * Build (bench/nlink_bench.sh does): cc -O2 -DNQ=3 -DNLINKS=3 -DPEER_MF=nlink_planar_n3_kane_mf
 *   peer_timing.c <sympy .c> <eomgen model .c> -lm
 * NQ is the number of coordinates, NLINKS of links (planar: NQ, 3-D: NQ / 2). The eomgen model is
 * the one nlink_bench.sh generates, named m (m.h, m_rhs); both functions are called directly, as a
 * controller calls them, not through a table of function pointers, and both use their default
 * parameters (all masses and lengths 1, g = 9.81, in SymPy's order [m1..mn, l1..ln, g] for
 * n = NLINKS links). The state is sympy_nlink.py's test_state: q_k = 0.5 sin(k + 1),
 * qdot_k = 0.3 cos(k + 1).
 *
 * With -DPEER_ALL=<name> and SymPy's joint function of M, f, G = d(f - M a)/d[q; u] and
 * B = d f/d inputs linked in (sympy_nlink.py --jacobian's <stem>_all.c), it also checks that
 * SymPy's Jacobian is the one eomgen's jac_x emits: the rows of d qdd/dx, M^-1 G at SymPy's qdd,
 * against eomgen's m_jac_x; prints "jacobian agree <max relative difference>" (exit 1 above 1e-9).
 *
 * Prints "agree <max relative difference of qdd>" (exit 1 above 1e-9: the two derivations differ),
 * then "ns ours <x> peer <y> ratio <peer / ours>" (> 1: eomgen faster): for each, the best of 50
 * rounds of >= 2 ms, the rounds of the two alternating, q[0] jiggled by 1e-9 on every other call.
 */
#define _POSIX_C_SOURCE 199309L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "eom_bench_cholesky.h"
#include "eom_bench_clock.h"

#include "m.h"

#if !defined(NQ) || !defined(NLINKS)
#error "define NQ (coordinates), NLINKS (links) and PEER_MF (the SymPy function)"
#endif

void PEER_MF(const double *restrict q, const double *restrict u, const double *restrict in,
             const double *restrict p, double *restrict M, double *restrict f);

#ifdef PEER_ALL
void PEER_ALL(const double *restrict q, const double *restrict u, const double *restrict a,
              const double *restrict in, const double *restrict p, double *restrict M, double *restrict f,
              double *restrict G, double *restrict B);
#endif

static m_params params_ours;
static double x[2 * NQ], xdot[2 * NQ];
static double q[NQ], u[NQ], p_peer[2 * NLINKS + 1], M[NQ * NQ], f[NQ], a[NQ], q0_base;

static double run_ours(long iters, double *sink)
{
    long i;
    double t0 = eom_bench_now();
    for (i = 0; i < iters; ++i) {
        x[0] = q0_base + ((i & 1) ? 1e-9 : 0.0);
        if (m_rhs(0.0, x, NULL, &params_ours, xdot) != EOM_OK)
            exit(2);
        *sink += xdot[2 * NQ - 1];
    }
    return eom_bench_now() - t0;
}

static double run_peer(long iters, double *sink)
{
    static const double in[1] = {0.0};
    long i;
    double t0 = eom_bench_now();
    for (i = 0; i < iters; ++i) {
        q[0] = q0_base + ((i & 1) ? 1e-9 : 0.0);
        PEER_MF(q, u, in, p_peer, M, f);
        if (eom_bench_cholesky_solve(M, f, a, NQ) != 0)
            exit(2);
        *sink += a[NQ - 1];
    }
    return eom_bench_now() - t0;
}

#ifdef PEER_ALL
/* Largest relative difference between eomgen's d qdd/dx (rows NQ.. of m_jac_x) and SymPy's
 * M^-1 G, each column solved with chol_solve on a copy of M; at the state in x, q, u and SymPy's
 * accelerations in a. */
static double jacobian_difference(void)
{
    static const double in[1] = {0.0};
    static double J[4 * NQ * NQ], G[2 * NQ * NQ], Mg[NQ * NQ], fg[NQ], Mc[NQ * NQ], col[NQ], z[NQ], B[1];
    double worst = 0.0;
    int i, j, k;
    if (m_jac_x(0.0, x, NULL, &params_ours, J) != EOM_OK)
        exit(2);
    PEER_ALL(q, u, a, in, p_peer, Mg, fg, G, B);
    for (j = 0; j < 2 * NQ; ++j) {
        for (k = 0; k < NQ * NQ; ++k)
            Mc[k] = Mg[k];
        for (i = 0; i < NQ; ++i)
            col[i] = G[i * 2 * NQ + j];
        if (eom_bench_cholesky_solve(Mc, col, z, NQ) != 0)
            exit(2);
        for (i = 0; i < NQ; ++i) {
            double ours = J[(NQ + i) * 2 * NQ + j];
            double d = fabs(ours - z[i]) / fmax(1.0, fabs(z[i]));
            worst = d > worst ? d : worst;
        }
    }
    return worst;
}
#endif

static long calibrate(double (*run)(long, double *), double *sink)
{
    long iters;
    for (iters = 16; run(iters, sink) < 0.002 && iters < (1L << 40); iters *= 2) {
    }
    return iters;
}

int main(void)
{
    double sink = 0.0, best_ours = 1e300, best_peer = 1e300, worst = 0.0;
    long it_ours, it_peer;
    int i, r;
    if (M_NQ != NQ || M_NX != 2 * NQ || M_NU != 0) {
        fprintf(stderr, "peer_timing: the model has nq = %d, built for NQ = %d\n", (int)M_NQ, NQ);
        return 2;
    }
    m_default_params(&params_ours);
    for (i = 0; i < NQ; ++i) {
        q[i] = x[i] = 0.5 * sin((double)(i + 1));
        u[i] = x[NQ + i] = 0.3 * cos((double)(i + 1));
    }
    for (i = 0; i < 2 * NLINKS; ++i)
        p_peer[i] = 1.0;
    p_peer[2 * NLINKS] = 9.81;
    q0_base = q[0];

    if (m_rhs(0.0, x, NULL, &params_ours, xdot) != EOM_OK)
        return 2;
    {
        static const double in[1] = {0.0};
        PEER_MF(q, u, in, p_peer, M, f);
        if (eom_bench_cholesky_solve(M, f, a, NQ) != 0)
            return 2;
    }
    for (i = 0; i < NQ; ++i) {
        double d = fabs(xdot[NQ + i] - a[i]) / fmax(1.0, fabs(a[i]));
        worst = d > worst ? d : worst;
    }
    printf("agree %.2e\n", worst);
    if (!(worst <= 1e-9)) {
        for (i = 0; i < NQ; ++i)
            printf("qdd %d eomgen %.17g sympy %.17g\n", i, xdot[NQ + i], a[i]);
        return 1;
    }
#ifdef PEER_ALL
    worst = jacobian_difference();
    printf("jacobian agree %.2e\n", worst);
    if (!(worst <= 1e-9))
        return 1;
#endif

    it_ours = calibrate(run_ours, &sink);
    it_peer = calibrate(run_peer, &sink);
    for (r = 0; r < 50; ++r) {
        best_ours = fmin(best_ours, run_ours(it_ours, &sink) / (double)it_ours);
        best_peer = fmin(best_peer, run_peer(it_peer, &sink) / (double)it_peer);
    }
    printf("ns ours %.2f peer %.2f ratio %.3f\n", 1e9 * best_ours, 1e9 * best_peer,
           best_peer / best_ours);
    printf("sink %g\n", sink);
    return 0;
}
