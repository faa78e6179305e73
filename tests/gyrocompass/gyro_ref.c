/* The gyrocompass reference: Lagrangian, Routhian, Euler-Lagrange equations (gyro_ref.h). */
#include "gyro_ref.h"
#include "gyro_linalg.h"

#include <string.h>

#define GYRO_PI 3.14159265358979323846

/* Section 3.1.3 (from the paper's reference (5)): J = 10.89 gw cm s^2, J_y1 = 40.13 gw cm s^2,
 * 2 C1 cos(e0) = 1.585e5 gw cm s, l P = 6.675e3 gw cm, 2 k l1^2 (1 - l0/l2) = 140 gw cm,
 * e0 = 45 deg, C11..C44 = 1e5 gw cm s; v in m/s converted to cm/s. Not given by the paper and
 * not in the reduced linear equations except through the products above: J_x1 (chosen as
 * 2 J_y1, a thin disc; it drops out of the Routh-reduced equations), the spring's l0, l1, l2
 * (l1 = 1 cm, l2 = 2 cm, l0 = 1 cm, k = 140 gw/cm give 140), m l = P l / g with
 * g = 981 cm/s^2, R = 6.371e8 cm, w_e = 7.292115e-5 rad/s. */
void gyro_paper_params(gyro_params *p, double xi, double v, double K, int damped)
{
    int i;
    memset(p, 0, sizeof *p);
    p->J = 10.89;
    p->Jy1 = p->Jz1 = p->Jy2 = p->Jz2 = 40.13;
    p->Jx1 = p->Jx2 = 2.0 * 40.13;
    p->e0 = GYRO_PI / 4.0;
    p->C1 = p->C2 = 1.585e5 / (2.0 * cos(p->e0));
    p->Pl = 6.675e3;
    p->ml = p->Pl / 981.0;
    p->k = 140.0;
    p->l0 = 1.0;
    p->l1 = 1.0;
    p->l2 = 2.0;
    gyro_base_motion(7.292115e-5, xi, 100.0 * v, K, 6.371e8, p->wb, p->ab);
    for (i = 0; i < 4; ++i)
        p->damp[i] = damped ? 1e5 : 0.0;
}

void gyro_base_motion(double we, double xi, double v, double K, double R, double wb[3], double ab[3])
{
    double vrel[3] = { v * cos(K), -v * sin(K), 0.0 };
    double w[3];
    wb[0] = we * cos(xi) + v * sin(K) / R;
    wb[1] = v * cos(K) / R;
    wb[2] = we * sin(xi) + v * sin(K) * tan(xi) / R;
    /* 2 w_e + rho = 2 w_b - rho... written out: w_e = [w1, 0, w2], rho = w_b - w_e */
    w[0] = wb[0] + we * cos(xi);
    w[1] = wb[1];
    w[2] = wb[2] + we * sin(xi);
    ab[0] = w[1] * vrel[2] - w[2] * vrel[1];
    ab[1] = w[2] * vrel[0] - w[0] * vrel[2];
    ab[2] = w[0] * vrel[1] - w[1] * vrel[0];
}

/* Table 1: the gyrosphere's angular velocity in its own axes, w = R^T w_b + relative rates, with
 * the rows of Table 1 (Ox, Oy, Oz in X0 Y0 Z0) and alphadot along Z0, thetadot along the
 * once-turned y axis, gammadot along x. */
