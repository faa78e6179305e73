/* test_helicopter_physics.c - physics of the generated helicopter that needs neither the
 * generator nor the reference to predict (docs/helicopter.md), with m_f = m_b unless said:
 *  - hover: at epsilon = p = 0, at rest, F_f = F_b = g ((m_f + m_b) La - m_c Lw) / (2 La) gives
 *    qdd = 0 (any travel angle, any parameters); with m_f != m_b the thrusts that also cancel the
 *    pitch moment, F_b - F_f = g (m_b - m_f), give qdd = 0 too. 1 % more thrust lifts with
 *    epsilon_ddot = 2 dF La / (ms La^2 + m_c Lw^2);
 *  - rotors off at epsilon = p = 0: epsilon_ddot = -g (ms La - m_c Lw) / (ms La^2 + m_c Lw^2);
 *  - differential thrust at hover: p_ddot = (F_b - F_f) / (ms Lh), no travel or elevation;
 *  - equal upward thrust and pitch p at epsilon = 0: tau_lambda = -(F_f + F_b) La cos(epsilon)
 *    sin(p), so travel accelerates with the sign of -p (the coupling through M12 = ms Lh^2 sp cp
 *    cannot flip it for La > Lh), and at hover thrust, for small p, lambda_ddot / p ->
 *    -2 F La / M11 with M11 = ms (La^2 + Lh^2) + m_c Lw^2 (the lab manual's linear model);
 *  - travel is cyclic: the rhs does not change when lambda does;
 *  - power balance: d(T + U)/dt along the motion equals tau . qdot with the generalized rotor
 *    forces of docs/helicopter.md (zero with the rotors off), from a central difference of the
 *    generated energy along the generated xdot. */
#include <math.h>
#include <stdio.h>

#include "eom_difftest.h"
#include "helicopter.h"
#include "mech_util.h"

static double hover_thrust(const helicopter_params *p)
{
    return p->g * ((p->m_f + p->m_b) * p->La - p->m_c * p->Lw) / (2.0 * p->La);
}

/* qdd at x = (lambda, epsilon, p, 0, 0, 0) */
static int qdd_at(const helicopter_params *p, double lambda, double eps, double pitch, double Ff,
                  double Fb, double qdd[3])
{
    double x[6] = {0, 0, 0, 0, 0, 0}, u[2], xdot[6];
    int rc, i;
    x[0] = lambda;
    x[1] = eps;
    x[2] = pitch;
    u[0] = Ff;
    u[1] = Fb;
    rc = helicopter_rhs(0.0, x, u, p, xdot);
    for (i = 0; i < 3; ++i)
        qdd[i] = xdot[3 + i];
    MECH_CHECK(rc == EOM_OK, "rhs rc %d", rc);
    MECH_CHECK(xdot[0] == 0.0 && xdot[1] == 0.0 && xdot[2] == 0.0, "qdot part of xdot at rest");
    return rc;
}

/* n parameter sets: the defaults, then +-30 % draws (m_b set to m_f when equal is asked). */
static void params_k(int k, int equal, helicopter_params *p)
{
    eom_difftest_options o;
    double t, x[6], u[2];
    eom_difftest_defaults(&o);
    o.seed = 91ul;
    o.scale_p = 0.3;
    if (k == 0)
        helicopter_default_params(p);
    else
        eom_difftest_point(&helicopter_model, &o, k, &t, x, u, p);
    if (equal)
        p->m_b = p->m_f;
}

