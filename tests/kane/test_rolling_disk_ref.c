/* test_rolling_disk_ref.c - self-checks of the rolling disk reference (rolling_disk_ref.h):
 *  1. M, f and udot against the second derivation (Kane's equations in inertial axes,
 *     rolling_disk_alt.c) and against the form printed in SymPy's documentation (same frames
 *     and speeds) at random states, to 1e-12 of the terms' size;
 *  2. the kinematic differential equations against finite differences of the rotation matrices:
 *     the lean-axes angular velocity equals u, and the angular velocity and contact velocity
 *     functions agree with differences of R_D and of the centre for arbitrary rates;
 *  3. RK4 (h = 1e-3, 10 s): T + U conserved to 1e-9 relative, and the disk's material point at the
 *     contact at rest along the trajectory, from the rates given by the rhs and, independently,
 *     from 4th-order differences of the integrated x, y, q1, q2, q3;
 *  4. steady circles: the closed-form u2 makes q2' = 0, u' = 0 in both derivations, the contact
 *     point traces a circle of radius r |q3'| / |q1'|, and the classical large-circle limit
 *     tan(lean) = 3 v^2 / (2 g R) of a rolling coin holds with its O(r/R) correction;
 *  5. the classical stability bound v^2 > g r / 3 of the upright disk rolling straight, from the
 *     linearization by finite differences;
 *  6. the flat disk (cos q2 = 0) is reported as singular. */
#include <math.h>
#include <stdio.h>

#include "kane_check.h"
#include "kane_vec.h"
#include "rolling_disk_alt.h"
#include "rolling_disk_ref.h"

static const double pi = 3.14159265358979323846;

/* The rolling_disk model's parameters and initial state, and two other parameter sets. */
static const double params[3][3] = {{1.0, 0.3, 9.81}, {2.5, 0.7, 3.0}, {0.2, 1.5, 9.81}};
static const double x_model[8] = {0.0, 0.0, 0.0, 0.1, 0.0, 0.0, -10.0, 0.5};

static int ref_rhs(const void *ctx, const double *x, double *xdot)
{
    return rolling_disk_ref_rhs((const double *)ctx, x, xdot);
}

/* The size of the terms of udot: g/r and the squared speeds (times tan q2 where it occurs). */
static double udot_scale(const double p[3], const double x[8])
{
    const double uu = x[5] * x[5] + x[6] * x[6] + x[7] * x[7];
    return p[2] / p[1] + uu * (1.0 + fabs(tan(x[3])));
}

static void random_state(unsigned long long *s, double umax, double x[8])
{
    int i;
    x[0] = kc_uniform(s, -5.0, 5.0);
    x[1] = kc_uniform(s, -5.0, 5.0);
    x[2] = kc_uniform(s, -pi, pi);
    x[3] = kc_uniform(s, -1.3, 1.3);
    x[4] = kc_uniform(s, -pi, pi);
    for (i = 5; i < 8; ++i)
        x[i] = kc_uniform(s, -umax, umax);
}

/* The test's own rotation matrices: R_L = rotz(q1) rotx(q2), R_D = R_L roty(q3). */
static void rotations(const double q[5], double RL[9], double RD[9])
{
    double Rz[9], Rx[9], Ry[9];
    km_rotz(q[2], Rz);
    km_rotx(q[3], Rx);
    km_roty(q[4], Ry);
    km_mul(Rz, Rx, RL);
    km_mul(RL, Ry, RD);
}

/* kc_vec_fn: R_D (9 values) and the centre P + R_L (0, 0, r) (3 values) of q (ctx: p). */
static void disk_pose(const void *ctx, const double *q, double *y)
{
    const double *p = (const double *)ctx;
    double RL[9], RD[9];
    int i;
    rotations(q, RL, RD);
    for (i = 0; i < 9; ++i)
        y[i] = RD[i];
    y[9] = q[0] + p[1] * RL[2];
    y[10] = q[1] + p[1] * RL[5];
    y[11] = p[1] * RL[8];
}

/* Angular velocity (inertial) and material contact velocity from central differences of the
 * pose along qdot: [w]x = R_D' R_D^T, v = C' + w x (P - C). */
static void fd_kinematics(const double p[3], const double q[5], const double qdot[5], double w[3],
                          double v[3])
{
    double y[12], dy[12], S[9], RDt[9], d[3];
    const double h = 2e-4;
    disk_pose(p, q, y);
    kc_central_diff(disk_pose, p, 5, 12, q, qdot, h, dy);
    km_transpose(y, RDt);
    km_mul(dy, RDt, S);
    km_skew_vee(S, w);
    d[0] = q[0] - y[9];
    d[1] = q[1] - y[10];
    d[2] = -y[11];
    kv_cross(w, d, v);
    kv_axpy(v, 1.0, &dy[9], v);
}