static void sphere_omega(const gyro_params *p, const gyro_hd *th, const gyro_hd *ga, const gyro_hd *al,
                         const gyro_hd *thd, const gyro_hd *gad, const gyro_hd *ald, gyro_hd w[3])
{
    gyro_hd st = hd_sin(*th), ct = hd_cos(*th), sg = hd_sin(*ga), cg = hd_cos(*ga);
    gyro_hd sa = hd_sin(*al), ca = hd_cos(*al);
    gyro_hd X = hd_const(p->wb[0]), Y = hd_const(p->wb[1]), Z = hd_addc(*ald, p->wb[2]);
    /* rows of Table 1 */
    gyro_hd x0 = hd_mul(ct, ca), x1 = hd_mul(ct, sa), x2 = hd_scale(-1.0, st);
    gyro_hd y0 = hd_add(hd_scale(-1.0, hd_mul(cg, sa)), hd_mul(hd_mul(sg, st), ca));
    gyro_hd y1 = hd_add(hd_mul(cg, ca), hd_mul(hd_mul(sg, st), sa));
    gyro_hd y2 = hd_mul(sg, ct);
    gyro_hd z0 = hd_add(hd_mul(sa, sg), hd_mul(hd_mul(cg, st), ca));
    gyro_hd z1 = hd_sub(hd_mul(hd_mul(cg, st), sa), hd_mul(sg, ca));
    gyro_hd z2 = hd_mul(cg, ct);
    w[0] = hd_add(*gad, hd_add(hd_add(hd_mul(X, x0), hd_mul(Y, x1)), hd_mul(Z, x2)));
    w[1] = hd_add(hd_mul(*thd, cg), hd_add(hd_add(hd_mul(X, y0), hd_mul(Y, y1)), hd_mul(Z, y2)));
    w[2] = hd_add(hd_scale(-1.0, hd_mul(*thd, sg)), hd_add(hd_add(hd_mul(X, z0), hd_mul(Y, z1)), hd_mul(Z, z2)));
}

/* A rotor's casing components: the sphere's w turned by rotz(sgn (e0 + phi)), plus
 * sgn phidot about z (sgn = -1 rotor 1, +1 rotor 2). */
static void casing_omega(const gyro_params *p, const gyro_hd w[3], const gyro_hd *ph, const gyro_hd *phd,
                         double sgn, gyro_hd c[3])
{
    gyro_hd b = hd_addc(*ph, p->e0);
    gyro_hd cb = hd_cos(b), sb = hd_scale(sgn, hd_sin(b));
    c[0] = hd_add(hd_mul(w[0], cb), hd_mul(w[1], sb));
    c[1] = hd_sub(hd_mul(w[1], cb), hd_mul(w[0], sb));
    c[2] = hd_add(w[2], hd_scale(sgn, *phd));
}

/* 2 T of a rotor with spin angle s, spin rate sd over its casing, inertias in spinning axes */
static gyro_hd rotor_2T(const gyro_hd c[3], const gyro_hd *s, const gyro_hd *sd, double Jx, double Jy, double Jz)
{
    gyro_hd cs = hd_cos(*s), ss = hd_sin(*s);
    gyro_hd wx = hd_add(*sd, c[0]);
    gyro_hd wy = hd_add(hd_mul(cs, c[1]), hd_mul(ss, c[2]));
    gyro_hd wz = hd_sub(hd_mul(cs, c[2]), hd_mul(ss, c[1]));
    return hd_add(hd_add(hd_scale(Jx, hd_sq(wx)), hd_scale(Jy, hd_sq(wy))), hd_scale(Jz, hd_sq(wz)));
}

/* V1 + V2 + V3 */
static gyro_hd potential(const gyro_params *p, const gyro_hd *th, const gyro_hd *ga, const gyro_hd *al,
                         const gyro_hd *ph)
{
    gyro_hd st = hd_sin(*th), ct = hd_cos(*th), sg = hd_sin(*ga), cg = hd_cos(*ga);
    gyro_hd sa = hd_sin(*al), ca = hd_cos(*al);
    /* Oz in X0 Y0 Z0 (third row of Table 1): the centre of gravity is at -l Oz */
    gyro_hd z0 = hd_add(hd_mul(sa, sg), hd_mul(hd_mul(cg, st), ca));
    gyro_hd z1 = hd_sub(hd_mul(hd_mul(cg, st), sa), hd_mul(sg, ca));
    gyro_hd z2 = hd_mul(cg, ct);
    gyro_hd v1 = hd_scale(-p->Pl, z2);
    gyro_hd s = hd_sqrt(hd_addc(hd_scale(p->l1 * p->l1, hd_sq(*ph)), p->l2 * p->l2));
    gyro_hd v2 = hd_scale(p->k, hd_sq(hd_addc(s, -p->l0)));
    /* the inertial force -m a_b at the centre of gravity: V3 = m a_b . r = -m l a_b . Oz */
    gyro_hd v3 = hd_scale(-p->ml, hd_add(hd_add(hd_scale(p->ab[0], z0), hd_scale(p->ab[1], z1)),
                                          hd_scale(p->ab[2], z2)));
    return hd_add(hd_add(v1, v2), v3);
}

