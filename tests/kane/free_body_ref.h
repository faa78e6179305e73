/* free_body_ref.h - hand-written reference equations of motion of a free rigid body (Kane design,
 * issue 15: the free_body and free_body_force models), written from mechanics, not from eomgen.
 *
 * Frame b = trans(x, y, z) * rotz(psi) * roty(theta) * rotx(phi): the body's mass centre is at
 * (x, y, z) and R = Rz(psi) Ry(theta) Rx(phi) turns body axes into inertial axes (z-y-x Euler
 * angles, right-handed rotations). Speeds: w = [w1, w2, w3] the body's angular velocity in body
 * axes (R^T dR/dt = [w]x, the expect query angular_velocity(b)), v = [v1, v2, v3] the mass
 * centre's velocity in body axes (R^T times the inertial velocity).
 * State x = [x, y, z, psi, theta, phi, w1, w2, w3, v1, v2, v3] (m, rad, rad/s, m/s).
 *
 * Equations (derivation: free_body_ref.c):
 *   [x', y', z'] = R v
 *   psi' = (sin phi w2 + cos phi w3) / cos theta
 *   theta' = cos phi w2 - sin phi w3
 *   phi' = w1 + tan theta (sin phi w2 + cos phi w3)
 *   I w' = tau + r x F - w x I w                       (Euler, about the mass centre)
 *   m (v' + w x v) = F + m R^T g                       (Newton in the turning body axes)
 *
 * C99, libm only, no allocation, no globals, reentrant.
 */
#ifndef FREE_BODY_REF_H
#define FREE_BODY_REF_H

typedef struct free_body_ref_params {
    double m;      /* mass [kg] */
    double I[9];   /* inertia about the mass centre in body axes, row-major, symmetric positive
                    * definite [kg m^2] (I[1] = Ixy = -integral of x y dm, as in inertia()) */
    double g[3];   /* gravitational acceleration, INERTIAL axes, e.g. [0, 0, -9.81] [m/s^2] */
    double F[3];   /* body-fixed force, body axes [N] (constant in the body) */
    double r[3];   /* its point of application from the mass centre, body axes [m] */
    double tau[3]; /* applied torque, body axes [N m] */
} free_body_ref_params;

/* Return codes; the nonzero value equals EOM_ERR_SINGULAR_MASS of runtime/eom_model.h. */
enum { FREE_BODY_REF_OK = 0, FREE_BODY_REF_ERR_SINGULAR = 2 };

/* R = Rz(psi) Ry(theta) Rx(phi) (row-major, body -> inertial) from q = x[0..6). */
void free_body_ref_rotation(const double q[6], double R[9]);

/* The kinematic differential equations qdot = [x', y', z', psi', theta', phi'] (above). Returns
 * FREE_BODY_REF_ERR_SINGULAR (qdot untouched) at cos theta = 0 (gimbal lock). */
int free_body_ref_kinematics(const double x[12], double qdot[6]);

/* Kane's equations M [w'; v'] = f for the speeds [w; v] (M row-major 6x6): M = blockdiag(I, m 1)
 * (partial angular velocities of w_r and partial velocities of v_r are the body axes e_r), and
 * f = [tau + r x F - w x I w; F + m R^T g - m w x v]. */
void free_body_ref_mass_forcing(const free_body_ref_params *p, const double x[12], double M[36],
                                double f[6]);

/* xdot = [qdot; w'; v'] (above). Returns FREE_BODY_REF_ERR_SINGULAR (xdot untouched) at
 * cos theta = 0, or when I is numerically singular or m = 0. */
int free_body_ref_rhs(const free_body_ref_params *p, const double x[12], double xdot[12]);

/* Kinetic energy 1/2 m |v|^2 + 1/2 w.I w [J]. */
double free_body_ref_kinetic_energy(const free_body_ref_params *p, const double x[12]);

/* T + U with U = -m g.(x, y, z) (zero at the inertial origin) [J]. */
double free_body_ref_energy(const free_body_ref_params *p, const double x[12]);

/* Linear momentum m R v, inertial axes [kg m/s]. */
void free_body_ref_linear_momentum(const free_body_ref_params *p, const double x[12],
                                   double L[3]);

/* Angular momentum about the mass centre R I w, inertial axes [kg m^2/s]. */
void free_body_ref_central_angular_momentum(const free_body_ref_params *p, const double x[12],
                                            double H[3]);

#endif
