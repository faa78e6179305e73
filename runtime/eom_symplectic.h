/* eom_symplectic.h - semi-implicit (symplectic) Euler for second-order models x = [q; v], v = qdot.
 *
 * As in the 2015 exam: v_{n+1} = v_n + h f(q_n, v_n, t_n), then q_{n+1} = q_n + h v_{n+1}, where
 * f is the lower half of the model's rhs. Updating v first makes the position update use the new
 * velocity without solving any equation: one rhs call per step, like explicit Euler, but stable on
 * the harmonic oscillator for h*w0 < 2 (see docs/runtime.md for what happens at exactly 2).
 */
#ifndef EOM_SYMPLECTIC_H
#define EOM_SYMPLECTIC_H

#include <stddef.h>

#include "eom_stepper.h"

/* Workspace for a model: 2 * nx doubles; 0 when the model is not second-order (nq < 1 or
 * nx != 2 * nq). */
size_t eom_symplectic_euler_work_size(const eom_model *model);

/* One step of size h from t; x is replaced on success and unchanged on failure. Returns EOM_OK, the
 * rhs's code, EOM_ERR_NONFINITE, or EOM_ERR_BAD_ARGUMENT for a model that is not second-order.
 * stats may be NULL. */
int eom_symplectic_euler_step(const eom_system *sys, eom_real t, eom_real h, eom_real *x, eom_real *work,
                              eom_step_stats *stats);

#endif
