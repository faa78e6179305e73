/* The emitted model gyrocompass (models.def; the draft is in docs/gyrocompass.md) against the
 * hand-written reference gyro_ref.h. Built only when models.def has the model.
 *
 *  1. Layout: 8 states, theta, gamma, alpha, phi and their rates (phi1, phi2 eliminated by
 *     Routh), looked up by name.
 *  2. rhs against the reference's Schur-reduced accelerations at random states for the paper's
 *     damped compass, the undamped compass at rest (v = 0) and a generic set (e0 = 0.3, fast
 *     base rates, V3 large): each acceleration to 1e-10 of the row's scale.
 *  3. linearization(): A at the operating point against the reference's Jacobian of the reduced
 *     rhs, gyro_state_jacobian (1e-9 of each row's largest entry; not the paper-form
 *     [[0, I], [-M^-1 K, -M^-1 C]]: the point is no equilibrium), and rhs at the point against
 *     [0, M^-1 Q].
 *  4. energy(): T + U against the reference's full T + V with the cyclic rates substituted. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "gyro_linalg.h"
#include "gyro_ref.h"
#include "gyrocompass.h"
#include "kane_check.h"

enum { NX = GYROCOMPASS_NX };

static const char *const names[8] = { "theta", "gamma", "alpha", "phi",
                                      "theta_dot", "gamma_dot", "alpha_dot", "phi_dot" };
static int idx[8];

static void to_ref(const gyrocompass_params *g, gyro_params *r)
{
    memset(r, 0, sizeof *r);
    r->J = g->J;
    r->Jx1 = r->Jx2 = g->Jx;
    r->Jy1 = r->Jz1 = r->Jy2 = r->Jz2 = g->Jy;
    r->e0 = g->e0;
    r->C1 = r->C2 = g->H2 / (2.0 * cos(g->e0));
    r->Pl = g->lp;
    r->ml = g->lp / g->g;
    r->k = g->k;
    r->l0 = g->l0;
    r->l1 = g->l1;
    r->l2 = g->l2;
    gyro_base_motion(g->we, g->xi, g->v, g->K, g->R, r->wb, r->ab);
    r->damp[0] = g->c11;
    r->damp[1] = g->c22;
    r->damp[2] = g->c33;
    r->damp[3] = g->c44;
}

static void check_layout(void)
{
    int i, j;
    KC_CHECK(NX == 8, "NX %d", (int)NX);
    for (i = 0; i < 8; ++i) {
        idx[i] = -1;
        for (j = 0; j < NX; ++j)
            if (strcmp(gyrocompass_state_names[j], names[i]) == 0)
                idx[i] = j;
        KC_CHECK(idx[i] >= 0, "no state %s", names[i]);
        if (idx[i] < 0)
            idx[i] = i;
    }
}

/* the parameter sets of item 2 */
static void params(int which, gyrocompass_params *g)
{
    gyrocompass_default_params(g);
    if (which == 1) {
        g->c11 = g->c22 = g->c33 = g->c44 = 0.0;
        g->v = 0.0;
    } else if (which == 2) {
        g->e0 = 0.3;
        g->H2 = 3.0;
        g->J = 1.3;
        g->Jx = 1.1;
        g->Jy = 0.7;
        g->lp = 5.0;
        g->g = 2.0;
        g->k = 3.0;
        g->we = 0.2;
        g->xi = 0.4;
        g->v = 0.5;
        g->K = 0.7;
        g->R = 2.0;
        g->c11 = 0.3;
        g->c22 = 0.2;
        g->c33 = 0.1;
        g->c44 = 0.4;
    }
}

