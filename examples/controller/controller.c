/* controller.c - holds the cart-pole of cartpole.def upright with a linear-quadratic regulator.
 *
 *   controller [TH0]     (TH0: the pole's initial angle from the upright in rad, default 0.3)
 *
 * 1. Linearizes the generated model at the upright equilibrium (x = 0, F = 0) with its jac_x and
 *    jac_u, and checks them against the linearization derived by hand (README.md).
 * 2. Discretizes it for a force held constant over each control period (zero-order hold) and
 *    computes the gain K of the discrete LQR by iterating the Riccati equation to its fixed point.
 * 3. Simulates the nonlinear model with the runtime's RK4 under F = -K x (clipped to the
 *    actuator's limit) from the cart 0.3 m off and the pole TH0 off the upright, for 10 s.
 * Prints K and the final state. Exit status 0 when the cart-pole settled (every state within
 * 1e-3 of 0 at the end), 1 when it did not, 2 when the model or the runtime returned an error.
 * The model and the runtime compute in eom_real (double, or float with eomgen --real float and
 * the float runtime: eomgen_add_models(... REAL float)); the gain is computed in double.
 * Plain C99 and libm; nothing is allocated.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "cartpole.h"
#include "eom_stepper.h"

enum { NX = CARTPOLE_NX, NU = CARTPOLE_NU };

static const double kPeriod = 0.02;  /* control period [s] */
static const int kSubsteps = 4;      /* RK4 steps per control period */
static const double kDuration = 10.0; /* [s] */
static const double kForceLimit = 10; /* the actuator's largest force [N] */
static const double kSettled = 1e-3; /* every state within this of 0 at the end */

/* C = A B with A n x m, B m x p, all row-major. */
static void mat_mul(int n, int m, int p, const double *A, const double *B, double *C)
{
    int i, j, k;
    for (i = 0; i < n; ++i)
        for (j = 0; j < p; ++j) {
            double s = 0;
            for (k = 0; k < m; ++k)
                s += A[i * m + k] * B[k * p + j];
            C[i * p + j] = s;
        }
}

/* C = A^T B with A m x n, B m x p. */
static void mat_tmul(int n, int m, int p, const double *A, const double *B, double *C)
{
    int i, j, k;
    for (i = 0; i < n; ++i)
        for (j = 0; j < p; ++j) {
            double s = 0;
            for (k = 0; k < m; ++k)
                s += A[k * n + i] * B[k * p + j];
            C[i * p + j] = s;
        }
}

/* Solves S X = G for X (S NU x NU, G and X NU x NX) by Gauss-Jordan elimination with partial
 * pivoting; S and G are overwritten. Returns 0, or -1 when S is singular. */
static int solve_nu(double *S, double *G, double *X)
{
    int i, j, k, piv;
    for (k = 0; k < NU; ++k) {
        piv = k;
        for (i = k + 1; i < NU; ++i)
            if (fabs(S[i * NU + k]) > fabs(S[piv * NU + k]))
                piv = i;
        if (S[piv * NU + k] == 0)
            return -1;
        for (j = 0; j < NU; ++j) {
            double t = S[k * NU + j];
            S[k * NU + j] = S[piv * NU + j];
            S[piv * NU + j] = t;
        }
        for (j = 0; j < NX; ++j) {
            double t = G[k * NX + j];
            G[k * NX + j] = G[piv * NX + j];
            G[piv * NX + j] = t;
        }
        for (i = 0; i < NU; ++i) {
            double f;
            if (i == k)
                continue;
            f = S[i * NU + k] / S[k * NU + k];
            for (j = 0; j < NU; ++j)
                S[i * NU + j] -= f * S[k * NU + j];
            for (j = 0; j < NX; ++j)
                G[i * NX + j] -= f * G[k * NX + j];
        }
    }
    for (i = 0; i < NU; ++i)
        for (j = 0; j < NX; ++j)
            X[i * NX + j] = G[i * NX + j] / S[i * NU + i];
    return 0;
}

/* The exact zero-order-hold discretization of xdot = A x + B u over dt: Ad = exp(A dt) and
 * Bd = int_0^dt exp(A s) ds B, from their power series (A dt is small: a few dozen terms reach
 * rounding). */