/* 2 T of the sphere and the casing components of both rotors */
static gyro_hd sphere_and_casings(const gyro_params *p, const gyro_hd q[GYRO_NQ], const gyro_hd qd[GYRO_NQ],
                                  gyro_hd c1[3], gyro_hd c2[3])
{
    gyro_hd w[3];
    sphere_omega(p, &q[2], &q[3], &q[4], &qd[2], &qd[3], &qd[4], w);
    casing_omega(p, w, &q[5], &qd[5], -1.0, c1);
    casing_omega(p, w, &q[5], &qd[5], 1.0, c2);
    return hd_scale(p->J, hd_add(hd_add(hd_sq(w[0]), hd_sq(w[1])), hd_sq(w[2])));
}

gyro_hd gyro_lagrangian(const gyro_params *p, const gyro_hd q[GYRO_NQ], const gyro_hd qd[GYRO_NQ], gyro_hd t)
{
    gyro_hd c1[3], c2[3], T2;
    (void)t;
    T2 = sphere_and_casings(p, q, qd, c1, c2);
    T2 = hd_add(T2, rotor_2T(c1, &q[0], &qd[0], p->Jx1, p->Jy1, p->Jz1));
    T2 = hd_add(T2, rotor_2T(c2, &q[1], &qd[1], p->Jx2, p->Jy2, p->Jz2));
    return hd_sub(hd_scale(0.5, T2), potential(p, &q[2], &q[3], &q[4], &q[5]));
}

gyro_hd gyro_routhian(const gyro_params *p, const gyro_hd qr[GYRO_NR], const gyro_hd qdr[GYRO_NR], gyro_hd t)
{
    gyro_hd q[GYRO_NQ], qd[GYRO_NQ], c1[3], c2[3];
    int i;
    q[0] = q[1] = hd_const(0.0);
    for (i = 0; i < GYRO_NR; ++i) {
        q[i + 2] = qr[i];
        qd[i + 2] = qdr[i];
    }
    /* J_x w_x = C with w_x = phidot + casing x component */
    sphere_and_casings(p, q, qd, c1, c2);
    qd[0] = hd_sub(hd_const(p->C1 / p->Jx1), c1[0]);
    qd[1] = hd_sub(hd_const(p->C2 / p->Jx2), c2[0]);
    return hd_sub(gyro_lagrangian(p, q, qd, t), hd_add(hd_scale(p->C1, qd[0]), hd_scale(p->C2, qd[1])));
}

void gyro_cyclic_rates(const gyro_params *p, const double qr[GYRO_NR], const double qdr[GYRO_NR], double rates[2])
{
    gyro_hd q[GYRO_NQ], qd[GYRO_NQ], c1[3], c2[3];
    int i;
    for (i = 0; i < GYRO_NQ; ++i)
        q[i] = qd[i] = hd_const(0.0);
    for (i = 0; i < GYRO_NR; ++i) {
        q[i + 2] = hd_const(qr[i]);
        qd[i + 2] = hd_const(qdr[i]);
    }
    sphere_and_casings(p, q, qd, c1, c2);
    rates[0] = p->C1 / p->Jx1 - c1[0].a;
    rates[1] = p->C2 / p->Jx2 - c2[0].a;
}

/* Euler-Lagrange terms of a Lagrangian of n coordinates (n <= GYRO_NQ) by hyper-duals.
 * Variables are ordered q (n), qd (n), t. */
typedef gyro_hd (*gyro_lag_fn)(const gyro_params *, const gyro_hd *, const gyro_hd *, gyro_hd);

