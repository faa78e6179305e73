/* test_adaptive.c - the adaptive, implicit and event machinery against independent references:
 *   - empirical order (log-log slope) of every new method at fixed step on x' = cos(t) x
 *     (analytic exp(sin t)) and on the oscillator (analytic cos, sin);
 *   - implicit Euler on the oscillator: amplitude factor exactly 1/sqrt(1 + (h w)^2) for all h;
 *   - adaptive dopri5 / sdirk4 / radau5: error against the analytic solution within a small
 *     multiple of the tolerance, decreasing with it; dense output at off-step times;
 *   - events: falling body and bouncing ball against the analytic impact times;
 *   - stiff problems: Van der Pol mu = 1000, Robertson, a damped 4-dof M,C,K system with
 *     eigenvalues from 1e-4 to 3e3 (modal analytic solution); work bounds;
 *   - finite-difference Jacobian when jac_x is NULL; Jacobian reuse on a linear problem;
 *   - per-state absolute tolerances (atol_vec) against an analytic solution, every adaptive method;
 *   - every error path: underflow, max steps, Newton, non-finite, model codes, bad arguments. */
#include "eom_erk.h"
#include "eom_ode.h"
#include "eom_stepper.h"
#include "ode_problems.h"
#include "test_util.h"

#include <float.h>
#include <math.h>
#include <stddef.h>
#include <string.h>

static const char *const names8[] = {"a", "b", "c", "d", "e", "f", "g", "h"};
static double zero8[8];

/* ---- models -------------------------------------------------------------------------------- */
static int tv_rhs(double t, const double *x, const double *u, const void *p, double *f)
{
    (void)u, (void)p;
    f[0] = cos(t) * x[0];
    return 0;
}
static int tv_jac(double t, const double *x, const double *u, const void *p, double *J)
{
    (void)x, (void)u, (void)p;
    J[0] = cos(t);
    return 0;
}
static const double one[] = {1.0};
static const eom_model tv = {.name = "tv", .nx = 1, .x0 = one, .state_names = names8,
                             .rhs = tv_rhs, .jac_x = tv_jac};

/* The oscillator, Van der Pol, Robertson and the damped 4-dof system: tests/problems/. */
static eom_gyro_params gp;


/* ---- helpers -------------------------------------------------------------------------------- */
static double work[40000];

static int run_ode(const eom_method *m, const eom_model *mod, const void *par, double rtol,
                   double atol, double h0, double t1, double *x, eom_ode *o)
{
    eom_system sys = {mod, par, NULL};
    eom_ode_options opt;
    int rc;
    memset(&opt, 0, sizeof opt);
    opt.rtol = rtol, opt.atol = atol, opt.h0 = h0, opt.max_steps = 200000;
    rc = eom_ode_init(o, m, &sys, &opt, work, sizeof work / sizeof work[0]);
    if (rc == EOM_OK)
        rc = eom_ode_reset(o, 0.0, mod->x0, t1);
    if (rc == EOM_OK)
        rc = eom_ode_advance(o, t1, x);
    return rc;
}

static double maxabs_diff(int n, const double *a, const double *b)
{
    double d = 0.0;
    int i;
    for (i = 0; i < n; ++i) {
        double e = fabs(a[i] - b[i]);
        d = (e > d || e != e) ? e : d; /* NaN propagates */
    }
    return d;
}

/* ---- orders --------------------------------------------------------------------------------- */
static void test_orders(void)
{
    const eom_method *ms[] = {&eom_method_dopri5, &eom_method_implicit_euler,
                              &eom_method_trapezoid, &eom_method_sdirk4, &eom_method_esdirk4,
                              &eom_method_radau5};
    int i, k, mdl;
    for (mdl = 0; mdl < 2; ++mdl) {
        const eom_model *mod = mdl == 0 ? &tv : &eom_problem_oscillator;
        const double T = 2.0;
        for (i = 0; i < (int)(sizeof ms / sizeof ms[0]); ++i) {
            double hs[4], errs[4], slope;
            int p = ms[i]->order;
            for (k = 0; k < 4; ++k) {
                eom_system sys = {mod, NULL, NULL};
                eom_stepper s;
                double x[2], ex[2];
                int n = (p >= 4 ? 8 : 40) << k, j, rc;
                double h = T / n;
                x[0] = mod->x0[0], x[1] = mdl == 1 ? mod->x0[1] : 0.0;
                rc = eom_stepper_init(&s, ms[i], &sys, work, sizeof work / sizeof work[0]);
                s.rtol = s.atol = 1e-15; /* Newton well below the discretization error */
                for (j = 0; j < n && rc == EOM_OK; ++j)
                    rc = eom_stepper_step(&s, j * h, h, x);
                CHECK(rc == EOM_OK, "%s on %s: rc %d", ms[i]->name, mod->name, rc);
                if (mdl == 0) {
                    ex[0] = exp(sin(T));
                    errs[k] = fabs(x[0] - ex[0]);
                } else {
                    ex[0] = cos(T), ex[1] = -sin(T);
                    errs[k] = maxabs_diff(2, x, ex);
                }
                hs[k] = h;
            }
            slope = test_loglog_slope(4, hs, errs);
            CHECK(fabs(slope - p) < 0.25, "%s on %s: slope %.3f, order %d (errors %.2e .. %.2e)",
                  ms[i]->name, mod->name, slope, p, errs[0], errs[3]);
        }
    }
}

/* Fixed steps of method m over [0, T] on x' = cos(t) x (mdl 0) or the oscillator (mdl 1), with
 * steps[k] steps: the errors at T against the exact solutions, and their log-log slope. */
static double fixed_step_slope(const eom_method *m, int mdl, const int steps[4], double T,
                               double errs[4])
{
    const eom_model *mod = mdl == 0 ? &tv : &eom_problem_oscillator;
    double hs[4];
    int k;
    for (k = 0; k < 4; ++k) {
        eom_system sys = {mod, NULL, NULL};
        eom_stepper s;
        double x[2], ex[2];
        int j, rc;
        const double h = T / steps[k];
        x[0] = mod->x0[0], x[1] = mdl == 1 ? mod->x0[1] : 0.0;
        rc = eom_stepper_init(&s, m, &sys, work, sizeof work / sizeof work[0]);
        for (j = 0; j < steps[k] && rc == EOM_OK; ++j)
            rc = eom_stepper_step(&s, j * h, h, x);
        CHECK(rc == EOM_OK, "%s on %s: rc %d", m->name, mod->name, rc);
        if (mdl == 0) {
            errs[k] = fabs(x[0] - exp(sin(T)));
        } else {
            ex[0] = cos(T), ex[1] = -sin(T);
            errs[k] = maxabs_diff(2, x, ex);
        }
        hs[k] = h;
    }
    return test_loglog_slope(4, hs, errs);
}

/* DOP853 at fixed step: slope 8 on x' = cos(t) x and on the oscillator, at steps where the error
 * (1e-3 .. 1e-11) stays far above round-off. */
