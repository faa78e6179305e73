/* test_errors.c - error paths: a model's error code propagates out of every method and the
 * driver with the state left at the last good step; non-finite states (NaN and Inf) become
 * EOM_ERR_NONFINITE; bad arguments are refused with EOM_ERR_BAD_ARGUMENT / EOM_ERR_NO_MEMORY. */
#include "eom_errors.h"
#include "eom_ode.h"
#include "eom_sim.h"
#include "eom_stepper.h"
#include "test_util.h"

#include <math.h>
#include <string.h>

static const char *const one_state[] = {"x"};
static const char *const two_states[] = {"q", "v"};
static const double one_x0[] = {1.0};
static const double two_x0[] = {0.0, 1.0};

/* x' = 1, but the model reports a singular mass matrix from t = 0.5 on. */
static int failing_rhs(double t, const double *x, const double *u, const void *p, double *xdot)
{
    (void)x;
    (void)u;
    (void)p;
    if (t >= 0.5)
        return EOM_ERR_SINGULAR_MASS;
    xdot[0] = 1.0;
    return EOM_OK;
}
static const eom_model failing = {
    .name = "failing", .nx = 1, .x0 = one_x0, .state_names = one_state, .rhs = failing_rhs};

/* Second-order version for symplectic Euler: q'' = 0 until t = 0.5. */
static int failing2_rhs(double t, const double *x, const double *u, const void *p, double *xdot)
{
    (void)u;
    (void)p;
    if (t >= 0.5)
        return EOM_ERR_SINGULAR_MASS;
    xdot[0] = x[1];
    xdot[1] = 0.0;
    return EOM_OK;
}
static const eom_model failing2 = {.name = "failing2",
                                   .nx = 2,
                                   .nq = 1,
                                   .x0 = two_x0,
                                   .state_names = two_states,
                                   .rhs = failing2_rhs};

/* x' = -sqrt(x) returns success while Euler overshoots below zero: the next rhs is NaN. */
static int sqrt_rhs(double t, const double *x, const double *u, const void *p, double *xdot)
{
    (void)t;
    (void)u;
    (void)p;
    xdot[0] = -sqrt(x[0]);
    return EOM_OK;
}
static const eom_model sqrt_model = {
    .name = "sqrt", .nx = 1, .x0 = one_x0, .state_names = one_state, .rhs = sqrt_rhs};

/* x' = 1e200 x overflows to Inf on the second unit step. */
static int huge_rhs(double t, const double *x, const double *u, const void *p, double *xdot)
{
    (void)t;
    (void)u;
    (void)p;
    xdot[0] = 1e200 * x[0];
    return EOM_OK;
}
static const eom_model huge_model = {
    .name = "huge", .nx = 1, .x0 = one_x0, .state_names = one_state, .rhs = huge_rhs};

/* Outputs that fail from t = 0.25 on. */
static int ok_rhs(double t, const double *x, const double *u, const void *p, double *xdot)
{
    (void)t;
    (void)x;
    (void)u;
    (void)p;
    xdot[0] = 1.0;
    return EOM_OK;
}
static int bad_outputs(double t, const double *x, const double *u, const void *p, double *y)
{
    (void)u;
    (void)p;
    y[0] = x[0];
    return t >= 0.25 ? EOM_ERR_NONFINITE : EOM_OK;
}
static const char *const one_output[] = {"y"};
static const eom_model bad_out_model = {.name = "badout",
                                        .nx = 1,
                                        .ny = 1,
                                        .x0 = one_x0,
                                        .state_names = one_state,
                                        .output_names = one_output,
                                        .rhs = ok_rhs,
                                        .outputs = bad_outputs};

static int count_calls(void *ctx, const eom_sim *sim, double t, const double *x, const double *y)
{
    (void)sim;
    (void)t;
    (void)x;
    (void)y;
    ++*(int *)ctx;
    return EOM_OK;
}

static int refuse_third(void *ctx, const eom_sim *sim, double t, const double *x, const double *y)
{
    (void)sim;
    (void)t;
    (void)x;
    (void)y;
    return ++*(int *)ctx == 3 ? EOM_ERR_IO : EOM_OK;
}

