/* test_free_body_ref.c - self-checks of the free rigid body reference (free_body_ref.h):
 *  1. the Euler-angle kinematic differential equations against finite differences of R:
 *     R^T R' = [w]x at random states;
 *  2. torque-free under gravity with a full inertia matrix, RK4 (h = 1e-3, 10 s): kinetic energy
 *     of rotation, T + U, the central angular momentum R I w (vector and magnitude) conserved to
 *     1e-9 relative, the linear momentum growing as m g t;
 *  3. the axisymmetric torque-free body against the analytic solution: w3 constant, (w1, w2)
 *     turning at (I3 - I1) w3 / I1;
 *  4. with a constant body-fixed force at a body-fixed point and a body torque, at random states,
 *     by central differences along the rhs: d(m R v)/dt = R F + m g (the linear momentum rate
 *     equals the inertial force), d(H_O)/dt = (x + R r) x R F + R tau + x x m g about the
 *     inertial origin, dE/dt = F.(v + w x r) + tau.w (the power of the applied loads), and
 *     M [w'; v'] = f for the mass-matrix form;
 *  5. gimbal lock (cos theta = 0) and a singular inertia are reported. */
#include <math.h>
#include <stdio.h>

#include "free_body_ref.h"
#include "kane_check.h"
#include "kane_vec.h"

static const double pi = 3.14159265358979323846;

/* A full, symmetric, positive definite inertia (diagonally dominant) and no loads. */
static free_body_ref_params base_params(void)
{
    free_body_ref_params p = {2.3,
                              {0.9, -0.12, 0.05, -0.12, 1.4, 0.08, 0.05, 0.08, 2.1},
                              {0.0, 0.0, -9.81},
                              {0.0, 0.0, 0.0},
                              {0.0, 0.0, 0.0},
                              {0.0, 0.0, 0.0}};
    return p;
}

static free_body_ref_params loaded_params(void)
{
    free_body_ref_params p = base_params();
    p.F[0] = 3.0, p.F[1] = -1.5, p.F[2] = 7.0;
    p.r[0] = 0.2, p.r[1] = 0.35, p.r[2] = -0.4;
    p.tau[0] = -0.6, p.tau[1] = 0.25, p.tau[2] = 0.9;
    return p;
}

static int ref_rhs(const void *ctx, const double *x, double *xdot)
{
    return free_body_ref_rhs((const free_body_ref_params *)ctx, x, xdot);
}

static void random_state(unsigned long long *s, double x[12])
{
    int i;
    for (i = 0; i < 3; ++i)
        x[i] = kc_uniform(s, -3.0, 3.0);
    x[3] = kc_uniform(s, -pi, pi);
    x[4] = kc_uniform(s, -1.2, 1.2);
    x[5] = kc_uniform(s, -pi, pi);
    for (i = 6; i < 12; ++i)
        x[i] = kc_uniform(s, -4.0, 4.0);
}

/* kc_vec_fn: R of the state (ctx unused). */
static void rotation_of(const void *ctx, const double *x, double *R)
{
    (void)ctx;
    free_body_ref_rotation(x, R);
}

/* kc_vec_fn: [m R v, H_O = x x m R v + R I w, E] (7 values; ctx: the parameters). */
static void balances(const void *ctx, const double *x, double *y)
{
    const free_body_ref_params *p = (const free_body_ref_params *)ctx;
    double xL[3];
    free_body_ref_linear_momentum(p, x, y);
    free_body_ref_central_angular_momentum(p, x, &y[3]);
    kv_cross(x, y, xL);
    kv_axpy(&y[3], 1.0, xL, &y[3]);
    y[6] = free_body_ref_energy(p, x);
}

static void check_kinematics(void)
{
    unsigned long long s = 0x6a09e667f3bcc909ULL;
    const free_body_ref_params p = base_params();
    double worst = 0.0;
    int k;
    for (k = 0; k < 500; ++k) {
        double x[12], xdot[12], R[9], dR[9], Rt[9], S[9], w[3], e;
        random_state(&s, x);
        KC_CHECK(free_body_ref_rhs(&p, x, xdot) == 0, "rhs failed");
        free_body_ref_rotation(x, R);
        kc_central_diff(rotation_of, NULL, 12, 9, x, xdot, 2e-4, dR);
        km_transpose(R, Rt);
        km_mul(Rt, dR, S);
        km_skew_vee(S, w);
        e = kc_rel_diff(3, w, &x[6], 1.0);
        KC_CHECK(e <= 1e-8, "R^T R' != [w]x: rel diff %.3g at theta = %g", e, x[4]);
        if (!(e <= worst))
            worst = e;
    }
    printf("kinematics: R^T R' = [w]x by finite differences, worst rel diff %.3g\n", worst);
}

