/* eom_implicit.h - the implicit Runge-Kutta engines behind the implicit methods of eom_methods.c.
 *
 * DIRK engine (implicit Euler, trapezoidal rule, ESDIRK4, SDIRK4): any diagonally implicit
 * tableau whose nonzero diagonal entries are all equal (gamma); stages with a zero diagonal are
 * explicit. Each implicit stage is solved by simplified Newton with the matrix I - h gamma J,
 * whose LU factors are kept between steps and stages; the Jacobian is refreshed by the rules of
 * eom_implicit.c (convergence rate, failures, age, step-size ratio). Adaptive use needs the
 * embedded weights bhat; the error estimate is filtered through (I - h gamma J)^-1 as in
 * Hairer-Wanner's SDIRK4, and dense output is cubic Hermite (all shipped DIRKs are stiffly
 * accurate, so the last stage slope is f(x_new)).
 *
 * Radau IIA engine (order 5, three stages), as Hairer-Wanner's RADAU5: the 3n stage system is
 * transformed with T (T^-1 A^-1 T = diag(gamma, [alpha -beta; beta alpha])) into one real and
 * one complex n x n system; simplified Newton with the rate-based stopping test, starting values
 * extrapolated from the previous step's collocation polynomial, the embedded error estimate
 * (I - h gamma0 J)^-1 (...), Gustafsson's predictive step control, and refactorization only when
 * the step size changes (kept when the proposal lies in [1, 1.2] h) or Newton was slow.
 */
#ifndef EOM_IMPLICIT_H
#define EOM_IMPLICIT_H

#include <stddef.h>

#include "eom_stepper.h"

size_t eom_dirk_work_size(const eom_method *method, const eom_model *model);
int eom_dirk_step(eom_stepper *s, eom_real t, eom_real h, eom_real *x, eom_real *err);
int eom_dirk_attempt(eom_stepper *s, eom_real t, eom_real h, const eom_real *x, eom_real *xnew,
                     eom_real *err_norm, eom_real *h_factor);
void eom_dirk_accept(eom_stepper *s, eom_real t, eom_real h, const eom_real *x, const eom_real *xnew);
void eom_dirk_dense(const eom_stepper *s, eom_real theta, eom_real h, const eom_real *x_old,
                    const eom_real *x_new, eom_real *out);

size_t eom_radau5_work_size(const eom_method *method, const eom_model *model);
int eom_radau5_step(eom_stepper *s, eom_real t, eom_real h, eom_real *x, eom_real *err);
int eom_radau5_attempt(eom_stepper *s, eom_real t, eom_real h, const eom_real *x, eom_real *xnew,
                       eom_real *err_norm, eom_real *h_factor);
void eom_radau5_accept(eom_stepper *s, eom_real t, eom_real h, const eom_real *x, const eom_real *xnew);
void eom_radau5_dense(const eom_stepper *s, eom_real theta, eom_real h, const eom_real *x_old,
                      const eom_real *x_new, eom_real *out);

/* The transformation of Radau IIA 5 (RADAU5's constants): T (3x3, row-major), its inverse TI,
 * and the eigenvalues gamma, alpha +- i beta of A^-1. Exposed for the test that checks
 * TI A^-1 T = diag(gamma, [alpha -beta; beta alpha]). */
void eom_radau5_transform(eom_real T[9], eom_real TI[9], eom_real *gamma, eom_real *alpha, eom_real *beta);

#endif