static void discretize(const double *A, const double *B, double dt, double *Ad, double *Bd)
{
    double term[NX * NX], next[NX * NX], integral[NX * NX];
    int i, k;
    for (i = 0; i < NX * NX; ++i) {
        term[i] = (i % (NX + 1) == 0) ? 1.0 : 0.0; /* (A dt)^k / k!, from k = 0 */
        Ad[i] = term[i];
        integral[i] = term[i] * dt; /* sum (A dt)^k dt / (k+1)! */
    }
    for (k = 1; k < 40; ++k) {
        double largest = 0;
        mat_mul(NX, NX, NX, term, A, next);
        for (i = 0; i < NX * NX; ++i) {
            term[i] = next[i] * dt / k;
            Ad[i] += term[i];
            integral[i] += term[i] * dt / (k + 1);
            largest = fmax(largest, fabs(term[i]));
        }
        if (largest < 1e-18)
            break;
    }
    mat_mul(NX, NX, NU, integral, B, Bd);
}

/* The gain of the discrete LQR, minimizing sum x'Qx + u'Ru: K = (R + Bd'P Bd)^-1 Bd'P Ad, and P
 * = Q + K'R K + (Ad - Bd K)'P (Ad - Bd K), iterated from P = Q until P stops changing. This form
 * of the Riccati recursion adds positive semidefinite terms only; the one that subtracts
 * Ad'P Bd K grew without bound in rounding on this model. Returns 0, or -1 when the iteration
 * does not converge. */
static int lqr_gain(const double *Ad, const double *Bd, const double *Q, const double *R, double *K)
{
    double P[NX * NX], PA[NX * NX], PB[NX * NU], S[NU * NU], G[NU * NX], C[NX * NX], PC[NX * NX];
    double RK[NU * NX], Pn[NX * NX], BK[NX * NX];
    int i, iter;
    for (i = 0; i < NX * NX; ++i)
        P[i] = Q[i];
    for (iter = 0; iter < 100000; ++iter) {
        double change = 0, size = 0;
        mat_mul(NX, NX, NX, P, Ad, PA);
        mat_mul(NX, NX, NU, P, Bd, PB);
        mat_tmul(NU, NX, NU, Bd, PB, S);
        for (i = 0; i < NU * NU; ++i)
            S[i] += R[i];
        mat_tmul(NU, NX, NX, Bd, PA, G);
        if (solve_nu(S, G, K) != 0)
            return -1;
        mat_mul(NX, NU, NX, Bd, K, BK);
        for (i = 0; i < NX * NX; ++i)
            C[i] = Ad[i] - BK[i]; /* the closed loop */
        mat_mul(NX, NX, NX, P, C, PC);
        mat_tmul(NX, NX, NX, C, PC, Pn);
        mat_mul(NU, NU, NX, R, K, RK);
        mat_tmul(NX, NU, NX, K, RK, BK);
        for (i = 0; i < NX * NX; ++i) {
            Pn[i] += Q[i] + BK[i];
            change = fmax(change, fabs(Pn[i] - P[i]));
            size = fmax(size, fabs(Pn[i]));
            P[i] = Pn[i];
        }
        if (!(size < 1e100))
            return -1;
        if (change <= 1e-12 * size)
            return 0;
    }
    return -1;
}

/* The linearization at the upright of a cart of mass mc carrying a point mass mp on a rod of
 * length l, derived by hand from M qdd = f (README.md): sdd = (F + mp g th) / mc,
 * thdd = (F + (mc + mp) g th) / (mc l). Returns the largest difference from A and B, relative to
 * the largest entry. */
static double linearization_error(const cartpole_params *p, const double *A, const double *B)
{
    const double mc = p->mc, mp = p->mp, l = p->l, g = p->g;
    double Aref[NX * NX] = {0}, Bref[NX * NU] = {0}, err = 0, scale = 0;
    int i;
    Aref[0 * NX + 2] = 1;
    Aref[1 * NX + 3] = 1;
    Aref[2 * NX + 1] = mp * g / mc;
    Aref[3 * NX + 1] = (mc + mp) * g / (mc * l);
    Bref[2] = 1 / mc;
    Bref[3] = 1 / (mc * l);
    for (i = 0; i < NX * NX; ++i) {
        err = fmax(err, fabs(A[i] - Aref[i]));
        scale = fmax(scale, fabs(Aref[i]));
    }
    for (i = 0; i < NX * NU; ++i) {
        err = fmax(err, fabs(B[i] - Bref[i]));
        scale = fmax(scale, fabs(Bref[i]));
    }
    return err / scale;
}

