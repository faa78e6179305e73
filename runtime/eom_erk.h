/* eom_erk.h - the fixed-step explicit Runge-Kutta engine: one step of any explicit tableau.
 *
 * Stage i evaluates k_i = f(t + c_i h, x + h sum_{j<i} a_ij k_j); the new state is
 * x + h sum_i b_i k_i. After a successful step the workspace starts with the s stage slopes
 * (k_i at work + i*nx), which is what dense output and FSAL reuse of a later adaptive driver read.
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
int eom_erk_step(const eom_rk_tableau *tab, const eom_system *sys, double t, double h, double *x,
                 double *err, double *work, eom_step_stats *stats);

#endif