static void check_torque_free(void)
{
    const free_body_ref_params p = base_params();
    const double x0[12] = {0.5, -1.0, 2.0, 0.3, 0.2, -0.1, 0.3, -0.2, 4.0, 1.0, 0.5, 2.0};
    const double h = 1e-3;
    const int nsteps = 10000;
    double x[12], H0[3], L0[3], Trot0, E0, nH0, dT = 0.0, dE = 0.0, dH = 0.0, dnH = 0.0, dL = 0.0;
    double theta_max = 0.0;
    int k, i, rc = 0;
    for (i = 0; i < 12; ++i)
        x[i] = x0[i];
    free_body_ref_central_angular_momentum(&p, x, H0);
    free_body_ref_linear_momentum(&p, x, L0);
    nH0 = kv_norm(H0);
    Trot0 = free_body_ref_kinetic_energy(&p, x) - 0.5 * p.m * kv_dot(&x[9], &x[9]);
    E0 = free_body_ref_energy(&p, x);
    for (k = 1; k <= nsteps && rc == 0; ++k) {
        double H[3], L[3], Lexp[3], e;
        rc = kc_rk4_step(ref_rhs, &p, 12, h, x);
        free_body_ref_central_angular_momentum(&p, x, H);
        free_body_ref_linear_momentum(&p, x, L);
        kv_axpy(L0, p.m * k * h, p.g, Lexp);
        e = fabs(free_body_ref_kinetic_energy(&p, x) - 0.5 * p.m * kv_dot(&x[9], &x[9]) - Trot0) /
            Trot0;
        dT = fmax(dT, e);
        dE = fmax(dE, fabs(free_body_ref_energy(&p, x) - E0) / fabs(E0));
        dH = fmax(dH, kc_rel_diff(3, H, H0, 0.0));
        dnH = fmax(dnH, fabs(kv_norm(H) - nH0) / nH0);
        dL = fmax(dL, kc_rel_diff(3, L, Lexp, 0.0));
        theta_max = fmax(theta_max, fabs(x[4]));
    }
    KC_CHECK(rc == 0, "rhs failed at step %d", k);
    KC_CHECK(dT <= 1e-9, "rotational kinetic energy drift %.3g", dT);
    KC_CHECK(dE <= 1e-9, "T + U drift %.3g", dE);
    KC_CHECK(dH <= 1e-9, "central angular momentum drift %.3g", dH);
    KC_CHECK(dnH <= 1e-9, "|R I w| drift %.3g", dnH);
    KC_CHECK(dL <= 1e-9, "linear momentum off m g t by %.3g", dL);
    printf("torque-free, RK4 10 s: T_rot %.3g, T+U %.3g, R I w %.3g, |R I w| %.3g, m R v - m g t "
           "%.3g (max |theta| %.3f)\n",
           dT, dE, dH, dnH, dL, theta_max);
}

static void check_axisymmetric(void)
{
    free_body_ref_params p = base_params();
    double x[12] = {0.0, 0.0, 0.0, 0.2, -0.3, 0.1, 0.7, -0.4, 3.0, 0.0, 0.0, 0.0};
    const double I1 = 1.1, I3 = 2.6, h = 1e-3;
    const int nsteps = 10000;
    double lambda, c, s, wexp[3], e;
    int i, k, rc = 0;
    for (i = 0; i < 9; ++i)
        p.I[i] = 0.0;
    p.I[0] = I1;
    p.I[4] = I1;
    p.I[8] = I3;
    lambda = (I3 - I1) * x[8] / I1;
    c = cos(lambda * nsteps * h);
    s = sin(lambda * nsteps * h);
    wexp[0] = c * x[6] - s * x[7];
    wexp[1] = s * x[6] + c * x[7];
    wexp[2] = x[8];
    for (k = 0; k < nsteps && rc == 0; ++k)
        rc = kc_rk4_step(ref_rhs, &p, 12, h, x);
    KC_CHECK(rc == 0, "rhs failed at step %d", k);
    e = kc_rel_diff(3, &x[6], wexp, 0.0);
    KC_CHECK(e <= 1e-9, "axisymmetric body: w(10 s) off the analytic solution by %.3g", e);
    printf("axisymmetric torque-free body: w(10 s) vs analytic rel diff %.3g\n", e);
}

