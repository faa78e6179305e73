/* test_order.c - the integrators do what their tableaus say.
 *   - tableau data: consistent, explicit; a broken table is rejected;
 *   - one step on x' = lambda x equals the method's stability polynomial R(h lambda), and one
 *     symplectic Euler step on the oscillator equals the exam's two update lines;
 *   - empirical order on the generated oscillator against its analytic solution: the slope of
 *     log(error) against log(h) is within 0.2 of 1, 2, 3, 4 (explicit) and 1 (symplectic);
 *   - the same on a time-dependent equation (x' = cos(t) x), which the autonomous oscillator
 *     cannot show: it checks the nodes c;
 *   - an embedded pair's error estimate equals the difference of its two solutions. */
#include "eom_erk.h"
#include "eom_sim.h"
#include "eom_stepper.h"
#include "eom_symplectic.h"
#include "eom_tableau.h"
#include "test_util.h"

#include <math.h>
#include <stddef.h>

/* ---- small hand-made models ------------------------------------------------------------------ */

static const char *const one_state[] = {"x"};
static const double one_x0[] = {1.0};

/* x' = lambda x with lambda stored in the parameter block. */
static int linear_rhs(double t, const double *x, const double *u, const void *p, double *xdot)
{
    (void)t;
    (void)u;
    xdot[0] = *(const double *)p * x[0];
    return 0;
}
static const size_t linear_offsets[] = {0};
static const char *const linear_params[] = {"lambda"};
static const eom_model linear_model = {.name = "linear",
                                       .description = "x' = lambda x",
                                       .nx = 1,
                                       .np = 1,
                                       .params_size = sizeof(double),
                                       .param_offsets = linear_offsets,
                                       .x0 = one_x0,
                                       .state_names = one_state,
                                       .param_names = linear_params,
                                       .rhs = linear_rhs};

/* x' = cos(t) x, x(0) = 1: x(t) = exp(sin t). */
static int tv_rhs(double t, const double *x, const double *u, const void *p, double *xdot)
{
    (void)u;
    (void)p;
    xdot[0] = cos(t) * x[0];
    return 0;
}
static const eom_model tv_model = {.name = "tv",
                                   .description = "x' = cos(t) x",
                                   .nx = 1,
                                   .x0 = one_x0,
                                   .state_names = one_state,
                                   .rhs = tv_rhs};

/* ---- tableaus ------------------------------------------------------------------------------- */

static const eom_rk_tableau *const tableaus[] = {&eom_rk_euler, &eom_rk_midpoint, &eom_rk_heun3,
                                                 &eom_rk_rk4};

static void test_tableau_data(void)
{
    static const double bad_c[3] = {0.0, 0.5, 2.0 / 3.0}; /* c2 should be 1/3 */
    eom_rk_tableau bad = eom_rk_heun3;
    int i;
    for (i = 0; i < 4; ++i) {
        CHECK(eom_rk_tableau_check(tableaus[i], 1e-15) == EOM_OK, "%s inconsistent",
              tableaus[i]->name);
        CHECK(eom_rk_tableau_is_explicit(tableaus[i]), "%s not explicit", tableaus[i]->name);
        CHECK(tableaus[i]->order == i + 1, "%s order %d", tableaus[i]->name, tableaus[i]->order);
    }
    bad.c = bad_c;
    CHECK(eom_rk_tableau_check(&bad, 1e-15) == EOM_ERR_BAD_ARGUMENT, "bad c accepted");
}

/* R(z) of each method: Euler 1 + z, modified Euler 1 + z + z^2/2, and the Taylor polynomials of
 * degree 3 (the exam's R(s) for Heun's method) and 4. */
static double stability_polynomial(int order, double z)
{
    double r = 1.0, term = 1.0;
    int k;
    for (k = 1; k <= order; ++k) {
        term *= z / k;
        r += term;
    }
    return r;
}