static void test_dop853_order(void)
{
    int k, mdl;
    CHECK(eom_method_dop853.order == 8 && eom_rk_dop853.stages == 12, "dop853 descriptor");
    /* Row sums of entries up to 44 in magnitude: rounding of the sum alone is ~1e-14. */
    CHECK(eom_rk_tableau_check(&eom_rk_dop853, 1e-13) == EOM_OK, "dop853 tableau");
    {
        /* The 3rd-order estimator weights: 31/127, 12675/17272, 3/136, summing to one. */
        double sum = 0.0;
        for (k = 0; k < 12; ++k)
            sum += eom_rk_dop853_bhat2[k];
        CHECK(fabs(sum - 1.0) < 1e-15 && eom_rk_dop853_bhat2[0] == 31.0 / 127.0 &&
                  fabs(eom_rk_dop853_bhat2[8] - 12675.0 / 17272.0) < 1e-16 &&
                  eom_rk_dop853_bhat2[11] == 3.0 / 136.0,
              "dop853 bhat3");
    }
    {
        /* Work: 12 rhs calls per accepted step (11 new stages + f at the new point, reused),
         * 11 per rejected attempt, 3 to start (two for the initial step size, f(t0, x0)); no
         * dense-output stages when no output time falls inside a step. */
        eom_ode o;
        double x[2];
        int rc = run_ode(&eom_method_dop853, &eom_problem_oscillator, NULL, 1e-9, 1e-9, 0.0, 10.0, x, &o);
        CHECK(rc == EOM_OK, "dop853: %s", o.message);
        CHECK(o.st.stats.rhs_calls == 3u + 12u * o.st.stats.steps + 11u * o.st.stats.rejected,
              "dop853: %lu rhs for %lu steps, %lu rejected", o.st.stats.rhs_calls,
              o.st.stats.steps, o.st.stats.rejected);
    }
    {
        /* Dense output by hand: refused until the extra stages are computed, then accurate;
         * the three stages cost exactly three rhs calls, once. */
        eom_system sys = {&eom_problem_oscillator, NULL, NULL};
        eom_ode_options opt = {1e-10, 1e-10, 0.0, 0.0, 0.0, 0, NULL};
        eom_ode o;
        double xm[2];
        unsigned long before;
        int rc = eom_ode_init(&o, &eom_method_dop853, &sys, &opt, work,
                              sizeof work / sizeof work[0]);
        rc = rc ? rc : eom_ode_reset(&o, 0.0, eom_problem_oscillator.x0, 10.0);
        rc = rc ? rc : eom_ode_step(&o);
        CHECK(rc == EOM_OK && o.t > 0.0, "dop853 step: rc %d", rc);
        {
            const double tm = 0.5 * (o.t_old + o.t);
            CHECK(eom_ode_dense(&o, tm, xm) == EOM_ERR_BAD_ARGUMENT, "dop853 dense unprepared");
            before = o.st.stats.rhs_calls;
            CHECK(eom_ode_prepare_dense(&o) == EOM_OK && eom_ode_prepare_dense(&o) == EOM_OK,
                  "dop853 prepare");
            CHECK(o.st.stats.rhs_calls == before + 3u, "dop853 prepare: %lu rhs",
                  o.st.stats.rhs_calls - before);
            CHECK(eom_ode_dense(&o, tm, xm) == EOM_OK &&
                      fabs(xm[0] - cos(tm)) < 1e-9 && fabs(xm[1] + sin(tm)) < 1e-9,
                  "dop853 dense at %g: %.17g %.17g", tm, xm[0], xm[1]);
        }
    }
    for (mdl = 0; mdl < 2; ++mdl) {
        static const int steps[2][4] = {{2, 4, 8, 16}, {4, 8, 16, 32}};
        const char *name = mdl == 0 ? tv.name : eom_problem_oscillator.name;
        double errs[4];
        const double slope =
            fixed_step_slope(&eom_method_dop853, mdl, steps[mdl], mdl == 0 ? 2.0 : 8.0, errs);
        /* Round-off of n steps is about n eps |x| (|x| <= e = 2.72 here): stay 10x above it. */
        CHECK(errs[3] > 10.0 * (double)steps[mdl][3] * 2.2e-16 * 2.72,
              "dop853 on %s: smallest error %.2e is near round-off", name, errs[3]);
        CHECK(fabs(slope - 8.0) < 0.3, "dop853 on %s: slope %.3f (errors %.2e .. %.2e)", name,
              slope, errs[0], errs[3]);
        printf("dop853 on %s: slope %.3f, errors %.2e .. %.2e\n", name, slope, errs[0], errs[3]);
    }
}

/* One of Verner's pairs and what the tests expect of it. */
typedef struct verner_case {
    const eom_method *m;
    const double *extra_a, *extra_c;
    int extras;                  /* dense-output stages, the first f at the new point */
    int steps[2][4];             /* fixed steps on x' = cos(t) x (t in [0, 6]) and the oscillator */
    double slope_lo, slope_hi;   /* observed fixed-step slopes */
    double dense_h0;             /* the largest of the four steps of the dense-output test */
    double dense_lo, dense_hi;   /* observed local slopes of the dense output */
} verner_case;

/* A Verner pair: its tables, the work per step, dense output by hand (extra stages, the first of
 * which the next step reuses), the fixed-step convergence of the solution, and that of the dense
 * output at an interior point of one step from the exact state. */
