/* eom_stepper.h - one interface for every integration method.
 *
 * Three layers, in the manner of GSL's odeiv2 (system / step / evolve):
 *   eom_system   a model bound to a parameter block and its inputs: what is integrated;
 *   eom_method   const data naming a method: its order, what it needs from the model, the size of
 *                its workspace and its step function. Fixed-step explicit Runge-Kutta methods are
 *                all one engine (eom_erk.h) fed different tableaus (eom_tableau.h);
 *   eom_stepper  a method bound to a system and a caller-provided workspace, plus call counts.
 * The drivers (eom_sim.h, eom_ode.h) own time, output sampling, step-size control and events.
 *
 * Each method is one file holding its descriptor and, as static functions, its code (as GSL's
 * odeiv2 keeps one file per stepping method): eom_erk.c (euler, midpoint, heun3, rk4),
 * eom_symplectic.c, eom_dopri5.c, eom_dop853.c, eom_verner.c (vern8, vern9), eom_dirk.c
 * (implicit-euler, trapezoid, sdirk4, esdirk4), eom_radau5.c; what families share is in internal
 * headers (eom_erk_pair.h, eom_newton.h). A method's arrays live in the caller's workspace, whose
 * size the method reports; what it carries between steps lives in the stepper's opaque `state`,
 * whose layout only its own file knows. Nothing allocates after eom_stepper_init.
 */
#ifndef EOM_STEPPER_H
#define EOM_STEPPER_H

#include <stddef.h>

#include "eom_config.h"
#include "eom_model.h"
#include "eom_tableau.h"

typedef struct eom_system {
    const eom_model *model;
    const void *params; /* the model's parameter block (params_size bytes) */
    const eom_real *u;    /* nu inputs, held constant; may be NULL when nu == 0 */
} eom_system;

typedef struct eom_step_stats {
    unsigned long steps;     /* accepted steps */
    unsigned long rhs_calls; /* evaluations of the model's rhs (finite differences included) */
    unsigned long jac_calls; /* evaluations of jac_x, or finite-difference Jacobians */
    unsigned long rejected;  /* rejected step attempts (adaptive driver) */
    unsigned long lu_count;  /* LU factorizations of a Newton matrix (real + complex count 1) */
    unsigned long newton_iters;    /* simplified Newton iterations */
    unsigned long newton_failures; /* Newton iterations that diverged or were too slow */
} eom_step_stats;

/* Method flags: what a method needs or offers. Dense output is offered by a method whose dense
 * function is not NULL. */
enum {
    EOM_METHOD_SECOND_ORDER = 1u << 0, /* needs a second-order model: nq > 0, x = [q; qdot] */
    EOM_METHOD_IMPLICIT = 1u << 4,     /* solves stage equations by simplified Newton on jac_x
                                          (a finite-difference Jacobian when jac_x is NULL) */
    EOM_METHOD_ADAPTIVE = 1u << 5      /* has an error estimate and an adaptive step (eom_ode.h) */
};

/* What a method keeps between steps, in a block whose layout only the method's own file knows
 * (as GSL's step->state): its Jacobian and LU bookkeeping, its step-size controller's memory,
 * which slopes of the workspace are still valid. Aligned for any member a method's state struct
 * has; each method's file checks at compile time that its struct fits. */
enum { EOM_METHOD_STATE_REALS = 32 };
typedef union eom_method_state {
    eom_real r[EOM_METHOD_STATE_REALS];
    long align_long;
    void *align_ptr;
} eom_method_state;

/* What the driver tells a method to forget (eom_method.forget). */
typedef enum eom_forget {
    EOM_FORGET_ALL,     /* everything carried between steps: a fresh start (eom_stepper_reset) */
    EOM_FORGET_ATTEMPT, /* an attempt failed (Newton, non-finite state): the workspace holds its
                           data, not the last accepted step's */
    EOM_FORGET_STEP     /* the last accepted step was cut short (an event): the next step does
                           not start where it ended */
} eom_forget;

typedef struct eom_method eom_method;

/* Workspace a method needs for a model, in eom_reals. */
typedef size_t (*eom_work_size_fn)(const eom_method *method, const eom_model *model);

/* Advance x (nx entries) from t to t + h. On success x holds the new state and, when err is not
 * NULL and the method is an explicit pair (its tableau has embedded weights bhat: dopri5, dop853,
 * vern8, vern9), err holds h sum_i (b_i - bhat_i) k_i, the difference of the pair's two solutions
 * (nx entries); every other method leaves err alone. On failure x is left unchanged and the code
 * says why: the model's own code, or EOM_ERR_NONFINITE when the new state is not finite. work has
 * at least work_size(method, model) eom_reals. */
typedef struct eom_stepper eom_stepper;
typedef int (*eom_step_fn)(eom_stepper *s, eom_real t, eom_real h, eom_real *x, eom_real *err);

/* One attempt of an adaptive step of size h from (t, x) (eom_ode.h drives it): the candidate
 * state goes to xnew and *err_norm receives the scaled RMS norm of the local error estimate
 * (accept when <= 1; tolerances s->rtol, s->atol). EOM_ERR_NEWTON means the stage equations did
 * not converge; *h_factor then suggests the factor for the retry. Other codes are the model's. */
typedef int (*eom_attempt_fn)(eom_stepper *s, eom_real t, eom_real h, const eom_real *x, eom_real *xnew,
                              eom_real *err_norm, eom_real *h_factor);
/* Called when the driver accepts the attempt (t, h, x -> xnew): prepares dense output and the
 * state the next attempt starts from. */
typedef void (*eom_accept_fn)(eom_stepper *s, eom_real t, eom_real h, const eom_real *x,
                              const eom_real *xnew);
