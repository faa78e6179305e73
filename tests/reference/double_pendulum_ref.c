/* double_pendulum_ref.c - hand-written reference model of the planar double pendulum with relative
 * joint angles (see double_pendulum_ref.h for the conventions). Derived by hand:
 *
 *   r1 = l1 (sin q1, -cos q1),   r2 = r1 + l2 (sin(q1+q2), -cos(q1+q2))
 *   T  = 1/2 m1 |r1'|^2 + 1/2 m2 |r2'|^2 = 1/2 qdot^T M(q) qdot,   U = g (m1 y1 + m2 y2)
 *   M11 = (m1 + m2) l1^2 + m2 l2^2 + 2 m2 l1 l2 cos q2
 *   M12 = M21 = m2 l2^2 + m2 l1 l2 cos q2
 *   M22 = m2 l2^2
 * Lagrange's equations M qdd + c(q, qdot) + dU/dq = tau with (h = m2 l1 l2 sin q2)
 *   c1 = -h (2 q1' q2' + q2'^2),   c2 = h q1'^2
 *   dU/dq1 = (m1 + m2) g l1 sin q1 + m2 g l2 sin(q1+q2),   dU/dq2 = m2 g l2 sin(q1+q2)
 * so f = tau - c - dU/dq.
 */
#include "double_pendulum_ref.h"

#include <math.h>
#include <stddef.h>

void dpend_ref_default_params(dpend_ref_params *p)
{
    p->l1 = 1.0;
    p->l2 = 1.0;
    p->m1 = 1.0;
    p->m2 = 1.0;
    p->g = 9.81;
}

int dpend_ref_mass_forcing(const double *x, const double *u, const dpend_ref_params *p, double M[4],
                           double f[2])
{
    const double q1 = x[0], q2 = x[1], q1d = x[2], q2d = x[3];
    const double l1 = p->l1, l2 = p->l2, m1 = p->m1, m2 = p->m2, g = p->g;
    const double tau1 = u ? u[0] : 0.0, tau2 = u ? u[1] : 0.0;

    /* trig of the link angles: link 1 at q1, link 2 at q1 + q2 (absolute) */
    const double s1 = sin(q1), s12 = sin(q1 + q2);
    const double c2 = cos(q2), s2 = sin(q2);

    /* mass matrix from T = 1/2 qdot^T M qdot */
    const double M11 = (m1 + m2) * l1 * l1 + m2 * l2 * l2 + 2.0 * m2 * l1 * l2 * c2;
    const double M12 = m2 * l2 * l2 + m2 * l1 * l2 * c2;
    const double M22 = m2 * l2 * l2;

    /* velocity-product terms (Coriolis / centripetal), h = -dM12/dq2 = m2 l1 l2 sin q2 */
    const double h = m2 * l1 * l2 * s2;
    const double c_1 = -h * (2.0 * q1d * q2d + q2d * q2d);
    const double c_2 = h * q1d * q1d;

    /* gravity, dU/dq */
    const double G1 = (m1 + m2) * g * l1 * s1 + m2 * g * l2 * s12;
    const double G2 = m2 * g * l2 * s12;

    M[0] = M11;
    M[1] = M12;
    M[2] = M12;
    M[3] = M22;
    f[0] = tau1 - c_1 - G1;
    f[1] = tau2 - c_2 - G2;
    return DPEND_REF_OK;
}

int dpend_ref_rhs(double t, const double *x, const double *u, const dpend_ref_params *p,
                  double *xdot)
{
    double M[4], f[2], det, scale;
    (void)t;

    dpend_ref_mass_forcing(x, u, p, M, f);

    /* 2x2 solve by Cramer's rule; det relative to the diagonal product decides singularity */
    det = M[0] * M[3] - M[1] * M[2];
    scale = fabs(M[0] * M[3]);
    if (!(det > 1e-12 * scale))
        return DPEND_REF_ERR_SINGULAR_MASS;

    xdot[0] = x[2];
    xdot[1] = x[3];
    xdot[2] = (M[3] * f[0] - M[1] * f[1]) / det;
    xdot[3] = (M[0] * f[1] - M[2] * f[0]) / det;
    return DPEND_REF_OK;
}

double dpend_ref_energy(const double *x, const dpend_ref_params *p)
{
    const double q1 = x[0], q2 = x[1], q1d = x[2], q2d = x[3];
    const double l1 = p->l1, l2 = p->l2, m1 = p->m1, m2 = p->m2, g = p->g;
    const double a12 = q1 + q2, a12d = q1d + q2d; /* absolute angle of link 2 and its rate */

    /* velocities from differentiating the positions */
    const double v1x = l1 * cos(q1) * q1d, v1y = l1 * sin(q1) * q1d;
    const double v2x = v1x + l2 * cos(a12) * a12d, v2y = v1y + l2 * sin(a12) * a12d;
    const double y1 = -l1 * cos(q1), y2 = y1 - l2 * cos(a12);

    const double T = 0.5 * m1 * (v1x * v1x + v1y * v1y) + 0.5 * m2 * (v2x * v2x + v2y * v2y);
    const double U = g * (m1 * y1 + m2 * y2);
    return T + U;
}

void dpend_ref_positions(const double *x, const dpend_ref_params *p, double r1[2], double r2[2])
{
    const double q1 = x[0], a12 = x[0] + x[1];
    r1[0] = p->l1 * sin(q1);
    r1[1] = -p->l1 * cos(q1);
    r2[0] = r1[0] + p->l2 * sin(a12);
    r2[1] = r1[1] - p->l2 * cos(a12);
}