static void test_one_step_equals_stability_function(void)
{
    static const double zs[] = {-2.5, -1.0, -0.3, 0.2, 1.0};
    double work[16];
    int i, k;
    for (i = 0; i < 4; ++i)
        for (k = 0; k < 5; ++k) {
            double lambda = zs[k] / 0.1, x = 1.5;
            eom_system sys = {&linear_model, &lambda, NULL};
            int rc = eom_erk_step(tableaus[i], &sys, 0.0, 0.1, &x, NULL, work, NULL);
            double expect = 1.5 * stability_polynomial(i + 1, zs[k]);
            CHECK(rc == EOM_OK && fabs(x - expect) <= 1e-14 * fabs(expect),
                  "%s at z = %g: %.17g, R(z) x0 = %.17g", tableaus[i]->name, zs[k], x, expect);
        }
}

static void test_one_symplectic_step(void)
{
    const eom_model *osc = test_model("oscillator");
    double w0 = 1.7, h = 0.3, x[2] = {0.8, -0.4}, work[4];
    double v1 = -0.4 + h * (-w0 * w0 * 0.8); /* y2 <- y2 + h f(y1, y2, t) */
    double q1 = 0.8 + h * v1;                /* y1 <- y1 + h y2(new) */
    eom_system sys;
    if (osc == NULL)
        return;
    sys.model = osc;
    sys.params = &w0; /* the oscillator's params struct is the single double w0 */
    sys.u = NULL;
    CHECK(osc->np == 1 && osc->params_size == sizeof(double), "oscillator parameter layout");
    CHECK(eom_symplectic_euler_step(&sys, 0.0, h, x, work, NULL) == EOM_OK, "step failed");
    CHECK(fabs(x[0] - q1) <= 1e-15 && fabs(x[1] - v1) <= 1e-15,
          "got (%.17g, %.17g), exam formula (%.17g, %.17g)", x[0], x[1], q1, v1);
}

/* A Heun-Euler pair (b of Heun's second-order method, bhat of Euler): the estimate must be the
 * difference of the two methods' results, each computed on its own. An implicit table (implicit
 * Euler) must be refused by the explicit engine rather than silently run as something else. */
static void test_embedded_estimate_and_implicit_refusal(void)
{
    static const double he_a[4] = {0.0, 0.0, 1.0, 0.0}, he_b[2] = {0.5, 0.5}, he_c[2] = {0.0, 1.0},
                        he_bhat[2] = {1.0, 0.0};
    static const double ie_a[1] = {1.0}, ie_b[1] = {1.0}, ie_c[1] = {1.0};
    const eom_rk_tableau heun_euler = {"heun-euler", 2, 2, he_a, he_b, he_c, he_bhat, 1};
    const eom_rk_tableau implicit_euler = {"implicit-euler", 1, 1, ie_a, ie_b, ie_c, NULL, 0};
    const eom_rk_tableau heun2 = {"heun2", 2, 2, he_a, he_b, he_c, NULL, 0};
    eom_system sys = {&tv_model, NULL, NULL};
    double work[8], xh = 1.2, xe = 1.2, xh2 = 1.2, err = 0.0, untouched = 42.0, x = 1.0;
    CHECK(eom_rk_tableau_check(&heun_euler, 1e-15) == EOM_OK, "pair inconsistent");
    CHECK(eom_erk_step(&heun_euler, &sys, 0.3, 0.2, &xh, &err, work, NULL) == EOM_OK, "pair");
    CHECK(eom_erk_step(&eom_rk_euler, &sys, 0.3, 0.2, &xe, NULL, work, NULL) == EOM_OK, "euler");
    CHECK(eom_erk_step(&heun2, &sys, 0.3, 0.2, &xh2, &untouched, work, NULL) == EOM_OK, "heun");
    CHECK(xh == xh2, "error estimate changed the solution");
    CHECK(fabs(err - (xh - xe)) <= 1e-15, "estimate %.17g, difference %.17g", err, xh - xe);
    CHECK(untouched == 42.0, "a table without bhat wrote the error vector");
    CHECK(eom_rk_tableau_is_explicit(&implicit_euler) == 0, "implicit Euler called explicit");
    CHECK(eom_erk_step(&implicit_euler, &sys, 0.0, 0.1, &x, NULL, work, NULL) ==
                  EOM_ERR_BAD_ARGUMENT &&
              x == 1.0,
          "explicit engine ran an implicit table");
}