static void check_hover(void)
{
    int k;
    double worst = 0.0;
    for (k = 0; k < 50; ++k) {
        helicopter_params p;
        double qdd[3], F, ms, dF, expect;
        int i;
        params_k(k, 1, &p);
        F = hover_thrust(&p);
        ms = p.m_f + p.m_b;
        qdd_at(&p, 0.7 * k, 0.0, 0.0, F, F, qdd);
        for (i = 0; i < 3; ++i) {
            worst = fmax(worst, fabs(qdd[i]));
            MECH_CHECK(fabs(qdd[i]) < 1e-12, "params %d, hover at F = %.17g: qdd[%d] = %g", k, F, i,
                       qdd[i]);
        }
        /* 1 % more upward thrust: elevation accelerates upwards, by the amount predicted (with
         * the +-30 % draws the counterweight may outweigh the rotors: then F < 0 at hover) */
        dF = 0.01 * fabs(F);
        qdd_at(&p, 0.7 * k, 0.0, 0.0, F + dF, F + dF, qdd);
        expect = 2.0 * dF * p.La / (ms * p.La * p.La + p.m_c * p.Lw * p.Lw);
        MECH_CHECK(qdd[1] > 0.0 && mech_close(qdd[1], expect, 1e-9) && fabs(qdd[0]) < 1e-12 &&
                       fabs(qdd[2]) < 1e-12,
                   "params %d, hover + 1 %%: qdd = (%g, %g, %g), expected (0, %g, 0)", k, qdd[0],
                   qdd[1], qdd[2], expect);
        /* rotors off: the arm falls front down */
        qdd_at(&p, 0.7 * k, 0.0, 0.0, 0.0, 0.0, qdd);
        expect = -p.g * (ms * p.La - p.m_c * p.Lw) / (ms * p.La * p.La + p.m_c * p.Lw * p.Lw);
        MECH_CHECK(mech_close(qdd[1], expect, 1e-9) && fabs(qdd[0]) < 1e-12 &&
                       fabs(qdd[2]) < 1e-12,
                   "params %d, rotors off: qdd = (%g, %g, %g), expected (0, %g, 0)", k, qdd[0],
                   qdd[1], qdd[2], expect);
        /* differential thrust at hover: pure pitch */
        qdd_at(&p, 0.7 * k, 0.0, 0.0, F - 0.05, F + 0.05, qdd);
        expect = 0.1 / (ms * p.Lh);
        MECH_CHECK(mech_close(qdd[2], expect, 1e-9) && fabs(qdd[0]) < 1e-12 &&
                       fabs(qdd[1]) < 1e-12,
                   "params %d, F_b - F_f = 0.1: qdd = (%g, %g, %g), expected (0, 0, %g)", k,
                   qdd[0], qdd[1], qdd[2], expect);
    }
    /* unequal rotor masses: the pitch moment of gravity is cancelled by differential thrust */
    for (k = 1; k < 50; ++k) {
        helicopter_params p;
        double qdd[3], S, D;
        int i;
        params_k(k, 0, &p);
        S = 2.0 * hover_thrust(&p);
        D = p.g * (p.m_b - p.m_f);
        qdd_at(&p, 0.3 * k, 0.0, 0.0, (S - D) / 2.0, (S + D) / 2.0, qdd);
        for (i = 0; i < 3; ++i) {
            worst = fmax(worst, fabs(qdd[i]));
            MECH_CHECK(fabs(qdd[i]) < 1e-12, "params %d (m_f %g, m_b %g), hover: qdd[%d] = %g", k,
                       p.m_f, p.m_b, i, qdd[i]);
        }
    }
    printf("hover (99 parameter sets, equal and unequal rotor masses): max |qdd| = %.3g; "
           "1 %% thrust, rotors off and differential thrust as predicted\n",
           worst);
}

static void check_travel_sign(void)
{
    static const double pitches[4] = {0.05, 0.2, 0.5, 1.0};
    int k, j, s, n = 0;
    for (k = 0; k < 20; ++k) {
        helicopter_params p;
        double F0, ms, M11, qdd[3], ratio;
        params_k(k, 1, &p);
        F0 = fabs(hover_thrust(&p)); /* upward thrust */
        ms = p.m_f + p.m_b;
        for (j = 0; j < 4; ++j)
            for (s = -1; s <= 1; s += 2) {
                const double pitch = s * pitches[j];
                /* hover thrust, the thrust that keeps elevation balanced at this pitch (when the
                 * rotor side is the heavier), three times hover */
                const double F[3] = {F0, F0 / cos(pitch), 3.0 * F0};
                int f;
                for (f = 0; f < 3; ++f) {
                    qdd_at(&p, 0.5 * k, 0.0, pitch, F[f], F[f], qdd);
                    MECH_CHECK(qdd[0] * pitch < 0.0,
                               "params %d, p = %g, F = %g: lambda_ddot = %g has the sign of p", k,
                               pitch, F[f], qdd[0]);
                    ++n;
                }
            }
        /* small pitch: the lab manual's linear travel model */
        M11 = ms * (p.La * p.La + p.Lh * p.Lh) + p.m_c * p.Lw * p.Lw;
        F0 = hover_thrust(&p);
        qdd_at(&p, 0.5 * k, 0.0, 1e-4, F0, F0, qdd);
        ratio = qdd[0] / 1e-4;
        MECH_CHECK(mech_close(ratio, -2.0 * F0 * p.La / M11, 1e-6),
                   "params %d: lambda_ddot / p = %.12g at p = 1e-4, expected %.12g", k, ratio,
                   -2.0 * F0 * p.La / M11);
    }
    printf("equal thrust and pitch p: lambda_ddot has the sign of -p in %d cases; lambda_ddot / p "
           "-> -2 F La / M11 at small p\n",
           n);
}

