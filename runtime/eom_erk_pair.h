/* eom_erk_pair.h - what the adaptive explicit pairs (dopri5, dop853, vern8, vern9, and tableaus
 * with an embedded solution given as data) share: their state between steps, Hairer's PI
 * step-size control, the first slope's reuse, and the dense-output stages. Internal to the
 * runtime: each pair's descriptor and step code live in its own file (eom_dopri5.c,
 * eom_dop853.c, eom_verner.c); the table-driven engine for tableaus given as data is here.
 */
#ifndef EOM_ERK_PAIR_H
#define EOM_ERK_PAIR_H

#include <stddef.h>

#include "eom_stepper.h"

/* Where the next attempt's first slope k_1 = f(t, x) comes from. */
typedef enum eom_erk_f0 {
    EOM_ERK_F0_NONE,  /* nowhere: evaluate it */
    EOM_ERK_F0_KEPT,  /* k[0] holds it (a rejected attempt from the same point) */
    EOM_ERK_F0_SAVED, /* the slot `saved` holds f at the last accepted step's end point */
    EOM_ERK_F0_AT_END /* a step was just accepted whose dense-output stages, once computed, hold
                         f at its end point (the Verner pairs); until then evaluate it */
} eom_erk_f0;

/* The state an explicit pair keeps in the stepper (eom_stepper.state). */
typedef struct eom_erk_pair_state {
    eom_erk_f0 f0;
    int rejected;      /* the last attempt was rejected (no step-size increase right after) */
    eom_real err_last; /* error norm of the last attempt */
    /* PI control: log(err_last), and beta log(err_acc), its memory term */
    eom_real log_err_last, beta_log_err_acc;
} eom_erk_pair_state;

eom_erk_pair_state *eom_erk_state(eom_stepper *s);

/* eom_method.forget of every explicit pair. */
void eom_erk_forget(eom_stepper *s, eom_forget what);

/* eom_method.step of the pairs: one fixed step on the method's tableau (eom_erk_step), which
 * leaves no reusable first slope behind. */
int eom_erk_pair_step(eom_stepper *s, eom_real t, eom_real h, eom_real *x, eom_real *err);

/* 1 when the tableau is first same as last: the last stage is f at the new state. */
int eom_erk_fsal(const eom_rk_tableau *tab);

/* slots stage slopes and one stage argument of nx each; 0 for a model without states. */
size_t eom_erk_slots_work_size(const eom_model *model, int slots);

/* k_1 = f(t, x) into k, from where the state says (slot `saved` for EOM_ERK_F0_SAVED). */
int eom_erk_first_slope(eom_stepper *s, eom_real t, const eom_real *x, eom_real *k, int saved);

/* Hairer's PI step ratio from the error norm err and log_err = log(err) (float: see eom_erk_pair.c),
 * exponent expo, ratio limits 1 / fac_max .. 1 / fac_min. */
eom_real eom_erk_pi_factor(eom_stepper *s, eom_real err, float log_err, eom_real expo,
                           eom_real fac_min, eom_real fac_max);

/* logf(v) with v held in [1e-30, 1e30]. */
float eom_erk_log_clamped(eom_real v);

/* The RMS error norm |h| sqrt(sq / nx) of the printed kernels and the PI ratio from it. */
int eom_erk_rms_control(eom_stepper *s, eom_real h, int nx, eom_real sq, int order_hat,
                        eom_real fac_min, eom_real fac_max, eom_real *err_norm,
                        eom_real *h_factor);

/* The bookkeeping of an accepted step; f0 says where the next first slope comes from. */
void eom_erk_accepted(eom_stepper *s, eom_erk_f0 f0);

/* Dense-output stages first .. first + count - 1 into their slots of the workspace. */
int eom_erk_extra_stages(eom_stepper *s, eom_real t, eom_real h, const eom_real *x_old,
                         eom_real *xs, int first, int count, const eom_real *a, int stride,
                         const eom_real *c);

#endif
