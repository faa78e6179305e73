/* Independent reference for the two-gyro Anschuetz compass of "Dynamic analysis of a two-gyro
 * Anschuetz compass": the paper's Lagrangian transcribed by hand (Table 1, T_total, V1, V2, V3,
 * Rayleigh's function) and its Euler-Lagrange equations evaluated by hyper-dual differentiation
 * (gyro_hd.h). Nothing here uses the generator. See docs/gyrocompass.md.
 *
 * Coordinates q = [phi1, phi2, theta, gamma, alpha, phi] (GYRO_NQ = 6); the reduced system
 * (phi1, phi2 eliminated by Routh with J_x1 w_x1 = C1, J_x2 w_x2 = C2) has
 * qr = [theta, gamma, alpha, phi] (GYRO_NR = 4). Base frame: X0 north, Y0 west, Z0 up.
 * Gyrosphere rotz(alpha) roty(theta) rotx(gamma) (Table 1), rotor 1 sphere rotz(-(e0+phi))
 * rotx(phi1), rotor 2 sphere rotz(e0+phi) rotx(phi2); rotor inertias in the spinning axes. */
#ifndef GYRO_REF_H
#define GYRO_REF_H

#include "gyro_hd.h"

#define GYRO_NQ 6
#define GYRO_NR 4

typedef struct {
    double J;                 /* gyrosphere about O, J_x = J_y = J_z */
    double Jx1, Jy1, Jz1;     /* rotor 1, spin axis x1 */
    double Jx2, Jy2, Jz2;     /* rotor 2 */
    double e0;                /* rotor axes at -e0 (rotor 1) and +e0 (rotor 2) from x */
    double Pl;                /* P l: weight times depth of the centre of gravity below O */
    double ml;                /* m l, for the inertial force field V3 */
    double k, l0, l1, l2;     /* spring of V2 */
    double wb[3];             /* base angular velocity, base axes */
    double ab[3];             /* base acceleration felt as an inertial force (V3), base axes */
    double damp[4];           /* Rayleigh C11..C44 on theta, gamma, alpha, phi rates */
    double C1, C2;            /* the cyclic momenta of the Routh reduction */
} gyro_params;

/* The paper's inputs of section 3.1.3 (units gw, cm, s), with heading K and speed v: see
 * gyro_ref.c for the values and for the spring and m that the paper leaves open. */
void gyro_paper_params(gyro_params *p, double xi, double v, double K, int damped);

/* w_b = [w1 + v sinK/R, v cosK/R, w2 + v sinK tan(xi)/R] and the acceleration a_b of the base
 * origin relative to inertial space less the centripetal part in gravity:
 * a_b = (2 w_e + rho) x v_rel with v_rel = [v cosK, -v sinK, 0] (constant speed and heading). */
void gyro_base_motion(double we, double xi, double v, double K, double R, double wb[3], double ab[3]);

/* The Lagrangian L = T_total - V1 - V2 - V3 of the 6 coordinates, t unused by the paper's
 * terms (constant w_b, a_b) but differentiated all the same. */
gyro_hd gyro_lagrangian(const gyro_params *p, const gyro_hd q[GYRO_NQ], const gyro_hd qd[GYRO_NQ], gyro_hd t);
/* The Routhian L - C1 phi1dot - C2 phi2dot with phi1dot, phi2dot solved from J_x w_x = C. */
gyro_hd gyro_routhian(const gyro_params *p, const gyro_hd qr[GYRO_NR], const gyro_hd qdr[GYRO_NR], gyro_hd t);

double gyro_energy(const gyro_params *p, const double q[GYRO_NQ], const double qd[GYRO_NQ]); /* T + V */
double gyro_jacobi(const gyro_params *p, const double q[GYRO_NQ], const double qd[GYRO_NQ]); /* qd.dL/dqd - L */
void gyro_momenta(const gyro_params *p, const double q[GYRO_NQ], const double qd[GYRO_NQ], double pq[GYRO_NQ]);
/* the cyclic rates phi1dot, phi2dot of J_x1 w_x1 = C1, J_x2 w_x2 = C2 at (qr, qdr) */
void gyro_cyclic_rates(const gyro_params *p, const double qr[GYRO_NR], const double qdr[GYRO_NR], double rates[2]);

/* M qdd = f of the 6 coordinates: M = d2L/dqd2, f = dL/dq - d2L/dqd dq qd - d2L/dqd dt - dR/dqd.
 * M, f may be NULL. Returns 0, or -1 for a singular M. */
int gyro_full(const gyro_params *p, const double q[GYRO_NQ], const double qd[GYRO_NQ], double t,
              double qdd[GYRO_NQ], double M[GYRO_NQ * GYRO_NQ], double f[GYRO_NQ]);
/* the reduced accelerations by the Schur complement of the full M, f on the cyclic rows, with
 * the cyclic rates of gyro_cyclic_rates; Mr, fr may be NULL */
int gyro_reduced_schur(const gyro_params *p, const double qr[GYRO_NR], const double qdr[GYRO_NR], double t,
                       double qdd[GYRO_NR], double Mr[GYRO_NR * GYRO_NR], double fr[GYRO_NR]);
/* the reduced accelerations from the Euler-Lagrange equations of the Routhian */
int gyro_reduced_routh(const gyro_params *p, const double qr[GYRO_NR], const double qdr[GYRO_NR], double t,
                       double qdd[GYRO_NR]);

/* M dqdd + C dqd + K dq = Q at qr0 with zero rates (the paper's form), exact from the Routhian:
 * M = d2R/dqd2, C_ij = d2R/dqd_i dq_j - d2R/dqd_j dq_i + damping, K = -d2R/dq2, Q = dR/dq. */
void gyro_linearize(const gyro_params *p, const double qr0[GYRO_NR], double M[16], double C[16],
                    double K[16], double Q[4]);

/* A = d xdot / dx of the reduced first-order system x = [qr, qdr] at (qr0, zero rates), 8 x 8
 * row-major: [[0, I], [-M^-1 (K + dM/dq qdd0), -M^-1 C]] with M, C, K of gyro_linearize and
 * qdd0 = M^-1 Q. At a point that is not an equilibrium (Q != 0) this differs from the state
 * matrix of the paper's form by the dM/dq qdd0 term; dM/dq by 4th-order central differences of
 * the exact M (step 1e-3). */
void gyro_state_jacobian(const gyro_params *p, const double qr0[GYRO_NR], double A[64]);

/* The equilibrium of the reduced system (zero rates, zero accelerations) by Newton's method
 * from qr (updated in place) with the exact K and Q of gyro_linearize. Returns the number of
 * iterations, or -1 without convergence to 1e-14 in 50. */
int gyro_equilibrium(const gyro_params *p, double qr[GYRO_NR]);

#endif
