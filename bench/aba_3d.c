/* aba_3d.c - hand-written ABA and CRBA + Cholesky of the 3-D n-link pendulum (aba_handwritten.h).
 * Each universal joint is two revolute joints with a massless body between them: body 2i turns by
 * a_i about x at (0, 0, -L) of body 2i - 1 (L = l_{i-1}, 0 for the first joint), body 2i + 1 by b_i
 * about y at body 2i's origin, and carries the point mass m_i at (0, 0, -l_i). A single-axis joint
 * keeps every transform a plane rotation plus a shift along z, and every motion subspace a unit
 * vector. Spatial vectors: motion (w, v), force (n, f), in a body's axes at its origin; a spatial
 * inertia is [[A, B], [B^T, C]] with A and C symmetric. Gravity is the base's acceleration
 * (0, 0, 0, 0, 0, g). */
#include <stddef.h>

#include "aba_handwritten.h"

#define N ABH_N
#define NB (2 * ABH_N)

#if defined(__GNUC__)
#define ABH_INLINE static inline __attribute__((always_inline))
#else
#define ABH_INLINE static inline
#endif

typedef struct sp_inertia {
    abh_real A[3][3], B[3][3], C[3][3];
} sp_inertia;

/* Body j's joint: axis k (0: x, 1: y), cosine c, sine s, shift z of its origin along the parent's z. */
typedef struct joint {
    abh_real c, s, z;
} joint;

/* The rotation about axis k acts in the plane (P(k), R(k)). */
#define P(k) (((k) + 1) % 3)
#define R(k) (((k) + 2) % 3)

/* w := R_k w (child axes to parent axes) */
ABH_INLINE void rot_up(int k, abh_real c, abh_real s, abh_real *w)
{
    abh_real a = w[P(k)], b = w[R(k)];
    w[P(k)] = c * a - s * b;
    w[R(k)] = s * a + c * b;
}

/* w := R_k^T w (parent axes to child axes) */
ABH_INLINE void rot_down(int k, abh_real c, abh_real s, abh_real *w)
{
    abh_real a = w[P(k)], b = w[R(k)];
    w[P(k)] = c * a + s * b;
    w[R(k)] = -s * a + c * b;
}

/* S := R_k S R_k^T for a symmetric S */
ABH_INLINE void rot_up_sym(int k, abh_real c, abh_real s, abh_real S[3][3])
{
    const int o = k, p = P(k), r = R(k);
    abh_real op = S[o][p], orr = S[o][r], pp = S[p][p], pr = S[p][r], rr = S[r][r];
    abh_real cc = c * c, ss = s * s, cs = c * s;
    S[o][p] = S[p][o] = c * op - s * orr;
    S[o][r] = S[r][o] = s * op + c * orr;
    S[p][p] = cc * pp - 2.0 * cs * pr + ss * rr;
    S[p][r] = S[r][p] = cs * (pp - rr) + (cc - ss) * pr;
    S[r][r] = ss * pp + 2.0 * cs * pr + cc * rr;
}

/* B := R_k B R_k^T */
ABH_INLINE void rot_up_gen(int k, abh_real c, abh_real s, abh_real B[3][3])
{
    const int p = P(k), r = R(k);
    int j;
    for (j = 0; j < 3; ++j) {
        abh_real a = B[p][j], b = B[r][j];
        B[p][j] = c * a - s * b;
        B[r][j] = s * a + c * b;
    }
    for (j = 0; j < 3; ++j) {
        abh_real a = B[j][p], b = B[j][r];
        B[j][p] = c * a - s * b;
        B[j][r] = s * a + c * b;
    }
}

/* X^T I X for body j's joint (axis k), computed in place in *I, then added to *out (or stored
 * there, with store): I rotated into the parent's axes, then shifted by r = (0, 0, z):
 * B += r~ C, A += T + T^T - r~ C r~ with T = r~ B^T (r~ the cross-product matrix of r). */
