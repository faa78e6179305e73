/* double_pendulum_ref.h - hand-written reference equations of motion for the planar double
 * pendulum: point masses m1, m2 at the ends of massless rods l1, l2, frictionless joints, the
 * independent check that a generated double pendulum is diff-tested against.
 *
 * Coordinates (RELATIVE joint angles): q1 = angle of link 1 from the downward vertical,
 * q2 = angle of link 2 relative to link 1 (q1 = q2 = 0: hanging straight down; both positive
 * counter-clockwise seen with x to the right and y up). Gravity g along -y; U = g (m1 y1 + m2 y2),
 * zero at the pivot. Optional inputs u = [tau1, tau2]: torque at joint 1 (base on link 1) and at
 * joint 2 (link 1 on link 2); with relative angles these are exactly the generalized forces.
 *
 * C99, libm only, no allocation, no globals, reentrant.
 */
#ifndef DOUBLE_PENDULUM_REF_H
#define DOUBLE_PENDULUM_REF_H

typedef struct dpend_ref_params {
    double l1, l2; /* rod lengths [m] */
    double m1, m2; /* end masses [kg] */
    double g;      /* gravitational acceleration [m/s^2] */
} dpend_ref_params;

/* Return codes; the nonzero value equals EOM_ERR_SINGULAR_MASS of runtime/eom_model.h. */
enum { DPEND_REF_OK = 0, DPEND_REF_ERR_SINGULAR_MASS = 2 };

/* Defaults: l1 = l2 = 1, m1 = m2 = 1, g = 9.81. */
void dpend_ref_default_params(dpend_ref_params *p);

/* x = [q1, q2, q1_dot, q2_dot], u = [tau1, tau2] or NULL (no torques).
 * M (row-major 2x2) and f with M qdd = f. Always returns 0. */
int dpend_ref_mass_forcing(const double *x, const double *u, const dpend_ref_params *p, double M[4],
                           double f[2]);

/* xdot = [qdot; qdd]. Returns DPEND_REF_ERR_SINGULAR_MASS (xdot untouched) if M is singular
 * (only for degenerate parameters: det M = m2 l1^2 l2^2 (m1 + m2 sin^2 q2)). */
int dpend_ref_rhs(double t, const double *x, const double *u, const dpend_ref_params *p,
                  double *xdot);

/* T + U. */
double dpend_ref_energy(const double *x, const dpend_ref_params *p);

/* Plane positions (x right, y up, pivot at the origin) of mass 1 and mass 2. */
void dpend_ref_positions(const double *x, const dpend_ref_params *p, double r1[2], double r2[2]);

#endif