static void check_against_alt(void)
{
    unsigned long long s = 0x9e3779b97f4a7c15ULL;
    double worst = 0.0;
    int k, n = 0;
    for (k = 0; k < 3000; ++k) {
        const double *p = params[k % 3];
        const double mr2 = p[0] * p[1] * p[1];
        double x[8], a[3], b[3], Ma[9], Mb[9], fa[3], fb[3], e, em, ef;
        random_state(&s, 10.0, x);
        if (rolling_disk_ref_udot(p, x, a) != 0 || rolling_disk_alt_udot(p, x, b) != 0 ||
            rolling_disk_ref_mass_forcing(p, x, Ma, fa) != 0 ||
            rolling_disk_alt_mass_forcing(p, x, Mb, fb) != 0) {
            KC_CHECK(0, "udot failed at a random state (q2 = %g)", x[3]);
            continue;
        }
        e = kc_rel_diff(3, a, b, udot_scale(p, x));
        KC_CHECK(e <= 1e-12, "ref vs Kane udot: rel diff %.3g at q2 = %g", e, x[3]);
        em = kc_rel_diff(9, Ma, Mb, mr2);
        KC_CHECK(em <= 1e-12, "ref vs Kane M: rel diff %.3g at q2 = %g", em, x[3]);
        ef = kc_rel_diff(3, fa, fb, mr2 * udot_scale(p, x));
        KC_CHECK(ef <= 1e-12, "ref vs Kane f: rel diff %.3g at q2 = %g", ef, x[3]);
        e = fmax(e, fmax(em, ef));
        if (!(e <= worst))
            worst = e;
        ++n;
    }
    printf("M, f and udot, Newton-Euler vs Kane's equations: %d random states, worst rel diff "
           "%.3g\n",
           n, worst);
}

/* The published form: SymPy's documentation, "A rolling disc, with Kane's method", derives this
 * disk in the same frames and speeds (Z, X, Y rotations; u = the lean-frame measure numbers of
 * the angular velocity) and prints
 *   u1' = (4 g sin q2 + 6 r u2 u3 - r u3^2 tan q2) / (5 r),  u2' = -2 u1 u3 / 3,
 *   u3' = (u3 tan q2 - 2 u2) u1. */
static void printed_udot(const double p[3], const double x[8], double udot[3])
{
    const double r = p[1], g = p[2], q2 = x[3], u1 = x[5], u2 = x[6], u3 = x[7];
    udot[0] = (4.0 * g * sin(q2) + 6.0 * r * u2 * u3 - r * u3 * u3 * tan(q2)) / (5.0 * r);
    udot[1] = -2.0 * u1 * u3 / 3.0;
    udot[2] = (u3 * tan(q2) - 2.0 * u2) * u1;
}

static void check_against_printed(void)
{
    unsigned long long s = 0x3c6ef372fe94f82bULL;
    double worst = 0.0;
    int k;
    for (k = 0; k < 3000; ++k) {
        const double *p = params[k % 3];
        double x[8], a[3], b[3], e;
        random_state(&s, 10.0, x);
        KC_CHECK(rolling_disk_ref_udot(p, x, a) == 0, "udot failed");
        printed_udot(p, x, b);
        e = kc_rel_diff(3, a, b, udot_scale(p, x));
        KC_CHECK(e <= 1e-12, "ref vs the printed udot: rel diff %.3g at q2 = %g", e, x[3]);
        if (!(e <= worst))
            worst = e;
    }
    printf("udot vs the form printed in SymPy's rolling disc example: 3000 states, worst %.3g\n",
           worst);
}

