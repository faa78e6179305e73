/* eom_sim.h - simulation driver: integrate a model over [t0, t_end] with a fixed step and hand
 * every output sample to an observer.
 *
 * The simulation starts from the model's defaults (x0, nominal inputs u0, default parameters),
 * which can be overridden by name; inputs are held constant. All storage is one caller-provided
 * block of doubles sized by eom_sim_work_size (eom_sim_create allocates it once, for programs that
 * may use malloc); eom_sim_run itself never allocates.
 *
 * Growth check (fixed-step methods): a step past a method's stability limit multiplies the state
 * by a large factor every step, and the run would end with finite nonsense. Whenever the state's
 * max-norm has grown by another factor EOM_SIM_GROWTH_FACTOR (over its reference, the max-norm
 * of x0 or of the first nonzero state when x0 = 0, then over the last probe), eom_sim_run steps
 * from the current state once by h and twice by h/2, on a second stepper of its own (the run
 * itself is unchanged, and its counts do not include these calls). It sets sim->warning (once
 * per run) when
 *   - a probe step fails, or
 *   - the two results differ by more than EOM_SIM_UNRESOLVED of their max-norm (one step's local
 *     error is a sizeable part of the state), or
 *   - their growth rates, the log of the ratio of their max-norms, differ by more than
 *     EOM_SIM_UNRESOLVED times the run's mean log-growth per step: halving the step would change
 *     the growth G seen so far by a factor of about G^EOM_SIM_UNRESOLVED or more (explicit Euler
 *     at h = 0.3 on y'' = -y: bounded in truth, grown 1000 times by t = 48).
 * Growth the step resolves, such as x' = x with rk4 at h = 0.01, passes both comparisons by
 * orders of magnitude. Adaptive methods control their local error and are not checked.
 */
#ifndef EOM_SIM_H
#define EOM_SIM_H

#include <stddef.h>

#include "eom_model.h"
#include "eom_ode.h"
#include "eom_stepper.h"

typedef struct eom_sim eom_sim;

/* A stop event (eom_sim_add_stop): the run ends where a state or an output crosses a value. */
typedef struct eom_sim_stop {
    eom_sim *sim;
    int index;     /* into the states, or into the outputs when is_output */
    int is_output;
    eom_real value;
} eom_sim_stop;

enum { EOM_SIM_MAX_STOPS = EOM_ODE_MAX_EVENTS };

/* Called at t0, after every `every`-th step and after the last step. y holds the model's ny
 * outputs at (t, x) (NULL when ny == 0). A nonzero return stops the run with that code. */
typedef int (*eom_observer_fn)(void *ctx, const eom_sim *sim, eom_real t, const eom_real *x,
                               const eom_real *y);

struct eom_sim {
    const eom_model *model;
    const eom_method *method;
    eom_real *params;      /* the parameter block (model->params_size bytes, eom_real aligned) */
    eom_real *x0;          /* initial state, nx */
    eom_real *u;           /* inputs, nu (NULL when nu == 0) */
    eom_real *x;           /* current state, nx: after a run, the state at time t */
    eom_real *y;           /* outputs, ny (NULL when ny == 0) */
    eom_real t;            /* time of x */
    eom_stepper stepper; /* its stats count the last run's steps, calls and factorizations */
    /* Adaptive methods (EOM_METHOD_ADAPTIVE) run through the adaptive driver: tolerances and
     * limits in ode_opt (eom_sim_init sets rtol 1e-6, atol 1e-9), and the samples at the span's
     * grid come from dense output, so span.h is then the output spacing, not the step. */
    eom_ode_options ode_opt;
    eom_real *atol;        /* nx per-state absolute tolerances; ode_opt.atol_vec points here once
                            eom_sim_set_atol has been called */
    eom_ode ode;
    eom_real *step_work;
    size_t step_work_len;
    /* The growth check of fixed-step runs (NULL for adaptive methods): its stepper, workspace and
     * the two probe states, nx each. */
    eom_stepper probe;
    eom_real *probe_full, *probe_half;
    eom_real *owned;       /* the block eom_sim_create allocated, else NULL */
    /* Stop events (adaptive methods): nstops of them, watched by the adaptive driver on every
     * run; stop_index is the one that ended the last run (-1: it reached t_end), at stop_t. */
    eom_sim_stop stops[EOM_SIM_MAX_STOPS];
    eom_event stop_events[EOM_SIM_MAX_STOPS];
    int nstops;
    int stop_index;
    eom_real stop_t;
    char message[256];   /* why the last call failed, one line; "" after success */
    char warning[320];   /* the growth check's finding on the last run, one line; "" if none */
};

/* The growth check's thresholds (see the top of this file). */
#define EOM_SIM_GROWTH_FACTOR EOM_LIT(1e3)
#define EOM_SIM_UNRESOLVED EOM_LIT(0.1)

