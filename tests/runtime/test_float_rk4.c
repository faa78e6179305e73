/* test_float_rk4.c - the fixed-step integrators of the float runtime (-DEOM_REAL_IS_FLOAT) on a
 * hand-written harmonic oscillator x'' = -x, x(0) = 1, x'(0) = 0, against its analytic solution
 * x = cos t, v = -sin t.
 *
 * RK4: on y' = i y one step multiplies by R(ih) = sum_{k<=4} (ih)^k / k!, which differs from
 * e^{ih} first in (ih)^5 / 5!: a local error of h^5 / 120 (|R| <= 1 for h <= 2 sqrt 2, so earlier
 * errors do not grow), a global error over T = N h of at most T h^4 / 120 (1 + h) (the factor
 * bounds the next terms, h^6 / 720 per step and below). Rounding: a step of a state of modulus 1
 * rounds the stage sums and the update x + h sum b_i k_i, whose last addition alone contributes
 * eps / 2; with the products and sums of h-scaled terms, at most ROUND_ULPS = 4 eps per step,
 * accumulated linearly over N steps (the worst case; a random walk gives sqrt(N)).
 * So |error| <= T h^4 / 120 (1 + h) + 4 N eps for every N, and where the truncation term exceeds
 * ten times the rounding term the error is truncation: it falls 16-fold when h halves (4th order)
 * and matches T h^4 / 120 to within the next term.
 *
 * Symplectic Euler (v first): the map (x, v) -> (x + h v', v' = v - h x) keeps
 * Q = x^2 - h x v + v^2 exactly (M^T Q M = Q by expansion), so in float Q drifts only by rounding:
 * at most 4 eps per step; explicit Euler would multiply x^2 + v^2 by 1 + h^2 per step.
 */
#include <stdio.h>

#include "eom_config.h"
#include "eom_stepper.h"
#include "test_check.h"

#ifndef EOM_REAL_IS_FLOAT
#error "test_float_rk4.c tests the float runtime: build it with -DEOM_REAL_IS_FLOAT"
#endif

int test_failures;

static int oscillator_rhs(eom_real t, const eom_real *x, const eom_real *u, const void *p,
                          eom_real *xdot)
{
    (void)t;
    (void)u;
    (void)p;
    xdot[0] = x[1];
    xdot[1] = -x[0];
    return EOM_OK;
}

static const eom_real oscillator_x0[2] = {EOM_LIT(1.0), EOM_LIT(0.0)};

static const eom_model oscillator = {.name = "oscillator",
                                     .description = "x'' = -x (hand-written)",
                                     .nx = 2,
                                     .nq = 1,
                                     .x0 = oscillator_x0,
                                     .rhs = oscillator_rhs};

#define ROUND_ULPS 4.0
#define WORK 64

static const double two_pi = 6.283185307179586;

/* x after n steps of size h from x0 (float state). Returns EOM_OK or the stepper's code. */
static int run(const eom_method *method, int n, eom_real h, eom_real *x)
{
    eom_real work[WORK];
    eom_system sys = {&oscillator, NULL, NULL};
    eom_stepper s;
    int k, rc;
    x[0] = oscillator_x0[0];
    x[1] = oscillator_x0[1];
    if (eom_stepper_work_size(method, &oscillator) > WORK)
        return EOM_ERR_NO_MEMORY;
    rc = eom_stepper_init(&s, method, &sys, work, WORK);
    for (k = 0; k < n && rc == EOM_OK; ++k)
        rc = eom_stepper_step(&s, (eom_real)k * h, h, x);
    return rc;
}

static double absd(double v)
{
    return v < 0.0 ? -v : v;
}

static void test_rk4(void)
{
    /* Two periods; N from 8 (h = 1.57) to 4096 (h = 3e-3). */
    const double T = 2.0 * two_pi, eps = (double)EOM_REAL_EPSILON;
    double err[10], trunc[10];
    int i, n;
    for (i = 0, n = 8; i < 10; ++i, n *= 2) {
        const double h = T / n;
        const double round = ROUND_ULPS * n * eps;
        eom_real x[2];
        int rc = run(&eom_method_rk4, n, (eom_real)h, x);
        CHECK(rc == EOM_OK, "rk4 N = %d: code %d", n, rc);
        /* T is two periods: x(T) = 1, v(T) = 0. */
        err[i] = absd((double)x[0] - 1.0);
        if (absd((double)x[1]) > err[i])
            err[i] = absd((double)x[1]);
        trunc[i] = T * h * h * h * h / 120.0;
        printf("rk4 N = %5d h = %.4f: error %.3e, bound %.3e (truncation %.3e, rounding %.3e)\n",
               n, h, err[i], trunc[i] * (1.0 + h) + round, trunc[i], round);
        CHECK(err[i] <= trunc[i] * (1.0 + h) + round, "N = %d: error %.3e", n, err[i]);
        /* Truncation-dominated: the error is T h^4 / 120 to within the next term (h). */
        if (trunc[i] > 10.0 * round && h < 0.5)
            CHECK(err[i] >= trunc[i] * (1.0 - h) - round, "N = %d: error %.3e below %.3e", n,
                  err[i], trunc[i] * (1.0 - h) - round);
        /* Order 4: both steps truncation-dominated and h below 1 (the next term is O(h)). */
        if (i > 0 && 2.0 * h < 1.0 && trunc[i] > 10.0 * round) {
            const double ratio = err[i - 1] / err[i];
            printf("    ratio to N = %d: %.2f (16 at 4th order)\n", n / 2, ratio);
            CHECK(ratio > 12.0 && ratio < 20.0, "N = %d: ratio %.2f", n, ratio);
        }
    }
}

static void test_symplectic_euler(void)
{
    const int n = 10000;
    const eom_real h = EOM_LIT(0.01);
    const double hd = (double)h, eps = (double)EOM_REAL_EPSILON;
    eom_real x[2];
    double q0, q;
    int rc = run(&eom_method_symplectic_euler, n, h, x);
    CHECK(rc == EOM_OK, "symplectic Euler: code %d", rc);
    q0 = 1.0; /* x0 = (1, 0) */
    q = (double)x[0] * (double)x[0] - hd * (double)x[0] * (double)x[1] +
        (double)x[1] * (double)x[1];
    printf("symplectic Euler, %d steps of %.2f: |Q - Q0| = %.3e, bound %.3e\n", n, hd,
           absd(q - q0), ROUND_ULPS * n * eps);
    CHECK(absd(q - q0) <= ROUND_ULPS * n * eps, "|Q - Q0| = %.3e", absd(q - q0));
}

int main(void)
{
    CHECK(sizeof(eom_real) == sizeof(float), "eom_real is %u bytes", (unsigned)sizeof(eom_real));
    test_rk4();
    test_symplectic_euler();
    if (test_failures != 0)
        fprintf(stderr, "test_float_rk4: %d checks failed\n", test_failures);
    return test_failures != 0;
}
