/* mass_forcing_pair.c - times the emitted mass_forcing of one model spelled by two eomgen runs
 * (MA and MB, upper-case prefixes MAU and MBU) in one binary: after checking that their M and f
 * agree at the model's initial state, interleaved rounds and the paired median ratio
 * mass_forcing(A)/mass_forcing(B) with its quartiles. Built and run by bench/mass_forcing_pair.sh
 * (not a test). */
#define _POSIX_C_SOURCE 199309L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "eom_bench_clock.h"
#include "eom_bench_rounds.h"
#include HA
#include HB

#define CAT(a, b) a##b
#define F(m, s) CAT(m, s)
#define N F(MAU, _NSPEEDS)

static double sink;

int main(int argc, char **argv)
{
    static double MA_[N * N], MB_[N * N], fa[N], fb[N], ratio[101], ta[101], tb[101];
    F(MA, _params) pa;
    F(MB, _params) pb;
    const int rounds = argc > 1 ? atoi(argv[1]) : 31;
    int r, k, calls = 1;
    double worst_M = 0.0, worst_f = 0.0, scale_M = 0.0, scale_f = 0.0, t0, t_a, t_b;
    F(MA, _default_params)(&pa);
    F(MB, _default_params)(&pb);
    if (F(MA, _mass_forcing)(0.3, F(MA, _x0), NULL, &pa, MA_, fa) || F(MB, _mass_forcing)(0.3, F(MB, _x0), NULL, &pb, MB_, fb))
        return 1;
    for (k = 0; k < N * N; ++k) scale_M = fmax(scale_M, fabs(MB_[k])), worst_M = fmax(worst_M, fabs(MA_[k] - MB_[k]));
    for (k = 0; k < N; ++k) scale_f = fmax(scale_f, fabs(fb[k])), worst_f = fmax(worst_f, fabs(fa[k] - fb[k]));
    worst_M /= fmax(scale_M, 1.0), worst_f /= fmax(scale_f, 1.0);
    if (!(worst_M <= 1e-11 && worst_f <= 1e-11)) {
        fprintf(stderr, "mass_forcing_pair: M differ by %g, f by %g (relative)\n", worst_M, worst_f);
        return 1;
    }
    for (;;) { /* calls per round: about 20 ms */
        t0 = eom_bench_now();
        for (k = 0; k < calls; ++k) F(MA, _mass_forcing)(0.3, F(MA, _x0), NULL, &pa, MA_, fa), sink += fa[N - 1];
        if (eom_bench_now() - t0 > 0.02 || calls > 1 << 20) break;
        calls *= 2;
    }
    for (r = 0; r < rounds && r < 101; ++r) {
        t0 = eom_bench_now();
        for (k = 0; k < calls; ++k) F(MA, _mass_forcing)(0.3, F(MA, _x0), NULL, &pa, MA_, fa), sink += fa[N - 1];
        t_a = eom_bench_now() - t0, t0 = eom_bench_now();
        for (k = 0; k < calls; ++k) F(MB, _mass_forcing)(0.3, F(MB, _x0), NULL, &pb, MB_, fb), sink += fb[N - 1];
        t_b = eom_bench_now() - t0;
        ratio[r] = t_a / t_b, ta[r] = 1e9 * t_a / calls, tb[r] = 1e9 * t_b / calls;
    }
    qsort(ratio, (size_t)r, sizeof ratio[0], eom_bench_by_value);
    qsort(ta, (size_t)r, sizeof ta[0], eom_bench_by_value);
    qsort(tb, (size_t)r, sizeof tb[0], eom_bench_by_value);
    printf("mass_forcing A %.0f ns, B %.0f ns, A/B %.3f (%.3f-%.3f), agree M %.2g f %.2g%s\n", ta[r / 2], tb[r / 2], ratio[r / 2],
           ratio[r / 4], ratio[3 * r / 4], worst_M, worst_f, sink == 12345.678 ? " " : "");
    return 0;
}
