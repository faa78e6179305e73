/* Self-checks of the gyrocompass reference (gyro_ref.h) against things independent of it:
 * the symmetry that makes phi1, phi2 cyclic, conservation of energy (w_b = 0) and of the Jacobi
 * integral (constant w_b, a_b) along RK4 runs with their fourth-order convergence, the Jacobi
 * integral's decay at the Rayleigh power, the conjugate momenta of phi1, phi2, the Routh
 * reduction by two routes (Schur complement of the full equations; Euler-Lagrange equations of
 * the Routhian) and along a trajectory of the full system, the linearization against central
 * differences of the reduced forces, and the paper's eqs (2) and (22) entry by entry
 * (docs/gyrocompass.md lists the verdicts tested here). */
#include "gyro_ref.h"
#include "gyro_linalg.h"
#include "gyro_printed.h"
#include "kane_check.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

static int failures;

static void check(int ok, const char *what, double got, double bound)
{
    if (!ok) {
        ++failures;
        printf("FAIL %s: %.6e (bound %.3e)\n", what, got, bound);
    } else
        printf("ok   %s: %.3e (bound %.3e)\n", what, got, bound);
}

/* generic test values (no symmetry between the angles, no 45 degrees) */
static void test_params(gyro_params *p)
{
    memset(p, 0, sizeof *p);
    p->J = 1.3;
    p->Jy1 = p->Jz1 = 0.7;
    p->Jy2 = p->Jz2 = 0.7;
    p->Jx1 = p->Jx2 = 1.1;
    p->e0 = 0.3;
    p->C1 = p->C2 = 2.0;
    p->Pl = 5.0;
    p->ml = 0.8;
    p->k = 3.0;
    p->l0 = 1.0;
    p->l1 = 1.0;
    p->l2 = 2.0;
}

/* a constant base rate and acceleration, generic directions */
static void turning_base(gyro_params *p)
{
    p->wb[0] = 0.3;
    p->wb[1] = -0.2;
    p->wb[2] = 0.5;
    p->ab[0] = 0.4;
    p->ab[1] = 0.25;
    p->ab[2] = -0.3;
}

static const double q_gen[GYRO_NQ] = { 0.4, -1.1, 0.21, -0.13, 0.37, 0.09 };
static const double qd_gen[GYRO_NQ] = { 1.7, 2.3, -0.3, 0.25, 0.4, -0.2 };

/* x = [q, qd] of the full system, and [qr, qdr] of the Routh-reduced one (kc_rk4_step) */
static int full_rhs(const void *ctx, const double *x, double *xdot)
{
    memcpy(xdot, x + GYRO_NQ, GYRO_NQ * sizeof *x);
    return gyro_full((const gyro_params *)ctx, x, x + GYRO_NQ, 0.0, xdot + GYRO_NQ, NULL, NULL);
}

static int reduced_rhs(const void *ctx, const double *x, double *xdot)
{
    memcpy(xdot, x + GYRO_NR, GYRO_NR * sizeof *x);
    return gyro_reduced_routh((const gyro_params *)ctx, x, x + GYRO_NR, 0.0, xdot + GYRO_NR);
}

/* max |I(t) - I(0)| of an invariant I over n steps of h to t_end */
static double drift(const gyro_params *p, double (*inv)(const gyro_params *, const double *, const double *),
                    double t_end, int n)
{
    double x[2 * GYRO_NQ], i0, worst = 0.0;
    int k;
    memcpy(x, q_gen, sizeof q_gen);
    memcpy(x + GYRO_NQ, qd_gen, sizeof qd_gen);
    i0 = inv(p, x, x + GYRO_NQ);
    for (k = 0; k < n; ++k) {
        kc_rk4_step(full_rhs, p, 2 * GYRO_NQ, t_end / n, x);
        worst = fmax(worst, fabs(inv(p, x, x + GYRO_NQ) - i0));
    }
    return worst;
}

static void test_symmetry(void)
{
    gyro_params p;
    gyro_hd q[GYRO_NQ], qd[GYRO_NQ];
    int i, k;
    double d[2][2];
    test_params(&p);
    for (k = 0; k < 2; ++k) {
        if (k == 1)
            p.Jz1 = 0.9; /* an unsymmetric rotor 1: phi1 is no longer cyclic */
        for (i = 0; i < GYRO_NQ; ++i) {
            q[i] = hd_var(q_gen[i], i == 0, i == 1);
            qd[i] = hd_const(qd_gen[i]);
        }
        d[k][0] = gyro_lagrangian(&p, q, qd, hd_const(0.0)).b;
        d[k][1] = gyro_lagrangian(&p, q, qd, hd_const(0.0)).c;
    }
    check(fabs(d[0][0]) < 1e-14 && fabs(d[0][1]) < 1e-14, "dL/dphi1, dL/dphi2 = 0 for J_y = J_z",
          fmax(fabs(d[0][0]), fabs(d[0][1])), 1e-14);
    check(fabs(d[1][0]) > 1e-3 && fabs(d[1][1]) < 1e-14, "dL/dphi1 != 0 for J_y1 != J_z1", fabs(d[1][0]), 1e-3);
}

