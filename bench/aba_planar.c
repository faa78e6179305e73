/* aba_planar.c - hand-written ABA and CRBA + Cholesky of the planar n-link pendulum
 * (aba_handwritten.h), in ground coordinates (Featherstone, "Rigid Body Dynamics Algorithms",
 * the algorithms with every spatial quantity in the base's axes about its origin): no coordinate
 * transforms between bodies at all, since every motion subspace is known in ground coordinates.
 * Planar spatial vectors: motion (w, vx, vy) of the point at the origin, force (n, fx, fy) with n
 * about the origin. Joint i at J_i turns about z: S_i = (1, J_iy, -J_ix). Body i is the point
 * mass m_i at P_i = J_i + l_i (sin th_i, -cos th_i), th_i = q_1 + ... + q_i, J_{i+1} = P_i; its
 * inertia about the origin [[m |P|^2, -m Py, m Px], [-m Py, m, 0], [m Px, 0, m]]. Gravity is the
 * base's acceleration (0, 0, g). */
#include "aba_handwritten.h"

#define N ABH_N

/* A symmetric planar spatial inertia (or articulated inertia): [[a00 a01 a02] [a01 a11 a12]
 * [a02 a12 a22]]. */
typedef struct planar_inertia {
    abh_real a00, a01, a02, a11, a12, a22;
} planar_inertia;

/* The pass both algorithms share: motion subspaces S, bob positions P, velocities, the
 * velocity-product accelerations cb = v x (S qd) (cb[0] = 0) and the bias forces
 * pb = v x* (I v). */
static void planar_kinematics(const abh_real *q, const abh_real *qd, const abh_params *p, abh_real (*S)[3],
                              abh_real (*P)[2], abh_real (*cb)[3], abh_real (*pb)[3])
{
    abh_real th = 0.0, jx = 0.0, jy = 0.0, w = 0.0, vx = 0.0, vy = 0.0;
    int i;
    for (i = 0; i < N; ++i) {
        abh_real m = p->m[i], l = p->l[i], h1, h2;
        th += q[i];
        S[i][0] = 1.0;
        S[i][1] = jy;
        S[i][2] = -jx;
        jx += l * ABH_SIN(th);
        jy -= l * ABH_COS(th);
        P[i][0] = jx;
        P[i][1] = jy;
        w += qd[i];
        vx += S[i][1] * qd[i];
        vy += S[i][2] * qd[i];
        /* v x (S qd), S qd = qd (1, Sy, Sz) */
        cb[i][0] = 0.0;
        cb[i][1] = qd[i] * (vy - w * S[i][2]);
        cb[i][2] = qd[i] * (w * S[i][1] - vx);
        /* h = I v; v x* h = (vx h2 - vy h1, -w h2, w h1) */
        h1 = m * (vx - jy * w);
        h2 = m * (vy + jx * w);
        pb[i][0] = vx * h2 - vy * h1;
        pb[i][1] = -w * h2;
        pb[i][2] = w * h1;
    }
}

static void point_mass(abh_real m, const abh_real *P, planar_inertia *I)
{
    I->a00 = m * (P[0] * P[0] + P[1] * P[1]);
    I->a01 = -m * P[1];
    I->a02 = m * P[0];
    I->a11 = m;
    I->a12 = 0.0;
    I->a22 = m;
}

