/* eom_erk.h - the fixed-step explicit Runge-Kutta engine: one step of any explicit tableau.
 *
 * Stage i evaluates k_i = f(t + c_i h, x + h sum_{j<i} a_ij k_j); the new state is
 * x + h sum_i b_i k_i. After a successful step the workspace starts with the s stage slopes
 * (k_i at work + i*nx), which is what the adaptive driver's dense output and FSAL reuse read.
 */
#ifndef EOM_ERK_H
#define EOM_ERK_H

#include <stddef.h>

#include "eom_stepper.h"
#include "eom_tableau.h"

/* Workspace for tableau tab on a model with nx states: (stages + 1) * nx doubles. */
size_t eom_erk_work_size(const eom_rk_tableau *tab, int nx);

/* One step of size h from t. x (nx) is replaced by the new state on success and left unchanged on
 * failure. When err is not NULL and tab->bhat is not NULL, err receives h sum_i (b_i - bhat_i) k_i;
 * when err is not NULL and there is no bhat, err is left alone. stats may be NULL. Returns EOM_OK,
 * the rhs's nonzero code, EOM_ERR_NONFINITE for a non-finite new state, or EOM_ERR_BAD_ARGUMENT for
 * a tableau that is not explicit. */
int eom_erk_step(const eom_rk_tableau *tab, const eom_system *sys, eom_real t, eom_real h, eom_real *x,
                 eom_real *err, eom_real *work, eom_step_stats *stats);

#endif

/* Adaptive explicit pairs (tableau with bhat) through the adaptive driver (eom_ode.h):
 * workspace (stages + 1) nx; first-same-as-last reuse when the last node is 1 and the last row
 * of a equals b; PI step-size control (Hairer's DOPRI5: beta = 0.04, safety 0.9, ratio in
 * [0.2, 10]). eom_erk_dopri5_dense is DOPRI5's fourth-order continuous extension. */
size_t eom_erk_adaptive_work_size(const eom_rk_tableau *tab, int nx);
/* Adaptive pairs with more stages than this are rejected by eom_erk_adaptive_work_size. */
#define EOM_ERK_MAX_STAGES 16
/* The memory exponent beta of the PI controller (err_acc^beta in the step-size ratio). */
#define EOM_ERK_PI_BETA EOM_LIT(0.04)
int eom_erk_attempt(eom_stepper *s, eom_real t, eom_real h, const eom_real *x, eom_real *xnew,
                    eom_real *err_norm, eom_real *h_factor);
void eom_erk_accept(eom_stepper *s, eom_real t, eom_real h, const eom_real *x, const eom_real *xnew);
/* eom_erk_attempt for DOPRI5, on its constant-coefficient kernel (eom_erk_kernels.c). */
int eom_erk_dopri5_attempt(eom_stepper *s, eom_real t, eom_real h, const eom_real *x, eom_real *xnew,
                           eom_real *err_norm, eom_real *h_factor);
void eom_erk_dopri5_dense(const eom_stepper *s, eom_real theta, eom_real h, const eom_real *x_old,
                          const eom_real *x_new, eom_real *out);

/* Dormand-Prince 8(5,3) (Hairer's DOP853) through the adaptive driver: workspace 17 nx (16 stage
 * slopes, stage 13 = f at the new point, reused as the next first stage; one stage argument).
 * Error norm as DOP853: err5^2 / sqrt(err5^2 + 0.01 err3^2) from the 5th- and 3rd-order
 * estimates; Hairer's stabilized (PI) control, exponent 1/8 - 0.2 beta with beta =
 * EOM_ERK_PI_BETA, safety 0.9, h_new / h in [1/3, 6] (no increase right after a rejection). f at the new
 * point is evaluated only for attempts that pass the error test (12 rhs calls per accepted
 * step, 11 per rejected one); the three dense-output stages only when dense output is used. */
size_t eom_erk_dop853_work_size(const eom_method *method, const eom_model *model);
int eom_erk_dop853_attempt(eom_stepper *s, eom_real t, eom_real h, const eom_real *x, eom_real *xnew,
                           eom_real *err_norm, eom_real *h_factor);
void eom_erk_dop853_accept(eom_stepper *s, eom_real t, eom_real h, const eom_real *x,
                           const eom_real *xnew);
int eom_erk_dop853_dense_prepare(eom_stepper *s, eom_real t, eom_real h, const eom_real *x_old,
                                 const eom_real *x_new);
void eom_erk_dop853_dense(const eom_stepper *s, eom_real theta, eom_real h, const eom_real *x_old,
                          const eom_real *x_new, eom_real *out);

/* Verner's most efficient pairs through the adaptive driver, one implementation for both (the
 * method's tableau, eom_rk_vern8 or eom_rk_vern9, selects the pair). Error norm: the RMS of the
 * embedded estimate; PI control with exponent 1 / (order_hat + 1) - 0.75 beta, safety 0.9,
 * h_new / h in [1/3, 6].
 * - vern8, 8(7): workspace 22 nx (13 stage slopes, 8 dense-output stages, one stage argument);
 *   13 rhs calls per accepted step (f at the new point is the next step's first stage), 12 per
 *   rejected one; 8th-order dense output from 8 extra stages.
 * - vern9, 9(8): workspace 27 nx (16 + 10 + 1); 16 calls per accepted step, 15 per rejected one;
 *   9th-order dense output from 10 extra stages.
 * The extra stages are evaluated only when dense output is used. The first of them is f at the
 * new point, which the next step then reuses (7 and 9 extra calls in effect). */
size_t eom_erk_verner_work_size(const eom_method *method, const eom_model *model);
int eom_erk_verner_attempt(eom_stepper *s, eom_real t, eom_real h, const eom_real *x, eom_real *xnew,
                           eom_real *err_norm, eom_real *h_factor);
void eom_erk_verner_accept(eom_stepper *s, eom_real t, eom_real h, const eom_real *x, const eom_real *xnew);
int eom_erk_verner_dense_prepare(eom_stepper *s, eom_real t, eom_real h, const eom_real *x_old,
                                 const eom_real *x_new);
void eom_erk_verner_dense(const eom_stepper *s, eom_real theta, eom_real h, const eom_real *x_old,
                          const eom_real *x_new, eom_real *out);