static void test_verner(const verner_case *vc)
{
    const eom_method *m = vc->m;
    const eom_rk_tableau *tab = m->tableau;
    const int st = tab->stages, slots = st + vc->extras;
    const unsigned long per_step = (unsigned long)st;
    double sum_abs_b = 0.0;
    int k, mdl;
    for (k = 0; k < st; ++k)
        sum_abs_b += fabs(tab->b[k]);
    CHECK(m->order == tab->order && tab->order_hat == tab->order - 1, "%s descriptor", m->name);
    /* Row sums of entries up to 118 in magnitude (vern8's stage 12): rounding alone is ~1e-14. */
    CHECK(eom_rk_tableau_check(tab, 1e-13) == EOM_OK, "%s tableau", m->name);
    {
        /* the extra stages' rows sum to their nodes; the first row is b (f at the new point) */
        int e, j;
        double worst = 0.0, first = 0.0;
        for (e = 0; e < vc->extras; ++e) {
            double sum = 0.0;
            for (j = 0; j < slots; ++j)
                sum += vc->extra_a[slots * e + j];
            worst = fmax(worst, fabs(sum - vc->extra_c[e]));
        }
        for (j = 0; j < st; ++j)
            first = fmax(first, fabs(vc->extra_a[j] - tab->b[j]));
        CHECK(worst < 1e-14 && first == 0.0 && vc->extra_c[0] == 1.0,
              "%s extra stages: row sums off by %.2e, first row off b by %.2e", m->name, worst,
              first);
    }
    {
        /* Work: s rhs calls per accepted step (s - 1 new stages + the first slope at its start),
         * s - 1 per rejected attempt, 2 to start (the initial step size); no dense stages
         * without output inside a step. */
        eom_ode o;
        double x[2];
        int rc = run_ode(m, &eom_problem_oscillator, NULL, 1e-9, 1e-9, 0.0, 10.0, x, &o);
        CHECK(rc == EOM_OK, "%s: %s", m->name, o.message);
        CHECK(o.st.stats.rhs_calls ==
                  2u + per_step * o.st.stats.steps + (per_step - 1u) * o.st.stats.rejected,
              "%s: %lu rhs for %lu steps, %lu rejected", m->name, o.st.stats.rhs_calls,
              o.st.stats.steps, o.st.stats.rejected);
        CHECK(fabs(x[0] - cos(10.0)) < 1e-8 && fabs(x[1] + sin(10.0)) < 1e-8,
              "%s at 1e-9: %.17g %.17g", m->name, x[0], x[1]);
    }
    {
        /* Dense output by hand: refused until prepared; one call per extra stage, once;
         * accurate; and the next step starts from the prepared slope (s - 1 calls instead of s). */
        eom_system sys = {&eom_problem_oscillator, NULL, NULL};
        eom_ode_options opt = {1e-10, 1e-10, 0.0, 0.0, 0.0, 0, NULL};
        eom_ode o;
        double xm[2];
        unsigned long before;
        int rc = eom_ode_init(&o, m, &sys, &opt, work, sizeof work / sizeof work[0]);
        rc = rc ? rc : eom_ode_reset(&o, 0.0, eom_problem_oscillator.x0, 10.0);
        rc = rc ? rc : eom_ode_step(&o);
        CHECK(rc == EOM_OK && o.t > 0.0, "%s step: rc %d", m->name, rc);
        {
            const double tm = 0.3 * o.t_old + 0.7 * o.t;
            unsigned long rej;
            CHECK(eom_ode_dense(&o, tm, xm) == EOM_ERR_BAD_ARGUMENT, "%s dense unprepared", m->name);
            before = o.st.stats.rhs_calls;
            CHECK(eom_ode_prepare_dense(&o) == EOM_OK && eom_ode_prepare_dense(&o) == EOM_OK,
                  "%s prepare", m->name);
            CHECK(o.st.stats.rhs_calls == before + (unsigned long)vc->extras,
                  "%s prepare: %lu rhs", m->name, o.st.stats.rhs_calls - before);
            CHECK(eom_ode_dense(&o, tm, xm) == EOM_OK && fabs(xm[0] - cos(tm)) < 1e-10 &&
                      fabs(xm[1] + sin(tm)) < 1e-10,
                  "%s dense at %g: %.17g %.17g", m->name, tm, xm[0], xm[1]);
            before = o.st.stats.rhs_calls;
            rej = o.st.stats.rejected;
            CHECK(eom_ode_step(&o) == EOM_OK, "%s second step", m->name);
            CHECK(o.st.stats.rhs_calls - before ==
                      (per_step - 1u) * (1u + o.st.stats.rejected - rej),
                  "%s step after dense output: %lu rhs", m->name, o.st.stats.rhs_calls - before);
        }
    }
    for (mdl = 0; mdl < 2; ++mdl) {
        /* steps in ratios of about 1.5: halving would go from the pre-asymptotic range to
         * round-off in four steps at these orders */
        const char *name = mdl == 0 ? tv.name : eom_problem_oscillator.name;
        double errs[4];
        const double slope =
            fixed_step_slope(m, mdl, vc->steps[mdl], mdl == 0 ? 6.0 : 8.0, errs);
        CHECK(errs[3] > 10.0 * (double)vc->steps[mdl][3] * 2.2e-16 * 2.72,
              "%s on %s: smallest error %.2e is near round-off", m->name, name, errs[3]);
        /* Between the pre-asymptotic steps and round-off the observed slope runs above the order
         * on these problems (small leading error terms); the order itself is checked exactly
         * against Butcher's conditions in test_order_conditions.c. */
        CHECK(slope > vc->slope_lo && slope < vc->slope_hi,
              "%s on %s: slope %.3f (errors %.2e .. %.2e)", m->name, name, slope, errs[0],
              errs[3]);
        printf("%s on %s: slope %.3f, errors %.2e .. %.2e\n", m->name, name, slope, errs[0],
               errs[3]);
    }
    {
        /* Dense output of one step of size h from the exact state of x' = cos(t) x at t = 0.4:
         * the error at theta = 0.37 falls as h^(p + 1). */
        double hs[4], errs[4], slope;
        eom_system sys = {&tv, NULL, NULL};
        for (k = 0; k < 4; ++k) {
            eom_stepper s;
            const double t0 = 0.4, h = vc->dense_h0 / pow(1.5, (double)k), theta = 0.37;
            double x[1] = {exp(sin(t0))}, xn[1], xd[1], err, fac;
            int rc = eom_stepper_init(&s, m, &sys, work, sizeof work / sizeof work[0]);
            s.rtol = s.atol = 1.0; /* any step passes */
            rc = rc ? rc : m->attempt(&s, t0, h, x, xn, &err, &fac);
            if (rc == EOM_OK)
                m->accept(&s, t0, h, x, xn);
            rc = rc ? rc : m->dense_prepare(&s, t0, h, x, xn);
            CHECK(rc == EOM_OK, "%s dense step: rc %d", m->name, rc);
            m->dense(&s, theta, h, x, xn, xd);
            errs[k] = fabs(xd[0] - exp(sin(t0 + theta * h)));
            hs[k] = h;
            {
                /* the interpolant starts at x and ends at the new state (to the rounding of sums with
         * weights b, of which vern8's reach 32) */
                double x0d[1], x1d[1];
                m->dense(&s, 0.0, h, x, xn, x0d);
                m->dense(&s, 1.0, h, x, xn, x1d);
                CHECK(x0d[0] == x[0] && fabs(x1d[0] - xn[0]) < 4e-16 * sum_abs_b * fabs(xn[0]),
                      "%s dense ends: %.17g vs %.17g, %.17g vs %.17g", m->name, x0d[0], x[0],
                      x1d[0], xn[0]);
            }
        }
        slope = test_loglog_slope(4, hs, errs);
        /* local error of an interpolant of order p: O(h^(p + 1)), observed steeper at these
         * steps */
        CHECK(errs[3] > 1e-13 && slope > vc->dense_lo && slope < vc->dense_hi,
              "%s dense output: local slope %.3f (errors %.2e .. %.2e)", m->name, slope, errs[0],
              errs[3]);
        printf("%s dense output: local slope %.3f, errors %.2e .. %.2e\n", m->name, slope,
               errs[0], errs[3]);
    }
}

static void test_verner_pairs(void)
{
    /* Observed slopes: vern9 9.5-10.5 at fixed steps, 11.4 for its dense output; vern8 8.0-10.4,
     * and its dense output approaches h^9 from below: 7.7 at h = 2 .. 0.6, 8.4 at 0.9 .. 0.27,
     * 8.8 at 0.6 .. 0.18 (the error ratio per step ratio 1.5 grows 19, 31, 37, 37, 41, against
     * 1.5^9 = 38). Above 8.5 tells an 8th-order interpolant from a 7th-order one (slope 8). */
    static const verner_case vern9 = {&eom_method_vern9, eom_rk_vern9_extra_a, eom_rk_vern9_extra_c,
                                      10, {{3, 5, 7, 10}, {6, 9, 13, 20}}, 8.7, 11.0, 2.0, 9.7, 13.0};
    static const verner_case vern8 = {&eom_method_vern8, eom_rk_vern8_extra_a, eom_rk_vern8_extra_c,
                                      8, {{3, 5, 7, 10}, {6, 9, 13, 20}}, 7.7, 11.0, 0.6, 8.5, 11.0};
    test_verner(&vern9);
    test_verner(&vern8);
}

/* Implicit Euler on the oscillator: one step multiplies the amplitude by 1/sqrt(1 + h^2). */
static void test_implicit_euler_stable(void)
{
    const double hs[] = {0.01, 0.5, 1.0, 10.0, 1e3, 1e6};
    int i, j;
    for (i = 0; i < 6; ++i) {
        eom_system sys = {&eom_problem_oscillator, NULL, NULL};
        eom_stepper s;
        double x[2] = {1.0, 0.0}, amp = 1.0;
        eom_stepper_init(&s, &eom_method_implicit_euler, &sys, work, 1000);
        for (j = 0; j < 20; ++j) {
            double a;
            CHECK(eom_stepper_step(&s, j * hs[i], hs[i], x) == EOM_OK, "h %g", hs[i]);
            a = sqrt(x[0] * x[0] + x[1] * x[1]);
            CHECK(test_close(a, amp / sqrt(1.0 + hs[i] * hs[i]), 1e-12), "h %g step %d: %g",
                  hs[i], j, a);
            CHECK(a < amp, "amplitude grew at h = %g", hs[i]);
            amp = a;
        }
    }
}