static void test_conservation(void)
{
    gyro_params p;
    double e1, e2;
    test_params(&p);
    p.ml = 0.0; /* w_b = 0, a_b = 0: T + V is conserved */
    e1 = drift(&p, gyro_energy, 2.0, 400);
    e2 = drift(&p, gyro_energy, 2.0, 800);
    check(e1 < 1e-6, "energy drift, w_b = 0 (h = 1/200)", e1, 1e-6);
    check(e1 / e2 > 12.0 && e1 / e2 < 20.0, "energy drift ratio h / (h/2) ~ 16", e1 / e2, 16.0);
    /* a turning, accelerating base: T + V is not conserved, the Jacobi integral is */
    p.ml = 0.8;
    turning_base(&p);
    e1 = drift(&p, gyro_jacobi, 2.0, 400);
    e2 = drift(&p, gyro_jacobi, 2.0, 800);
    check(e1 < 1e-6, "Jacobi integral drift, constant w_b, a_b", e1, 1e-6);
    check(e1 / e2 > 12.0 && e1 / e2 < 20.0, "Jacobi drift ratio ~ 16", e1 / e2, 16.0);
    e1 = drift(&p, gyro_energy, 2.0, 800);
    check(e1 > 1e-3, "T + V changes on the turning base", e1, 1e-3);
}

static double p_phi1(const gyro_params *p, const double *q, const double *qd)
{
    double pq[GYRO_NQ];
    gyro_momenta(p, q, qd, pq);
    return pq[0];
}

static double p_phi2(const gyro_params *p, const double *q, const double *qd)
{
    double pq[GYRO_NQ];
    gyro_momenta(p, q, qd, pq);
    return pq[1];
}

static void test_momenta_and_damping(void)
{
    gyro_params p;
    double x[2 * GYRO_NQ], pq[GYRO_NQ], h0, h2, power, dt = 1e-4;
    int i;
    test_params(&p);
    p.wb[0] = 0.3;
    p.wb[2] = 0.5;
    p.ab[1] = 0.25;
    p.damp[0] = 0.3;
    p.damp[1] = 0.2;
    p.damp[2] = 0.4;
    p.damp[3] = 0.1;
    h0 = fmax(drift(&p, p_phi1, 2.0, 400), drift(&p, p_phi2, 2.0, 400));
    /* not exactly: p_phi is nonlinear in the state, RK4 keeps it to its truncation error */
    check(h0 < 1e-8, "p_phi1, p_phi2 constant with damping on the other rates", h0, 1e-8);
    /* the momenta are J_x w_x: the rotor spin equations (36), (37) */
    gyro_momenta(&p, q_gen, qd_gen, pq);
    {
        double rates[2], qr[4], qdr[4];
        gyro_params r = p;
        for (i = 0; i < 4; ++i) {
            qr[i] = q_gen[i + 2];
            qdr[i] = qd_gen[i + 2];
        }
        r.C1 = pq[0];
        r.C2 = pq[1];
        gyro_cyclic_rates(&r, qr, qdr, rates);
        h0 = fmax(fabs(rates[0] - qd_gen[0]), fabs(rates[1] - qd_gen[1]));
        check(h0 < 1e-13, "J_x1 w_x1 = p_phi1 solved back for phi1dot", h0, 1e-13);
    }
    /* dh/dt = -2 Rayleigh by central differences along RK4 */
    memcpy(x, q_gen, sizeof q_gen);
    memcpy(x + GYRO_NQ, qd_gen, sizeof qd_gen);
    h0 = gyro_jacobi(&p, x, x + GYRO_NQ);
    kc_rk4_step(full_rhs, &p, 2 * GYRO_NQ, dt, x);
    power = 0.0;
    for (i = 0; i < 4; ++i)
        power += p.damp[i] * x[GYRO_NQ + i + 2] * x[GYRO_NQ + i + 2];
    kc_rk4_step(full_rhs, &p, 2 * GYRO_NQ, dt, x);
    h2 = gyro_jacobi(&p, x, x + GYRO_NQ);
    check(fabs((h2 - h0) / (2.0 * dt) + power) < 1e-7 * power, "dh/dt = -sum C_ii qd_i^2",
          fabs((h2 - h0) / (2.0 * dt) + power), 1e-7 * power);
}