static void test_model_error_propagates(void)
{
    int i;
    for (i = 0; i < eom_methods_count; ++i) {
        const eom_method *m = eom_methods[i];
        const eom_model *model = (m->flags & EOM_METHOD_SECOND_ORDER) != 0u ? &failing2 : &failing;
        eom_sim sim;
        eom_sim_span span = {0.0, 1.0, 0.1, 1};
        double before[2];
        int calls = 0, rc;
        CHECK(eom_sim_create(&sim, model, m) == EOM_OK, "%s: %s", m->name, sim.message);
        rc = eom_sim_run(&sim, &span, count_calls, &calls);
        CHECK(rc == EOM_ERR_SINGULAR_MASS, "%s: run returned %d", m->name, rc);
        if ((m->flags & EOM_METHOD_ADAPTIVE) != 0u) {
            /* The adaptive driver stops inside a step: the last accepted state is exact. */
            CHECK(sim.t <= 0.5 && sim.t > 0.0 && fabs(sim.x[0] - (model->nx == 1 ? 1.0 + sim.t
                                                                                 : sim.t)) <= 1e-12,
                  "%s: state %.17g at t = %g", m->name, sim.x[0], sim.t);
            CHECK(strstr(sim.message, "mass matrix") != NULL && strstr(sim.message, m->name),
                  "%s: message '%s'", m->name, sim.message);
            eom_sim_destroy(&sim);
            continue;
        }
        /* The first failing step is the first one with a stage at t_k + c_max h >= 0.5: from
         * 0.4 for RK4 (c = 1), from 0.5 for the others (c_max = 0, 1/2, 2/3; symplectic 0). */
        {
            double cmax = 0.0;
            int j;
            if (m->tableau != NULL)
                for (j = 0; j < m->tableau->stages; ++j)
                    cmax = fmax(cmax, m->tableau->c[j]);
            CHECK(fabs(sim.t - 0.1 * ceil(5.0 - cmax - 1e-9)) <= 1e-12, "%s: stopped at t = %.17g",
                  m->name, sim.t);
        }
        CHECK(calls == (int)lround(sim.t / 0.1) + 1, "%s: %d observations up to t = %g", m->name,
              calls, sim.t);
        CHECK(strstr(sim.message, "mass matrix") != NULL && strstr(sim.message, m->name) != NULL,
              "%s: message '%s'", m->name, sim.message);
        /* The failed step leaves x untouched: one more step from the same state fails the same
         * way and changes nothing. */
        before[0] = sim.x[0];
        before[1] = model->nx > 1 ? sim.x[1] : 0.0;
        rc = eom_stepper_step(&sim.stepper, sim.t, 0.1, sim.x);
        CHECK(rc == EOM_ERR_SINGULAR_MASS && sim.x[0] == before[0] &&
                  (model->nx == 1 || sim.x[1] == before[1]),
              "%s: failed step changed the state", m->name);
        /* The state is the exact solution at the last good time (x' = 1, or q = t). */
        CHECK(fabs(sim.x[0] - (model->nx == 1 ? 1.0 + sim.t : sim.t)) <= 1e-12,
              "%s: state %.17g at t = %g", m->name, sim.x[0], sim.t);
        eom_sim_destroy(&sim);
    }
}

static void test_nonfinite(void)
{
    double work[8], x = 1.0, last;
    eom_system sys = {&sqrt_model, NULL, NULL};
    eom_stepper s;
    int k, rc = EOM_OK;
    CHECK(eom_stepper_init(&s, &eom_method_euler, &sys, work, 8) == EOM_OK, "init");
    for (k = 0; k < 3; ++k)
        rc |= eom_stepper_step(&s, 0.5 * k, 0.5, &x);
    CHECK(rc == EOM_OK && x < 0.0, "three Euler steps: rc %d, x = %g", rc, x);
    last = x;
    rc = eom_stepper_step(&s, 1.5, 0.5, &x);
    CHECK(rc == EOM_ERR_NONFINITE && x == last, "NaN: rc %d, x = %g", rc, x);

    sys.model = &huge_model;
    x = 1.0;
    CHECK(eom_stepper_init(&s, &eom_method_rk4, &sys, work, 8) == EOM_OK, "init");
    rc = eom_stepper_step(&s, 0.0, 1.0, &x);
    CHECK(rc == EOM_ERR_NONFINITE && x == 1.0, "Inf: rc %d, x = %g", rc, x);
}