/* ---- adaptive accuracy and dense output ------------------------------------------------------ */
static void test_adaptive_accuracy(void)
{
    const eom_method *ms[] = {&eom_method_dopri5, &eom_method_sdirk4, &eom_method_radau5,
                              &eom_method_dop853, &eom_method_vern8, &eom_method_vern9,
                              &eom_method_esdirk4};
    int i, k;
    for (i = 0; i < (int)(sizeof ms / sizeof ms[0]); ++i) {
        double prev = 1.0;
        for (k = 0; k < 3; ++k) {
            const double tol = k == 0 ? 1e-4 : k == 1 ? 1e-7 : 1e-10;
            eom_ode o;
            double x[2], ex[2] = {cos(10.0), -sin(10.0)}, e, dmax = 0.0;
            int rc = run_ode(ms[i], &eom_problem_oscillator, NULL, tol, tol, 0.0, 10.0, x, &o);
            CHECK(rc == EOM_OK, "%s tol %g: %s", ms[i]->name, tol, o.message);
            e = maxabs_diff(2, x, ex);
            CHECK(e < 200.0 * tol, "%s tol %g: error %.3e", ms[i]->name, tol, e);
            CHECK(e < prev, "%s: error %.3e did not decrease with tol %g", ms[i]->name, e, tol);
            prev = e;
            /* Dense output: 37 off-grid times, each within the tolerance scale too. */
            rc = eom_ode_reset(&o, 0.0, eom_problem_oscillator.x0, 10.0);
            {
                int j;
                for (j = 1; j <= 37 && rc == EOM_OK; ++j) {
                    double t = 10.0 * j / 37.0 - 0.013 * (j % 3);
                    double ed[2] = {cos(t), -sin(t)};
                    rc = eom_ode_advance(&o, t, x);
                    dmax = fmax(dmax, maxabs_diff(2, x, ed));
                }
            }
            CHECK(rc == EOM_OK && dmax < 400.0 * tol, "%s tol %g: dense error %.3e",
                  ms[i]->name, tol, dmax);
            if (i == 3)
                printf("dop853 tol %g on the oscillator: %lu steps, %lu rejected, %lu rhs, "
                       "end error %.2e, dense error %.2e\n",
                       tol, o.st.stats.steps, o.st.stats.rejected, o.st.stats.rhs_calls, e, dmax);
            if (i == 0 && k == 1)
                printf("dopri5 tol 1e-7 on the oscillator: %lu steps, %lu rejected, %lu rhs, "
                       "end error %.2e, dense error %.2e\n",
                       o.st.stats.steps, o.st.stats.rejected, o.st.stats.rhs_calls, e, dmax);
        }
    }
}

/* ---- events --------------------------------------------------------------------------------- */
/* Falling body / bouncing ball: x = [y, v], y' = v, v' = -g. */
static int fall_rhs(double t, const double *x, const double *u, const void *p, double *f)
{
    (void)t, (void)u, (void)p;
    f[0] = x[1];
    f[1] = -9.81;
    return 0;
}
static const double fall_x0[] = {10.0, 0.0};
static const eom_model fall = {.name = "fall", .nx = 2, .x0 = fall_x0, .state_names = names8,
                               .rhs = fall_rhs};
static int height(void *ctx, double t, const double *x, double *g)
{
    (void)ctx, (void)t;
    *g = x[0];
    return 0;
}
static int bounce(void *ctx, double t, double *x)
{
    (void)t;
    x[1] = -*(const double *)ctx * x[1];
    x[0] = 0.0;
    return 0;
}

static void test_events(void)
{
    const double g = 9.81, t_hit = sqrt(2.0 * 10.0 / g), e = 0.8;
    const eom_method *ms[] = {&eom_method_dopri5, &eom_method_radau5, &eom_method_sdirk4,
                              &eom_method_rk4, &eom_method_dop853, &eom_method_vern8,
                              &eom_method_vern9, &eom_method_esdirk4};
    int i;
    for (i = 0; i < (int)(sizeof ms / sizeof ms[0]); ++i) {
        eom_system sys = {&fall, NULL, NULL};
        eom_ode_options opt = {1e-8, 1e-8, 0.0, 0.0, 0.0, 0, NULL};
        eom_event stop = {height, -1, 1, NULL, NULL};
        eom_ode o;
        double x[2];
        int rc;
        opt.h0 = i == 3 ? 0.1 : 0.0;
        rc = eom_ode_init(&o, ms[i], &sys, &opt, work, sizeof work / sizeof work[0]);
        rc = rc ? rc : eom_ode_reset(&o, 0.0, fall_x0, 5.0);
        rc = rc ? rc : eom_ode_set_events(&o, &stop, 1);
        rc = rc ? rc : eom_ode_advance(&o, 5.0, x);
        CHECK(rc == EOM_OK && o.stopped && o.event_index == 0, "%s: rc %d stopped %d",
              ms[i]->name, rc, o.stopped);
        /* Every method is exact on this quadratic solution but for rounding; the implicit ones
         * also carry their Newton iterations' residual, which the stopping test bounds by
         * 0.03 (atol + rtol |x|) per stage and step: a few 1e-9 in position, 1e-10 in time at
         * the impact speed 14 (observed 2.6e-11 for sdirk4 and esdirk4, whose finite-difference
         * Jacobian is not exact; 1e-15 for the explicit methods). */
        CHECK(fabs(o.t - t_hit) < ((ms[i]->flags & EOM_METHOD_IMPLICIT) ? 5e-10 : 1e-12),
              "%s: impact at %.17g, exact %.17g", ms[i]->name, o.t, t_hit);
        CHECK(fabs(x[1] + g * t_hit) < 1e-9, "%s: impact speed %.17g", ms[i]->name, x[1]);
    }
    { /* bouncing ball: impacts at t1 = sqrt(2 h / g), then intervals 2 e^k v1 / g */
        eom_system sys = {&fall, NULL, NULL};
        eom_ode_options opt = {1e-9, 1e-9, 0.0, 0.0, 0.0, 0, NULL};
        eom_event ev = {height, -1, 0, bounce, NULL};
        eom_ode o;
        double x[2], t_exact = t_hit, v1 = g * t_hit, ee = e;
        int k, rc;
        ev.ctx = &ee;
        rc = eom_ode_init(&o, &eom_method_dopri5, &sys, &opt, work, sizeof work / sizeof work[0]);
        rc = rc ? rc : eom_ode_reset(&o, 0.0, fall_x0, 20.0);
        rc = rc ? rc : eom_ode_set_events(&o, &ev, 1);
        for (k = 0; k < 4 && rc == EOM_OK; ++k) {
            /* Advance just past the next impact and check the time of the last event. */
            double t_next = t_exact + (k < 3 ? 1e-3 : 0.0);
            rc = eom_ode_advance(&o, t_next, x);
            CHECK(rc == EOM_OK && (int)o.event_count == k + 1, "bounce %d: count %lu", k,
                  o.event_count);
            CHECK(fabs(o.event_t - t_exact) < 1e-9 * (k + 1), "bounce %d at %.15g, exact %.15g",
                  k, o.event_t, t_exact);
            t_exact += 2.0 * pow(e, k + 1) * v1 / g;
        }
    }
}

/* An event function that reaches 0 and stays there: g = max(x, 0) on x = 1 - t (falling) and
 * g = min(x, 0) on x = t - 1 (rising) cross at t = 1 exactly, where g first reaches 0; every
 * step that ends beyond it ends with g = 0 exactly. x is linear, so every method's dense output
 * is exact but for rounding. */
static int ramp_rhs(double t, const double *x, const double *u, const void *p, double *f)
{
    (void)t, (void)x, (void)u;
    f[0] = *(const double *)p;
    return 0;
}
static int clamped_above(void *ctx, double t, const double *x, double *g)
{
    (void)ctx, (void)t;
    *g = fmax(x[0], 0.0);
    return 0;
}
static int clamped_below(void *ctx, double t, const double *x, double *g)
{
    (void)ctx, (void)t;
    *g = fmin(x[0], 0.0);
    return 0;
}

