/* rolling_disk_ref.h - hand-written reference equations of motion of a thin disk rolling without
 * slipping on a horizontal plane, in the coordinates and speeds of the rolling_disk model of the
 * Kane design (issue 15), derived by hand with Newton-Euler in the lean frame (derivation:
 * rolling_disk_ref.c and tests/kane/README.md). Written from mechanics, not from eomgen.
 *
 * Parameters p = [m, r, g]: mass [kg], radius [m], gravitational acceleration [m/s^2] (gravity
 * along -z of the inertial frame). Thin uniform disk: inertia about its centre m r^2/4 about any
 * diameter, m r^2/2 about its axis.
 *
 * Frames (products read left to right, each factor in the axes of the previous one):
 *   heading = trans(x, y, 0) * rotz(q1)      origin P = (x, y, 0): the geometric contact point
 *   lean    = heading * rotx(q2)             q2 = 0: upright; the disk's axis is lean's y axis
 *   disk    = lean * trans(0, 0, r) * roty(q3)   origin: the disk's centre C = P + r * lean_z
 * Coordinates q = [x, y, q1, q2, q3]; speeds u1, u2, u3 = the lean-frame measure numbers of the
 * disk's angular velocity: u1 = q2', u2 = q1' sin q2 + q3', u3 = q1' cos q2; dependent speeds
 * u4 = x', u5 = y' (eliminated by the two no-slip constraints).
 * State x = [x, y, q1, q2, q3, u1, u2, u3] (lengths in m, angles in rad, speeds in rad/s).
 *
 * C99, libm only, no allocation, no globals, reentrant.
 */
#ifndef ROLLING_DISK_REF_H
#define ROLLING_DISK_REF_H

/* Return codes; the nonzero value equals EOM_ERR_SINGULAR_MASS of runtime/eom_model.h. */
enum { ROLLING_DISK_REF_OK = 0, ROLLING_DISK_REF_ERR_SINGULAR = 2 };

/* The dependent speeds ud = [u4, u5] = [x', y'] = r (u2 - u3 tan q2) [cos q1, sin q1].
 * Returns ROLLING_DISK_REF_ERR_SINGULAR (ud untouched) when cos q2 = 0 (disk flat on the
 * plane, where u1..u3 do not determine q1' and q3'). */
int rolling_disk_ref_dependent(const double p[3], const double x[8], double ud[2]);

/* The kinematic differential equations qdot = [x', y', q1', q2', q3'](q, u) with
 * q1' = u3 / cos q2, q2' = u1, q3' = u2 - u3 tan q2 and x', y' the dependent speeds.
 * Returns ROLLING_DISK_REF_ERR_SINGULAR (qdot untouched) when cos q2 = 0. */
int rolling_disk_ref_kinematics(const double p[3], const double x[8], double qdot[5]);

/* Kane's equations M udot = f for the independent speeds (A = m r^2/4, B = m r^2/2; s, c, t =
 * sin, cos, tan q2), M row-major:
 *   (A + m r^2) u1' = (B + m r^2) u2 u3 - A t u3^2 + m g r s
 *   (B + m r^2) u2' = -m r^2 u1 u3
 *            A  u3' = A t u1 u3 - B u1 u2
 * With these speeds M and f are unique: M_rs = m V_r.V_s + W_r.I W_s with the constrained
 * partial velocities V_1 = -r l2, V_2 = r l1, V_3 = 0 and partial angular velocities W_r = l_r
 * (the lean axes), f_r = the generalized active force plus the velocity part of the inertia
 * force. Returns ROLLING_DISK_REF_ERR_SINGULAR (M, f untouched) when cos q2 = 0. */
int rolling_disk_ref_mass_forcing(const double p[3], const double x[8], double M[9], double f[3]);

/* udot = [u1', u2', u3'] = M^-1 f. Returns ROLLING_DISK_REF_ERR_SINGULAR (udot untouched) when
 * cos q2 = 0 or m r = 0. */
int rolling_disk_ref_udot(const double p[3], const double x[8], double udot[3]);

/* xdot = [qdot; udot] as above. Returns ROLLING_DISK_REF_ERR_SINGULAR (xdot untouched) when
 * cos q2 = 0 or m r = 0. */
int rolling_disk_ref_rhs(const double p[3], const double x[8], double xdot[8]);

/* Total energy T + U [J], U = m g r cos q2 (zero with the centre at the plane's height):
 * T = 1/2 m r^2 (u1^2 + u2^2) + 1/2 (A u1^2 + B u2^2 + A u3^2). */
double rolling_disk_ref_energy(const double p[3], const double x[8]);

/* Inertial position of the disk's centre C from q = [x, y, q1, q2, q3]. */
void rolling_disk_ref_centre(const double p[3], const double q[5], double c[3]);

/* Inertial components of the disk's angular velocity q1' n_z + q2' heading_x + q3' lean_y, from
 * q and arbitrary coordinate rates qdot (no constraint used). */
void rolling_disk_ref_angular_velocity(const double q[5], const double qdot[5], double w[3]);

/* Inertial velocity of the disk's MATERIAL point at the geometric contact P, from q and arbitrary
 * coordinate rates qdot (no constraint used): v = v_C + w x (P - C), v_C by the chain rule of
 * rolling_disk_ref_centre. Zero exactly when the disk rolls without slipping. */
void rolling_disk_ref_contact_velocity(const double p[3], const double q[5], const double qdot[5],
                                       double v[3]);

/* Steady rolling in a circle: with u1 = 0 (q2 constant) u2' = u3' = 0 hold identically and
 * u1' = 0 if and only if (B + m r^2) u2 u3 = A t u3^2 - m g r s, i.e. for the thin disk
 *   u2 = (tan q2 u3^2 - 4 (g/r) sin q2) / (6 u3).
 * Stores that u2 for the lean q2 and speed u3 = q1' cos q2. The heading rate q1' = u3 / cos q2,
 * the spin rate q3' = u2 - u3 tan q2, and the contact point runs on a circle of radius
 * r |q3'| / |q1'|. Returns ROLLING_DISK_REF_ERR_SINGULAR (u2 untouched) when u3 = 0 (there is no
 * circle: only q2 = 0 rolls straight), cos q2 = 0, or m r = 0. */
int rolling_disk_ref_steady_u2(const double p[3], double q2, double u3, double *u2);

/* The same for a given heading rate q1dot (u3 = q1dot cos q2). */
int rolling_disk_ref_steady_u2_heading_rate(const double p[3], double q2, double q1dot,
                                            double *u2);

#endif
