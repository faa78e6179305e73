/* controller_min.c - what a controller takes of a generated model: double_pendulum.c compiled with
 * EOM_NO_DESCRIPTOR, of which this program calls double_pendulum_default_params and
 * double_pendulum_rhs only (no runtime, no registry). no_descriptor.sh links it, checks with nm
 * that nothing else of the model is in the program, and runs it on the host and, under QEMU, on
 * a Cortex-M4F.
 *
 * It checks xdot against the double pendulum's equations transcribed from models.def's expect
 * lines (relative joint angles q1, q2, joint torques tau1, tau2), M qdd = f, solved by Cramer's
 * rule in double:
 *   M11 = (m1 + m2) l1^2 + m2 l2^2 + 2 m2 l1 l2 cos q2,  M12 = m2 l2^2 + m2 l1 l2 cos q2,
 *   M22 = m2 l2^2,
 *   f1 = tau1 + m2 l1 l2 sin q2 (2 q1' q2' + q2'^2) - (m1 + m2) g l1 sin q1 - m2 g l2 sin(q1 + q2),
 *   f2 = tau2 - m2 l1 l2 sin q2 q1'^2 - m2 g l2 sin(q1 + q2).
 * The emitted code factors M and orders its operations differently, so the two agree to rounding
 * only: M and f are sums of a few terms, each right to about 10 EOM_REAL_EPSILON, and M's
 * condition number at this state is 35, so the accelerations agree to 2 * 35 * 10 = 700 epsilons
 * of the largest one; the test allows 1e3.
 */
#include "double_pendulum.h"

#include <math.h>
#include <stdio.h>

int main(void)
{
    static const double xd[4] = {0.7, -0.4, 1.3, -2.1}, ud[2] = {0.25, -0.5};
    double_pendulum_params p;
    eom_real x[4], u[2], xdot[4];
    double l1, l2, m1, m2, g, c2, s2, m11, m12, m22, f1, f2, det, qdd[2], scale, worst = 0.0;
    int i, rc;

    for (i = 0; i < 4; ++i) x[i] = (eom_real)xd[i];
    for (i = 0; i < 2; ++i) u[i] = (eom_real)ud[i];
    double_pendulum_default_params(&p);
    p.m2 = (eom_real)1.5; /* unequal masses and lengths, so that a swapped parameter shows */
    p.l2 = (eom_real)0.8;
    rc = double_pendulum_rhs((eom_real)0, x, u, &p, xdot);
    if (rc != EOM_OK) {
        printf("FAIL: double_pendulum_rhs returned %d\n", rc);
        return 1;
    }

    /* the reference, from the state as the model received it (rounded to eom_real) */
    l1 = (double)p.l1, l2 = (double)p.l2, m1 = (double)p.m1, m2 = (double)p.m2, g = (double)p.g;
    c2 = cos((double)x[1]), s2 = sin((double)x[1]);
    m11 = (m1 + m2) * l1 * l1 + m2 * l2 * l2 + 2.0 * m2 * l1 * l2 * c2;
    m12 = m2 * l2 * l2 + m2 * l1 * l2 * c2;
    m22 = m2 * l2 * l2;
    f1 = (double)u[0] + m2 * l1 * l2 * s2 * (2.0 * (double)x[2] * (double)x[3] + (double)x[3] * (double)x[3]) -
         (m1 + m2) * g * l1 * sin((double)x[0]) - m2 * g * l2 * sin((double)x[0] + (double)x[1]);
    f2 = (double)u[1] - m2 * l1 * l2 * s2 * (double)x[2] * (double)x[2] -
         m2 * g * l2 * sin((double)x[0] + (double)x[1]);
    det = m11 * m22 - m12 * m12;
    qdd[0] = (f1 * m22 - m12 * f2) / det;
    qdd[1] = (m11 * f2 - m12 * f1) / det;

    scale = fmax(fabs(qdd[0]), fabs(qdd[1]));
    for (i = 0; i < 2; ++i) {
        worst = fmax(worst, fabs((double)xdot[i] - (double)x[2 + i]));
        worst = fmax(worst, fabs((double)xdot[2 + i] - qdd[i]));
    }
    printf("qdd = %.9g %.9g, reference %.9g %.9g, worst difference %.3g, bound %.3g\n",
           (double)xdot[2], (double)xdot[3], qdd[0], qdd[1], worst,
           1e3 * (double)EOM_REAL_EPSILON * scale);
    if (!(worst <= 1e3 * (double)EOM_REAL_EPSILON * scale)) {
        printf("FAIL: rhs differs from the hand-written equations\n");
        return 1;
    }
    printf("ok\n");
    return 0;
}
