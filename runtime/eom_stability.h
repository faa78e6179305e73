/* eom_stability.h - the stability function of a Runge-Kutta tableau, evaluated numerically.
 *
 * R(z) = 1 + z b^T (I - z A)^-1 1 (one step of the method on x' = lambda x, z = h lambda), in
 * complex arithmetic on (re, im) pairs (libm only, no <complex.h>). The exact rational function
 * and exact verdicts come from `eomgen stability` (gen/stability.cpp) reading the same
 * coefficients (runtime/tableaus.txt), which also draws the regions (`--plot`); these numeric
 * versions serve the runtime's tests.
 */
#ifndef EOM_STABILITY_H
#define EOM_STABILITY_H

#include "eom_tableau.h"

enum { EOM_STABILITY_MAX_STAGES = 16 };

/* R(zr + i zi) into (*rr, *ri). EOM_OK, EOM_ERR_BAD_ARGUMENT (NULL, too many stages) or
 * EOM_ERR_NONFINITE when z is a pole (I - z A singular). */
int eom_stability_eval(const eom_rk_tableau *tab, eom_real zr, eom_real zi, eom_real *rr, eom_real *ri);

/* |R(z)|, or +Inf at a pole. */
eom_real eom_stability_abs(const eom_rk_tableau *tab, eom_real zr, eom_real zi);

/* The imaginary-axis stability interval: the largest y0 with |R(i y)| <= 1 for all |y| <= y0
 * (to 1e-12 in |R| and ~1e-12 relative in y0), searched up to y_max; returns y_max when it holds
 * all the way (A-stable methods), 0 when it fails immediately. */
eom_real eom_stability_imag_interval(const eom_rk_tableau *tab, eom_real y_max);

/* Numerical verdicts: A-stable when |R| <= 1 + 1e-10 on the imaginary axis (log grid to 1e8) and
 * on a log-polar grid of the left half-plane (poles there show as large values); L-stable when
 * also |R(z)| < 1e-6 at |z| = 1e8 along the negative real and the imaginary axes. */
void eom_stability_verdict(const eom_rk_tableau *tab, int *a_stable, int *l_stable);

#endif