static void test_event_reaching_zero(void)
{
    const eom_method *ms[] = {&eom_method_rk4, &eom_method_dopri5, &eom_method_dop853, &eom_method_radau5};
    int i, falling;
    for (falling = 0; falling <= 1; ++falling)
        for (i = 0; i < (int)(sizeof ms / sizeof ms[0]); ++i) {
            const double slope = falling ? -1.0 : 1.0, x0 = -slope;
            const eom_model ramp = {.name = "ramp", .nx = 1, .x0 = &x0, .state_names = names8, .rhs = ramp_rhs};
            eom_system sys = {&ramp, &slope, NULL};
            eom_ode_options opt = {1e-8, 1e-8, i == 0 ? 0.3 : 0.0, 0.0, 0.0, 0, NULL};
            eom_event stop = {falling ? clamped_above : clamped_below, falling ? -1 : 1, 1, NULL, NULL};
            eom_ode o;
            double x[1];
            int rc = eom_ode_init(&o, ms[i], &sys, &opt, work, sizeof work / sizeof work[0]);
            rc = rc ? rc : eom_ode_reset(&o, 0.0, &x0, 3.0);
            rc = rc ? rc : eom_ode_set_events(&o, &stop, 1);
            rc = rc ? rc : eom_ode_advance(&o, 3.0, x);
            CHECK(rc == EOM_OK && o.stopped && fabs(o.event_t - 1.0) < 1e-12 && fabs(x[0]) < 1e-12,
                  "%s, g %s reaching 0 at t = 1: rc %d stopped %d at t = %.17g, x %.3g", ms[i]->name,
                  falling ? "falling" : "rising", rc, o.stopped, o.event_t, x[0]);
            {
                /* The same run advanced to the event time itself (the same steps find the same
                 * time): the terminal event stops it there, as it stops a run asked for later. */
                const double te = o.event_t;
                rc = eom_ode_reset(&o, 0.0, &x0, 3.0);
                rc = rc ? rc : eom_ode_set_events(&o, &stop, 1);
                rc = rc ? rc : eom_ode_advance(&o, te, x);
                CHECK(rc == EOM_OK && o.stopped && o.t == te,
                      "%s, g %s: advanced to the event time %.17g itself: rc %d stopped %d at t = %.17g",
                      ms[i]->name, falling ? "falling" : "rising", te, rc, o.stopped, o.t);
            }
        }
}

/* A non-terminal event without action cuts a step; dense output asked for before the event time
 * must not leave the cut step's end slope (at its uncut end point) for the next step to start
 * from. Output times cost no steps, so with or without an output at 1.2345 (before the event at
 * 1.234567) the runs take the same steps to the same end state. x' = cos(t) x. */
static int at_time(void *ctx, double t, const double *x, double *g)
{
    (void)x;
    *g = t - *(const double *)ctx;
    return 0;
}

static void test_event_cut_then_dense(void)
{
    const eom_method *ms[] = {&eom_method_dopri5, &eom_method_dop853, &eom_method_vern8,
                              &eom_method_vern9};
    static const double te = 1.234567;
    int i, with_output;
    for (i = 0; i < (int)(sizeof ms / sizeof ms[0]); ++i) {
        double end[2];
        unsigned long steps[2];
        for (with_output = 0; with_output < 2; ++with_output) {
            eom_system sys = {&tv, NULL, NULL};
            eom_ode_options opt = {1e-10, 1e-10, 0.0, 0.0, 0.0, 0, NULL};
            eom_event ev = {at_time, 0, 0, NULL, (void *)&te};
            eom_ode o;
            double x[1];
            int rc = eom_ode_init(&o, ms[i], &sys, &opt, work, sizeof work / sizeof work[0]);
            rc = rc ? rc : eom_ode_reset(&o, 0.0, tv.x0, 3.0);
            rc = rc ? rc : eom_ode_set_events(&o, &ev, 1);
            if (with_output)
                rc = rc ? rc : eom_ode_advance(&o, 1.2345, x);
            rc = rc ? rc : eom_ode_advance(&o, 3.0, x);
            CHECK(rc == EOM_OK && o.event_count == 1, "%s event cut: rc %d, %lu events", ms[i]->name,
                  rc, o.event_count);
            end[with_output] = x[0];
            steps[with_output] = o.st.stats.steps;
        }
        CHECK(end[1] == end[0] && steps[1] == steps[0],
              "%s after an event cut: an output before the event changed the run (%lu -> %lu "
              "steps, end error %.2e -> %.2e)",
              ms[i]->name, steps[0], steps[1], fabs(end[0] - exp(sin(3.0))),
              fabs(end[1] - exp(sin(3.0))));
    }
}

/* ---- stiff problems ------------------------------------------------------------------------- */
static void test_stiff(void)
{
    eom_ode o;
    double mu = 1000.0, x[8], ref[8], ex[8];
    int rc;
    /* Van der Pol mu = 1000 on [0, 3000]: radau5 at 1e-6 vs a reference from sdirk4 at 1e-10. */
    rc = run_ode(&eom_method_sdirk4, &eom_problem_vdp, &mu, 1e-10, 1e-10, 0.0, 3000.0, ref, &o);
    CHECK(rc == EOM_OK, "vdp reference: %s", o.message);
    rc = run_ode(&eom_method_radau5, &eom_problem_vdp, &mu, 1e-6, 1e-6, 0.0, 3000.0, x, &o);
    CHECK(rc == EOM_OK, "vdp radau5: %s", o.message);
    printf("vdp mu=1000 radau5 1e-6: %lu steps %lu rej %lu rhs %lu jac %lu lu, y1 %.10g ref %.10g\n",
           o.st.stats.steps, o.st.stats.rejected, o.st.stats.rhs_calls, o.st.stats.jac_calls,
           o.st.stats.lu_count, x[0], ref[0]);
    CHECK(fabs(x[0] - ref[0]) < 1e-3 * fabs(ref[0]), "vdp y1 %.10g ref %.10g", x[0], ref[0]);
    CHECK(o.st.stats.steps < 2000, "vdp radau5 took %lu steps", o.st.stats.steps);
    {
        double xf[2];
        eom_ode o2;
        rc = run_ode(&eom_method_radau5, &eom_problem_vdp_nojac, &mu, 1e-6, 1e-6, 0.0, 3000.0, xf, &o2);
        CHECK(rc == EOM_OK && fabs(xf[0] - ref[0]) < 1e-3 * fabs(ref[0]),
              "vdp radau5 with finite-difference Jacobian: %s y1 %.10g", o2.message, xf[0]);
        CHECK(o2.st.stats.rhs_calls >= o.st.stats.rhs_calls + 2 * o2.st.stats.jac_calls,
              "finite differences cost rhs calls");
    }
    rc = run_ode(&eom_method_sdirk4, &eom_problem_vdp, &mu, 1e-6, 1e-6, 0.0, 3000.0, x, &o);
    CHECK(rc == EOM_OK && fabs(x[0] - ref[0]) < 1e-3 * fabs(ref[0]),
          "vdp sdirk4 1e-6: %s y1 %.10g", o.message, x[0]);
    printf("vdp mu=1000 sdirk4 1e-6: %lu steps %lu rhs\n", o.st.stats.steps,
           o.st.stats.rhs_calls);

    /* Robertson to 4e10: radau5 at 1e-6 vs radau5 at 1e-11 and sdirk4 at 1e-10 (which must
     * agree with each other); mass y1 + y2 + y3 = 1 is a linear invariant. */
    rc = run_ode(&eom_method_sdirk4, &eom_problem_robertson, NULL, 1e-10, 1e-14, 0.0, 4e10, ref, &o);
    CHECK(rc == EOM_OK, "robertson reference: %s", o.message);
    rc = run_ode(&eom_method_radau5, &eom_problem_robertson, NULL, 1e-11, 1e-16, 0.0, 4e10, ex, &o);
    CHECK(rc == EOM_OK && fabs(ex[0] - ref[0]) < 2e-5 * ref[0] && fabs(ex[2] - ref[2]) < 1e-12,
          "robertson: two references differ: %.10g %.10g / %.10g %.10g", ex[0], ref[0], ex[2],
          ref[2]);
    rc = run_ode(&eom_method_radau5, &eom_problem_robertson, NULL, 1e-6, 1e-10, 0.0, 4e10, x, &o);
    printf("robertson radau5 1e-6: %lu steps %lu rhs, y = %.6e %.6e %.6e (ref %.6e %.6e %.6e)\n",
           o.st.stats.steps, o.st.stats.rhs_calls, x[0], x[1], x[2], ref[0], ref[1], ref[2]);
    CHECK(rc == EOM_OK && fabs(x[0] - ref[0]) < 1e-4 * ref[0] + 1e-10 &&
              fabs(x[2] - ref[2]) < 1e-6,
          "robertson radau5 1e-6: %.10g vs %.10g", x[0], ref[0]);
    CHECK(fabs(x[0] + x[1] + x[2] - 1.0) < 1e-12, "mass %.17g", x[0] + x[1] + x[2]);
    CHECK(x[0] >= 0.0 && x[1] >= 0.0 && x[2] >= 0.0, "negative concentration");
    CHECK(o.st.stats.steps < 500, "robertson: %lu steps", o.st.stats.steps);

    /* Damped 4-dof system on [0, 20] against the modal solution. */
    eom_gyro_setup(&gp);
    eom_gyro_exact(&gp, 20.0, ex);
    {
        const eom_method *ms[] = {&eom_method_radau5, &eom_method_sdirk4, &eom_method_esdirk4};
        int i;
        for (i = 0; i < 3; ++i) {
            rc = run_ode(ms[i], &eom_problem_gyro, &gp, 1e-6, 1e-8, 0.0, 20.0, x, &o);
            CHECK(rc == EOM_OK && maxabs_diff(8, x, ex) < 1e-5, "gyro %s: %s error %.3e",
                  ms[i]->name, o.message, maxabs_diff(8, x, ex));
            CHECK(o.st.stats.steps < (i == 0 ? 600u : 1500u), "gyro %s: %lu steps", ms[i]->name,
                  o.st.stats.steps);
            CHECK(5 * o.st.stats.jac_calls < o.st.stats.steps &&
                      o.st.stats.lu_count < o.st.stats.steps,
                  "linear problem: %lu Jacobians, %lu LU for %lu steps", o.st.stats.jac_calls,
                  o.st.stats.lu_count, o.st.stats.steps);
            printf("gyro %s 1e-6: %lu steps %lu rhs %lu jac %lu lu, error %.2e\n", ms[i]->name,
                   o.st.stats.steps, o.st.stats.rhs_calls, o.st.stats.jac_calls,
                   o.st.stats.lu_count, maxabs_diff(8, x, ex));
        }
        /* Explicit dopri5 is stable-step bound here: many more steps. */
        rc = run_ode(&eom_method_dopri5, &eom_problem_gyro, &gp, 1e-6, 1e-6, 0.0, 20.0, x, &o);
        CHECK(rc == EOM_OK && o.st.stats.steps > 5000, "gyro dopri5: %lu steps",
              o.st.stats.steps);
    }
}

