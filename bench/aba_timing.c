/* aba_timing.c - the emitted rhs and jac_x of an n-link pendulum (scripts/nlink.sh) against the
 * hand-written ABA and CRBA + Cholesky of the same model (aba_handwritten.h), in one binary, at one
 * state, in interleaved rounds with paired ratios. Not a test: figures only (bench/aba.md).
 *
 * Build (bench/aba_bench.sh does): cc -O2 -std=c99 -DABH_N=<n> [-DABH_3D] -Ibench -Iruntime -I<dir>
 *   aba_timing.c aba_planar.c|aba_3d.c <dir>/m.c -lm
 * The emitted model is named m (m.h, m_rhs, m_jac_x), with the parameters g, m1, l1, ... of
 * scripts/nlink.sh, whose default values the hand-written code is given.
 *
 *   aba_timing [ROUNDS]     (default 31)
 * First the check, so that a wrong code never gives a ratio: at 20 pseudo-random states (q and
 * qdot uniform in [-1, 1]), each code's qdd (the emitted rhs, the hand-written ABA and CRBA)
 * against the reference, the hand-written ABA in long double (ABH_LONG_DOUBLE: 64-bit mantissa),
 * as max |qdd - qdd_ref| / max |qdd_ref|. Each must be at most the forward error bound of a
 * backward stable solve in double, AGREE_C * NQ * u * kappa(M) with u = 2^-53 and kappa the
 * infinity-norm condition number of M at that state (the emitted m_mass_forcing, inverted
 * column by column with the Cholesky solve): a perturbation of M and of the forces by a few NQ
 * rounding errors, relative to their norms, moves qdd by up to kappa times as much. Exit 1 above
 * the bound. Prints "agree rhs <a> aba <b> crba <c> kappa <k> bound <d>" (the worst relative
 * difference of each, the largest kappa, the least bound over the states). Then, at sympy_nlink.py's test state (q_k = 0.5 sin(k + 1), qdot_k =
 * 0.3 cos(k + 1)), ROUNDS rounds, each of SUB passes over the four codes (rhs, jac_x, aba, crba)
 * in a rotating order, one block of >= 0.3 ms of calls each, q[0] jiggled by 1e-9 on every other
 * call; a code's figure of the round is its least block (a block cut by a preemption drops out),
 * and each ratio of a round pairs figures taken within milliseconds of each other. Prints
 * "<code> ns min <a> median <b> max <c>" and "ratio <name> min .. median .. max .." over rounds.
 *
 * With -DABH_PAIR, a second emitted copy of the model, m2 (m2.h, m2_rhs, m2_jac_x: the same model
 * under other eomgen options, e.g. another jac_x route, or from another build), is checked at the
 * 20 states, its rhs against the long double reference like m_rhs ("agree rhs2 <d>") and its
 * jac_x against m_jac_x (relative 1e-10, "agree jac_x2 <d>"), and timed as a fifth and sixth
 * code: "jac_x2 ns", "rhs2 ns", "ratio jac_x2/jac_x", "ratio rhs2/rhs" and "ratio rhs2/aba",
 * paired like the others.
 */
#define _POSIX_C_SOURCE 199309L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "aba_handwritten.h"
#include "eom_bench_clock.h"
#include "eom_bench_rounds.h"

#include "m.h"
#ifdef ABH_PAIR
#include "m2.h"
#endif

#ifdef ABH_3D
#define NQ ABH_NQ_3D
#define HAND_ABA abh_3d_aba
#define HAND_ABA_LD abh_3d_aba_ld
#define HAND_CRBA abh_3d_crba
#else
#define NQ ABH_NQ_PLANAR
#define HAND_ABA abh_planar_aba
#define HAND_ABA_LD abh_planar_aba_ld
#define HAND_CRBA abh_planar_crba
#endif
#define NX (2 * NQ)
#define MAX_ROUNDS 1001
#define SUB 5
#ifdef ABH_PAIR
#define NCODE 6
#else
#define NCODE 4
#endif

static m_params p_emit;
static abh_params p_hand;
static double x[NX], xdot[NX], qdd[NQ], jac[NX * NX], q0_base;

#define TIMED_LOOP(call, sinkexpr)                                                                                     \
    long i;                                                                                                            \
    double t0 = eom_bench_now();                                                                                       \
    for (i = 0; i < iters; ++i) {                                                                                      \
        x[0] = q0_base + ((i & 1) ? 1e-9 : 0.0);                                                                       \
        call;                                                                                                          \
        *sink += sinkexpr;                                                                                             \
    }                                                                                                                  \
    return eom_bench_now() - t0

static double run_rhs(long iters, double *sink)
{
    TIMED_LOOP(if (m_rhs(0.0, x, NULL, &p_emit, xdot) != EOM_OK) exit(2), xdot[NX - 1]);
}

static double run_jac(long iters, double *sink)
{
    TIMED_LOOP(if (m_jac_x(0.0, x, NULL, &p_emit, jac) != EOM_OK) exit(2), jac[NX * NX - 1]);
}

#ifdef ABH_PAIR
static m2_params p_emit2;
static double jac2[NX * NX];