int main(int argc, char **argv)
{
    cartpole_params p;
    eom_real x[NX] = {0}, u[NU] = {0}, xdot[NX], Am[NX * NX], Bm[NX * NU], work[64 * NX], t = 0;
    double A[NX * NX], B[NX * NU], Ad[NX * NX], Bd[NX * NU], Q[NX * NX] = {0}, R[NU * NU] = {0};
    double K[NU * NX], worst = 0;
    const double h = kPeriod / kSubsteps;
    eom_system sys;
    eom_stepper st;
    int i, j, n, rc;
    const double th0 = argc > 1 ? atof(argv[1]) : 0.3;

    cartpole_default_params(&p);
    printf("cartpole (%s): mc = %g, mp = %g, l = %g, g = %g\n", EOM_REAL_NAME, (double)p.mc, (double)p.mp,
           (double)p.l, (double)p.g);
    /* the upright is an equilibrium, and the model's linearization there is the hand-derived one */
    if (cartpole_rhs(0, x, u, &p, xdot) != EOM_OK || cartpole_jac_x(0, x, u, &p, Am) != EOM_OK ||
        cartpole_jac_u(0, x, u, &p, Bm) != EOM_OK) {
        fprintf(stderr, "controller: the model failed at the upright\n");
        return 2;
    }
    for (i = 0; i < NX; ++i)
        if (xdot[i] != 0) {
            fprintf(stderr, "controller: the upright is not an equilibrium (xdot[%d] = %g)\n", i, (double)xdot[i]);
            return 1;
        }
    for (i = 0; i < NX * NX; ++i)
        A[i] = (double)Am[i];
    for (i = 0; i < NX * NU; ++i)
        B[i] = (double)Bm[i];
    /* a few roundings of eom_real apart */
    if (linearization_error(&p, A, B) > 100 * (double)EOM_REAL_EPSILON) {
        fprintf(stderr, "controller: jac_x, jac_u differ from the hand-derived linearization by %g\n",
                linearization_error(&p, A, B));
        return 1;
    }

    /* weights: the pole's angle most, the cart's position next, the force least */
    Q[0 * NX + 0] = 10;
    Q[1 * NX + 1] = 100;
    Q[2 * NX + 2] = 1;
    Q[3 * NX + 3] = 1;
    R[0] = 1;
    discretize(A, B, kPeriod, Ad, Bd);
    if (lqr_gain(Ad, Bd, Q, R, K) != 0) {
        fprintf(stderr, "controller: the Riccati iteration did not converge\n");
        return 2;
    }
    printf("K =");
    for (j = 0; j < NX; ++j)
        printf(" %.6g", K[j]);
    printf("\n");

    sys.model = &cartpole_model;
    sys.params = &p;
    sys.u = u;
    if (eom_stepper_work_size(&eom_method_rk4, &cartpole_model) > sizeof work / sizeof work[0] ||
        eom_stepper_init(&st, &eom_method_rk4, &sys, work, sizeof work / sizeof work[0]) != EOM_OK) {
        fprintf(stderr, "controller: cannot set up the integrator\n");
        return 2;
    }
    x[0] = (eom_real)0.3;
    x[1] = (eom_real)th0;
    for (n = 0; (double)t < kDuration - 0.5 * kPeriod; ++n) {
        double f = 0;
        for (j = 0; j < NX; ++j)
            f -= K[j] * (double)x[j];
        u[0] = (eom_real)fmax(-kForceLimit, fmin(kForceLimit, f));
        eom_stepper_reset(&st); /* the input changed: nothing carried over from the last step holds */
        for (i = 0; i < kSubsteps; ++i) {
            rc = eom_stepper_step(&st, t, (eom_real)h, x);
            if (rc != EOM_OK) {
                fprintf(stderr, "controller: the integrator failed at t = %g (code %d)\n", (double)t, rc);
                return 2;
            }
            t = (eom_real)((n * kSubsteps + i + 1) * h);
        }
        worst = fmax(worst, fabs((double)x[1]));
    }
    printf("t = %g: s = %.3e, th = %.3e, s_dot = %.3e, th_dot = %.3e (largest |th| %.3f)\n", (double)t,
           (double)x[0], (double)x[1], (double)x[2], (double)x[3], worst);
    for (j = 0; j < NX; ++j)
        if (!(fabs((double)x[j]) <= kSettled)) {
            printf("did not settle\n");
            return 1;
        }
    printf("settled\n");
    return 0;
}