static void test_generated_model_domain(void)
{
    const eom_model *tank = test_model("tank");
    eom_sim sim;
    eom_sim_span span = {0.0, 1.0, 0.1, 1};
    if (tank == NULL)
        return;
    CHECK(eom_sim_create(&sim, tank, &eom_method_rk4) == EOM_OK, "%s", sim.message);
    CHECK(eom_sim_set_x0(&sim, "h", -1.0) == EOM_OK, "%s", sim.message);
    CHECK(eom_sim_run(&sim, &span, NULL, NULL) == EOM_ERR_NONFINITE && sim.t == 0.0,
          "negative level: %s", sim.message);
    eom_sim_destroy(&sim);
}

static void test_outputs_and_observer_errors(void)
{
    eom_sim sim;
    eom_sim_span span = {0.0, 1.0, 0.1, 1};
    int calls = 0;
    CHECK(eom_sim_create(&sim, &bad_out_model, &eom_method_euler) == EOM_OK, "%s", sim.message);
    CHECK(eom_sim_run(&sim, &span, count_calls, &calls) == EOM_ERR_NONFINITE && calls == 3,
          "failing outputs: %d calls, %s", calls, sim.message);
    CHECK(strstr(sim.message, "outputs") != NULL, "%s", sim.message);
    eom_sim_destroy(&sim);

    calls = 0;
    CHECK(eom_sim_create(&sim, &failing, &eom_method_euler) == EOM_OK, "%s", sim.message);
    span.t_end = 0.4;
    CHECK(eom_sim_run(&sim, &span, refuse_third, &calls) == EOM_ERR_IO && calls == 3 &&
              fabs(sim.t - 0.2) < 1e-15,
          "observer error: %d calls, t = %g", calls, sim.t);
    CHECK(strstr(sim.message, "writing output failed") != NULL, "%s", sim.message);
    eom_sim_destroy(&sim);
}