void ABH_FN(abh_planar_aba)(const abh_real *q, const abh_real *qd, const abh_params *p, abh_real *qdd)
{
    abh_real S[N][3], P[N][2], cb[N][3], pa[N][3], U[N][3], Dinv[N], u[N], a0 = 0.0, a1 = 0.0, a2 = p->g;
    planar_inertia IA[N];
    int i;
    planar_kinematics(q, qd, p, S, P, cb, pa);
    for (i = 0; i < N; ++i)
        point_mass(p->m[i], P[i], &IA[i]);
    for (i = N - 1; i >= 0; --i) {
        const planar_inertia *A = &IA[i];
        const abh_real sy = S[i][1], sz = S[i][2];
        abh_real u0 = A->a00 + A->a01 * sy + A->a02 * sz;
        abh_real u1 = A->a01 + A->a11 * sy + A->a12 * sz;
        abh_real u2 = A->a02 + A->a12 * sy + A->a22 * sz;
        abh_real inv = 1.0 / (u0 + u1 * sy + u2 * sz), ui = -(pa[i][0] + pa[i][1] * sy + pa[i][2] * sz), w;
        U[i][0] = u0;
        U[i][1] = u1;
        U[i][2] = u2;
        Dinv[i] = inv;
        u[i] = ui;
        if (i == 0)
            break;
        /* Ia = IA - U U^T / D into the parent; pa + Ia c + U u / D = pa + IA c + U (u - U.c) / D */
        w = (ui - u1 * cb[i][1] - u2 * cb[i][2]) * inv;
        IA[i - 1].a00 += A->a00 - u0 * u0 * inv;
        IA[i - 1].a01 += A->a01 - u0 * u1 * inv;
        IA[i - 1].a02 += A->a02 - u0 * u2 * inv;
        IA[i - 1].a11 += A->a11 - u1 * u1 * inv;
        IA[i - 1].a12 += A->a12 - u1 * u2 * inv;
        IA[i - 1].a22 += A->a22 - u2 * u2 * inv;
        pa[i - 1][0] += pa[i][0] + A->a01 * cb[i][1] + A->a02 * cb[i][2] + u0 * w;
        pa[i - 1][1] += pa[i][1] + A->a11 * cb[i][1] + A->a12 * cb[i][2] + u1 * w;
        pa[i - 1][2] += pa[i][2] + A->a12 * cb[i][1] + A->a22 * cb[i][2] + u2 * w;
    }
    for (i = 0; i < N; ++i) {
        abh_real b1 = a1 + cb[i][1], b2 = a2 + cb[i][2];
        qdd[i] = (u[i] - U[i][0] * a0 - U[i][1] * b1 - U[i][2] * b2) * Dinv[i];
        a0 += qdd[i];
        a1 = b1 + S[i][1] * qdd[i];
        a2 = b2 + S[i][2] * qdd[i];
    }
}

/* The CRBA in double only: its Cholesky solve (eom_bench_cholesky.h) is in double. */
#ifndef ABH_LONG_DOUBLE
void ABH_FN(abh_planar_crba)(const abh_real *q, const abh_real *qd, const abh_params *p, abh_real *qdd)
{
    abh_real S[N][3], P[N][2], cb[N][3], f[N][3], M[N * N], a0 = 0.0, a1 = 0.0, a2 = p->g, F0 = 0.0, F1 = 0.0, F2 = 0.0;
    planar_inertia Ic = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
    int i, j;
    planar_kinematics(q, qd, p, S, P, cb, f);
    /* recursive Newton-Euler with qdd = 0: body forces I a + v x* (I v), summed from the tip */
    for (i = 0; i < N; ++i) {
        abh_real m = p->m[i], fx, fy;
        a1 += cb[i][1];
        a2 += cb[i][2];
        fx = m * (a1 - P[i][1] * a0);
        fy = m * (a2 + P[i][0] * a0);
        f[i][0] += P[i][0] * fy - P[i][1] * fx;
        f[i][1] += fx;
        f[i][2] += fy;
    }
    for (i = N - 1; i >= 0; --i) {
        F0 += f[i][0];
        F1 += f[i][1];
        F2 += f[i][2];
        qdd[i] = -(F0 + S[i][1] * F1 + S[i][2] * F2);
    }
    /* composite inertias (sums: no transforms in ground coordinates); M_ij = S_i . Ic_j S_j, i <= j */
    for (j = N - 1; j >= 0; --j) {
        planar_inertia I;
        abh_real g0, g1, g2;
        point_mass(p->m[j], P[j], &I);
        Ic.a00 += I.a00;
        Ic.a01 += I.a01;
        Ic.a02 += I.a02;
        Ic.a11 += I.a11;
        Ic.a22 += I.a22;
        g0 = Ic.a00 + Ic.a01 * S[j][1] + Ic.a02 * S[j][2];
        g1 = Ic.a01 + Ic.a11 * S[j][1] + Ic.a12 * S[j][2];
        g2 = Ic.a02 + Ic.a12 * S[j][1] + Ic.a22 * S[j][2];
        for (i = 0; i <= j; ++i)
            M[i * N + j] = M[j * N + i] = g0 + S[i][1] * g1 + S[i][2] * g2;
    }
    eom_bench_cholesky_solve(M, qdd, qdd, N);
}
#endif