ABH_INLINE void inertia_up(int k, const joint *J, sp_inertia *I, sp_inertia *out, int store)
{
    int a, b;
    rot_up_sym(k, J->c, J->s, I->A);
    rot_up_gen(k, J->c, J->s, I->B);
    rot_up_sym(k, J->c, J->s, I->C);
    if (J->z != 0.0) {
        const abh_real z = J->z, zz = z * z;
        abh_real t00 = -z * I->B[0][1], t01 = -z * I->B[1][1], t02 = -z * I->B[2][1];
        abh_real t10 = z * I->B[0][0], t11 = z * I->B[1][0], t12 = z * I->B[2][0];
        I->A[0][0] += 2.0 * t00 + zz * I->C[1][1];
        I->A[1][1] += 2.0 * t11 + zz * I->C[0][0];
        I->A[0][1] += t01 + t10 - zz * I->C[0][1];
        I->A[0][2] += t02;
        I->A[1][2] += t12;
        I->A[1][0] = I->A[0][1];
        I->A[2][0] = I->A[0][2];
        I->A[2][1] = I->A[1][2];
        for (b = 0; b < 3; ++b) {
            I->B[0][b] -= z * I->C[1][b];
            I->B[1][b] += z * I->C[0][b];
        }
    }
    if (store) {
        *out = *I;
        return;
    }
    for (a = 0; a < 3; ++a)
        for (b = 0; b < 3; ++b) {
            out->A[a][b] += I->A[a][b];
            out->B[a][b] += I->B[a][b];
            out->C[a][b] += I->C[a][b];
        }
}

/* out += X^T f: body j's force (n, f) into the parent's axes and origin. */
ABH_INLINE void force_up(int k, const joint *J, const abh_real *fin, abh_real *out)
{
    abh_real f[6] = {fin[0], fin[1], fin[2], fin[3], fin[4], fin[5]};
    rot_up(k, J->c, J->s, f);
    rot_up(k, J->c, J->s, f + 3);
    out[0] += f[0] - J->z * f[4];
    out[1] += f[1] + J->z * f[3];
    out[2] += f[2];
    out[3] += f[3];
    out[4] += f[4];
    out[5] += f[5];
}

/* v := X v: the parent's motion into body j's axes at its origin. */
ABH_INLINE void motion_down(int k, const joint *J, abh_real *v)
{
    v[3] += J->z * v[1];
    v[4] -= J->z * v[0];
    rot_down(k, J->c, J->s, v);
    rot_down(k, J->c, J->s, v + 3);
}

/* out = w x (qd e_k) */
ABH_INLINE void cross_axis(int k, const abh_real *w, abh_real qd, abh_real *out)
{
    out[k] = 0.0;
    out[P(k)] = w[R(k)] * qd;
    out[R(k)] = -w[P(k)] * qd;
}

static void cross3(const abh_real *a, const abh_real *b, abh_real *out)
{
    out[0] = a[1] * b[2] - a[2] * b[1];
    out[1] = a[2] * b[0] - a[0] * b[2];
    out[2] = a[0] * b[1] - a[1] * b[0];
}

/* The spatial inertia of the point mass m at (0, 0, -l). */
static void point_mass(abh_real m, abh_real l, sp_inertia *I)
{
    int a, b;
    for (a = 0; a < 3; ++a)
        for (b = 0; b < 3; ++b)
            I->A[a][b] = I->B[a][b] = I->C[a][b] = 0.0;
    I->A[0][0] = I->A[1][1] = m * l * l;
    I->B[0][1] = m * l;
    I->B[1][0] = -m * l;
    I->C[0][0] = I->C[1][1] = I->C[2][2] = m;
}

/* f = I a for the point mass m at (0, 0, -l): p = m (a_v + a_w x c), n = c x p. */
static void point_mass_times(abh_real m, abh_real l, const abh_real *a, abh_real *f)
{
    f[3] = m * (a[3] - l * a[1]);
    f[4] = m * (a[4] + l * a[0]);
    f[5] = m * a[5];
    f[0] = l * f[4];
    f[1] = -l * f[3];
    f[2] = 0.0;
}

/* f += v x* (I v) for the point mass: (w x n + v x p, w x p) with (n, p) = I v. */
static void point_mass_bias(abh_real m, abh_real l, const abh_real *v, abh_real *f)
{
    abh_real h[6], t[3];
    point_mass_times(m, l, v, h);
    cross3(v, h, t);
    f[0] += t[0];
    f[1] += t[1];
    f[2] += t[2];
    cross3(v + 3, h + 3, t);
    f[0] += t[0];
    f[1] += t[1];
    f[2] += t[2];
    cross3(v, h + 3, t);
    f[3] += t[0];
    f[4] += t[1];
    f[5] += t[2];
}

