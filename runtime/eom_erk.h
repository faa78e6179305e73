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

/* Adaptive explicit pairs given as data (a tableau with bhat) through the adaptive driver
 * (eom_ode.h): the table-driven engine of eom_erk_pair.c, for an eom_method whose attempt is
 * eom_erk_attempt, accept eom_erk_accept and forget eom_erk_forget (eom_erk_pair.h).
 * Workspace (stages + 1) nx; first-same-as-last reuse when the last node is 1 and the last row
 * of a equals b; PI step-size control (Hairer's DOPRI5: beta = 0.04, safety 0.9, ratio in
 * [0.2, 10]). The shipped pairs (dopri5, dop853, vern8, vern9) run on their printed kernels
 * instead (eom_dopri5.c, eom_dop853.c, eom_verner.c). */
size_t eom_erk_adaptive_work_size(const eom_rk_tableau *tab, int nx);
/* Adaptive pairs with more stages than this are rejected by eom_erk_adaptive_work_size. */
#define EOM_ERK_MAX_STAGES 16
/* The memory exponent beta of the PI controller (err_acc^beta in the step-size ratio). */
#define EOM_ERK_PI_BETA EOM_LIT(0.04)
int eom_erk_attempt(eom_stepper *s, eom_real t, eom_real h, const eom_real *x, eom_real *xnew,
                    eom_real *err_norm, eom_real *h_factor);
void eom_erk_accept(eom_stepper *s, eom_real t, eom_real h, const eom_real *x, const eom_real *xnew);

#endif
