/* aba_planar.c - hand-written ABA and CRBA + Cholesky of the planar n-link pendulum
 * (aba_handwritten.h). Planar spatial vectors: motion (w, vx, vy), force (n, fx, fy), in the axes
 * of body i, whose origin is joint i. Body i's parent is body i - 1; joint i sits at (0, -L) in the
 * parent's axes (L = l_{i-1}, 0 for the first joint) and turns by q_i about z, so a parent vector
 * reaches body i's axes rotated by -q_i. Body i's inertia is a point mass m_i at (0, -l_i):
 * [[m l^2, m l, 0], [m l, m, 0], [0, 0, m]]. Gravity is the base's acceleration (0, 0, g). */
#include "aba_handwritten.h"

#define N ABH_N

/* A symmetric planar spatial inertia (or articulated inertia): [[a00 a01 a02] [a01 a11 a12]
 * [a02 a12 a22]]. */
typedef struct planar_inertia {
    double a00, a01, a02, a11, a12, a22;
} planar_inertia;

/* Adds X^T I X to *out, with X the transform from the parent into body i (cosine c and sine s of
 * q_i, joint offset L): I is rotated into the parent's axes, then shifted from the joint to the
 * parent's origin by d = (L, 0) (the motion at the joint is (w, v + w d)). */
static void planar_inertia_to_parent(const planar_inertia *I, double c, double s, double L, planar_inertia *out)
{
    double h1 = c * I->a01 - s * I->a02, h2 = s * I->a01 + c * I->a02;
    double cc = c * c, ss = s * s, cs = c * s;
    double c11 = cc * I->a11 - 2.0 * cs * I->a12 + ss * I->a22;
    double c12 = cs * (I->a11 - I->a22) + (cc - ss) * I->a12;
    double c22 = ss * I->a11 + 2.0 * cs * I->a12 + cc * I->a22;
    out->a00 += I->a00 + L * (2.0 * h1 + L * c11);
    out->a01 += h1 + L * c11;
    out->a02 += h2 + L * c12;
    out->a11 += c11;
    out->a12 += c12;
    out->a22 += c22;
}

/* Force (n, fx, fy) of body i into its parent's axes and origin, added to f. */
static void planar_force_to_parent(double n, double fx, double fy, double c, double s, double L, double *f)
{
    double px = c * fx - s * fy, py = s * fx + c * fy;
    f[0] += n + L * px;
    f[1] += px;
    f[2] += py;
}

/* Motion (w, vx, vy) of the parent into body i's axes at joint i. */
static void planar_motion_to_child(const double *v, double c, double s, double L, double *out)
{
    double x = v[1] + v[0] * L, y = v[2];
    out[0] = v[0];
    out[1] = c * x + s * y;
    out[2] = -s * x + c * y;
}

/* The velocity pass both algorithms share: cosines, sines and joint offsets, body velocities v,
 * the velocity-product accelerations cb = v x (S qd) and the bias forces pb = v x* (I v). */
static void planar_velocities(const double *q, const double *qd, const abh_params *p, double (*cs)[3],
                              double (*cb)[3], double (*pb)[3])
{
    double v[3] = {0.0, 0.0, 0.0};
    int i;
    for (i = 0; i < N; ++i) {
        double m = p->m[i], l = p->l[i], h1, h2;
        cs[i][0] = cos(q[i]);
        cs[i][1] = sin(q[i]);
        cs[i][2] = i > 0 ? p->l[i - 1] : 0.0;
        planar_motion_to_child(v, cs[i][0], cs[i][1], cs[i][2], v);
        v[0] += qd[i];
        cb[i][0] = 0.0;
        cb[i][1] = v[2] * qd[i];
        cb[i][2] = -v[1] * qd[i];
        /* the point mass's momentum I v = (l h1, h1, h2), then v x* (I v) */
        h1 = m * (v[1] + l * v[0]);
        h2 = m * v[2];
        pb[i][0] = v[1] * h2 - v[2] * h1;
        pb[i][1] = -v[0] * h2;
        pb[i][2] = v[0] * h1;
    }
}

static void planar_point_mass(double m, double l, planar_inertia *I)
{
    I->a00 = m * l * l;
    I->a01 = m * l;
    I->a02 = 0.0;
    I->a11 = m;
    I->a12 = 0.0;
    I->a22 = m;
}