static double run_jac2(long iters, double *sink)
{
    TIMED_LOOP(if (m2_jac_x(0.0, x, NULL, &p_emit2, jac2) != EOM_OK) exit(2), jac2[NX * NX - 1]);
}

static double run_rhs2(long iters, double *sink)
{
    TIMED_LOOP(if (m2_rhs(0.0, x, NULL, &p_emit2, xdot) != EOM_OK) exit(2), xdot[NX - 1]);
}

/* The largest |m2_jac_x - m_jac_x| over max |m_jac_x| at the state in x. */
static double jac_disagreement(void)
{
    double num = 0.0, den = 0.0;
    int k;
    if (m_jac_x(0.0, x, NULL, &p_emit, jac) != EOM_OK || m2_jac_x(0.0, x, NULL, &p_emit2, jac2) != EOM_OK)
        exit(2);
    for (k = 0; k < NX * NX; ++k) {
        num = fmax(num, fabs(jac2[k] - jac[k]));
        den = fmax(den, fabs(jac[k]));
    }
    return num / den;
}
#endif

static double run_aba(long iters, double *sink)
{
    TIMED_LOOP(HAND_ABA(x, x + NQ, &p_hand, qdd), qdd[NQ - 1]);
}

static double run_crba(long iters, double *sink)
{
    TIMED_LOOP(HAND_CRBA(x, x + NQ, &p_hand, qdd), qdd[NQ - 1]);
}

/* The hand-written code's parameters from the emitted model's defaults, by name. */
static int copy_params(void)
{
    const double *v = (const double *)&p_emit;
    int k, found = 0;
    for (k = 0; k < M_NP; ++k) {
        const char *name = m_param_names[k];
        int i = name[0] == 'g' ? 0 : atoi(name + 1);
        if (strcmp(name, "g") == 0) {
            p_hand.g = v[k], ++found;
        } else if ((name[0] == 'm' || name[0] == 'l') && i >= 1 && i <= ABH_N) {
            (name[0] == 'm' ? p_hand.m : p_hand.l)[i - 1] = v[k];
            ++found;
        }
    }
    return found == 1 + 2 * ABH_N && M_NP == 1 + 2 * ABH_N && (int)M_NQ == NQ && M_NU == 0;
}

/* The bound of the check is AGREE_C * NQ * u * kappa (see above). */
#define AGREE_C 4.0

static long double qdd_ref[NQ];

/* The reference qdd at the state in x: the hand-written ABA in long double. */
static void reference(void)
{
    long double xl[NX];
    int k;
    for (k = 0; k < NX; ++k)
        xl[k] = x[k];
    HAND_ABA_LD(xl, xl + NQ, &p_hand, qdd_ref);
}

/* max |qdd - qdd_ref| / max |qdd_ref|. */
static double reference_error(const double *qdd_code)
{
    long double num = 0.0L, den = 0.0L;
    int k;
    for (k = 0; k < NQ; ++k) {
        num = fmaxl(num, fabsl(qdd_code[k] - qdd_ref[k]));
        den = fmaxl(den, fabsl(qdd_ref[k]));
    }
    return (double)(num / den);
}

/* kappa(M) = |M| |M^-1| in the infinity norm at the state in x, M from m_mass_forcing. */
static double condition(void)
{
    static double M[NQ * NQ], L[NQ * NQ], f[NQ], e[NQ], col[NQ], inv_rows[NQ];
    double norm = 0.0, inv_norm = 0.0;
    int i, j;
    if (m_mass_forcing(0.0, x, NULL, &p_emit, M, f) != EOM_OK)
        exit(2);
    for (i = 0; i < NQ; ++i) {
        double row = 0.0;
        for (j = 0; j < NQ; ++j)
            row += fabs(M[i * NQ + j]);
        norm = fmax(norm, row);
        inv_rows[i] = 0.0;
    }
    for (j = 0; j < NQ; ++j) {
        memcpy(L, M, sizeof L);
        for (i = 0; i < NQ; ++i)
            e[i] = i == j ? 1.0 : 0.0;
        if (eom_bench_cholesky_solve(L, e, col, NQ))
            exit(2);
        for (i = 0; i < NQ; ++i)
            inv_rows[i] += fabs(col[i]);
    }
    for (i = 0; i < NQ; ++i)
        inv_norm = fmax(inv_norm, inv_rows[i]);
    return norm * inv_norm;
}