static gyro_hd eval_dir(gyro_lag_fn L, const gyro_params *p, int n, const double *q, const double *qd,
                        double t, const double *u, const double *w)
{
    gyro_hd hq[GYRO_NQ], hqd[GYRO_NQ];
    int i;
    for (i = 0; i < n; ++i) {
        hq[i] = hd_var(q[i], u[i], w[i]);
        hqd[i] = hd_var(qd[i], u[n + i], w[n + i]);
    }
    return L(p, hq, hqd, hd_var(t, u[2 * n], w[2 * n]));
}

/* M = d2L/dqd2; f = dL/dq - d2L/dqd dq qd - d2L/dqd dt (without dissipation); mom = dL/dqd */
static void el_terms(gyro_lag_fn L, const gyro_params *p, int n, const double *q, const double *qd, double t,
                     double *M, double *f, double *mom)
{
    double u[2 * GYRO_NQ + 1], w[2 * GYRO_NQ + 1];
    int i, j, nv = 2 * n + 1;
    for (i = 0; i < n; ++i) {
        gyro_hd r;
        memset(u, 0, sizeof u);
        memset(w, 0, sizeof w);
        u[i] = 1.0;
        f[i] = eval_dir(L, p, n, q, qd, t, u, w).b;
        u[i] = 0.0;
        u[n + i] = 1.0;
        for (j = 0; j < n; ++j)
            w[j] = qd[j];
        w[2 * n] = 1.0;
        r = eval_dir(L, p, n, q, qd, t, u, w);
        f[i] -= r.d;
        if (mom)
            mom[i] = r.b;
        for (j = 0; j < nv; ++j)
            w[j] = 0.0;
        for (j = 0; j <= i; ++j) {
            w[n + j] = 1.0;
            M[i * n + j] = M[j * n + i] = eval_dir(L, p, n, q, qd, t, u, w).d;
            w[n + j] = 0.0;
        }
    }
}

static void to_hd(int n, const double *x, gyro_hd *h)
{
    int i;
    for (i = 0; i < n; ++i)
        h[i] = hd_const(x[i]);
}

double gyro_energy(const gyro_params *p, const double q[GYRO_NQ], const double qd[GYRO_NQ])
{
    gyro_hd hq[GYRO_NQ], hqd[GYRO_NQ], c1[3], c2[3], T2;
    to_hd(GYRO_NQ, q, hq);
    to_hd(GYRO_NQ, qd, hqd);
    T2 = sphere_and_casings(p, hq, hqd, c1, c2);
    T2 = hd_add(T2, rotor_2T(c1, &hq[0], &hqd[0], p->Jx1, p->Jy1, p->Jz1));
    T2 = hd_add(T2, rotor_2T(c2, &hq[1], &hqd[1], p->Jx2, p->Jy2, p->Jz2));
    return 0.5 * T2.a + potential(p, &hq[2], &hq[3], &hq[4], &hq[5]).a;
}

void gyro_momenta(const gyro_params *p, const double q[GYRO_NQ], const double qd[GYRO_NQ], double pq[GYRO_NQ])
{
    double M[GYRO_NQ * GYRO_NQ], f[GYRO_NQ];
    el_terms(gyro_lagrangian, p, GYRO_NQ, q, qd, 0.0, M, f, pq);
}

double gyro_jacobi(const gyro_params *p, const double q[GYRO_NQ], const double qd[GYRO_NQ])
{
    double pq[GYRO_NQ], h;
    gyro_hd hq[GYRO_NQ], hqd[GYRO_NQ];
    int i;
    gyro_momenta(p, q, qd, pq);
    to_hd(GYRO_NQ, q, hq);
    to_hd(GYRO_NQ, qd, hqd);
    h = -gyro_lagrangian(p, hq, hqd, hd_const(0.0)).a;
    for (i = 0; i < GYRO_NQ; ++i)
        h += qd[i] * pq[i];
    return h;
}

