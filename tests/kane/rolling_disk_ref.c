/* rolling_disk_ref.c - the thin rolling disk, derived by hand (conventions in rolling_disk_ref.h).
 *
 * Notation: n = inertial axes (n3 up); l1, l2, l3 = the lean frame's axes; s, c, t = sin, cos,
 * tan q2; A = m r^2/4, B = m r^2/2; P = (x, y, 0); C = P + r l3.
 *
 * 1. Contact. The rim is C + r (cos a l1 + sin a l3). n3.l1 = 0 and n3.l3 = c, so its height is
 *    r c (1 + sin a), lowest at a = -pi/2: the rim touches the plane at C - r l3 = P (|q2| < pi/2).
 *
 * 2. Angular velocities. The lean frame turns with W_L = q1' n3 + q2' l1, the disk with
 *    w = W_L + q3' l2. With n3 = s l2 + c l3:
 *        w = q2' l1 + (q1' s + q3') l2 + q1' c l3 = u1 l1 + u2 l2 + u3 l3,
 *        W_L = u1 l1 + u3 t l2 + u3 l3.
 *
 * 3. Kinematic differential equations (inverting step 2):
 *        q1' = u3 / c,   q2' = u1,   q3' = u2 - u3 t.
 *
 * 4. No slip. l3 is fixed in the lean frame, so v_C = v_P + W_L x r l3. The disk's material
 *    point at P moves with v_C + w x (P - C) = v_P + (W_L - w) x r l3 = v_P - r q3' l2 x l3
 *    = v_P - r q3' l1. Zero slip: v_P = r q3' l1, i.e. with l1 = (cos q1, sin q1, 0)
 *        u4 = x' = r (u2 - u3 t) cos q1,   u5 = y' = r (u2 - u3 t) sin q1.
 *    Then v_C = w x r l3 = r (u2 l1 - u1 l2).
 *
 * 5. Acceleration of the centre, differentiating its lean-axes components in the frame turning
 *    with W_L (a = d/dt|_L v + W_L x v):
 *        a_C = r (u2' + u1 u3) l1 + r (-u1' + u2 u3) l2 + r (-u1^2 - t u2 u3) l3.
 *
 * 6. Newton-Euler. Contact force F at P, gravity -m g n3 at C:
 *        m a_C = F - m g n3,                 so F = m (a_C + g (s l2 + c l3));
 *    the disk is symmetric about l2, so its central inertia in lean axes is diag(A, B, A)
 *    whatever q3; H_C = A u1 l1 + B u2 l2 + A u3 l3 and
 *        dH_C/dt = A u1' l1 + B u2' l2 + A u3' l3 + W_L x H_C = (P - C) x F = -r l3 x F,
 *    with W_L x H_C = (A t u3^2 - B u2 u3) l1 + 0 l2 + (B u1 u2 - A t u1 u3) l3 and
 *    -r l3 x F = r F.l2 l1 - r F.l1 l2. Component by component, F eliminated:
 *        l1: (A + m r^2) u1' = (B + m r^2) u2 u3 - A t u3^2 + m g r s
 *        l2: (B + m r^2) u2' = -m r^2 u1 u3
 *        l3:            A u3' = A t u1 u3 - B u1 u2
 *
 * 7. Energy: T = 1/2 m |v_C|^2 + 1/2 w.I w = 1/2 m r^2 (u1^2 + u2^2) + 1/2 (A u1^2 + B u2^2 +
 *    A u3^2), U = m g r c. With step 6, dT/dt = m g r s u1 = -dU/dt.
 *
 * 8. Steady circle: u1 = 0 gives u2' = u3' = 0 and q2' = 0; u1' = 0 then needs
 *    (B + m r^2) u2 u3 = A t u3^2 - m g r s.
 */
#include "rolling_disk_ref.h"

#include <math.h>

#include "kane_vec.h"

/* |cos q2| below this is the flat disk, where the speeds do not determine q1' and q3'. */
static const double flat_tol = 1e-12;

int rolling_disk_ref_dependent(const double p[3], const double x[8], double ud[2])
{
    const double r = p[1], q1 = x[2], q2 = x[3], u2 = x[6], u3 = x[7];
    const double c = cos(q2);
    double spin;
    if (!(fabs(c) > flat_tol))
        return ROLLING_DISK_REF_ERR_SINGULAR;
    spin = u2 - u3 * sin(q2) / c; /* q3', step 3 */
    ud[0] = r * spin * cos(q1);
    ud[1] = r * spin * sin(q1);
    return ROLLING_DISK_REF_OK;
}

int rolling_disk_ref_kinematics(const double p[3], const double x[8], double qdot[5])
{
    const double q2 = x[3], u1 = x[5], u2 = x[6], u3 = x[7];
    const double c = cos(q2);
    double ud[2];
    if (rolling_disk_ref_dependent(p, x, ud) != ROLLING_DISK_REF_OK)
        return ROLLING_DISK_REF_ERR_SINGULAR;
    qdot[0] = ud[0];
    qdot[1] = ud[1];
    qdot[2] = u3 / c;
    qdot[3] = u1;
    qdot[4] = u2 - u3 * sin(q2) / c;
    return ROLLING_DISK_REF_OK;
}

