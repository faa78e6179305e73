/* rolling_disk_alt.c - Kane's equations for the rolling disk in inertial axes (see
 * rolling_disk_alt.h). Steps, all numeric:
 *
 * 1. R_L = rotz(q1) rotx(q2), R_D = R_L roty(q3); the speeds are u = R_L^T w (w the disk's
 *    angular velocity, inertial). w = q1' n3 + q2' (R_H e1) + q3' (R_L e2), so u = Y qdot with
 *    the columns R_L^T n3, R_L^T R_H e1, e2 of Y; qdot = Y^-1 u by a 3x3 solve.
 * 2. The lean frame's angular velocity W_L = q1' n3 + q2' R_H e1.
 * 3. w = sum_r u_r (R_L e_r): partial angular velocities W_r = R_L e_r. Rolling without slipping
 *    makes the material point at P instantaneously at rest, so v_C = w x rho, rho = C - P =
 *    R_L (0, 0, r): partial velocities V_r = W_r x rho.
 * 4. Accelerations split into the parts along udot and the rest:
 *    alpha = d/dt (R_L u) = sum W_r u_r' + W_L x w          (dR_L/dt = [W_L]x R_L),
 *    a_C = d/dt (w x rho) = alpha x rho + w x (W_L x rho)   (d rho/dt = W_L x rho),
 *    so alpha0 = W_L x w, a0 = alpha0 x rho + w x (W_L x rho).
 * 5. Central inertia in inertial axes I = R_D diag(m r^2/4, m r^2/2, m r^2/4) R_D^T.
 * 6. Kane: sum_s (m V_r.V_s + W_r.I W_s) u_s' = V_r.(m g_vec) - m V_r.a0
 *    - W_r.(I alpha0 + w x I w); the contact force does no work (V of the material point
 *    at P is zero) and drops out.
 */
#include "rolling_disk_alt.h"

#include "kane_vec.h"

static const double solve_tol = 1e-12;

/* Column j of the row-major 3x3 R. */
static void column(const double R[9], int j, double c[3])
{
    c[0] = R[j];
    c[1] = R[3 + j];
    c[2] = R[6 + j];
}

int rolling_disk_alt_mass_forcing(const double p[3], const double x[8], double M[9], double f[3])
{
    const double m = p[0], r = p[1], g = p[2];
    const double n3[3] = {0.0, 0.0, 1.0}, gvec[3] = {0.0, 0.0, -g};
    const double *u = &x[5];
    double RH[9], Rx[9], Ry[9], RL[9], RD[9], Y[9], Yt[9], yc[3], h1[3], tmp[3];
    double qd[3], WL[3], w[3], rho[3], W[3][3], V[3][3], alpha0[3], a0[3], wxrho[3];
    double Iin[9], Ib[9] = {0}, T9[9], RDt[9], Iw[3], wxIw[3], Ia[3], IWs[3];
    const double rho_l[3] = {0.0, 0.0, r};
    int i, j;

    km_rotz(x[2], RH);
    km_rotx(x[3], Rx);
    km_roty(x[4], Ry);
    km_mul(RH, Rx, RL);
    km_mul(RL, Ry, RD);

    /* step 1: Y columns; km_solve takes rows, so build Y^T first and transpose */
    km_mul_tvec(RL, n3, yc);
    Yt[0] = yc[0]; Yt[1] = yc[1]; Yt[2] = yc[2];
    column(RH, 0, h1);
    km_mul_tvec(RL, h1, yc);
    Yt[3] = yc[0]; Yt[4] = yc[1]; Yt[5] = yc[2];
    Yt[6] = 0.0; Yt[7] = 1.0; Yt[8] = 0.0;
    km_transpose(Yt, Y);
    if (km_solve(Y, u, solve_tol, qd) != 0)
        return 2;

    /* step 2 */
    for (i = 0; i < 3; ++i)
        WL[i] = qd[0] * n3[i] + qd[1] * h1[i];

    /* step 3 */
    km_mul_vec(RL, u, w);
    km_mul_vec(RL, rho_l, rho);
    for (j = 0; j < 3; ++j) {
        column(RL, j, W[j]);
        kv_cross(W[j], rho, V[j]);
    }

    /* step 4 */
    kv_cross(WL, w, alpha0);
    kv_cross(alpha0, rho, a0);
    kv_cross(WL, rho, tmp);
    kv_cross(w, tmp, wxrho);
    kv_axpy(a0, 1.0, wxrho, a0);

    /* step 5 */
    Ib[0] = m * r * r / 4.0;
    Ib[4] = m * r * r / 2.0;
    Ib[8] = m * r * r / 4.0;
    km_mul(RD, Ib, T9);
    km_transpose(RD, RDt);
    km_mul(T9, RDt, Iin);

    /* step 6 */
    km_mul_vec(Iin, w, Iw);
    kv_cross(w, Iw, wxIw);
    km_mul_vec(Iin, alpha0, Ia);
    for (i = 0; i < 3; ++i) {
        for (j = 0; j < 3; ++j) {
            km_mul_vec(Iin, W[j], IWs);
            M[3 * i + j] = m * kv_dot(V[i], V[j]) + kv_dot(W[i], IWs);
        }
        f[i] = m * kv_dot(V[i], gvec) - m * kv_dot(V[i], a0) - kv_dot(W[i], Ia) -
               kv_dot(W[i], wxIw);
    }
    return 0;
}

int rolling_disk_alt_udot(const double p[3], const double x[8], double udot[3])
{
    double M[9], f[3];
    if (rolling_disk_alt_mass_forcing(p, x, M, f) != 0 || km_solve(M, f, solve_tol, udot) != 0)
        return 2;
    return 0;
}