/* ---- per-state absolute tolerances ---------------------------------------------------------- */
/* x1' = -x1, x2' = -10 x2 from (1, 1e-10) to t = 1 against e^-t, 1e-10 e^-10: with the scalar
 * atol = rtol = 1e-6 the second component lies below atol, so nothing controls its error and it
 * ends wrong by more than 1e-3 of itself (observed 6e-3 to 1e3); with atol_vec = (1e-6, 1e-22)
 * its relative error is within 100 rtol (observed 2e-8 to 9e-6), the bound of the oscillator
 * accuracy test above. Every adaptive method; eom_ode_init refuses a vector entry that is
 * zero, negative or not finite. */
static void test_atol_vec(void)
{
    const eom_method *ms[] = {&eom_method_dopri5, &eom_method_dop853, &eom_method_vern8,
                              &eom_method_vern9, &eom_method_sdirk4, &eom_method_esdirk4,
                              &eom_method_radau5};
    static const double atv[2] = {1e-6, 1e-22};
    eom_system sys = {&eom_problem_decay2, NULL, NULL};
    double ex[2];
    int i, v;
    eom_problem_decay2_exact(1.0, ex);
    for (i = 0; i < (int)(sizeof ms / sizeof ms[0]); ++i) {
        double rel[2];
        for (v = 0; v < 2; ++v) {
            eom_ode_options opt;
            eom_ode o;
            double x[2];
            int rc;
            memset(&opt, 0, sizeof opt);
            opt.rtol = 1e-6, opt.atol = 1e-6, opt.atol_vec = v ? atv : NULL;
            rc = eom_ode_init(&o, ms[i], &sys, &opt, work, sizeof work / sizeof work[0]);
            rc = rc ? rc : eom_ode_reset(&o, 0.0, eom_problem_decay2.x0, 1.0);
            rc = rc ? rc : eom_ode_advance(&o, 1.0, x);
            CHECK(rc == EOM_OK, "%s atol_vec %d: %s", ms[i]->name, v, o.message);
            CHECK(fabs(x[0] - ex[0]) < 1e-5, "%s atol_vec %d: x1 error %.2e", ms[i]->name, v,
                  fabs(x[0] - ex[0]));
            rel[v] = fabs(x[1] - ex[1]) / ex[1];
        }
        CHECK(rel[0] > 1e-3, "%s scalar atol: x2 relative error %.2e, expected uncontrolled",
              ms[i]->name, rel[0]);
        CHECK(rel[1] < 100.0 * 1e-6, "%s atol_vec: x2 relative error %.2e", ms[i]->name, rel[1]);
        printf("%s on decay2: x2 relative error %.2e (scalar atol), %.2e (atol_vec)\n",
               ms[i]->name, rel[0], rel[1]);
    }
    {
        const double bad[][2] = {{1e-6, 0.0}, {-1e-6, 1e-6}, {1e-6, NAN}, {INFINITY, 1e-6}};
        eom_ode_options opt;
        eom_ode o;
        memset(&opt, 0, sizeof opt);
        opt.rtol = 1e-6, opt.atol = 1e-6;
        for (v = 0; v < 4; ++v) {
            opt.atol_vec = bad[v];
            CHECK(eom_ode_init(&o, &eom_method_radau5, &sys, &opt, work,
                               sizeof work / sizeof work[0]) == EOM_ERR_BAD_ARGUMENT,
                  "atol_vec (%g, %g) accepted", bad[v][0], bad[v][1]);
        }
    }
}

/* ---- error paths ---------------------------------------------------------------------------- */
static int blow_rhs(double t, const double *x, const double *u, const void *p, double *f)
{
    (void)t, (void)u, (void)p;
    f[0] = x[0] * x[0];
    return 0;
}
static int blow_jac(double t, const double *x, const double *u, const void *p, double *J)
{
    (void)t, (void)u, (void)p;
    J[0] = 2.0 * x[0];
    return 0;
}
static int stiff_rhs(double t, const double *x, const double *u, const void *p, double *f)
{
    (void)t, (void)u, (void)p;
    f[0] = -1000.0 * x[0];
    return 0;
}
static int wrong_jac(double t, const double *x, const double *u, const void *p, double *J)
{
    (void)t, (void)x, (void)u, (void)p;
    J[0] = 1000.0; /* wrong sign: the simplified Newton iteration diverges */
    return 0;
}
static int nan_rhs(double t, const double *x, const double *u, const void *p, double *f)
{
    (void)t, (void)u, (void)p, (void)x;
    f[0] = NAN;
    return 0;
}
static int code_rhs(double t, const double *x, const double *u, const void *p, double *f)
{
    (void)u, (void)p;
    f[0] = 1.0 + 0.0 * x[0];
    return t > 0.5 ? EOM_ERR_SINGULAR_MASS : 0;
}
static const eom_model blow = {.name = "blow", .nx = 1, .x0 = one, .state_names = names8,
                               .rhs = blow_rhs, .jac_x = blow_jac};
