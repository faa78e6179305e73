/* tank_ref.c - the stirred tank with cooling jacket of exam 2015, problem 4, in the exam's own
 * final form (models.def writes the T equation with Q = G h (T - Tc) over rho cp A h instead,
 * which is the same function for h != 0; the diff test checks exactly that):
 *   dh/dt  = (w1 - C u sqrt(h)) / (rho A)           (the printed mass balance lost its d/dt)
 *   dT/dt  = w1 / (rho A h) (T1 - T) - G / (rho cp A) (T - Tc)
 *   dTc/dt = w3 / (rho_c Vc) (T3 - Tc) + G h / (rho_c cp_c Vc) (T - Tc)
 * outputs: outflow w2 = C u sqrt(h), heat Q = G h (T - Tc). Jacobians differentiated by hand. */
#include "eom_reference.h"
#include "tank.h" /* tank_params only */

#include <math.h>

enum { H, T, TC };              /* states */
enum { U, W1, T1, W3, T3, NU }; /* inputs */

int tank_ref_rhs(double t, const double *x, const double *u, const void *p, double *xdot)
{
    const tank_params *q = p;
    (void)t;
    xdot[H] = (u[W1] - q->C * u[U] * sqrt(x[H])) / (q->rho * q->A);
    xdot[T] = u[W1] / (q->rho * q->A * x[H]) * (u[T1] - x[T]) -
              q->G / (q->rho * q->cp * q->A) * (x[T] - x[TC]);
    xdot[TC] = u[W3] / (q->rho_c * q->Vc) * (u[T3] - x[TC]) +
               q->G * x[H] / (q->rho_c * q->cp_c * q->Vc) * (x[T] - x[TC]);
    return 0;
}

int tank_ref_jac_x(double t, const double *x, const double *u, const void *p, double *J)
{
    const tank_params *q = p;
    const double rA = q->rho * q->A;
    const double kT = q->G / (q->rho * q->cp * q->A);      /* heat term of dT/dt per kelvin */
    const double kc = q->G / (q->rho_c * q->cp_c * q->Vc); /* heat term of dTc/dt per m*K */
    (void)t;
    J[3 * H + H] = -q->C * u[U] / (2.0 * sqrt(x[H]) * rA);
    J[3 * H + T] = 0.0;
    J[3 * H + TC] = 0.0;
    J[3 * T + H] = -u[W1] * (u[T1] - x[T]) / (rA * x[H] * x[H]);
    J[3 * T + T] = -u[W1] / (rA * x[H]) - kT;
    J[3 * T + TC] = kT;
    J[3 * TC + H] = kc * (x[T] - x[TC]);
    J[3 * TC + T] = kc * x[H];
    J[3 * TC + TC] = -u[W3] / (q->rho_c * q->Vc) - kc * x[H];
    return 0;
}

int tank_ref_jac_u(double t, const double *x, const double *u, const void *p, double *B)
{
    const tank_params *q = p;
    const double rA = q->rho * q->A;
    int i;
    (void)t;
    for (i = 0; i < 3 * NU; ++i)
        B[i] = 0.0;
    B[NU * H + U] = -q->C * sqrt(x[H]) / rA;
    B[NU * H + W1] = 1.0 / rA;
    B[NU * T + W1] = (u[T1] - x[T]) / (rA * x[H]);
    B[NU * T + T1] = u[W1] / (rA * x[H]);
    B[NU * TC + W3] = (u[T3] - x[TC]) / (q->rho_c * q->Vc);
    B[NU * TC + T3] = u[W3] / (q->rho_c * q->Vc);
    return 0;
}

int tank_ref_outputs(double t, const double *x, const double *u, const void *p, double *y)
{
    const tank_params *q = p;
    (void)t;
    y[0] = q->C * u[U] * sqrt(x[H]);
    y[1] = q->G * x[H] * (x[T] - x[TC]);
    return 0;
}