static void test_routh(void)
{
    gyro_params p;
    double qr[4], qdr[4], a1[4], a2[4], worst = 0.0, x[2 * GYRO_NQ], y[2 * GYRO_NR], pq[GYRO_NQ];
    int i, k;
    test_params(&p);
    turning_base(&p);
    p.damp[1] = 0.2;
    for (k = 0; k < 3; ++k) {
        for (i = 0; i < 4; ++i) {
            qr[i] = q_gen[i + 2] * (1.0 + 0.5 * k);
            qdr[i] = qd_gen[i + 2] * (1.0 - 0.7 * k);
        }
        gyro_reduced_schur(&p, qr, qdr, 0.0, a1, NULL, NULL);
        gyro_reduced_routh(&p, qr, qdr, 0.0, a2);
        for (i = 0; i < 4; ++i)
            worst = fmax(worst, fabs(a1[i] - a2[i]) / (1.0 + fabs(a1[i])));
    }
    check(worst < 1e-12, "reduced accelerations: Schur complement = Routhian's Euler-Lagrange", worst, 1e-12);
    /* along a trajectory: the full system from phi rates with momenta C1, C2, against RK4 on the
     * reduced (Routhian) system; both at h = 1/1000 to t = 1 */
    memcpy(x, q_gen, sizeof q_gen);
    memcpy(x + GYRO_NQ, qd_gen, sizeof qd_gen);
    gyro_momenta(&p, x, x + GYRO_NQ, pq);
    p.C1 = pq[0];
    p.C2 = pq[1];
    for (i = 0; i < 4; ++i) {
        y[i] = x[i + 2];
        y[4 + i] = x[GYRO_NQ + i + 2];
    }
    for (k = 0; k < 1000; ++k) {
        kc_rk4_step(full_rhs, &p, 2 * GYRO_NQ, 1e-3, x);
        kc_rk4_step(reduced_rhs, &p, 2 * GYRO_NR, 1e-3, y);
    }
    worst = 0.0;
    for (i = 0; i < 4; ++i)
        worst = fmax(worst, fmax(fabs(y[i] - x[i + 2]), fabs(y[4 + i] - x[GYRO_NQ + i + 2])));
    check(worst < 1e-9, "full 6-coordinate run = Routh-reduced run at t = 1", worst, 1e-9);
}

static void test_linearization(void)
{
    gyro_params p;
    double M[16], C[16], K[16], Q[4], q0[4] = { 0.0 }, qd0[4] = { 0.0 }, a[4], f[4], fp[4], fm[4];
    double Mr[16], worst = 0.0, h = 1e-5;
    int i, j, k;
    test_params(&p);
    turning_base(&p);
    p.damp[2] = 0.4;
    gyro_linearize(&p, q0, M, C, K, Q);
    gyro_reduced_schur(&p, q0, qd0, 0.0, a, Mr, f);
    for (i = 0; i < 4; ++i) {
        worst = fmax(worst, fabs(f[i] - Q[i]));
        for (j = 0; j < 4; ++j)
            worst = fmax(worst, fabs(Mr[i * 4 + j] - M[i * 4 + j]));
    }
    for (k = 0; k < 2; ++k)
        for (j = 0; j < 4; ++j) {
            double *x = k == 0 ? q0 : qd0;
            x[j] = h;
            gyro_reduced_schur(&p, q0, qd0, 0.0, a, NULL, fp);
            x[j] = -h;
            gyro_reduced_schur(&p, q0, qd0, 0.0, a, NULL, fm);
            x[j] = 0.0;
            for (i = 0; i < 4; ++i) {
                double d = -(fp[i] - fm[i]) / (2.0 * h);
                worst = fmax(worst, fabs(d - (k == 0 ? K : C)[i * 4 + j]));
            }
        }
    check(worst < 1e-8, "linearization (hyper-dual, Routhian) = central differences of the Schur-reduced f", worst, 1e-8);
}

/* eqs (2) and (22) entry by entry against the linearization, at e0 = 0.3 (so that sin e0 and
 * cos e0 differ) and generic base rates; the inertial-force terms (V3) separately */