static const eom_model blow_wrong = {.name = "wrongjac", .nx = 1, .x0 = one,
                                     .state_names = names8, .rhs = stiff_rhs,
                                     .jac_x = wrong_jac};
static const eom_model nanm = {.name = "nan", .nx = 1, .x0 = one, .state_names = names8,
                               .rhs = nan_rhs};
static const eom_model codem = {.name = "code", .nx = 1, .x0 = one, .state_names = names8,
                                .rhs = code_rhs};

static void test_errors(void)
{
    eom_ode o;
    eom_system sys = {&eom_problem_oscillator, NULL, NULL};
    eom_ode_options opt = {0.0, 1e-6, 0.0, 0.0, 0.0, 0, NULL};
    double x[2];
    int rc, i;
    const eom_method *adaptive[] = {&eom_method_dopri5, &eom_method_sdirk4, &eom_method_radau5,
                                    &eom_method_dop853, &eom_method_vern8, &eom_method_vern9,
                                    &eom_method_esdirk4};
    const int n_adaptive = (int)(sizeof adaptive / sizeof adaptive[0]);
    for (i = 0; i < n_adaptive; ++i) {
        /* x' = x^2, x(0) = 1 blows up at t = 1. */
        rc = run_ode(adaptive[i], &blow, NULL, 1e-6, 1e-6, 0.0, 2.0, x, &o);
        CHECK(rc == EOM_ERR_STEP_UNDERFLOW || rc == EOM_ERR_NONFINITE,
              "%s blow-up: rc %d (%s)", adaptive[i]->name, rc, o.message);
        CHECK(o.t < 1.01 && o.t > 0.99, "%s stopped at t = %.17g", adaptive[i]->name, o.t);
        CHECK(strstr(o.message, adaptive[i]->name) != NULL, "message: %s", o.message);
        /* the step budget */
        memset(&opt, 0, sizeof opt);
        opt.rtol = opt.atol = 1e-8, opt.max_steps = 10;
        rc = eom_ode_init(&o, adaptive[i], &sys, &opt, work, sizeof work / sizeof work[0]);
        rc = rc ? rc : eom_ode_reset(&o, 0.0, eom_problem_oscillator.x0, 100.0);
        rc = rc ? rc : eom_ode_advance(&o, 100.0, x);
        CHECK(rc == EOM_ERR_MAX_STEPS && strstr(o.message, "budget") != NULL, "%s: rc %d %s",
              adaptive[i]->name, rc, o.message);
        /* non-finite rhs values */
        rc = run_ode(adaptive[i], &nanm, NULL, 1e-6, 1e-6, 0.0, 1.0, x, &o);
        CHECK(rc == EOM_ERR_NONFINITE, "%s NaN rhs: rc %d", adaptive[i]->name, rc);
        /* a model error code is passed through, with the time */
        rc = run_ode(adaptive[i], &codem, NULL, 1e-6, 1e-6, 0.0, 1.0, x, &o);
        CHECK(rc == EOM_ERR_SINGULAR_MASS && o.t <= 0.5, "%s model code: rc %d at %g",
              adaptive[i]->name, rc, o.t);
        /* the failed attempts overwrote what the last step's dense output reads: none is
         * given (the state at o.t stays available) */
        {
            double xm[1];
            CHECK(o.t > o.t_old &&
                      eom_ode_dense(&o, 0.5 * (o.t_old + o.t), xm) == EOM_ERR_BAD_ARGUMENT &&
                      eom_ode_dense(&o, o.t, xm) == EOM_OK && xm[0] == o.x[0],
                  "%s dense output after a failed step", adaptive[i]->name);
        }
        /* bad tolerances */
        memset(&opt, 0, sizeof opt);
        opt.rtol = -1.0, opt.atol = 1e-6;
        CHECK(eom_ode_init(&o, adaptive[i], &sys, &opt, work, 40000) == EOM_ERR_BAD_ARGUMENT,
              "negative rtol accepted");
        CHECK(eom_ode_init(&o, adaptive[i], &sys, NULL, work, 3) == EOM_ERR_NO_MEMORY,
              "small workspace accepted");
    }
    /* fixed-step method without a step */
    CHECK(eom_ode_init(&o, &eom_method_rk4, &sys, NULL, work, 40000) == EOM_ERR_BAD_ARGUMENT,
          "rk4 without h0");
    /* Newton divergence at a fixed step (wrong Jacobian), both implicit engines */
    {
        const eom_method *im[] = {&eom_method_implicit_euler, &eom_method_sdirk4,
                                  &eom_method_esdirk4, &eom_method_radau5};
        eom_system bs = {&blow_wrong, NULL, NULL};
        eom_stepper s;
        for (i = 0; i < 4; ++i) {
            double y = 1.0;
            eom_stepper_init(&s, im[i], &bs, work, 40000);
            rc = eom_stepper_step(&s, 0.0, 0.1, &y);
            CHECK(rc == EOM_ERR_NEWTON && y == 1.0, "%s wrong Jacobian: rc %d, y %g",
                  im[i]->name, rc, y);
            CHECK(s.stats.newton_failures >= 1, "%s: no Newton failure counted", im[i]->name);
        }
        /* singular Newton matrix: x' = x^2 at x = 1, implicit Euler with h = 1/2: 1 - h*2 = 0 */
        bs.model = &blow;
        eom_stepper_init(&s, &eom_method_implicit_euler, &bs, work, 40000);
        {
            double y = 1.0;
            rc = eom_stepper_step(&s, 0.0, 0.5, &y);
            CHECK(rc == EOM_ERR_NEWTON && y == 1.0, "singular Newton matrix: rc %d", rc);
        }
    }
    /* fixed-step explicit overflow: non-finite */
    {
        eom_system bs = {&blow, NULL, NULL};
        eom_stepper s;
        double y = 1e200;
        eom_stepper_init(&s, &eom_method_rk4, &bs, work, 100);
        CHECK(eom_stepper_step(&s, 0.0, 1.0, &y) == EOM_ERR_NONFINITE && y == 1e200,
              "overflow not reported");
    }
}

/* One attempt of method m's printed kernel from (t, x) with tolerance tol, and one step of the
 * table-driven eom_erk_step on its tableau from the same state (its stage slopes left in w2):
 * the two new states agree to rounding. The attempt's error norm and step ratio are returned. */
static void kernel_against_tables(const eom_method *m, const eom_system *sys, double t, double h,
                                  double tol, const double *x, double *xa, double *w1, double *w2,
                                  double *err, double *fac)
{
    eom_stepper a;
    double xb[8];
    /* The two sum in different orders, so they differ by a few roundings of the largest terms:
     * rows of vern8's A reach 282 in absolute sum (vern9's 124) for nodes under 1. */
    const double state_tol = m->tableau == &eom_rk_vern8 ? 3e-13 : 1e-13;
    int rc = eom_stepper_init(&a, m, sys, w1, 400);
    a.rtol = tol, a.atol = tol;
    rc |= m->attempt(&a, t, h, x, xa, err, fac);
    memcpy(xb, x, sizeof xb);
    rc |= eom_erk_step(m->tableau, sys, t, h, xb, NULL, w2, NULL);
    CHECK(rc == EOM_OK, "%s attempts: %d", m->name, rc);
    CHECK(maxabs_diff(8, xa, xb) < state_tol, "%s kernel state differs by %.2e", m->name,
          maxabs_diff(8, xa, xb));
    {
        /* Every stage slope, those of weight 0 in b too (vern8's stage 13, vern9's 16, which
         * only the error estimate uses), against the tables'. The slopes inherit the stage
         * arguments' rounding gaps (up to 3e-13) times the fastest eigenvalue (3e3): observed
         * gaps are up to 1e-13 of the largest slope (dop853, vern8). */
        double kmax = 0.0, dmax = 0.0;
        int i;
        for (i = 0; i < m->tableau->stages * 8; ++i) {
            kmax = fmax(kmax, fabs(w2[i]));
            dmax = fmax(dmax, fabs(w1[i] - w2[i]));
        }
        CHECK(dmax <= 1e-12 * kmax, "%s kernel slopes differ from the tables' by %.2e (of %.2e)",
              m->name, dmax, kmax);
        printf("%s kernel slopes: largest gap %.2e of %.2e\n", m->name, dmax, kmax);
    }
}

