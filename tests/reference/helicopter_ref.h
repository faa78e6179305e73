/* helicopter_ref.h - hand-written reference equations of motion for the Quanser 3-DOF helicopter
 * (exam in modelling and simulation 2015, problem 3), the independent check that the generated
 * helicopter model is diff-tested against. Derivation and audit of the printed equations:
 * docs/helicopter.md.
 *
 * Model: three point masses (front rotor m_f, back rotor m_b, counterweight m_c) on massless rods,
 * generalized coordinates q = (lambda, epsilon, p) = (travel, elevation, pitch), rotor lift forces
 * F_f, F_b along each rotor frame's z axis, gravity along -z_i (U = g * sum m z), no friction.
 *
 * C99, libm only, no allocation, no globals, reentrant.
 */
#ifndef HELICOPTER_REF_H
#define HELICOPTER_REF_H

typedef struct heli_ref_params {
    double La;  /* elevation axis -> rotor-pair centre (pitch axis) [m] */
    double Lh;  /* pitch axis -> each rotor [m] */
    double Lw;  /* elevation axis -> counterweight [m] */
    double m_f; /* front rotor mass [kg] */
    double m_b; /* back rotor mass [kg] */
    double m_c; /* counterweight mass [kg] */
    double g;   /* gravitational acceleration [m/s^2] */
} heli_ref_params;

/* Return codes; the nonzero value equals EOM_ERR_SINGULAR_MASS of runtime/eom_model.h. */
enum { HELI_REF_OK = 0, HELI_REF_ERR_SINGULAR_MASS = 2 };

/* Recommended defaults (roughly the Quanser lab values): La 0.66, Lh 0.18, Lw 0.47, m_f = m_b = 0.7,
 * m_c = 1.9, g = 9.81. */
void heli_ref_default_params(heli_ref_params *p);

/* x = [lambda, epsilon, p, lambda_dot, epsilon_dot, p_dot], u = [F_f, F_b] (u == NULL: no thrust).
 * M (row-major 3x3) and f such that M qdd = f: f = generalized rotor forces - dU/dq - velocity
 * product (Coriolis/centripetal) terms. Always returns 0. */
int heli_ref_mass_forcing(const double *x, const double *u, const heli_ref_params *p, double M[9],
                          double f[3]);

/* xdot = [qdot; qdd] with qdd from M qdd = f. Returns HELI_REF_ERR_SINGULAR_MASS (xdot untouched)
 * when M is numerically singular (det M ~ cos(epsilon)^2: epsilon = +-pi/2, where pitch and travel
 * axes coincide). */
int heli_ref_rhs(double t, const double *x, const double *u, const heli_ref_params *p, double *xdot);

/* Total mechanical energy T + U (U = g * (m_f z_f + m_b z_b + m_c z_c), zero at the base). */
double heli_ref_energy(const double *x, const heli_ref_params *p);

/* Inertial positions of front rotor, back rotor and counterweight (reads only x[0..2]). */
void heli_ref_positions(const double *x, const heli_ref_params *p, double r_f[3], double r_b[3],
                        double r_c[3]);

#endif
