/* oscillator_ref.c - the harmonic oscillator of exam 2015, problem 2, by hand:
 *   y'' = -w0^2 y  as  y' = v, v' = -w0^2 y;  energy (v^2 + w0^2 y^2) / 2 (models.def). */
#include "eom_reference.h"
#include "oscillator.h" /* oscillator_params only */

int oscillator_ref_rhs(double t, const double *x, const double *u, const void *p, double *xdot)
{
    const oscillator_params *q = p;
    (void)t;
    (void)u;
    xdot[0] = x[1];
    xdot[1] = -q->w0 * q->w0 * x[0];
    return 0;
}

int oscillator_ref_jac_x(double t, const double *x, const double *u, const void *p, double *J)
{
    const oscillator_params *q = p;
    (void)t;
    (void)x;
    (void)u;
    J[0] = 0.0;            /* dy'/dy */
    J[1] = 1.0;            /* dy'/dv */
    J[2] = -q->w0 * q->w0; /* dv'/dy */
    J[3] = 0.0;            /* dv'/dv */
    return 0;
}

int oscillator_ref_outputs(double t, const double *x, const double *u, const void *p, double *y)
{
    const oscillator_params *q = p;
    (void)t;
    (void)u;
    y[0] = 0.5 * (x[1] * x[1] + q->w0 * q->w0 * x[0] * x[0]);
    return 0;
}