static void check_kinematics(void)
{
    unsigned long long s = 0x2545f4914f6cdd1dULL;
    double worst_u = 0.0, worst_w = 0.0, worst_v = 0.0, worst_slip = 0.0;
    int k, i;
    for (k = 0; k < 500; ++k) {
        const double *p = params[k % 3];
        double x[8], qdot[5], qr[5], RL[9], RD[9], wi[3], ul[3], wfd[3], vfd[3], wref[3], vref[3];
        double e, vs;
        random_state(&s, 10.0, x);
        /* the speeds reproduced from the kinematic differential equations */
        KC_CHECK(rolling_disk_ref_kinematics(p, x, qdot) == 0, "kinematics failed");
        rotations(x, RL, RD);
        rolling_disk_ref_angular_velocity(x, qdot, wi);
        km_mul_tvec(RL, wi, ul);
        e = kc_rel_diff(3, ul, &x[5], 1e-3);
        KC_CHECK(e <= 1e-13, "R_L^T w != u: rel diff %.3g", e);
        if (!(e <= worst_u))
            worst_u = e;
        /* with these rates the material contact point is at rest, by differences of the pose */
        fd_kinematics(p, x, qdot, wfd, vfd);
        vs = p[1] * kv_norm(wi);
        e = kv_norm(vfd) / vs;
        KC_CHECK(e <= 1e-8, "contact point slips by finite differences: |v| / (r |w|) = %.3g", e);
        if (!(e <= worst_slip))
            worst_slip = e;
        /* arbitrary rates: angular and contact velocity functions against the differences */
        for (i = 0; i < 5; ++i)
            qr[i] = kc_uniform(&s, -5.0, 5.0);
        fd_kinematics(p, x, qr, wfd, vfd);
        rolling_disk_ref_angular_velocity(x, qr, wref);
        rolling_disk_ref_contact_velocity(p, x, qr, vref);
        e = kc_rel_diff(3, wref, wfd, 1.0);
        KC_CHECK(e <= 1e-8, "angular velocity vs differences: rel diff %.3g", e);
        if (!(e <= worst_w))
            worst_w = e;
        e = kc_rel_diff(3, vref, vfd, p[1]);
        KC_CHECK(e <= 1e-8, "contact velocity vs differences: rel diff %.3g", e);
        if (!(e <= worst_v))
            worst_v = e;
    }
    printf("kinematics: R_L^T w = u worst %.3g; finite differences: slip %.3g, w %.3g, v %.3g\n",
           worst_u, worst_slip, worst_w, worst_v);
}

/* RK4 over 10 s; energy drift and contact slip along the trajectory. */
static void check_trajectory(const char *label, const double p[3], const double x0[8])
{
    enum { NBUF = 5 };
    const double h = 1e-3;
    const int nsteps = 10000;
    double x[8], buf[NBUF][8], E0, drift = 0.0, slip_rhs = 0.0, slip_fd = 0.0, vscale;
    int k, i, rc = 0;
    for (i = 0; i < 8; ++i)
        x[i] = x0[i];
    E0 = rolling_disk_ref_energy(p, x);
    vscale = p[1] * sqrt(x[5] * x[5] + x[6] * x[6] + x[7] * x[7]) + 1e-3;
    for (k = 0; k <= nsteps; ++k) {
        double xdot[8], v[3], e;
        for (i = 0; i < 8; ++i)
            buf[k % NBUF][i] = x[i];
        rc = rolling_disk_ref_rhs(p, x, xdot);
        if (rc != 0)
            break;
        rolling_disk_ref_contact_velocity(p, x, xdot, v);
        e = kv_norm(v) / vscale;
        if (!(e <= slip_rhs))
            slip_rhs = e;
        if (k >= NBUF - 1) { /* 4th-order central difference of the integrated q at step k - 2 */
            const double *xm2 = buf[(k - 4) % NBUF], *xm1 = buf[(k - 3) % NBUF];
            const double *xc = buf[(k - 2) % NBUF], *xp1 = buf[(k - 1) % NBUF];
            const double *xp2 = buf[k % NBUF];
            double qd[5];
            for (i = 0; i < 5; ++i)
                qd[i] = (xm2[i] - 8.0 * xm1[i] + 8.0 * xp1[i] - xp2[i]) / (12.0 * h);
            rolling_disk_ref_contact_velocity(p, xc, qd, v);
            e = kv_norm(v) / vscale;
            if (!(e <= slip_fd))
                slip_fd = e;
        }
        e = fabs(rolling_disk_ref_energy(p, x) - E0) / fabs(E0);
        if (!(e <= drift))
            drift = e;
        if (k < nsteps && (rc = kc_rk4_step(ref_rhs, p, 8, h, x)) != 0)
            break;
    }
    KC_CHECK(rc == 0, "%s: rhs failed at step %d (q2 = %g)", label, k, x[3]);
    KC_CHECK(drift <= 1e-9, "%s: energy drift %.3g", label, drift);
    KC_CHECK(slip_rhs <= 1e-13, "%s: contact slip from the rhs rates %.3g", label, slip_rhs);
    KC_CHECK(slip_fd <= 1e-7, "%s: contact slip from the integrated path %.3g", label, slip_fd);
    printf("%s: RK4 10 s, |dE|/E %.3g, slip (rhs rates) %.3g, slip (path differences) %.3g, "
           "final q2 %.4f\n",
           label, drift, slip_rhs, slip_fd, x[3]);
}

