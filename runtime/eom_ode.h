/* eom_ode.h - the adaptive driver ("evolve" layer): step-size control, dense output, events.
 *
 * Binds any method to a system like eom_stepper, but owns time and the step size:
 *   - adaptive methods (EOM_METHOD_ADAPTIVE: dopri5, dop853, vern8, vern9, esdirk4, sdirk4,
 *     radau5) take steps whose local error estimate is within rtol and atol (or atol_vec: one
 *     per state), scaled RMS norm <= 1, each method with its own controller (PI for the
 *     explicit pairs, predictive Gustafsson for the implicit ones);
 *   - every other method takes fixed steps of options.h0 (the last one shortened to land on the
 *     stop time); dense output is then cubic Hermite (one extra rhs call per step for explicit
 *     methods) unless the method has its own;
 *   - eom_ode_advance(t_out) steps past t_out and interpolates, so output times cost no steps;
 *   - events: sign changes of user functions g(t, x), located on the dense output to within a few
 *     ulps of t, with an optional action that may change the state (then the integrator
 *     restarts) and stop or continue.
 * Everything lives in one caller-provided block (eom_ode_work_size doubles); nothing allocates.
 * Failures: EOM_ERR_STEP_UNDERFLOW (h below h_min), EOM_ERR_MAX_STEPS (budget exhausted),
 * EOM_ERR_NEWTON (stage equations failed to converge 20 times in a row), EOM_ERR_NONFINITE
 * (non-finite candidates 20 times in a row, or a non-finite event function), or the model's own
 * code, passed through. o->message then says what happened and when.
 */
#ifndef EOM_ODE_H
#define EOM_ODE_H

#include <stddef.h>

#include "eom_stepper.h"

enum { EOM_ODE_MAX_EVENTS = 8 };

typedef struct eom_ode_options {
    eom_real rtol, atol;       /* adaptive methods; defaults 1e-6, 1e-9 */
    eom_real h0;               /* adaptive: first step (0: automatic); fixed-step methods: the step */
    eom_real h_min;            /* smallest step allowed (0: 16 eps |t|) */
    eom_real h_max;            /* largest step (0: unlimited) */
    unsigned long max_steps; /* accepted + rejected attempts since the last reset (0: 100000) */
    const eom_real *atol_vec; /* nx per-state absolute tolerances, or NULL: atol for every state */
} eom_ode_options;

/* Event function: *g = g(t, x); a sign change of g inside a step is an event. Return 0 or a code. */
typedef int (*eom_event_fn)(void *ctx, eom_real t, const eom_real *x, eom_real *g);
/* Called at the located event time with the state there; may change x (the integrator then
 * restarts from it). Return 1 to stop the integration, 0 to continue; any other value is an
 * error code, passed through. */
typedef int (*eom_event_action_fn)(void *ctx, eom_real t, eom_real *x);

typedef struct eom_event {
    eom_event_fn g;
    int direction;              /* +1: rising crossings only, -1: falling only, 0: both */
    int terminal;               /* 1: stop at the event (after the action, if any) */
    eom_event_action_fn action; /* NULL: none */
    void *ctx;
} eom_event;

typedef struct eom_ode {
    eom_stepper st; /* method, system, method workspace and the counts (st.stats) */
    eom_ode_options opt;
    eom_real t;       /* time of x */
    eom_real h;       /* next step size to try */
    eom_real t_old;   /* the last accepted step is [t_old, t_old + h_last] */
    eom_real h_last;
    eom_real t_stop;  /* no step goes past it */
    eom_real *x, *x_old, *xnew, *f_old, *f_new, *tmp; /* nx each */
    int dense_valid;
    int dense_prepared; /* the method's extra dense-output stages of that step are computed */
    int started;
    int need_f;     /* fixed-step Hermite: f at (t, x) not yet evaluated */
    int consecutive_failures;
    unsigned long attempts;
    const eom_event *events;
    int nevents;
    eom_real g_old[EOM_ODE_MAX_EVENTS];
    int event_pending;   /* an event was located and the state set to it; action not yet run */
    int event_index;     /* the last located event (-1: none yet) */
    eom_real event_t;      /* its time */
    unsigned long event_count;
    int stopped;         /* a terminal event stopped the integration */
    char message[256];
} eom_ode;

/* Doubles needed for method on model; 0 when the method cannot integrate it. */
size_t eom_ode_work_size(const eom_method *method, const eom_model *model);

/* Bind; opt may be NULL (defaults). Codes as eom_stepper_init, plus EOM_ERR_BAD_ARGUMENT for
 * bad tolerances (rtol, atol and every entry of atol_vec must be > 0 and finite for adaptive
 * methods; atol_vec must outlive o), a fixed-step method without options.h0 > 0, or step bounds
 * that are negative, not finite, or h_min > h_max (h_max > 0). The
 * tolerances enter every adaptive method's error norm and the implicit methods' Newton test. */
int eom_ode_init(eom_ode *o, const eom_method *method, const eom_system *sys,
                 const eom_ode_options *opt, eom_real *work, size_t work_len);

/* Start (again) at (t0, x0); no step goes past t_stop (>= t0). EOM_ERR_BAD_ARGUMENT, o
 * unchanged, for t0 or t_stop not finite, t_stop < t0, or an entry of x0 not finite. */
int eom_ode_reset(eom_ode *o, eom_real t0, const eom_real *x0, eom_real t_stop);

/* Watch n (<= EOM_ODE_MAX_EVENTS) events; the array must outlive the integration. Call after
 * eom_ode_reset (which clears them) and before the first step. Each g is evaluated at (t, x)
 * first: its own code if one fails, EOM_ERR_NONFINITE if one is not finite there (o.message
 * says so); on any error the events watched before stay as they were. */
int eom_ode_set_events(eom_ode *o, const eom_event *events, int n);

/* One accepted step (shortened at t_stop, or at an event, which is then pending). */
int eom_ode_step(eom_ode *o);

/* Methods whose dense output needs extra stages (dop853, vern8, vern9) compute them here, once per
 * step;
 * eom_ode_advance and event location call it themselves. Call it before eom_ode_dense when
 * interpolating by hand. EOM_OK (also for every other method) or the rhs's code. */
int eom_ode_prepare_dense(eom_ode *o);

/* x(t) for t within the last accepted step [t_old, t]. EOM_ERR_BAD_ARGUMENT outside it, for
 * dop853, vern8 and vern9 before eom_ode_prepare_dense, and after a failed eom_ode_step (its attempts
 * overwrote what the interpolant reads; x at t itself stays available). */
int eom_ode_dense(const eom_ode *o, eom_real t, eom_real *out);

/* Integrate until t_out (<= t_stop, not before the current step's start) and write x(t_out) to
 * x_out. Pending events are handled first. If a terminal event stops the integration before
 * t_out, returns EOM_OK with o->stopped = 1, o->t the event time and x_out the state there. */
int eom_ode_advance(eom_ode *o, eom_real t_out, eom_real *x_out);

#endif