/* The velocity pass of both algorithms for body j (axis k): the joint's transform, body j's
 * velocity v (the parent's on entry), cb = v x (S qd) and the bias force pb = v x* (I v). */
ABH_INLINE void velocity_step(int k, abh_real qj, abh_real qdj, abh_real z, const abh_real *m_l, abh_real *v, joint *J,
                              abh_real *cb, abh_real *pb)
{
    int a;
    J->c = ABH_COS(qj);
    J->s = ABH_SIN(qj);
    J->z = z;
    motion_down(k, J, v);
    v[k] += qdj;
    cross_axis(k, v, qdj, cb);
    cross_axis(k, v + 3, qdj, cb + 3);
    for (a = 0; a < 6; ++a)
        pb[a] = 0.0;
    if (m_l)
        point_mass_bias(m_l[0], m_l[1], v, pb);
}

static void velocities(const abh_real *q, const abh_real *qd, const abh_params *p, joint *J, abh_real (*cb)[6],
                       abh_real (*pb)[6])
{
    abh_real v[6] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
    int i;
    for (i = 0; i < N; ++i) {
        abh_real ml[2] = {p->m[i], p->l[i]};
        velocity_step(0, q[2 * i], qd[2 * i], i > 0 ? -p->l[i - 1] : 0.0, NULL, v, &J[2 * i], cb[2 * i], pb[2 * i]);
        velocity_step(1, q[2 * i + 1], qd[2 * i + 1], 0.0, ml, v, &J[2 * i + 1], cb[2 * i + 1], pb[2 * i + 1]);
    }
}

/* The ABA's inward step at body j (axis k): U, D, u; then Ia = IA - U U^T / D and
 * pa = pA + Ia c + U u / D = pA + IA c + U (u - U^T c) / D into the parent (stored there when
 * the parent is a massless body, which has nothing else). c = v x (S qd) has no k-th components. */
ABH_INLINE void aba_inward(int k, int j, sp_inertia *IA, abh_real (*pa)[6], const joint *J, const abh_real (*cb)[6],
                           abh_real (*U)[6], abh_real *D, abh_real *u)
{
    sp_inertia *I = &IA[j];
    const abh_real *c = cb[j];
    abh_real inv, w, f[6];
    int a, b;
    for (a = 0; a < 3; ++a) {
        U[j][a] = I->A[a][k];
        U[j][3 + a] = I->B[k][a];
    }
    D[j] = I->A[k][k];
    u[j] = -pa[j][k];
    if (j == 0)
        return;
    inv = 1.0 / D[j];
    w = u[j];
    for (b = 0; b < 3; ++b)
        if (b != k)
            w -= U[j][b] * c[b] + U[j][3 + b] * c[3 + b];
    w *= inv;
    for (a = 0; a < 3; ++a) {
        f[a] = pa[j][a] + U[j][a] * w;
        f[3 + a] = pa[j][3 + a] + U[j][3 + a] * w;
        for (b = 0; b < 3; ++b)
            if (b != k) {
                f[a] += I->A[a][b] * c[b] + I->B[a][b] * c[3 + b];
                f[3 + a] += I->B[b][a] * c[b] + I->C[a][b] * c[3 + b];
            }
    }
    for (a = 0; a < 3; ++a) {
        const abh_real ua = U[j][a] * inv, va = U[j][3 + a] * inv;
        for (b = a; b < 3; ++b) {
            I->A[a][b] = I->A[b][a] = I->A[a][b] - ua * U[j][b];
            I->C[a][b] = I->C[b][a] = I->C[a][b] - va * U[j][3 + b];
        }
        for (b = 0; b < 3; ++b)
            I->B[a][b] -= ua * U[j][3 + b];
    }
    inertia_up(k, &J[j], I, &IA[j - 1], j % 2);
    force_up(k, &J[j], f, pa[j - 1]);
}

/* The ABA's outward step at body j (axis k): a (the parent's acceleration on entry) becomes body j's. */
ABH_INLINE void aba_outward(int k, int j, const joint *J, const abh_real (*cb)[6], const abh_real (*U)[6],
                            const abh_real *D, const abh_real *u, abh_real *a, abh_real *qdd)
{
    abh_real s = u[j];
    int b;
    motion_down(k, &J[j], a);
    for (b = 0; b < 6; ++b) {
        a[b] += cb[j][b];
        s -= U[j][b] * a[b];
    }
    qdd[j] = s / D[j];
    a[k] += qdd[j];
}