static void check_steady(void)
{
    const double q2s[4] = {0.1, -0.3, 0.6, 1.0};
    const double u3s[3] = {0.5, -2.0, 4.0};
    double worst = 0.0, worst_circle = 0.0, worst_lean = 0.0;
    int a, b, k, i, n = 0;
    for (a = 0; a < 4; ++a) {
        for (b = 0; b < 3; ++b) {
            const double *p = params[(a + b) % 3];
            double x[8] = {0.3, -0.2, 0.7, 0.0, 0.4, 0.0, 0.0, 0.0}, xdot[8], ua[3], u2h, e, sc;
            double q1d, q3d, R, P0[2], d, T, h, x0[8];
            int nsteps;
            x[3] = q2s[a];
            x[7] = u3s[b];
            KC_CHECK(rolling_disk_ref_steady_u2(p, x[3], x[7], &x[6]) == 0, "steady_u2 failed");
            KC_CHECK(rolling_disk_ref_steady_u2_heading_rate(p, x[3], x[7] / cos(x[3]), &u2h) == 0,
                     "steady_u2_heading_rate failed");
            KC_CHECK(fabs(u2h - x[6]) <= 1e-14 * fabs(x[6]),
                     "u2 from the heading rate %.17g vs %.17g", u2h, x[6]);
            KC_CHECK(rolling_disk_ref_rhs(p, x, xdot) == 0 && rolling_disk_alt_udot(p, x, ua) == 0,
                     "rhs failed at a steady state");
            sc = udot_scale(p, x);
            KC_CHECK(xdot[3] == 0.0, "q2' = %g at a steady state", xdot[3]);
            e = fmax(kc_rel_diff(3, &xdot[5], (const double[3]){0, 0, 0}, sc),
                     kc_rel_diff(3, ua, (const double[3]){0, 0, 0}, sc));
            KC_CHECK(e <= 1e-14, "udot at a steady state: %.3g of the terms' size", e);
            if (!(e <= worst))
                worst = e;
            /* half a heading period later the contact point is diametrically opposite */
            q1d = xdot[2];
            q3d = xdot[4];
            R = p[1] * fabs(q3d) / fabs(q1d);
            T = pi / fabs(q1d);
            nsteps = (int)ceil(T / 1e-3);
            h = T / nsteps;
            P0[0] = x[0];
            P0[1] = x[1];
            for (i = 0; i < 8; ++i)
                x0[i] = x[i];
            for (k = 0; k < nsteps; ++k)
                KC_CHECK(kc_rk4_step(ref_rhs, p, 8, h, x) == 0, "rk4 failed");
            d = hypot(x[0] - P0[0], x[1] - P0[1]);
            e = fabs(d - 2.0 * R) / (2.0 * R);
            KC_CHECK(e <= 1e-9, "contact circle: |P(T/2) - P(0)| = %.15g, 2R = %.15g", d, 2.0 * R);
            if (!(e <= worst_circle))
                worst_circle = e;
            e = fabs(x[3] - x0[3]);
            for (i = 5; i < 8; ++i)
                e = fmax(e, fabs(x[i] - x0[i]) / sqrt(sc));
            KC_CHECK(e <= 1e-9, "steady state not kept over T/2: deviation %.3g", e);
            if (!(e <= worst_lean))
                worst_lean = e;
            ++n;
        }
    }
    printf("steady circles: %d cases, udot %.3g of the terms' size, circle radius rel err %.3g, "
           "state deviation after T/2 %.3g\n",
           n, worst, worst_circle, worst_lean);
}

/* The classical large-circle limit of a rolling coin: tan(lean) = (1 + B/(m r^2)) v^2/(g R)
 * = 3 v^2 / (2 g R) with v the rolling speed and R the radius, leaning into the turn; the finite
 * size changes it by O(r/R). */