int rolling_disk_ref_mass_forcing(const double p[3], const double x[8], double M[9], double f[3])
{
    const double m = p[0], r = p[1], g = p[2];
    const double q2 = x[3], u1 = x[5], u2 = x[6], u3 = x[7];
    const double s = sin(q2), c = cos(q2);
    const double mr2 = m * r * r, A = mr2 / 4.0, B = mr2 / 2.0;
    double t;
    int i;
    if (!(fabs(c) > flat_tol))
        return ROLLING_DISK_REF_ERR_SINGULAR;
    t = s / c;
    for (i = 0; i < 9; ++i)
        M[i] = 0.0;
    M[0] = A + mr2;
    M[4] = B + mr2;
    M[8] = A;
    f[0] = (B + mr2) * u2 * u3 - A * t * u3 * u3 + m * g * r * s;
    f[1] = -mr2 * u1 * u3;
    f[2] = A * t * u1 * u3 - B * u1 * u2;
    return ROLLING_DISK_REF_OK;
}

int rolling_disk_ref_udot(const double p[3], const double x[8], double udot[3])
{
    double M[9], f[3];
    if (!(fabs(p[0] * p[1]) > 0.0) || rolling_disk_ref_mass_forcing(p, x, M, f) != 0)
        return ROLLING_DISK_REF_ERR_SINGULAR;
    udot[0] = f[0] / M[0];
    udot[1] = f[1] / M[4];
    udot[2] = f[2] / M[8];
    return ROLLING_DISK_REF_OK;
}

int rolling_disk_ref_rhs(const double p[3], const double x[8], double xdot[8])
{
    double qdot[5], udot[3];
    int i;
    if (rolling_disk_ref_kinematics(p, x, qdot) != ROLLING_DISK_REF_OK ||
        rolling_disk_ref_udot(p, x, udot) != ROLLING_DISK_REF_OK)
        return ROLLING_DISK_REF_ERR_SINGULAR;
    for (i = 0; i < 5; ++i)
        xdot[i] = qdot[i];
    for (i = 0; i < 3; ++i)
        xdot[5 + i] = udot[i];
    return ROLLING_DISK_REF_OK;
}

double rolling_disk_ref_energy(const double p[3], const double x[8])
{
    const double m = p[0], r = p[1], g = p[2];
    const double q2 = x[3], u1 = x[5], u2 = x[6], u3 = x[7];
    const double mr2 = m * r * r, A = mr2 / 4.0, B = mr2 / 2.0;
    const double T =
        0.5 * mr2 * (u1 * u1 + u2 * u2) + 0.5 * (A * u1 * u1 + B * u2 * u2 + A * u3 * u3);
    return T + m * g * r * cos(q2);
}

/* Inertial heading x axis h1, lean y axis l2 and lean z axis l3 (columns of rotz(q1) rotx(q2)). */
static void lean_axes(const double q[5], double h1[3], double l2[3], double l3[3])
{
    const double s1 = sin(q[2]), c1 = cos(q[2]), s2 = sin(q[3]), c2 = cos(q[3]);
    h1[0] = c1;
    h1[1] = s1;
    h1[2] = 0.0;
    l2[0] = -s1 * c2;
    l2[1] = c1 * c2;
    l2[2] = s2;
    l3[0] = s1 * s2;
    l3[1] = -c1 * s2;
    l3[2] = c2;
}

void rolling_disk_ref_centre(const double p[3], const double q[5], double c[3])
{
    double h1[3], l2[3], l3[3];
    const double P[3] = {q[0], q[1], 0.0};
    lean_axes(q, h1, l2, l3);
    kv_axpy(P, p[1], l3, c);
}

void rolling_disk_ref_angular_velocity(const double q[5], const double qdot[5], double w[3])
{
    double h1[3], l2[3], l3[3];
    lean_axes(q, h1, l2, l3);
    w[0] = qdot[3] * h1[0] + qdot[4] * l2[0];
    w[1] = qdot[3] * h1[1] + qdot[4] * l2[1];
    w[2] = qdot[2] + qdot[3] * h1[2] + qdot[4] * l2[2];
}

void rolling_disk_ref_contact_velocity(const double p[3], const double q[5], const double qdot[5],
                                       double v[3])
{
    const double r = p[1];
    const double s1 = sin(q[2]), c1 = cos(q[2]), s2 = sin(q[3]), c2 = cos(q[3]);
    double h1[3], l2[3], l3[3], w[3], wxl3[3], vc[3];
    /* C = (x + r s1 s2, y - r c1 s2, r c2) differentiated in x, y, q1, q2 */
    vc[0] = qdot[0] + r * (c1 * s2 * qdot[2] + s1 * c2 * qdot[3]);
    vc[1] = qdot[1] + r * (s1 * s2 * qdot[2] - c1 * c2 * qdot[3]);
    vc[2] = -r * s2 * qdot[3];
    lean_axes(q, h1, l2, l3);
    rolling_disk_ref_angular_velocity(q, qdot, w);
    kv_cross(w, l3, wxl3);
    kv_axpy(vc, -r, wxl3, v); /* P - C = -r l3 */
}

int rolling_disk_ref_steady_u2(const double p[3], double q2, double u3, double *u2)
{
    const double m = p[0], r = p[1], g = p[2];
    const double s = sin(q2), c = cos(q2);
    const double mr2 = m * r * r, A = mr2 / 4.0, B = mr2 / 2.0;
    if (!(fabs(c) > flat_tol) || !(fabs(m * r) > 0.0) || !(u3 != 0.0))
        return ROLLING_DISK_REF_ERR_SINGULAR;
    *u2 = (A * (s / c) * u3 * u3 - m * g * r * s) / ((B + mr2) * u3);
    return ROLLING_DISK_REF_OK;
}

int rolling_disk_ref_steady_u2_heading_rate(const double p[3], double q2, double q1dot,
                                            double *u2)
{
    return rolling_disk_ref_steady_u2(p, q2, q1dot * cos(q2), u2);
}