/* copies M, f out (when asked) and solves M qdd = f */
static int finish(int n, double *Mw, const double *fw, double *M, double *f, double *qdd)
{
    int i;
    for (i = 0; i < n * n && M; ++i)
        M[i] = Mw[i];
    for (i = 0; i < n; ++i) {
        if (f)
            f[i] = fw[i];
        qdd[i] = fw[i];
    }
    return mech_solve(n, Mw, qdd) ? -1 : 0;
}

int gyro_full(const gyro_params *p, const double q[GYRO_NQ], const double qd[GYRO_NQ], double t,
              double qdd[GYRO_NQ], double M[GYRO_NQ * GYRO_NQ], double f[GYRO_NQ])
{
    double Mw[GYRO_NQ * GYRO_NQ], fw[GYRO_NQ];
    int i;
    el_terms(gyro_lagrangian, p, GYRO_NQ, q, qd, t, Mw, fw, NULL);
    for (i = 0; i < GYRO_NR; ++i)
        fw[i + 2] -= p->damp[i] * qd[i + 2];
    return finish(GYRO_NQ, Mw, fw, M, f, qdd);
}

int gyro_reduced_schur(const gyro_params *p, const double qr[GYRO_NR], const double qdr[GYRO_NR], double t,
                       double qdd[GYRO_NR], double Mr[GYRO_NR * GYRO_NR], double fr[GYRO_NR])
{
    double q[GYRO_NQ] = { 0.0 }, qd[GYRO_NQ], M[GYRO_NQ * GYRO_NQ], f[GYRO_NQ], acc[GYRO_NQ];
    double Mcc[4], X[2 * (GYRO_NR + 1)], S[GYRO_NR * GYRO_NR], g[GYRO_NR];
    int i, j, k;
    gyro_cyclic_rates(p, qr, qdr, qd);
    for (i = 0; i < GYRO_NR; ++i) {
        q[i + 2] = qr[i];
        qd[i + 2] = qdr[i];
    }
    if (gyro_full(p, q, qd, t, acc, M, f) != 0)
        return -1;
    /* X = Mcc^-1 [Mcr fc]: columns 0..3 Mcr, column 4 fc */
    for (j = 0; j <= GYRO_NR; ++j) {
        double col[2];
        for (i = 0; i < 2; ++i)
            col[i] = j < GYRO_NR ? M[i * GYRO_NQ + j + 2] : f[i];
        Mcc[0] = M[0];
        Mcc[1] = M[1];
        Mcc[2] = M[GYRO_NQ];
        Mcc[3] = M[GYRO_NQ + 1];
        if (mech_solve(2, Mcc, col) != 0)
            return -1;
        X[j] = col[0];
        X[GYRO_NR + 1 + j] = col[1];
    }
    for (i = 0; i < GYRO_NR; ++i) {
        g[i] = f[i + 2];
        for (k = 0; k < 2; ++k)
            g[i] -= M[(i + 2) * GYRO_NQ + k] * X[k * (GYRO_NR + 1) + GYRO_NR];
        for (j = 0; j < GYRO_NR; ++j) {
            S[i * GYRO_NR + j] = M[(i + 2) * GYRO_NQ + j + 2];
            for (k = 0; k < 2; ++k)
                S[i * GYRO_NR + j] -= M[(i + 2) * GYRO_NQ + k] * X[k * (GYRO_NR + 1) + j];
        }
    }
    return finish(GYRO_NR, S, g, Mr, fr, qdd);
}

int gyro_reduced_routh(const gyro_params *p, const double qr[GYRO_NR], const double qdr[GYRO_NR], double t,
                       double qdd[GYRO_NR])
{
    double M[GYRO_NR * GYRO_NR];
    int i;
    el_terms(gyro_routhian, p, GYRO_NR, qr, qdr, t, M, qdd, NULL);
    for (i = 0; i < GYRO_NR; ++i)
        qdd[i] -= p->damp[i] * qdr[i];
    return mech_solve(GYRO_NR, M, qdd) ? -1 : 0;
}