/* The printed kernels of eom_erk_kernels.c against the tableau tables of eom_tableau.c read by
 * the generic engine, on one attempt of the 4-dof system (nonlinear enough in t and coupled in
 * every component) from a state away from the start: the new state to rounding, the error norm,
 * and the step ratio of the single-precision controller against Hairer's formula in double. */
static void test_kernels_match_tables(void)
{
    static double w1[400], w2[400];
    const double h = 4e-4, t = 0.3; /* h times the fastest eigenvalue (3e3): 1.2 */
    const eom_system sys = {&eom_problem_gyro, &gp, NULL};
    double x[8], xa[8], xb[8], err_a, err_b, fac_a, fac_b, expect;
    eom_stepper a, b;
    eom_method generic = eom_method_dopri5;
    int i, k, n, rc;
    generic.attempt = eom_erk_attempt;
    eom_gyro_setup(&gp);
    for (i = 0; i < 8; ++i)
        x[i] = eom_problem_gyro.x0[i] + 0.1 * (double)(i + 1);

    /* DOPRI5: kernel against the generic engine on the same tableau. */
    rc = eom_stepper_init(&a, &eom_method_dopri5, &sys, w1, 400);
    rc |= eom_stepper_init(&b, &generic, &sys, w2, 400);
    a.rtol = b.rtol = 1e-3, a.atol = b.atol = 1e-3; /* an accepted attempt (err about 0.5) */
    rc |= eom_method_dopri5.attempt(&a, t, h, x, xa, &err_a, &fac_a);
    rc |= generic.attempt(&b, t, h, x, xb, &err_b, &fac_b);
    CHECK(rc == EOM_OK, "dopri5 attempts: %d", rc);
    CHECK(maxabs_diff(8, xa, xb) < 1e-14 * 10.0, "dopri5 kernel state differs by %.2e",
          maxabs_diff(8, xa, xb));
    CHECK(fabs(err_a - err_b) < 1e-10 * err_b, "dopri5 kernel error %.17g, tables %.17g", err_a,
          err_b);
    expect = 0.9 * pow(err_a, -(0.2 - 0.75 * EOM_ERK_PI_BETA)) * pow(1e-4, EOM_ERK_PI_BETA);
    expect = expect > 10.0 ? 10.0 : expect < 0.2 ? 0.2 : expect;
    CHECK(err_a <= 1.0 && fabs(fac_a - expect) < 1e-6 * expect,
          "dopri5 step ratio %.9g, Hairer's %.9g (err %.3g)", fac_a, expect, err_a);

    /* DOP853: kernel against eom_erk_step on its tables, and its error norm recomputed here from
     * b, bhat and the 3rd-order weights. */
    kernel_against_tables(&eom_method_dop853, &sys, t, h, 1e-6, x, xa, w1, w2, &err_a, &fac_a);
    {
        double e5 = 0.0, e3 = 0.0, deno;
        for (n = 0; n < 8; ++n) {
            const double sk = 1e-6 + 1e-6 * fmax(fabs(x[n]), fabs(xa[n]));
            double d5 = 0.0, d3 = 0.0;
            for (k = 0; k < 12; ++k) {
                d5 += (eom_rk_dop853.b[k] - eom_rk_dop853.bhat[k]) * w2[k * 8 + n];
                d3 += (eom_rk_dop853.b[k] - eom_rk_dop853_bhat2[k]) * w2[k * 8 + n];
            }
            e5 += (d5 / sk) * (d5 / sk);
            e3 += (d3 / sk) * (d3 / sk);
        }
        deno = e5 + 0.01 * e3;
        err_b = h * e5 / sqrt(8.0 * deno);
    }
    CHECK(fabs(err_a - err_b) < 1e-9 * err_b, "dop853 kernel error %.17g, tables %.17g", err_a,
          err_b);
    expect = 0.9 * pow(err_a, -(0.125 - 0.2 * EOM_ERK_PI_BETA)) * pow(1e-4, EOM_ERK_PI_BETA);
    expect = expect > 6.0 ? 6.0 : expect < 1.0 / 3.0 ? 1.0 / 3.0 : expect;
    CHECK(err_a <= 1.0 && fabs(fac_a - expect) < 1e-6 * expect,
          "dop853 step ratio %.9g, Hairer's %.9g (err %.3g)", fac_a, expect, err_a);

    /* Verner's pairs: kernel against eom_erk_step on their tables, the RMS error of the embedded
     * estimate recomputed from b and bhat, and the step ratio against the PI formula. */
    {
        const eom_method *pairs[] = {&eom_method_vern8, &eom_method_vern9};
        for (i = 0; i < 2; ++i) {
            const eom_method *m = pairs[i];
            const eom_rk_tableau *tab = m->tableau;
            double e = 0.0, e_abs = 0.0;
            kernel_against_tables(m, &sys, t, h, 1e-6, x, xa, w1, w2, &err_a, &fac_a);
            for (n = 0; n < 8; ++n) {
                const double sk = 1e-6 + 1e-6 * fmax(fabs(x[n]), fabs(xa[n]));
                double d = 0.0, d_abs = 0.0;
                for (k = 0; k < tab->stages; ++k) {
                    d += (tab->b[k] - tab->bhat[k]) * w1[k * 8 + n];
                    d_abs += fabs((tab->b[k] - tab->bhat[k]) * w1[k * 8 + n]);
                }
                e += (d / sk) * (d / sk);
                e_abs += (d_abs / sk) * (d_abs / sk);
            }
            err_b = h * sqrt(e / 8.0);
            /* Recomputed from the kernel's own slopes (w1; the stages themselves were compared
             * with the tables' above): the estimate is a difference of terms up to 1e8 times
             * larger (vern8's b - bhat reach 23), so the two orders of summation may differ by a
             * few roundings of the terms' absolute sum. */
            CHECK(fabs(err_a - err_b) < 1e-9 * err_b + 16.0 * DBL_EPSILON * h * sqrt(e_abs / 8.0),
                  "%s kernel error %.17g, tables %.17g (terms %.3g)", m->name, err_a, err_b,
                  h * sqrt(e_abs / 8.0));
            expect = 0.9 * pow(err_a, -(1.0 / (double)(tab->order_hat + 1) - 0.75 * EOM_ERK_PI_BETA)) *
                     pow(1e-4, EOM_ERK_PI_BETA);
            expect = expect > 6.0 ? 6.0 : expect < 1.0 / 3.0 ? 1.0 / 3.0 : expect;
            CHECK(err_a <= 1.0 && fabs(fac_a - expect) < 1e-6 * expect,
                  "%s step ratio %.9g, PI formula %.9g (err %.3g)", m->name, fac_a, expect, err_a);
        }
    }
}

int main(void)
{
    (void)zero8;
    test_orders();
    test_dop853_order();
    test_verner_pairs();
    test_kernels_match_tables();
    test_implicit_euler_stable();
    test_adaptive_accuracy();
    test_events();
    test_event_reaching_zero();
    test_event_cut_then_dense();
    test_stiff();
    test_atol_vec();
    test_errors();
    return test_exit_status("runtime_adaptive");
}
