/* free_body_ref.c - the free rigid body, derived by hand (conventions in free_body_ref.h).
 *
 * 1. Angular velocity. R = Rz(psi) Ry(theta) Rx(phi), so the inertial angular velocity is
 *    psi' n3 + theta' (Rz e2) + phi' (Rz Ry e1); in body axes (multiply by R^T):
 *        w = phi' e1 + theta' Rx^T e2 + psi' (Ry Rx)^T e3
 *          = (phi' - sin theta psi',
 *             cos phi theta' + sin phi cos theta psi',
 *             -sin phi theta' + cos phi cos theta psi').
 *    Inverting: sin phi w2 + cos phi w3 = cos theta psi', cos phi w2 - sin phi w3 = theta',
 *    phi' = w1 + sin theta psi'.
 * 2. Position: the mass centre's inertial velocity is R v.
 * 3. Euler's equations about the mass centre, in body axes (I constant there):
 *    dH/dt = I w' + w x I w = tau + r x F (gravity acts at the mass centre: no moment).
 * 4. Newton: d(R v)/dt = R (v' + w x v), so m (v' + w x v) = F + R^T m g.
 */
#include "free_body_ref.h"

#include <math.h>

#include "kane_vec.h"

static const double gimbal_tol = 1e-12;
static const double solve_tol = 1e-13;

void free_body_ref_rotation(const double q[6], double R[9])
{
    double Rz[9], Ry[9], Rx[9], T[9];
    km_rotz(q[3], Rz);
    km_roty(q[4], Ry);
    km_rotx(q[5], Rx);
    km_mul(Rz, Ry, T);
    km_mul(T, Rx, R);
}

int free_body_ref_kinematics(const double x[12], double qdot[6])
{
    const double ct = cos(x[4]), st = sin(x[4]), cp = cos(x[5]), sp = sin(x[5]);
    const double w2 = x[7], w3 = x[8];
    double R[9], a;
    if (!(fabs(ct) > gimbal_tol))
        return FREE_BODY_REF_ERR_SINGULAR;
    free_body_ref_rotation(x, R);
    km_mul_vec(R, &x[9], qdot);
    a = sp * w2 + cp * w3; /* cos theta psi' */
    qdot[3] = a / ct;
    qdot[4] = cp * w2 - sp * w3;
    qdot[5] = x[6] + st * a / ct;
    return FREE_BODY_REF_OK;
}

void free_body_ref_mass_forcing(const free_body_ref_params *p, const double x[12], double M[36],
                                double f[6])
{
    const double *w = &x[6], *v = &x[9];
    double R[9], Iw[3], wxIw[3], rxF[3], gb[3], wxv[3];
    int i, j;
    km_mul_vec(p->I, w, Iw);
    kv_cross(w, Iw, wxIw);
    kv_cross(p->r, p->F, rxF);
    free_body_ref_rotation(x, R);
    km_mul_tvec(R, p->g, gb);
    kv_cross(w, v, wxv);
    for (i = 0; i < 36; ++i)
        M[i] = 0.0;
    for (i = 0; i < 3; ++i) {
        for (j = 0; j < 3; ++j)
            M[6 * i + j] = p->I[3 * i + j];
        M[6 * (3 + i) + 3 + i] = p->m;
        f[i] = p->tau[i] + rxF[i] - wxIw[i];
        f[3 + i] = p->F[i] + p->m * (gb[i] - wxv[i]);
    }
}

int free_body_ref_rhs(const free_body_ref_params *p, const double x[12], double xdot[12])
{
    double qdot[6], M[36], f[6], wdot[3];
    int i;
    if (!(fabs(p->m) > 0.0) || free_body_ref_kinematics(x, qdot) != FREE_BODY_REF_OK)
        return FREE_BODY_REF_ERR_SINGULAR;
    free_body_ref_mass_forcing(p, x, M, f);
    if (km_solve(p->I, f, solve_tol, wdot) != 0) /* the rotational block of M is I */
        return FREE_BODY_REF_ERR_SINGULAR;
    for (i = 0; i < 6; ++i)
        xdot[i] = qdot[i];
    for (i = 0; i < 3; ++i) {
        xdot[6 + i] = wdot[i];
        xdot[9 + i] = f[3 + i] / p->m;
    }
    return FREE_BODY_REF_OK;
}

double free_body_ref_kinetic_energy(const free_body_ref_params *p, const double x[12])
{
    double Iw[3];
    km_mul_vec(p->I, &x[6], Iw);
    return 0.5 * p->m * kv_dot(&x[9], &x[9]) + 0.5 * kv_dot(&x[6], Iw);
}

double free_body_ref_energy(const free_body_ref_params *p, const double x[12])
{
    return free_body_ref_kinetic_energy(p, x) - p->m * kv_dot(p->g, x);
}

void free_body_ref_linear_momentum(const free_body_ref_params *p, const double x[12], double L[3])
{
    double R[9];
    free_body_ref_rotation(x, R);
    km_mul_vec(R, &x[9], L);
    L[0] *= p->m;
    L[1] *= p->m;
    L[2] *= p->m;
}

void free_body_ref_central_angular_momentum(const free_body_ref_params *p, const double x[12],
                                            double H[3])
{
    double R[9], Iw[3];
    free_body_ref_rotation(x, R);
    km_mul_vec(p->I, &x[6], Iw);
    km_mul_vec(R, Iw, H);
}