/* ---- empirical orders ------------------------------------------------------------------------ */

enum { NH = 5 };

/* Error of the generated oscillator (w0 = 1.3, y(0) = 1, v(0) = 0) at t = 2 against
 * y = cos(w0 t), v = -w0 sin(w0 t), through the simulation driver. */
static double oscillator_error(const eom_method *method, double h)
{
    const eom_model *osc = test_model("oscillator");
    const double w0 = 1.3, t_end = 2.0;
    eom_sim_span span;
    eom_sim sim;
    double e;
    if (osc == NULL || eom_sim_create(&sim, osc, method) != EOM_OK)
        return (double)NAN;
    span.t0 = 0.0;
    span.t_end = t_end;
    span.h = h;
    span.every = 1000000;
    if (eom_sim_set_param(&sim, "w0", w0) != EOM_OK || eom_sim_run(&sim, &span, NULL, NULL) != 0 ||
        sim.t != t_end) {
        eom_sim_destroy(&sim);
        return (double)NAN;
    }
    e = fmax(fabs(sim.x[0] - cos(w0 * t_end)), fabs(sim.x[1] + w0 * sin(w0 * t_end)));
    eom_sim_destroy(&sim);
    return e;
}

static double tv_error(const eom_method *method, double h)
{
    double work[16], x = 1.0;
    eom_stepper s;
    eom_system sys = {&tv_model, NULL, NULL};
    long k, n = lround(2.0 / h);
    if (eom_stepper_init(&s, method, &sys, work, 16) != EOM_OK)
        return (double)NAN;
    for (k = 0; k < n; ++k)
        if (eom_stepper_step(&s, (double)k * h, h, &x) != EOM_OK)
            return (double)NAN;
    return fabs(x - exp(sin(2.0)));
}

static void check_order(const char *what, const eom_method *method,
                        double (*error)(const eom_method *, double), double h0)
{
    double h[NH], err[NH], slope;
    int i;
    for (i = 0; i < NH; ++i) {
        h[i] = h0 / (double)(1 << i);
        err[i] = error(method, h[i]);
        CHECK(isfinite(err[i]) && err[i] > 0.0, "%s %s: error %g at h = %g", what, method->name,
              err[i], h[i]);
    }
    slope = test_loglog_slope(NH, h, err);
    printf("%-10s %-17s order %d: slope %.3f (errors %.3g .. %.3g)\n", what, method->name,
           method->order, slope, err[0], err[NH - 1]);
    CHECK(fabs(slope - method->order) <= 0.2, "%s %s: slope %.3f, order %d", what, method->name,
          slope, method->order);
}

int main(void)
{
    static const eom_method *const erk[] = {&eom_method_euler, &eom_method_midpoint,
                                            &eom_method_heun3, &eom_method_rk4};
    int i;
    test_tableau_data();
    test_one_step_equals_stability_function();
    test_one_symplectic_step();
    test_embedded_estimate_and_implicit_refusal();
    /* Steps 0.1 .. 0.00625: small enough for the asymptotic regime, large enough that RK4's
     * error (about 1e-10 at the smallest) stays far above rounding. */
    for (i = 0; i < 4; ++i)
        check_order("oscillator", erk[i], oscillator_error, 0.1);
    check_order("oscillator", &eom_method_symplectic_euler, oscillator_error, 0.1);
    /* Half those steps: at h = 0.1 Heun's method is still visibly pre-asymptotic here (slope
     * 2.83, rising to 2.93 over this range). A stage evaluated at the wrong time (wrong c)
     * would drop the slope to 1. */
    for (i = 0; i < 4; ++i)
        check_order("cos(t) x", erk[i], tv_error, 0.05);
    return test_exit_status("runtime_order");
}