static void check_loads(void)
{
    unsigned long long s = 0xbb67ae8584caa73bULL;
    const free_body_ref_params p = loaded_params();
    double worst[3] = {0.0, 0.0, 0.0};
    int k;
    for (k = 0; k < 500; ++k) {
        double x[12], xdot[12], dy[7], R[9], RF[3], Rr[3], Rtau[3], arm[3], rate[7], wxr[3], vp[3];
        double e;
        random_state(&s, x);
        KC_CHECK(free_body_ref_rhs(&p, x, xdot) == 0, "rhs failed");
        kc_central_diff(balances, &p, 12, 7, x, xdot, 2e-4, dy);
        free_body_ref_rotation(x, R);
        km_mul_vec(R, p.F, RF);
        km_mul_vec(R, p.r, Rr);
        km_mul_vec(R, p.tau, Rtau);
        /* linear momentum rate: R F + m g */
        kv_axpy(RF, p.m, p.g, rate);
        /* about the origin: (x + R r) x R F + R tau + x x m g */
        kv_axpy(x, 1.0, Rr, arm);
        kv_cross(arm, RF, &rate[3]);
        kv_axpy(&rate[3], 1.0, Rtau, &rate[3]);
        kv_cross(x, p.g, arm);
        kv_axpy(&rate[3], p.m, arm, &rate[3]);
        /* power: F.(v + w x r) + tau.w, body axes */
        kv_cross(&x[6], p.r, wxr);
        kv_axpy(&x[9], 1.0, wxr, vp);
        rate[6] = kv_dot(p.F, vp) + kv_dot(p.tau, &x[6]);
        e = kc_rel_diff(3, dy, rate, p.m * 9.81);
        KC_CHECK(e <= 1e-8, "d(m R v)/dt vs R F + m g: rel diff %.3g", e);
        worst[0] = fmax(worst[0], e);
        e = kc_rel_diff(3, &dy[3], &rate[3], 1.0);
        KC_CHECK(e <= 1e-8, "dH_O/dt vs the moment of the loads: rel diff %.3g", e);
        worst[1] = fmax(worst[1], e);
        /* the check resolves the force's moment about the mass centre: without it, it fails */
        kv_cross(Rr, RF, arm);
        kv_axpy(&rate[3], -1.0, arm, &rate[3]);
        e = kc_rel_diff(3, &dy[3], &rate[3], 1.0);
        KC_CHECK(e > 1e-3, "dH_O/dt does not see the moment R r x R F (rel diff %.3g)", e);
        /* the layout of the mass-matrix form: M times the rhs's speed rates gives f */
        {
            double M[36], f[6], Ma[6];
            int i, j;
            free_body_ref_mass_forcing(&p, x, M, f);
            for (i = 0; i < 6; ++i) {
                Ma[i] = 0.0;
                for (j = 0; j < 6; ++j)
                    Ma[i] += M[6 * i + j] * xdot[6 + j];
            }
            e = kc_rel_diff(6, Ma, f, p.m * 9.81);
            KC_CHECK(e <= 1e-13, "M [w'; v'] != f: rel diff %.3g", e);
        }
        e = kc_rel_diff(1, &dy[6], &rate[6], 1.0);
        KC_CHECK(e <= 1e-8, "dE/dt vs the power of the loads: rel diff %.3g", e);
        worst[2] = fmax(worst[2], e);
    }
    printf("body-fixed force and torque, finite differences at 500 states: linear momentum %.3g, "
           "angular momentum %.3g, power %.3g\n",
           worst[0], worst[1], worst[2]);
}

static void check_singular(void)
{
    free_body_ref_params p = base_params();
    double x[12] = {0.0, 0.0, 0.0, 0.1, 0.0, 0.2, 1.0, 2.0, 3.0, 0.0, 0.0, 0.0}, xdot[12];
    x[4] = pi / 2.0;
    KC_CHECK(free_body_ref_rhs(&p, x, xdot) == FREE_BODY_REF_ERR_SINGULAR,
             "gimbal lock not reported");
    x[4] = 0.3;
    p.I[8] = 0.0;
    p.I[2] = p.I[5] = p.I[6] = p.I[7] = 0.0;
    KC_CHECK(free_body_ref_rhs(&p, x, xdot) == FREE_BODY_REF_ERR_SINGULAR,
             "singular inertia not reported");
}

int main(void)
{
    check_kinematics();
    check_torque_free();
    check_axisymmetric();
    check_loads();
    check_singular();
    return kc_exit("test_free_body_ref");
}