void gyro_linearize(const gyro_params *p, const double qr0[GYRO_NR], double M[16], double C[16],
                    double K[16], double Q[4])
{
    double zero[GYRO_NR] = { 0.0 }, u[2 * GYRO_NR + 1], w[2 * GYRO_NR + 1], G[16];
    int i, j, n = GYRO_NR;
    for (i = 0; i < n; ++i)
        for (j = 0; j < n; ++j) {
            memset(u, 0, sizeof u);
            memset(w, 0, sizeof w);
            u[n + i] = 1.0;
            w[n + j] = 1.0;
            M[i * n + j] = eval_dir(gyro_routhian, p, n, qr0, zero, 0.0, u, w).d;
            w[n + j] = 0.0;
            w[j] = 1.0;
            G[i * n + j] = eval_dir(gyro_routhian, p, n, qr0, zero, 0.0, u, w).d; /* d2R/dqd_i dq_j */
            u[n + i] = 0.0;
            u[i] = 1.0;
            K[i * n + j] = -eval_dir(gyro_routhian, p, n, qr0, zero, 0.0, u, w).d;
            if (j == 0)
                Q[i] = eval_dir(gyro_routhian, p, n, qr0, zero, 0.0, u, w).b;
        }
    for (i = 0; i < n; ++i)
        for (j = 0; j < n; ++j)
            C[i * n + j] = G[i * n + j] - G[j * n + i] + (i == j ? p->damp[i] : 0.0);
}

int gyro_equilibrium(const gyro_params *p, double qr[GYRO_NR])
{
    double M[16], C[16], K[16], Q[4];
    int it, i;
    for (it = 1; it <= 50; ++it) {
        double step = 0.0;
        gyro_linearize(p, qr, M, C, K, Q);
        if (mech_solve(GYRO_NR, K, Q) != 0)
            return -1;
        for (i = 0; i < GYRO_NR; ++i) {
            qr[i] += Q[i];
            step = fmax(step, fabs(Q[i]));
        }
        if (step < 1e-14)
            return it;
    }
    return -1;
}

void gyro_state_jacobian(const gyro_params *p, const double qr0[GYRO_NR], double A[64])
{
    static const double w[4] = { 1.0, -8.0, 8.0, -1.0 }, off[4] = { -2.0, -1.0, 1.0, 2.0 };
    double M[16], C[16], K[16], Q[4], qdd[4], Mw[16], q[GYRO_NR], Ms[16], dMq[16], h = 1e-3;
    int i, j, k, s;
    gyro_linearize(p, qr0, M, C, K, Q);
    memcpy(Mw, M, sizeof Mw);
    memcpy(qdd, Q, sizeof qdd);
    mech_solve(GYRO_NR, Mw, qdd);
    /* column j of the q block: K e_j + (dM/dq_j) qdd */
    for (j = 0; j < GYRO_NR; ++j) {
        double col[GYRO_NR] = { 0.0 };
        for (s = 0; s < 4; ++s) {
            memcpy(q, qr0, sizeof q);
            q[j] += off[s] * h;
            gyro_linearize(p, q, Ms, C, K, Q);
            for (i = 0; i < GYRO_NR; ++i)
                for (k = 0; k < GYRO_NR; ++k)
                    col[i] += w[s] * Ms[i * GYRO_NR + k] * qdd[k] / (12.0 * h);
        }
        for (i = 0; i < GYRO_NR; ++i)
            dMq[i * GYRO_NR + j] = col[i];
    }
    gyro_linearize(p, qr0, M, C, K, Q);
    memset(A, 0, 64 * sizeof A[0]);
    for (j = 0; j < GYRO_NR; ++j) {
        A[j * 8 + 4 + j] = 1.0;
        for (k = 0; k < 2; ++k) {
            double col[GYRO_NR];
            memcpy(Mw, M, sizeof Mw);
            for (i = 0; i < GYRO_NR; ++i)
                col[i] = k == 0 ? -(K[i * GYRO_NR + j] + dMq[i * GYRO_NR + j]) : -C[i * GYRO_NR + j];
            mech_solve(GYRO_NR, Mw, col);
            for (i = 0; i < GYRO_NR; ++i)
                A[(4 + i) * 8 + 4 * k + j] = col[i];
        }
    }
}
