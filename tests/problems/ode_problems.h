/* ode_problems.h - the reference ODE problems that the runtime tests (tests/runtime/test_adaptive.c)
 * and the integrator benchmark (bench/integrators.c) share, as eom_model descriptors with analytic
 * Jacobians. */
#ifndef EOM_ODE_PROBLEMS_H
#define EOM_ODE_PROBLEMS_H

#include "eom_model.h"

/* y'' = -y, x = [y, v], x0 = [1, 0]: x(t) = [cos t, -sin t]. */
extern const eom_model eom_problem_oscillator;
void eom_problem_oscillator_exact(double t, double *x);

/* Van der Pol, x0 = [2, 0]; the parameter block is one double, mu. The _nojac copy has no jac_x
 * (finite-difference Jacobian). */
extern const eom_model eom_problem_vdp;
extern const eom_model eom_problem_vdp_nojac;

/* Robertson's chemical kinetics, x0 = [1, 0, 0]. */
extern const eom_model eom_problem_robertson;

/* A damped 4-dof system q'' + C q' + K q = 0 with K = Q diag(k) Q^T, C = Q diag(c) Q^T, Q a
 * Householder reflection: modes with eigenvalues from about 1e-4 to 3e3 (gyrocompass-like);
 * x = [q; q'], x0 fixed. The parameter block is an eom_gyro_params filled by eom_gyro_setup. */
typedef struct eom_gyro_params {
    double K[16], C[16], Q[16];
} eom_gyro_params;
void eom_gyro_setup(eom_gyro_params *g);
extern const eom_model eom_problem_gyro;
/* The modal analytic solution at t. */
void eom_gyro_exact(const eom_gyro_params *g, double t, double *x);

#endif