static void test_printed(void)
{
    /* the printed entries that are wrong (docs/gyrocompass.md): C24 (sin e0 missing), Q1 (sin for
     * cos and the sign), Q3, Q4 (the sign); eq (22): Q1 (s^2 for cos^2, sign), Q4 (w2^2 for w1^2,
     * sign). The transposed entry of C (skew) or K (symmetric) shares the verdict. */
    static const int bad2_C[16] = { 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 1, 0, 0 };
    static const int bad2_Q[4] = { 1, 0, 1, 1 };
    static const int bad22_Q[4] = { 1, 0, 0, 1 };
    gyro_params p;
    gyro_printed_in in;
    double M[16], C[16], K[16], Q[4], Mp[16], Cp[16], Kp[16], Qp[4], q0[4] = { 0.0 }, scale;
    int i, wrong = 0, v;
    test_params(&p);
    memset(&in, 0, sizeof in);
    in.J = p.J;
    in.Jy1 = p.Jy1;
    in.H = p.C1;
    in.e0 = p.e0;
    in.lp = p.Pl;
    in.H44 = 2.0 * p.k * p.l1 * p.l1 * (1.0 - p.l0 / p.l2);
    for (v = 0; v < 2; ++v) {
        /* eq (2): base rates a, b, c; eq (22): c = 0 with a = w1, b = w2; no V3 */
        p.ml = 0.0;
        p.wb[0] = in.a = in.w1 = 0.11;
        p.wb[1] = in.c = v == 0 ? 0.07 : 0.0;
        p.wb[2] = in.b = in.w2 = 0.05;
        in.omega = in.w1; /* K23's omega read as omega_1 */
        in.R = 1.0;
        gyro_linearize(&p, q0, M, C, K, Q);
        (v == 0 ? gyro_printed_eq2 : gyro_printed_eq22)(&in, Mp, Cp, Kp, Qp);
        scale = 0.1; /* the smallest gyroscopic products J w^2 here are ~1e-3 */
        for (i = 0; i < 16; ++i) {
            int bad = v == 0 ? bad2_C[i] : 0;
            double dm = fabs(M[i] - Mp[i]), dc = fabs(C[i] - Cp[i]), dk = fabs(K[i] - Kp[i]);
            if (dm > 1e-13 || dk > 1e-13 || (bad ? dc < 1e-6 * scale : dc > 1e-13)) {
                ++wrong;
                printf("FAIL eq (%s) entry %d%d: M %.3e C %.3e K %.3e (C expected %s)\n", v ? "22" : "2", i / 4 + 1,
                       i % 4 + 1, dm, dc, dk, bad ? "wrong" : "right");
            }
        }
        for (i = 0; i < 4; ++i) {
            int bad = (v == 0 ? bad2_Q : bad22_Q)[i];
            double dq = fabs(Q[i] - Qp[i]);
            if (bad ? dq < 1e-6 * scale : dq > 1e-13) {
                ++wrong;
                printf("FAIL eq (%s) Q%d: %.3e (expected %s)\n", v ? "22" : "2", i + 1, dq, bad ? "wrong" : "right");
            }
        }
    }
    check(wrong == 0, "eqs (2), (22): printed entries right/wrong as listed", (double)wrong, 0.0);
    /* the corrected forms with V3 from a_b, against the linearization with m l != 0 */
    p.ml = 0.8;
    p.wb[1] = in.c = 0.07;
    p.ab[0] = 0.3;
    p.ab[1] = -0.2;
    p.ab[2] = 0.45;
    gyro_linearize(&p, q0, M, C, K, Q);
    gyro_corrected_eq2(&in, p.ab, p.ml, Mp, Cp, Kp, Qp);
    scale = 0.0;
    for (i = 0; i < 16; ++i)
        scale = fmax(scale, fmax(fabs(M[i] - Mp[i]), fmax(fabs(C[i] - Cp[i]), fabs(K[i] - Kp[i]))));
    for (i = 0; i < 4; ++i)
        scale = fmax(scale, fabs(Q[i] - Qp[i]));
    check(scale < 1e-13, "corrected eq (2) with V3 = linearization", scale, 1e-13);
    /* the printed V3 terms (m omega vX0 in K23, m omega vY0 in K13, none in Q1, Q2) do not
     * follow from the paper's own V3 (a_X = omega vY0, a_Y = omega vX0, dv/dt = 0): its
     * linearization gives K13 -m l omega vX0, K23 -m l omega vY0, Q1 m l omega vY0,
     * Q2 -m l omega vX0 */
    {
        double K0[16], Q0[4], w = 0.5, vX0 = 0.3, vY0 = -0.6, d;
        p.ab[0] = p.ab[1] = p.ab[2] = 0.0;
        gyro_linearize(&p, q0, M, C, K0, Q0);
        p.ab[0] = w * vY0;
        p.ab[1] = w * vX0;
        gyro_linearize(&p, q0, M, C, K, Q);
        d = fmax(fmax(fabs(K[2] - K0[2] + p.ml * w * vX0), fabs(K[6] - K0[6] + p.ml * w * vY0)),
                 fmax(fabs(Q[0] - Q0[0] - p.ml * w * vY0), fabs(Q[1] - Q0[1] + p.ml * w * vX0)));
        check(d < 1e-13, "V3 parts: K13 -m l w vX0, K23 -m l w vY0, Q1 m l w vY0, Q2 -m l w vX0", d, 1e-13);
    }
}