/* items 2 and 4 at the same random states */
static void check_states(void)
{
    unsigned long long seed = 12345;
    int which, n, i;
    for (which = 0; which < 3; ++which) {
        gyrocompass_params g;
        gyro_params r;
        params(which, &g);
        to_ref(&g, &r);
        for (n = 0; n < 20; ++n) {
            double x[NX], xdot[NX], q[GYRO_NQ] = { 0.0 }, qd[GYRO_NQ], a[4], scale = 0.0, T, U, e;
            double rate = which == 2 ? 1.0 : 1e-3;
            for (i = 0; i < 4; ++i) {
                q[i + 2] = x[idx[i]] = kc_uniform(&seed, -0.5, 0.5);
                qd[i + 2] = x[idx[4 + i]] = kc_uniform(&seed, -rate, rate);
            }
            KC_CHECK(gyrocompass_rhs(0.0, x, NULL, &g, xdot) == EOM_OK, "rhs failed");
            KC_CHECK(gyro_reduced_schur(&r, q + 2, qd + 2, 0.0, a, NULL, NULL) == 0, "reference failed");
            for (i = 0; i < 4; ++i)
                scale = fmax(scale, fabs(a[i]));
            for (i = 0; i < 4; ++i) {
                KC_CHECK(xdot[idx[i]] == qd[i + 2], "qdot %s", names[i]);
                KC_CHECK(fabs(xdot[idx[4 + i]] - a[i]) <= 1e-10 * scale, "set %d, %s: %.17g vs %.17g", which,
                         names[4 + i], xdot[idx[4 + i]], a[i]);
            }
            gyro_cyclic_rates(&r, q + 2, qd + 2, qd);
            KC_CHECK(gyrocompass_energy(0.0, x, NULL, &g, &T, &U) == EOM_OK, "energy failed");
            e = gyro_energy(&r, q, qd);
            KC_CHECK(fabs(T + U - e) <= 1e-12 * fabs(T), "set %d: T + U %.17g vs %.17g", which, T + U, e);
        }
    }
}

static void check_linearization(void)
{
    int which, i, j;
    for (which = 0; which < 3; ++which) {
        gyrocompass_params g;
        gyro_params r;
        double A[NX * NX], B[1], ref[64], M[16], C[16], K[16], Q[4], q0[4] = { 0.0 }, x[NX], xdot[NX], scale;
        params(which, &g);
        to_ref(&g, &r);
        KC_CHECK(gyrocompass_linearization(0.0, &g, A, B) == EOM_OK, "linearization failed");
        gyro_state_jacobian(&r, q0, ref);
        for (i = 0; i < 8; ++i) {
            scale = 0.0;
            for (j = 0; j < 8; ++j)
                scale = fmax(scale, fabs(ref[i * 8 + j]));
            for (j = 0; j < 8; ++j)
                KC_CHECK(fabs(A[idx[i] * NX + idx[j]] - ref[i * 8 + j]) <= 1e-9 * scale,
                         "set %d, A[%s][%s]: %.17g vs %.17g", which, names[i], names[j], A[idx[i] * NX + idx[j]],
                         ref[i * 8 + j]);
        }
        /* the point is no equilibrium: xdot = [0, M^-1 Q] there */
        memset(x, 0, sizeof x);
        KC_CHECK(gyrocompass_rhs(0.0, x, NULL, &g, xdot) == EOM_OK, "rhs failed");
        gyro_linearize(&r, q0, M, C, K, Q);
        mech_solve(4, M, Q);
        /* to 1e-12 of the largest: at K = 90 deg the gamma row is zero but for cos(K) = 6e-17, the
         * rounding of pi/2, and both sides' value there (4e-20 against 1e-1) is rounding */
        scale = 0.0;
        for (i = 0; i < 4; ++i)
            scale = fmax(scale, fabs(Q[i]));
        for (i = 0; i < 4; ++i)
            KC_CHECK(fabs(xdot[idx[4 + i]] - Q[i]) <= 1e-12 * scale, "set %d, forcing %s: %.17g vs %.17g", which,
                     names[i], xdot[idx[4 + i]], Q[i]);
    }
}

int main(void)
{
    check_layout();
    check_states();
    check_linearization();
    return kc_exit("gyro_generated");
}