void abh_planar_aba(const double *q, const double *qd, const abh_params *p, double *qdd)
{
    double cs[N][3], cb[N][3], pa[N][3], U[N][3], D[N], u[N], a[3];
    planar_inertia IA[N];
    int i;
    planar_velocities(q, qd, p, cs, cb, pa);
    for (i = 0; i < N; ++i)
        planar_point_mass(p->m[i], p->l[i], &IA[i]);
    for (i = N - 1; i >= 0; --i) {
        const planar_inertia *A = &IA[i];
        double d = A->a00, inv = 1.0 / d, ui = -pa[i][0];
        planar_inertia Ia;
        U[i][0] = d;
        U[i][1] = A->a01;
        U[i][2] = A->a02;
        D[i] = d;
        u[i] = ui;
        if (i == 0)
            break;
        /* Ia = IA - U U^T / D: its first row and column vanish, and so does pa[0] */
        Ia.a00 = Ia.a01 = Ia.a02 = 0.0;
        Ia.a11 = A->a11 - A->a01 * A->a01 * inv;
        Ia.a12 = A->a12 - A->a01 * A->a02 * inv;
        Ia.a22 = A->a22 - A->a02 * A->a02 * inv;
        planar_inertia_to_parent(&Ia, cs[i][0], cs[i][1], cs[i][2], &IA[i - 1]);
        planar_force_to_parent(0.0,
                               pa[i][1] + Ia.a11 * cb[i][1] + Ia.a12 * cb[i][2] + A->a01 * ui * inv,
                               pa[i][2] + Ia.a12 * cb[i][1] + Ia.a22 * cb[i][2] + A->a02 * ui * inv,
                               cs[i][0], cs[i][1], cs[i][2], pa[i - 1]);
    }
    a[0] = 0.0;
    a[1] = 0.0;
    a[2] = p->g;
    for (i = 0; i < N; ++i) {
        planar_motion_to_child(a, cs[i][0], cs[i][1], cs[i][2], a);
        a[1] += cb[i][1];
        a[2] += cb[i][2];
        qdd[i] = (u[i] - U[i][0] * a[0] - U[i][1] * a[1] - U[i][2] * a[2]) / D[i];
        a[0] += qdd[i];
    }
}

void abh_planar_crba(const double *q, const double *qd, const abh_params *p, double *qdd)
{
    double cs[N][3], cb[N][3], pb[N][3], f[N][3], M[N * N], a[3];
    planar_inertia Ic[N];
    int i, j;
    planar_velocities(q, qd, p, cs, cb, pb);
    /* recursive Newton-Euler with qdd = 0: the bias forces C(q, qd) + gravity */
    a[0] = 0.0;
    a[1] = 0.0;
    a[2] = p->g;
    for (i = 0; i < N; ++i) {
        double m = p->m[i], l = p->l[i], f1;
        planar_motion_to_child(a, cs[i][0], cs[i][1], cs[i][2], a);
        a[1] += cb[i][1];
        a[2] += cb[i][2];
        f1 = m * (a[1] + l * a[0]);
        f[i][0] = l * f1 + pb[i][0];
        f[i][1] = f1 + pb[i][1];
        f[i][2] = m * a[2] + pb[i][2];
    }
    for (i = N - 1; i >= 0; --i) {
        qdd[i] = -f[i][0];
        if (i > 0)
            planar_force_to_parent(f[i][0], f[i][1], f[i][2], cs[i][0], cs[i][1], cs[i][2], f[i - 1]);
    }
    /* composite inertias, and the columns of M from them */
    for (i = 0; i < N; ++i)
        planar_point_mass(p->m[i], p->l[i], &Ic[i]);
    for (i = N - 1; i >= 0; --i) {
        double F[3];
        F[0] = Ic[i].a00;
        F[1] = Ic[i].a01;
        F[2] = Ic[i].a02;
        M[i * N + i] = F[0];
        for (j = i; j > 0; --j) {
            double G[3] = {0.0, 0.0, 0.0};
            planar_force_to_parent(F[0], F[1], F[2], cs[j][0], cs[j][1], cs[j][2], G);
            F[0] = G[0];
            F[1] = G[1];
            F[2] = G[2];
            M[(j - 1) * N + i] = M[i * N + (j - 1)] = F[0];
        }
        if (i > 0)
            planar_inertia_to_parent(&Ic[i], cs[i][0], cs[i][1], cs[i][2], &Ic[i - 1]);
    }
    eom_bench_cholesky_solve(M, qdd, qdd, N);
}