/* the Jacobian of the reduced rhs at the (non-equilibrium) operating point against 4th-order
 * central differences of the Schur-reduced accelerations; and that it is not the paper's state
 * matrix there */
static void test_state_jacobian(void)
{
    gyro_params p;
    double A[64], x[8] = { 0.0 }, a[4][4], M[16], C[16], K[16], Q[4], zero[4] = { 0.0 }, h = 1e-4;
    double worst = 0.0, apart = 0.0;
    static const double w[4] = { 1.0, -8.0, 8.0, -1.0 }, off[4] = { -2.0, -1.0, 1.0, 2.0 };
    int i, j, s;
    test_params(&p);
    turning_base(&p);
    p.damp[0] = 0.3;
    gyro_state_jacobian(&p, zero, A);
    gyro_linearize(&p, zero, M, C, K, Q);
    for (j = 0; j < 8; ++j) {
        for (s = 0; s < 4; ++s) {
            x[j] = off[s] * h;
            gyro_reduced_schur(&p, x, x + 4, 0.0, a[s], NULL, NULL);
        }
        x[j] = 0.0;
        for (i = 0; i < 4; ++i) {
            double d = (w[0] * a[0][i] + w[1] * a[1][i] + w[2] * a[2][i] + w[3] * a[3][i]) / (12.0 * h);
            worst = fmax(worst, fabs(d - A[(4 + i) * 8 + j]));
        }
    }
    for (i = 0; i < 4; ++i)
        for (j = 0; j < 4; ++j) {
            double Mw[16], col[4];
            int k;
            memcpy(Mw, M, sizeof Mw);
            for (k = 0; k < 4; ++k)
                col[k] = -K[k * 4 + j];
            mech_solve(4, Mw, col);
            apart = fmax(apart, fabs(col[i] - A[(4 + i) * 8 + j]));
        }
    check(worst < 1e-9, "state Jacobian at the operating point = differences of the reduced rhs", worst, 1e-9);
    check(apart > 1e-3, "... and differs from -M^-1 K there (dM/dq qdd0, Q != 0)", apart, 1e-3);
}

/* the paper's compass at its equilibrium: zero accelerations, and the linear K X = Q to second
 * order (the tilt and splay are small) */
static void test_equilibrium(void)
{
    gyro_params p;
    double q[4] = { 0.0 }, zero[4] = { 0.0 }, a[4], M[16], C[16], K[16], Q[4], worst = 0.0;
    int i, it;
    gyro_paper_params(&p, 30.0 * 3.14159265358979323846 / 180.0, 0.67, 3.14159265358979323846 / 2.0, 1);
    it = gyro_equilibrium(&p, q);
    check(it > 0 && it < 10, "Newton equilibrium converged (iterations)", (double)it, 10.0);
    gyro_reduced_schur(&p, q, zero, 0.0, a, NULL, NULL);
    for (i = 0; i < 4; ++i)
        worst = fmax(worst, fabs(a[i]));
    check(worst < 1e-12, "accelerations at the equilibrium", worst, 1e-12);
    gyro_linearize(&p, zero, M, C, K, Q);
    mech_solve(4, K, Q);
    worst = 0.0;
    for (i = 0; i < 4; ++i)
        worst = fmax(worst, fabs(Q[i] - q[i]));
    check(worst < 0.01 * 0.0669 && worst > 0.0, "equilibrium - K^-1 Q (second order in phi = 0.067)", worst,
          0.01 * 0.0669);
    printf("equilibrium theta %.10g gamma %.10g alpha %.10g phi %.10g\n", q[0], q[1], q[2], q[3]);
}

int main(void)
{
    test_symmetry();
    test_conservation();
    test_momenta_and_damping();
    test_routh();
    test_linearization();
    test_printed();
    test_state_jacobian();
    test_equilibrium();
    if (failures)
        printf("%d failure(s)\n", failures);
    return failures ? 1 : 0;
}
