/* eom_stepper.h - one interface for every integration method.
 *
 * Three layers, in the manner of GSL's odeiv2 (system / step / evolve):
 *   eom_system   a model bound to a parameter block and its inputs: what is integrated;
 *   eom_method   const data naming a method: its order, what it needs from the model, the size of
 *                its workspace and its step function. Fixed-step explicit Runge-Kutta methods are
 *                all one engine (eom_erk.h) fed different tableaus (eom_tableau.h);
 *   eom_stepper  a method bound to a system and a caller-provided workspace, plus call counts.
 * The driver (eom_sim.h) owns time, output sampling and, later, step-size control and events.
 *
 * Planned methods fit the same shapes: adaptive pairs (Dormand-Prince) set EOM_METHOD_EMBEDDED and
 * fill the step's error vector; their dense output reads the stage slopes the step leaves at the
 * start of the workspace; implicit methods (implicit Euler, SDIRK, Radau IIA) set
 * EOM_METHOD_NEEDS_JAC and keep their Newton matrices in the same workspace, whose size the method
 * reports. Nothing allocates after eom_stepper_init.
 */
#ifndef EOM_STEPPER_H
#define EOM_STEPPER_H

#include <stddef.h>

#include "eom_model.h"
#include "eom_tableau.h"

typedef struct eom_system {
    const eom_model *model;
    const void *params; /* the model's parameter block (params_size bytes) */
    const double *u;    /* nu inputs, held constant; may be NULL when nu == 0 */
} eom_system;

typedef struct eom_step_stats {
    unsigned long steps;     /* accepted steps */
    unsigned long rhs_calls; /* evaluations of the model's rhs */
    unsigned long jac_calls; /* evaluations of jac_x (implicit methods) */
} eom_step_stats;

/* Method flags: what a method needs or offers. */
enum {
    EOM_METHOD_SECOND_ORDER = 1u << 0, /* needs a second-order model: nq > 0, x = [q; qdot] */
    EOM_METHOD_EMBEDDED = 1u << 1,     /* fills an error estimate (adaptive pairs) */
    EOM_METHOD_NEEDS_JAC = 1u << 2,    /* calls jac_x (implicit methods) */
    EOM_METHOD_DENSE = 1u << 3         /* offers dense output over the last step */
};

typedef struct eom_method eom_method;

/* Workspace a method needs for a model, in doubles. */
typedef size_t (*eom_work_size_fn)(const eom_method *method, const eom_model *model);

/* Advance x (nx entries) from t to t + h. On success x holds the new state and, when err is not
 * NULL and the method is EMBEDDED, err holds the local error estimate (nx entries). On failure x is
 * left unchanged and the code says why: the model's own code, or EOM_ERR_NONFINITE when the new
 * state is not finite. work has at least work_size(method, model) doubles. */
typedef int (*eom_step_fn)(const eom_method *method, const eom_system *sys, double t, double h,
                           double *x, double *err, double *work, eom_step_stats *stats);

struct eom_method {
    const char *name;        /* command-line name: "rk4" */
    const char *description; /* one line for --help */
    int order;
    unsigned flags;
    const eom_rk_tableau *tableau; /* Runge-Kutta methods; NULL for others */
    eom_work_size_fn work_size;
    eom_step_fn step;
};

/* The methods of version 1 and a registry of them (for look-up by name). */
extern const eom_method eom_method_euler;
extern const eom_method eom_method_midpoint;
extern const eom_method eom_method_heun3;
extern const eom_method eom_method_rk4;
extern const eom_method eom_method_symplectic_euler;
extern const eom_method *const eom_methods[];
extern const int eom_methods_count;

/* The method called name, or NULL. */
const eom_method *eom_method_find(const char *name);

typedef struct eom_stepper {
    const eom_method *method;
    eom_system sys;
    double *work;
    size_t work_len; /* doubles */
    eom_step_stats stats;
} eom_stepper;

/* Doubles of workspace eom_stepper_init needs; 0 when the method cannot integrate the model
 * (for example symplectic Euler on a first-order model). */
size_t eom_stepper_work_size(const eom_method *method, const eom_model *model);

/* Bind method, system and workspace. The system is copied; the model, parameter block, inputs and
 * workspace must outlive the stepper. Returns EOM_ERR_BAD_ARGUMENT for NULL or inconsistent
 * arguments (including a method the model cannot use), EOM_ERR_NO_MEMORY when work_len is smaller
 * than eom_stepper_work_size. */
int eom_stepper_init(eom_stepper *s, const eom_method *method, const eom_system *sys, double *work,
                     size_t work_len);

/* One step of size h (finite, nonzero) from time t; see eom_step_fn for x and the codes. */
int eom_stepper_step(eom_stepper *s, double t, double h, double *x);

#endif