static void test_bad_arguments(void)
{
    const eom_model *tank = test_model("tank"), *osc = test_model("oscillator");
    double work[64], x[3] = {1, 1, 1}, big[256];
    eom_system sys = {&failing, NULL, NULL};
    eom_stepper s;
    eom_sim sim;
    eom_sim_span span = {0.0, 1.0, 0.1, 1};
    if (tank == NULL || osc == NULL)
        return;

    CHECK(eom_stepper_init(NULL, &eom_method_rk4, &sys, work, 64) == EOM_ERR_BAD_ARGUMENT, "s");
    CHECK(eom_stepper_init(&s, NULL, &sys, work, 64) == EOM_ERR_BAD_ARGUMENT, "method");
    CHECK(eom_stepper_init(&s, &eom_method_rk4, NULL, work, 64) == EOM_ERR_BAD_ARGUMENT, "sys");
    CHECK(eom_stepper_init(&s, &eom_method_rk4, &sys, work,
                           eom_stepper_work_size(&eom_method_rk4, &failing) - 1) ==
              EOM_ERR_NO_MEMORY,
          "short workspace");
    CHECK(eom_stepper_init(&s, &eom_method_rk4, &sys, NULL, 64) == EOM_ERR_NO_MEMORY, "NULL work");
    sys.model = tank; /* np > 0 and nu > 0 without parameters and inputs */
    CHECK(eom_stepper_init(&s, &eom_method_rk4, &sys, work, 64) == EOM_ERR_BAD_ARGUMENT,
          "missing params/inputs");
    sys.model = &failing;
    CHECK(eom_stepper_work_size(&eom_method_symplectic_euler, tank) == 0 &&
              eom_stepper_work_size(&eom_method_symplectic_euler, osc) == 4,
          "symplectic work sizes");
    CHECK(eom_stepper_init(&s, &eom_method_symplectic_euler, &sys, work, 64) ==
              EOM_ERR_BAD_ARGUMENT,
          "symplectic Euler accepted a first-order model");
    CHECK(eom_stepper_init(&s, &eom_method_rk4, &sys, work, 64) == EOM_OK, "init");
    CHECK(eom_stepper_step(&s, 0.0, 0.0, x) == EOM_ERR_BAD_ARGUMENT, "h = 0");
    CHECK(eom_stepper_step(&s, 0.0, (double)NAN, x) == EOM_ERR_BAD_ARGUMENT, "h = NaN");
    CHECK(eom_stepper_step(&s, (double)INFINITY, 0.1, x) == EOM_ERR_BAD_ARGUMENT, "t = Inf");
    CHECK(eom_stepper_step(&s, 0.0, 0.1, NULL) == EOM_ERR_BAD_ARGUMENT, "x = NULL");
    CHECK(eom_stepper_step(NULL, 0.0, 0.1, x) == EOM_ERR_BAD_ARGUMENT, "s = NULL");
    CHECK(eom_method_find("rk4") == &eom_method_rk4 && eom_method_find("rk5") == NULL &&
              eom_method_find(NULL) == NULL,
          "method look-up");

    CHECK(eom_sim_init(&sim, NULL, &eom_method_rk4, big, 256) == EOM_ERR_BAD_ARGUMENT, "model");
    CHECK(eom_sim_init(&sim, tank, &eom_method_rk4, big,
                       eom_sim_work_size(tank, &eom_method_rk4) - 1) == EOM_ERR_NO_MEMORY,
          "short sim workspace");
    CHECK(eom_sim_init(&sim, tank, &eom_method_symplectic_euler, big, 256) ==
                  EOM_ERR_BAD_ARGUMENT &&
              strstr(sim.message, "second-order") != NULL,
          "symplectic on tank: %s", sim.message);
    CHECK(eom_sim_init(&sim, tank, &eom_method_rk4, big, 256) == EOM_OK, "%s", sim.message);

    CHECK(eom_sim_set_param(&sim, "nope", 1.0) == EOM_ERR_BAD_ARGUMENT &&
              strstr(sim.message, "'nope'") != NULL && strstr(sim.message, "rho_c") != NULL,
          "unknown parameter: %s", sim.message);
    CHECK(eom_sim_set_x0(&sim, "w1", 1.0) == EOM_ERR_BAD_ARGUMENT &&
              strstr(sim.message, "no state 'w1'") != NULL,
          "input name as state: %s", sim.message);
    CHECK(eom_sim_set_input(&sim, "h", 1.0) == EOM_ERR_BAD_ARGUMENT &&
              strstr(sim.message, "no input 'h'") != NULL,
          "state name as input: %s", sim.message);
    CHECK(eom_sim_set_param(&sim, "G", (double)NAN) == EOM_ERR_BAD_ARGUMENT, "NaN parameter");
    CHECK(eom_sim_set_param(&sim, NULL, 1.0) == EOM_ERR_BAD_ARGUMENT, "NULL name");
    CHECK(eom_sim_assign(&sim, EOM_SIM_PARAM, "G") == EOM_ERR_BAD_ARGUMENT, "no '='");
    CHECK(eom_sim_assign(&sim, EOM_SIM_PARAM, "=3") == EOM_ERR_BAD_ARGUMENT, "no name");
    CHECK(eom_sim_assign(&sim, EOM_SIM_PARAM, "G=") == EOM_ERR_BAD_ARGUMENT, "no value");
    CHECK(eom_sim_assign(&sim, EOM_SIM_PARAM, "G=3x") == EOM_ERR_BAD_ARGUMENT &&
              strstr(sim.message, "'3x'") != NULL,
          "trailing junk: %s", sim.message);
    CHECK(eom_sim_assign(&sim, EOM_SIM_PARAM, "G=1e999") == EOM_ERR_BAD_ARGUMENT, "overflow");
    CHECK(eom_sim_assign(&sim, EOM_SIM_INPUT, "w1=2.5") == EOM_OK && sim.u[1] == 2.5, "input");

    span.h = 0.0;
    CHECK(eom_sim_run(&sim, &span, NULL, NULL) == EOM_ERR_BAD_ARGUMENT, "h = 0");
    span.h = -0.1;
    CHECK(eom_sim_run(&sim, &span, NULL, NULL) == EOM_ERR_BAD_ARGUMENT, "h < 0");
    span.h = 0.1;
    span.t_end = -1.0;
    CHECK(eom_sim_run(&sim, &span, NULL, NULL) == EOM_ERR_BAD_ARGUMENT, "t_end < t0");
    span.t_end = 1.0;
    span.every = 0;
    CHECK(eom_sim_run(&sim, &span, NULL, NULL) == EOM_ERR_BAD_ARGUMENT, "every = 0");
    span.every = 1;
    span.t0 = (double)NAN;
    CHECK(eom_sim_run(&sim, &span, NULL, NULL) == EOM_ERR_BAD_ARGUMENT, "t0 = NaN");
    span.t0 = 0.0;
    span.h = 1e-300;
    CHECK(eom_sim_run(&sim, &span, NULL, NULL) == EOM_ERR_BAD_ARGUMENT &&
              strstr(sim.message, "too many steps") != NULL,
          "1e300 steps: %s", sim.message);
    CHECK(eom_sim_run(&sim, NULL, NULL, NULL) == EOM_ERR_BAD_ARGUMENT, "NULL span");
}