int main(int argc, char **argv)
{
    static double ns[NCODE][MAX_ROUNDS], ratio[6][MAX_ROUNDS];
#ifdef ABH_PAIR
    static double (*const run[NCODE])(long, double *) = {run_rhs, run_jac, run_aba, run_crba, run_jac2, run_rhs2};
    static const char *const label[NCODE] = {"rhs ns", "jac_x ns", "aba ns", "crba ns", "jac_x2 ns", "rhs2 ns"};
    double worst_jac = 0.0, worst_rhs2 = 0.0;
#else
    static double (*const run[NCODE])(long, double *) = {run_rhs, run_jac, run_aba, run_crba};
    static const char *const label[NCODE] = {"rhs ns", "jac_x ns", "aba ns", "crba ns"};
#endif
    int rounds = argc > 1 ? atoi(argv[1]) : 31, i, r, c;
    double sink = 0.0, worst[3] = {0.0, 0.0, 0.0}, kappa_max = 0.0, bound_min = 1e300;
    int within = 1;
    long iters[NCODE];
    unsigned seed = 2026u;
    if (rounds < 1 || rounds > MAX_ROUNDS) {
        fprintf(stderr, "aba_timing: ROUNDS must be 1..%d\n", rounds);
        return 2;
    }
    m_default_params(&p_emit);
#ifdef ABH_PAIR
    m2_default_params(&p_emit2);
#endif
    if (!copy_params()) {
        fprintf(stderr, "aba_timing: the emitted model is not the n-link pendulum of ABH_N = %d\n", ABH_N);
        return 2;
    }
    for (r = 0; r < 20; ++r) {
        for (i = 0; i < NX; ++i) {
            seed = seed * 1103515245u + 12345u;
            x[i] = 2.0 * ((double)(seed >> 8 & 0xffffu) / 65535.0) - 1.0;
        }
        {
            const double kappa = condition(), bound = AGREE_C * NQ * 0x1p-53 * kappa;
            double err[3];
            reference();
            if (m_rhs(0.0, x, NULL, &p_emit, xdot) != EOM_OK)
                exit(2);
            err[0] = reference_error(xdot + NQ);
            HAND_ABA(x, x + NQ, &p_hand, qdd);
            err[1] = reference_error(qdd);
            HAND_CRBA(x, x + NQ, &p_hand, qdd);
            err[2] = reference_error(qdd);
            for (c = 0; c < 3; ++c) {
                worst[c] = fmax(worst[c], err[c]);
                within = within && err[c] <= bound;
            }
#ifdef ABH_PAIR
            if (m2_rhs(0.0, x, NULL, &p_emit2, xdot) != EOM_OK)
                exit(2);
            worst_rhs2 = fmax(worst_rhs2, reference_error(xdot + NQ));
            within = within && reference_error(xdot + NQ) <= bound;
#endif
            kappa_max = fmax(kappa_max, kappa);
            bound_min = fmin(bound_min, bound);
        }
#ifdef ABH_PAIR
        worst_jac = fmax(worst_jac, jac_disagreement());
#endif
    }
    printf("agree rhs %.2e aba %.2e crba %.2e kappa %.3g bound %.2e\n", worst[0], worst[1], worst[2], kappa_max, bound_min);
    if (!within) {
        fprintf(stderr, "aba_timing: a qdd differs from the long double reference by more than %g NQ u kappa(M)\n", AGREE_C);
        return 1;
    }
#ifdef ABH_PAIR
    printf("agree rhs2 %.2e\n", worst_rhs2);
    printf("agree jac_x2 %.2e\n", worst_jac);
    if (!(worst_jac <= 1e-10)) {
        fprintf(stderr, "aba_timing: m2_jac_x differs from m_jac_x by more than 1e-10\n");
        return 1;
    }
#endif

    for (i = 0; i < NQ; ++i) {
        x[i] = 0.5 * sin((double)(i + 1));
        x[NQ + i] = 0.3 * cos((double)(i + 1));
    }
    q0_base = x[0];
    for (c = 0; c < NCODE; ++c)
        iters[c] = eom_bench_calibrate(run[c], &sink, 0.0003);
    for (r = 0; r < rounds; ++r) {
        int k;
        for (c = 0; c < NCODE; ++c)
            ns[c][r] = 1e300;
        for (k = 0; k < SUB; ++k)
            for (c = 0; c < NCODE; ++c) {
                int code = (c + k + r) % NCODE;
                ns[code][r] = fmin(ns[code][r], run[code](iters[code], &sink) / (double)iters[code]);
            }
        ratio[0][r] = ns[0][r] / ns[2][r];
        ratio[1][r] = ns[0][r] / ns[3][r];
        ratio[2][r] = ns[1][r] / ns[0][r];
#ifdef ABH_PAIR
        ratio[3][r] = ns[4][r] / ns[1][r];
        ratio[4][r] = ns[5][r] / ns[0][r];
        ratio[5][r] = ns[5][r] / ns[2][r];
#endif
    }
    for (c = 0; c < NCODE; ++c)
        eom_bench_spread(label[c], ns[c], rounds, 1e9);
    eom_bench_spread("ratio rhs/aba", ratio[0], rounds, 1.0);
    eom_bench_spread("ratio rhs/crba", ratio[1], rounds, 1.0);
    eom_bench_spread("ratio jac_x/rhs", ratio[2], rounds, 1.0);
#ifdef ABH_PAIR
    eom_bench_spread("ratio jac_x2/jac_x", ratio[3], rounds, 1.0);
    eom_bench_spread("ratio rhs2/rhs", ratio[4], rounds, 1.0);
    eom_bench_spread("ratio rhs2/aba", ratio[5], rounds, 1.0);
#endif
    printf("sink %g\n", sink);
    return 0;
}