void ABH_FN(abh_3d_aba)(const abh_real *q, const abh_real *qd, const abh_params *p, abh_real *qdd)
{
    joint J[NB];
    abh_real cb[NB][6], pa[NB][6], U[NB][6], D[NB], u[NB], a[6] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
    sp_inertia IA[NB];
    int i;
    velocities(q, qd, p, J, cb, pa);
    for (i = 0; i < N; ++i)
        point_mass(p->m[i], p->l[i], &IA[2 * i + 1]);
    for (i = N - 1; i >= 0; --i) {
        aba_inward(1, 2 * i + 1, IA, pa, J, (const abh_real (*)[6])cb, U, D, u);
        aba_inward(0, 2 * i, IA, pa, J, (const abh_real (*)[6])cb, U, D, u);
    }
    a[5] = p->g;
    for (i = 0; i < N; ++i) {
        aba_outward(0, 2 * i, J, (const abh_real (*)[6])cb, (const abh_real (*)[6])U, D, u, a, qdd);
        aba_outward(1, 2 * i + 1, J, (const abh_real (*)[6])cb, (const abh_real (*)[6])U, D, u, a, qdd);
    }
}

/* The CRBA in double only: its Cholesky solve (eom_bench_cholesky.h) is in double. */
#ifndef ABH_LONG_DOUBLE
/* The CRBA's step at body j (axis k): column j of M from the composite inertia Ic[j], then Ic[j]
 * into the parent's. */
ABH_INLINE void crba_column(int k, int j, sp_inertia *Ic, const joint *J, abh_real *M)
{
    abh_real F[6];
    int a, l;
    for (a = 0; a < 3; ++a) {
        F[a] = Ic[j].A[a][k];
        F[3 + a] = Ic[j].B[k][a];
    }
    M[j * NB + j] = F[k];
    for (l = j; l > 0; --l) {
        abh_real G[6] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
        /* body l's axis is l % 2; its parent's the other */
        if (l % 2)
            force_up(1, &J[l], F, G);
        else
            force_up(0, &J[l], F, G);
        for (a = 0; a < 6; ++a)
            F[a] = G[a];
        M[(l - 1) * NB + j] = M[j * NB + (l - 1)] = F[(l - 1) % 2];
    }
    if (j > 0)
        inertia_up(k, &J[j], &Ic[j], &Ic[j - 1], j % 2);
}

void ABH_FN(abh_3d_crba)(const abh_real *q, const abh_real *qd, const abh_params *p, abh_real *qdd)
{
    joint J[NB];
    abh_real cb[NB][6], f[NB][6], M[NB * NB], a[6] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
    sp_inertia Ic[NB];
    int i, j, b;
    velocities(q, qd, p, J, cb, f);
    /* recursive Newton-Euler with qdd = 0: f_j = I a_j + v x* (I v) (the latter already in f) */
    a[5] = p->g;
    for (i = 0; i < N; ++i) {
        abh_real fa[6];
        motion_down(0, &J[2 * i], a);
        for (b = 0; b < 6; ++b)
            a[b] += cb[2 * i][b];
        motion_down(1, &J[2 * i + 1], a);
        for (b = 0; b < 6; ++b)
            a[b] += cb[2 * i + 1][b];
        point_mass_times(p->m[i], p->l[i], a, fa);
        for (b = 0; b < 6; ++b)
            f[2 * i + 1][b] += fa[b];
    }
    for (i = N - 1; i >= 0; --i) {
        qdd[2 * i + 1] = -f[2 * i + 1][1];
        force_up(1, &J[2 * i + 1], f[2 * i + 1], f[2 * i]);
        qdd[2 * i] = -f[2 * i][0];
        if (i > 0)
            force_up(0, &J[2 * i], f[2 * i], f[2 * i - 1]);
    }
    for (i = 0; i < N; ++i)
        point_mass(p->m[i], p->l[i], &Ic[2 * i + 1]);
    for (j = N - 1; j >= 0; --j) {
        crba_column(1, 2 * j + 1, Ic, J, M);
        crba_column(0, 2 * j, Ic, J, M);
    }
    eom_bench_cholesky_solve(M, qdd, qdd, NB);
}
#endif