/* x' = 1 (ok_rhs) and an event function that is NaN everywhere, one that is x - 2. */
static int nan_event(void *ctx, double t, const double *x, double *g)
{
    (void)ctx;
    (void)t;
    (void)x;
    *g = (double)NAN;
    return EOM_OK;
}
static int x_minus_2(void *ctx, double t, const double *x, double *g)
{
    (void)ctx;
    (void)t;
    *g = x[0] - 2.0;
    return EOM_OK;
}
static int nonfinite_rhs(double t, const double *x, const double *u, const void *p, double *xdot)
{
    (void)t;
    (void)x;
    (void)u;
    (void)p;
    xdot[0] = (double)NAN;
    return EOM_ERR_NONFINITE;
}
static const eom_model ones_model = {
    .name = "ones", .nx = 1, .x0 = one_x0, .state_names = one_state, .rhs = ok_rhs};
static const eom_model nonfinite_model = {
    .name = "nonfinite", .nx = 1, .x0 = one_x0, .state_names = one_state, .rhs = nonfinite_rhs};

/* The driver's argument checks (eom_ode.h): a refused call returns its documented code and leaves
 * the integration as it was. */
static void test_ode_arguments(void)
{
    static double work[256];
    const eom_event nan_ev = {nan_event, 0, 0, NULL, NULL}, x2_ev = {x_minus_2, 0, 1, NULL, NULL};
    eom_system sys = {&ones_model, NULL, NULL};
    eom_ode_options opt = {1e-8, 1e-10, 0, 0.5, 0.1, 0, NULL}; /* h_min 0.5 > h_max 0.1 */
    eom_ode o;
    double x[1], bad[1] = {(double)NAN}, inf[1] = {(double)INFINITY};
    const size_t n = eom_ode_work_size(&eom_method_dopri5, &ones_model);
    if (n > 256) {
        CHECK(0, "workspace of %zu doubles", n);
        return;
    }
    CHECK(eom_ode_init(&o, &eom_method_dopri5, &sys, &opt, work, n) == EOM_ERR_BAD_ARGUMENT,
          "h_min 0.5 > h_max 0.1 accepted");
    opt.h_max = (double)INFINITY;
    CHECK(eom_ode_init(&o, &eom_method_dopri5, &sys, &opt, work, n) == EOM_ERR_BAD_ARGUMENT,
          "h_max = Inf accepted");
    opt.h_max = 0.0; /* unlimited: any h_min */
    CHECK(eom_ode_init(&o, &eom_method_dopri5, &sys, &opt, work, n) == EOM_OK, "h_min 0.5, h_max 0");
    opt.h_min = 0.0;
    opt.h_max = 0.1;
    CHECK(eom_ode_init(&o, &eom_method_dopri5, &sys, &opt, work, n) == EOM_OK, "h_min 0, h_max 0.1");

    CHECK(eom_ode_reset(&o, 0.25, one_x0, 5.0) == EOM_OK, "reset");
    CHECK(eom_ode_reset(&o, 0.0, bad, 5.0) == EOM_ERR_BAD_ARGUMENT, "NaN x0 accepted");
    CHECK(eom_ode_reset(&o, 0.0, inf, 5.0) == EOM_ERR_BAD_ARGUMENT, "Inf x0 accepted");
    CHECK(o.t == 0.25 && o.x[0] == 1.0 && o.t_stop == 5.0, "a refused reset changed the state: t = %g, x = %g",
          o.t, o.x[0]);

    /* an event function NaN at the start: EOM_ERR_NONFINITE, nothing installed; the integration
     * then runs without it (x = 1 + (t - 0.25) at t = 1) */
    CHECK(eom_ode_set_events(&o, &nan_ev, 1) == EOM_ERR_NONFINITE && o.nevents == 0 && o.events == NULL,
          "a NaN event function was installed (%d events)", o.nevents);
    CHECK(eom_ode_advance(&o, 1.0, x) == EOM_OK && fabs(x[0] - 1.75) < 1e-12,
          "advance after the refused events: %s, x = %g", o.message, x[0]);
    /* a watched event stays watched when a replacement is refused: it stops at x = 2, t = 1.25 */
    CHECK(eom_ode_set_events(&o, &x2_ev, 1) == EOM_OK, "set_events x - 2");
    CHECK(eom_ode_set_events(&o, &nan_ev, 1) == EOM_ERR_NONFINITE && o.nevents == 1 && o.events == &x2_ev,
          "a refused set_events replaced the events watched");
    CHECK(eom_ode_advance(&o, 3.0, x) == EOM_OK && o.stopped && fabs(o.t - 1.25) < 1e-9,
          "the kept event did not stop at t = 1.25: stopped %d, t = %g, %s", o.stopped, o.t, o.message);

    /* the rhs fails before the first step: the message says so rather than show h = 0 */
    sys.model = &nonfinite_model;
    CHECK(eom_ode_init(&o, &eom_method_dopri5, &sys, NULL, work, n) == EOM_OK &&
              eom_ode_reset(&o, 0.0, one_x0, 1.0) == EOM_OK,
          "init on the non-finite model");
    CHECK(eom_ode_step(&o) == EOM_ERR_NONFINITE && strstr(o.message, "to choose the first step") != NULL &&
              strstr(o.message, "h = 0") == NULL,
          "failure before the first step: %s", o.message);
}

static void test_error_names(void)
{
    int code;
    for (code = EOM_OK; code <= EOM_ERR_SINGULAR_KINEMATICS; ++code)
        CHECK(strncmp(eom_error_name(code), "EOM_", 4) == 0 &&
                  strcmp(eom_error_name(code), "EOM_ERR_UNKNOWN") != 0 &&
                  strcmp(eom_strerror(code), "unknown error code") != 0,
              "code %d has no name", code);
    CHECK(strcmp(eom_error_name(EOM_ERR_NONFINITE), "EOM_ERR_NONFINITE") == 0, "name");
    CHECK(strcmp(eom_error_name(99), "EOM_ERR_UNKNOWN") == 0, "unknown code");
}

int main(void)
{
    test_model_error_propagates();
    test_nonfinite();
    test_generated_model_domain();
    test_outputs_and_observer_errors();
    test_bad_arguments();
    test_ode_arguments();
    test_error_names();
    return test_exit_status("runtime_errors");
}