/* Dense output over the last accepted step [t_old, t_old + h]: out = x(t_old + theta h),
 * theta in [0, 1]. x_old and x_new are that step's end points. */
typedef void (*eom_dense_fn)(const eom_stepper *s, eom_real theta, eom_real h, const eom_real *x_old,
                             const eom_real *x_new, eom_real *out);
/* Methods whose dense output needs extra rhs evaluations (dop853: three stages, vern8: eight,
 * vern9: ten) compute them here, once per accepted step and only when dense output is used
 * (eom_ode calls it before the first eom_dense_fn call of a step). The Verner pairs' first extra
 * stage is f at the step's end point, which their next step then reuses (f0_state). Returns
 * EOM_OK or the rhs's code. */
typedef int (*eom_dense_prepare_fn)(eom_stepper *s, eom_real t, eom_real h, const eom_real *x_old,
                                    const eom_real *x_new);

struct eom_method {
    const char *name;        /* command-line name: "rk4" */
    const char *description; /* one line for --help */
    int order;
    unsigned flags;
    const eom_rk_tableau *tableau; /* Runge-Kutta methods; NULL for others */
    eom_work_size_fn work_size;
    eom_step_fn step;      /* one step of given size (every method) */
    eom_attempt_fn attempt; /* adaptive methods (EOM_METHOD_ADAPTIVE), else NULL */
    eom_accept_fn accept;   /* adaptive methods */
    eom_dense_fn dense;     /* dense output; NULL for the fixed-step explicit and symplectic methods */
    eom_dense_prepare_fn dense_prepare; /* NULL unless dense output needs extra stages */
    void (*forget)(eom_stepper *s, eom_forget what); /* NULL for methods that keep no state */
};

/* The methods and a registry of them (for look-up by name). */
extern const eom_method eom_method_euler;
extern const eom_method eom_method_midpoint;
extern const eom_method eom_method_heun3;
extern const eom_method eom_method_rk4;
extern const eom_method eom_method_symplectic_euler;
extern const eom_method eom_method_dopri5;         /* adaptive, dense output */
extern const eom_method eom_method_dop853;         /* adaptive, 7th-order dense output */
extern const eom_method eom_method_vern8;          /* adaptive, 8th-order dense output */
extern const eom_method eom_method_vern9;          /* adaptive, 9th-order dense output */
extern const eom_method eom_method_implicit_euler; /* fixed step */
extern const eom_method eom_method_trapezoid;      /* fixed step */
extern const eom_method eom_method_esdirk4;        /* fixed or adaptive; stage order 2 */
extern const eom_method eom_method_sdirk4;         /* fixed or adaptive; order 2 when stiff */
extern const eom_method eom_method_radau5;         /* fixed or adaptive, dense output */
extern const eom_method *const eom_methods[];
extern const int eom_methods_count;

/* The method called name, or NULL. */
const eom_method *eom_method_find(const char *name);

struct eom_stepper {
    const eom_method *method;
    eom_system sys;
    eom_real *work;
    size_t work_len; /* eom_reals */
    eom_step_stats stats;
    /* Tolerances: the adaptive error norm, and the Newton stopping test of implicit methods
     * (fixed-step use too). eom_stepper_init sets rtol = atol = EOM_TOL_DEFAULT
     * (eom_math.h: 1e-10 in double, 1e-5 in float) and atol_vec = NULL. */
    eom_real rtol, atol;
    const eom_real *atol_vec; /* nx per-state absolute tolerances, or NULL: atol for every state */
    eom_method_state state;   /* the method's own (eom_method_state) */
};

/* The absolute tolerance of state i: atol_vec[i], or atol when there is no vector. */
static inline eom_real eom_stepper_atol(const eom_stepper *s, int i)
{
    return s->atol_vec != NULL ? s->atol_vec[i] : s->atol;
}

/* Doubles of workspace eom_stepper_init needs; 0 when the method cannot integrate the model
 * (for example symplectic Euler on a first-order model). */
size_t eom_stepper_work_size(const eom_method *method, const eom_model *model);

/* Bind method, system and workspace. The system is copied; the model, parameter block, inputs and
 * workspace must outlive the stepper. Returns EOM_ERR_BAD_ARGUMENT for NULL or inconsistent
 * arguments (including a method the model cannot use), EOM_ERR_NO_MEMORY when work_len is smaller
 * than eom_stepper_work_size. */
int eom_stepper_init(eom_stepper *s, const eom_method *method, const eom_system *sys, eom_real *work,
                     size_t work_len);

/* One step of size h (finite, nonzero) from time t; see eom_step_fn for x and the codes.
 * Implicit methods return EOM_ERR_NEWTON when the stage equations do not converge even with a
 * fresh Jacobian (x unchanged). */
int eom_stepper_step(eom_stepper *s, eom_real t, eom_real h, eom_real *x);

/* Forget everything carried between steps (f at the step start, the Jacobian and LU factors,
 * Radau's extrapolation data): needed after the caller changes x or the parameters between
 * steps. eom_stepper_init calls it. */
void eom_stepper_reset(eom_stepper *s);

/* Tell the method what to forget (the adaptive driver after a failed attempt or an event). */
void eom_stepper_forget(eom_stepper *s, eom_forget what);

/* The model's Jacobian at (t, x) into J (nx*nx), or, when the model has no jac_x, forward
 * differences of the rhs (f0 = f(t, x) given; nx rhs calls; tmp has 2 nx eom_reals). */
int eom_stepper_jacobian(eom_stepper *s, eom_real t, const eom_real *x, const eom_real *f0, eom_real *J,
                         eom_real *tmp);

#endif