typedef struct eom_sim_span {
    eom_real t0, t_end; /* t_end >= t0 */
    eom_real h;         /* step, > 0; a last partial step lands exactly on t_end */
    long every;       /* observe after every `every` steps (>= 1); t_end is always observed */
} eom_sim_span;

/* What eom_sim_assign sets. */
typedef enum eom_sim_target {
    EOM_SIM_PARAM,
    EOM_SIM_X0,
    EOM_SIM_INPUT,
    EOM_SIM_ATOL, /* a state's absolute tolerance, eom_sim_set_atol */
    EOM_SIM_STOP_BELOW, /* a stop event, eom_sim_add_stop with direction -1 */
    EOM_SIM_STOP_ABOVE  /* a stop event, eom_sim_add_stop with direction +1 */
} eom_sim_target;

/* Doubles needed by eom_sim_init for this model and method; 0 when the method cannot integrate
 * the model or an argument is NULL. */
size_t eom_sim_work_size(const eom_model *model, const eom_method *method);

/* Set up sim in the caller's block and load the model's defaults. Codes: EOM_ERR_BAD_ARGUMENT
 * (NULL, or a method that cannot integrate this model: see sim->message), EOM_ERR_NO_MEMORY
 * (work_len < eom_sim_work_size). */
int eom_sim_init(eom_sim *sim, const eom_model *model, const eom_method *method, eom_real *work,
                 size_t work_len);

/* eom_sim_init with a block from one malloc; release with eom_sim_destroy. Returns
 * EOM_ERR_NO_MEMORY when malloc fails. */
int eom_sim_create(eom_sim *sim, const eom_model *model, const eom_method *method);
void eom_sim_destroy(eom_sim *sim);

/* Overrides by name. Unknown name or non-finite value: EOM_ERR_BAD_ARGUMENT with a message that
 * lists the known names. */
int eom_sim_set_param(eom_sim *sim, const char *name, eom_real value);
int eom_sim_set_x0(eom_sim *sim, const char *name, eom_real value);
int eom_sim_set_input(eom_sim *sim, const char *name, eom_real value);
/* The absolute tolerance of one state (adaptive methods; value > 0). The first call fills every
 * state's entry with ode_opt.atol as it is then, and points ode_opt.atol_vec at sim->atol. */
int eom_sim_set_atol(eom_sim *sim, const char *name, eom_real value);

/* Ends every later run where the state or output `name` (states are looked up first) crosses
 * value: falling through it (direction -1: the value is reached from above) or rising (+1). The
 * adaptive driver locates the crossing on its dense output (eom_ode_set_events, a terminal event),
 * the run's last sample is at that time, and sim->stop_index, sim->stop_t say which stop ended it
 * and when. A run that starts on the far side stops only after crossing back and then through the
 * value in the given direction. EOM_ERR_BAD_ARGUMENT for a fixed-step method (its runs do not go
 * through the driver), an unknown name, a non-finite value, or more than EOM_SIM_MAX_STOPS. */
int eom_sim_add_stop(eom_sim *sim, const char *name, int direction, eom_real value);

/* The name of stop i, for messages. */
const char *eom_sim_stop_name(const eom_sim *sim, int i);

/* Reads a parameter by name into *value (EOM_ERR_BAD_ARGUMENT for an unknown name). */
int eom_sim_get_param(const eom_sim *sim, const char *name, eom_real *value);

/* Parses "name=value" (value as eom_sim_parse_number reads it) and sets it (for the stop targets:
 * adds the stop). */
int eom_sim_assign(eom_sim *sim, eom_sim_target target, const char *assignment);

/* Reads a whole decimal number: [+-] digits [. digits] [(e|E) [+-] digits], with at least one
 * digit before or after the point, nothing before or after it (no spaces). Hexadecimal, inf,
 * nan, and values outside the normal double range (overflow, or underflow to a subnormal or 0
 * from nonzero digits) are refused. EOM_OK, or EOM_ERR_BAD_ARGUMENT with *value untouched. */
int eom_sim_parse_number(const char *text, eom_real *value);

/* Integrate from (span->t0, x0). Returns EOM_OK, EOM_ERR_BAD_ARGUMENT for a bad span, the
 * stepper's or the outputs function's code (sim->x, sim->t then hold the last good state),
 * EOM_ERR_NONFINITE for a sample whose state or outputs are not finite (the observer never sees
 * one), or the observer's code. A stop event ends the run with EOM_OK after its sample at the
 * event time. sim->message says what failed and when; sim->warning holds the
 * growth check's finding, also after a failure. The stepper's stats start from zero. */
int eom_sim_run(eom_sim *sim, const eom_sim_span *span, eom_observer_fn observer, void *ctx);

#endif