/* rhs at random points, with lambda replaced: identical up to rounding. */
static void check_cyclic(void)
{
    eom_difftest_options o;
    int k, i;
    double worst = 0.0;
    eom_difftest_defaults(&o);
    o.seed = 92ul;
    o.points = 200;
    o.scale_x = 1.3;
    o.scale_u = 4.0;
    o.scale_p = 0.3;
    for (k = 0; k < o.points; ++k) {
        double t, x[6], u[2], a[6], b[6];
        helicopter_params p;
        int r1, r2;
        eom_difftest_point(&helicopter_model, &o, k, &t, x, u, &p);
        r1 = helicopter_rhs(t, x, u, &p, a);
        x[0] += 1.0 + 0.37 * k;
        r2 = helicopter_rhs(t, x, u, &p, b);
        MECH_CHECK(r1 == EOM_OK && r2 == EOM_OK, "point %d: rc %d, %d", k, r1, r2);
        for (i = 0; i < 6; ++i) {
            double e = fabs(a[i] - b[i]) / fmax(1.0, fabs(a[i]));
            worst = fmax(worst, e);
            MECH_CHECK(e < 1e-12, "point %d: xdot[%d] = %.17g, with lambda moved %.17g", k, i,
                       a[i], b[i]);
        }
    }
    printf("travel is cyclic: rhs unchanged by lambda at %d points (max difference %.3g)\n",
           o.points, worst);
}

static double energy(const double *x, const double *u, const helicopter_params *p)
{
    double T, U;
    int rc = helicopter_energy(0.0, x, u, p, &T, &U);
    MECH_CHECK(rc == EOM_OK, "energy rc %d", rc);
    return T + U;
}

/* d(T + U)/dt = tau . qdot, tau from docs/helicopter.md "Generalized forces (corrected)". */
static void check_power(void)
{
    eom_difftest_options o;
    int k, pass, printed_fails = 0;
    double worst = 0.0;
    eom_difftest_defaults(&o);
    o.seed = 93ul;
    o.points = 200;
    o.scale_x = 1.3;
    o.scale_u = 4.0;
    o.scale_p = 0.3;
    for (pass = 0; pass < 2; ++pass)
        for (k = 0; k < o.points; ++k) {
            double t, x[6], u[2], xdot[6], xp[6], xm[6], h = 1e-5, dE, power, size, tau[3];
            double se, ce, sp, cp;
            helicopter_params p;
            int i, rc;
            eom_difftest_point(&helicopter_model, &o, k, &t, x, u, &p);
            if (pass == 0)
                u[0] = u[1] = 0.0;
            rc = helicopter_rhs(t, x, u, &p, xdot);
            MECH_CHECK(rc == EOM_OK, "point %d: rc %d", k, rc);
            for (i = 0; i < 6; ++i) {
                xp[i] = x[i] + h * xdot[i];
                xm[i] = x[i] - h * xdot[i];
            }
            dE = (energy(xp, u, &p) - energy(xm, u, &p)) / (2.0 * h);
            se = sin(x[1]);
            ce = cos(x[1]);
            sp = sin(x[2]);
            cp = cos(x[2]);
            tau[0] = (u[1] - u[0]) * p.Lh * se - (u[0] + u[1]) * p.La * ce * sp;
            tau[1] = (u[0] + u[1]) * p.La * cp;
            tau[2] = (u[1] - u[0]) * p.Lh;
            power = tau[0] * x[3] + tau[1] * x[4] + tau[2] * x[5];
            /* the size of what is differenced: |E| and the terms of the power */
            size = fabs(energy(x, u, &p)) + fabs(tau[0] * x[3]) + fabs(tau[1] * x[4]) +
                   fabs(tau[2] * x[5]) + 1.0;
            worst = fmax(worst, fabs(dE - power) / size);
            MECH_CHECK(fabs(dE - power) < 1e-7 * size,
                       "point %d%s: d(T+U)/dt = %.12g, tau . qdot = %.12g", k,
                       pass == 0 ? " (rotors off)" : "", dE, power);
            /* the printed tau_lambda, (F_b - F_f)(Lh se - La ce sp), must not balance */
            if (pass == 1) {
                double printed = (u[1] - u[0]) * (p.Lh * se - p.La * ce * sp);
                double wrong = printed * x[3] + tau[1] * x[4] + tau[2] * x[5];
                if (!(fabs(dE - wrong) < 1e-7 * size))
                    ++printed_fails;
            }
        }
    MECH_CHECK(printed_fails > o.points * 9 / 10,
               "the printed tau_lambda balances the power at %d of %d points",
               o.points - printed_fails, o.points);
    printf("power balance d(T+U)/dt = tau . qdot at %d points (rotors off and on): max "
           "difference %.3g relative to the terms; with the printed tau_lambda it fails at %d of "
           "%d\n",
           2 * o.points, worst, printed_fails, o.points);
}

int main(void)
{
    check_hover();
    check_travel_sign();
    check_cyclic();
    check_power();
    return mech_exit("mech_helicopter_physics");
}