static void check_large_circle(void)
{
    const double *p = params[0];
    const double q2 = 0.2, r = p[1], g = p[2];
    double eps;
    for (eps = 1e-2; eps >= 1e-4 * 0.999; eps /= 10.0) {
        const double u3 = sqrt(eps * g / r);
        double x[8] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0}, xdot[8], v, R, ratio;
        x[3] = q2;
        x[7] = u3;
        KC_CHECK(rolling_disk_ref_steady_u2(p, q2, u3, &x[6]) == 0 &&
                     rolling_disk_ref_rhs(p, x, xdot) == 0,
                 "steady state failed");
        v = r * fabs(xdot[4]);
        R = v / fabs(xdot[2]);
        ratio = 1.5 * v * v / (g * R) / tan(q2);
        KC_CHECK(fabs(ratio - 1.0) <= r / R, "large circle R/r = %.4g: 3v^2/(2gR)/tan = %.12g",
                 R / r, ratio);
        /* q2 > 0 leans towards the heading frame's -y, the right of the rolling direction
         * r q3' h1: the turn q1' must go that way */
        KC_CHECK(xdot[4] * xdot[2] < 0.0, "leaning right but turning left (q3' %g, q1' %g)",
                 xdot[4], xdot[2]);
        printf("large circle R/r = %.4g: 3 v^2/(2 g R) / tan(lean) - 1 = %.3g (bound r/R = %.3g)\n",
               R / r, ratio - 1.0, r / R);
    }
}

/* The classical stability bound of the upright disk rolling straight (a thin disk: v^2 > g r / 3,
 * i.e. u2^2 > g / (3 r)). Its linearization in (q2, u1, u3), by central differences of the rhs,
 * has the eigenvalues 0 and +-sqrt(-c2), c2 the sum of its principal 2x2 minors: oscillation
 * (stable) for c2 > 0, divergence for c2 < 0. */
static double upright_c2(const double p[3], double u2)
{
    const int idx[3] = {3, 5, 7}; /* q2, u1, u3 */
    double J[9];
    int i, j;
    for (j = 0; j < 3; ++j) {
        double xp[8] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0}, xm[8], fp[8], fm[8];
        const double h = 1e-6;
        xp[6] = u2;
        for (i = 0; i < 8; ++i)
            xm[i] = xp[i];
        xp[idx[j]] += h;
        xm[idx[j]] -= h;
        KC_CHECK(rolling_disk_ref_rhs(p, xp, fp) == 0 && rolling_disk_ref_rhs(p, xm, fm) == 0,
                 "rhs failed near the upright state");
        for (i = 0; i < 3; ++i)
            J[3 * i + j] = (fp[idx[i]] - fm[idx[i]]) / (2.0 * h);
    }
    return J[0] * J[4] - J[1] * J[3] + J[0] * J[8] - J[2] * J[6] + J[4] * J[8] - J[5] * J[7];
}

static void check_upright_stability(void)
{
    int k;
    for (k = 0; k < 3; ++k) {
        const double *p = params[k];
        const double crit = sqrt(p[2] / (3.0 * p[1]));
        const double above = upright_c2(p, 1.02 * crit), below = upright_c2(p, -0.98 * crit);
        const double at = upright_c2(p, crit), scale = p[2] / p[1];
        KC_CHECK(above > 0.0, "upright rolling above v^2 = g r/3 unstable (c2 = %g)", above);
        KC_CHECK(below < 0.0, "upright rolling below v^2 = g r/3 stable (c2 = %g)", below);
        KC_CHECK(fabs(at) <= 1e-7 * scale, "c2 = %g at the critical speed", at);
        printf("upright stability, p = [%g, %g, %g]: c2 at 1.02, 1, -0.98 x critical u2: %.4g, "
               "%.2g, %.4g (g/r = %.4g)\n",
               p[0], p[1], p[2], above, at, below, scale);
    }
}

static void check_singular(void)
{
    double x[8] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.1, 1.0, 0.5}, xdot[8] = {0}, ud[2], u2;
    x[3] = pi / 2.0;
    KC_CHECK(rolling_disk_ref_rhs(params[0], x, xdot) == ROLLING_DISK_REF_ERR_SINGULAR,
             "flat disk not singular");
    KC_CHECK(rolling_disk_ref_dependent(params[0], x, ud) == ROLLING_DISK_REF_ERR_SINGULAR,
             "flat disk: dependent speeds not singular");
    KC_CHECK(rolling_disk_ref_steady_u2(params[0], 0.3, 0.0, &u2) == ROLLING_DISK_REF_ERR_SINGULAR,
             "steady circle with u3 = 0 not refused");
}

int main(void)
{
    unsigned long long s = 0x853c49e6748fea9bULL;
    double x[8];
    int i;
    check_against_alt();
    check_against_printed();
    check_kinematics();
    check_trajectory("model initial state", params[0], x_model);
    for (i = 0; i < 2; ++i) {
        random_state(&s, 1.0, x);
        x[3] *= 0.2;
        x[6] = -12.0 + 4.0 * i; /* fast enough to stay up */
        check_trajectory(i == 0 ? "random state 1" : "random state 2", params[1 + i], x);
    }
    check_steady();
    check_large_circle();
    check_upright_stability();
    check_singular();
    return kc_exit("test_rolling_disk_ref");
}
