/* test_stability.c - the exam's stability results, measured by stepping the generated oscillator
 * y'' = -w0^2 y (eigenvalues +-j w0) and reading its energy output.
 *
 * For a Runge-Kutta method the step maps z = (w0 y, v) by R(h A), a normal matrix in these
 * coordinates, so the amplitude |z| = sqrt(2 E) is multiplied by exactly |R(j h w0)| every step:
 * the measured factor must equal the stability function's modulus, which is what "stable" means
 * here (<= 1). Symplectic Euler is a different linear map, M = [[1 - s^2, h], [-h w0^2, 1]]
 * (s = h w0) on (y, v), analysed through its eigenvalues as in the exam, problem 2c. */
#include "eom_stepper.h"
#include "oscillator.h"
#include "test_util.h"

#include <math.h>

typedef struct run {
    const eom_model *m;
    oscillator_params p;
    eom_stepper s;
    double work[32];
    double x[2];
    double t, h;
} run;

static int run_start(run *r, const eom_method *method, double w0, double h, double y0, double v0)
{
    eom_system sys;
    r->m = test_model("oscillator");
    if (r->m == NULL)
        return 0;
    oscillator_default_params(&r->p);
    r->p.w0 = w0;
    sys.model = r->m;
    sys.params = &r->p;
    sys.u = NULL;
    r->x[0] = y0;
    r->x[1] = v0;
    r->t = 0.0;
    r->h = h;
    CHECK(eom_stepper_work_size(method, r->m) <= 32, "workspace");
    return eom_stepper_init(&r->s, method, &sys, r->work, 32) == EOM_OK;
}

static int run_step(run *r)
{
    int rc = eom_stepper_step(&r->s, r->t, r->h, r->x);
    r->t += r->h;
    return rc == EOM_OK;
}

/* sqrt(2 E) from the model's energy output: |(w0 y, v)|. */
static double amplitude(const run *r)
{
    double e = (double)NAN;
    r->m->outputs(r->t, r->x, NULL, &r->p, &e);
    return sqrt(2.0 * e);
}

/* Per-step amplification over n steps, and the largest deviation of any single step's factor
 * from that mean. */
static double amplification(const eom_method *method, double w0, double h, int n, double *spread)
{
    run r;
    double a0, prev, lo = (double)INFINITY, hi = -(double)INFINITY;
    int k;
    if (!run_start(&r, method, w0, h, 1.0, 0.0))
        return (double)NAN;
    a0 = prev = amplitude(&r);
    for (k = 0; k < n; ++k) {
        double a, f;
        if (!run_step(&r))
            return (double)NAN;
        a = amplitude(&r);
        f = a / prev;
        lo = fmin(lo, f);
        hi = fmax(hi, f);
        prev = a;
    }
    *spread = hi - lo;
    return pow(prev / a0, 1.0 / n);
}

/* |R(j s)| of the stability polynomial of order p (1 + z + ... + z^p / p!). */
static double modulus_R(int p, double s)
{
    double re = 0.0, im = 0.0, term_re = 1.0, term_im = 0.0;
    int k;
    for (k = 0; k <= p; ++k) {
        double nr, ni;
        re += term_re;
        im += term_im;
        /* term *= j s / (k + 1) */
        nr = -term_im * s / (k + 1);
        ni = term_re * s / (k + 1);
        term_re = nr;
        term_im = ni;
    }
    return hypot(re, im);
}

static void test_heun3_at_one(void)
{
    double spread, a;
    /* The exam: R(1j) = 1/2 + 5/6 j, |R(1j)| = sqrt(34/36) < 1. Both (w0, h) give h w0 = 1. */
    a = amplification(&eom_method_heun3, 1.0, 1.0, 200, &spread);
    printf("heun3 at h w0 = 1: amplification %.17g, sqrt(34/36) = %.17g\n", a, sqrt(34.0 / 36.0));
    CHECK(fabs(a - sqrt(34.0 / 36.0)) <= 1e-13, "amplification %.17g", a);
    CHECK(spread <= 1e-13, "step factors vary by %g", spread);
    a = amplification(&eom_method_heun3, 2.0, 0.5, 200, &spread);
    CHECK(fabs(a - sqrt(34.0 / 36.0)) <= 1e-13, "w0 = 2, h = 0.5: amplification %.17g", a);
}

static void test_euler_family_grows(void)
{
    static const double s[] = {0.01, 0.1, 0.5, 1.0, 1.5, 2.5};
    int i;
    for (i = 0; i < 6; ++i) {
        double spread;
        /* 200 steps: at s = 2.5 Euler's 2.69^200 ~ 1e86 still squares to a finite energy. */
        double ae = amplification(&eom_method_euler, 1.0, s[i], 200, &spread);
        double am = amplification(&eom_method_midpoint, 1.0, s[i], 200, &spread);
        /* exam: |1 + j s| = sqrt(1 + s^2); modified Euler sqrt(1 + s^4 / 4) */
        CHECK(ae > 1.0 && fabs(ae - sqrt(1.0 + s[i] * s[i])) <= 1e-13 * ae,
              "euler at h w0 = %g: %.17g", s[i], ae);
        CHECK(am > 1.0 && fabs(am - sqrt(1.0 + pow(s[i], 4) / 4.0)) <= 1e-13 * am,
              "midpoint at h w0 = %g: %.17g", s[i], am);
    }
}

static void test_heun3_boundary(void)
{
    static const double stable[] = {0.5, 1.0, 1.5, 1.7, 1.73};
    static const double unstable[] = {1.75, 1.8, 2.0};
    double spread, a;
    int i;
    for (i = 0; i < 5; ++i) {
        a = amplification(&eom_method_heun3, 1.0, stable[i], 1000, &spread);
        CHECK(a < 1.0 && fabs(a - modulus_R(3, stable[i])) <= 1e-13,
              "heun3 at h w0 = %g: %.17g (|R| = %.17g)", stable[i], a, modulus_R(3, stable[i]));
    }
    /* |R(j s)|^2 = 1 + s^4 (s^2 - 3) / 36: exactly 1 at s = sqrt(3), the exam's "1.73". Rounding
     * of s and of each step leaves a factor within a few ulps of 1: neutral, not growing. */
    a = amplification(&eom_method_heun3, 1.0, sqrt(3.0), 10000, &spread);
    printf("heun3 at h w0 = sqrt(3): amplification 1 %+.3g\n", a - 1.0);
    CHECK(fabs(a - 1.0) <= 1e-15, "heun3 at sqrt(3): %.17g", a);
    for (i = 0; i < 3; ++i) {
        double expect = sqrt(1.0 + pow(unstable[i], 4) * (unstable[i] * unstable[i] - 3.0) / 36.0);
        a = amplification(&eom_method_heun3, 1.0, unstable[i], 1000, &spread);
        CHECK(a > 1.0 && fabs(a - expect) <= 1e-13, "heun3 at h w0 = %g: %.17g, expected %.17g",
              unstable[i], a, expect);
    }
}

/* RK4: |R(j s)|^2 = 1 - s^6/72 + s^8/576, at most 1 exactly for s <= 2 sqrt(2)
 * (docs/runtime.md). */
static void test_rk4_boundary(void)
{
    static const double s[] = {1.0, 2.0, 2.8, 2.85, 3.0};
    int i;
    for (i = 0; i < 5; ++i) {
        double spread;
        double expect = sqrt(1.0 - pow(s[i], 6) / 72.0 + pow(s[i], 8) / 576.0);
        double a = amplification(&eom_method_rk4, 1.0, s[i], 200, &spread);
        CHECK(fabs(a - expect) <= 1e-13 && (a < 1.0) == (s[i] < 2.0 * sqrt(2.0)),
              "rk4 at h w0 = %g: %.17g, |R| = %.17g", s[i], a, expect);
        CHECK(fabs(expect - modulus_R(4, s[i])) <= 1e-14, "closed form %.17g vs series %.17g",
              expect, modulus_R(4, s[i]));
    }
}

/* I = v^2 + w0^2 y^2 - h w0^2 y v is invariant under the symplectic Euler map (M^T Q M = Q). It
 * is positive definite exactly when s = h w0 < 2, and then |z|^2 stays in
 * [I/(1 + s/2), I/(1 - s/2)]. */
static void test_symplectic_bounded_below_two(void)
{
    static const double s[] = {0.1, 1.0, 1.9, 1.99};
    int i, k;
    for (i = 0; i < 4; ++i) {
        const double w0 = 1.5, h = s[i] / w0;
        run r;
        double i0, drift = 0.0, amax = 0.0, amin = (double)INFINITY;
        if (!run_start(&r, &eom_method_symplectic_euler, w0, h, 1.0, 0.0))
            return;
        i0 = r.x[1] * r.x[1] + w0 * w0 * r.x[0] * r.x[0] - h * w0 * w0 * r.x[0] * r.x[1];
        for (k = 0; k < 100000; ++k) {
            double inv, a;
            if (!run_step(&r)) {
                CHECK(0, "step failed");
                return;
            }
            inv = r.x[1] * r.x[1] + w0 * w0 * r.x[0] * r.x[0] - h * w0 * w0 * r.x[0] * r.x[1];
            drift = fmax(drift, fabs(inv - i0) / i0);
            a = amplitude(&r);
            amax = fmax(amax, a);
            amin = fmin(amin, a);
        }
        CHECK(drift <= 1e-11, "h w0 = %g: invariant drifts by %g", s[i], drift);
        CHECK(amax <= sqrt(i0 / (1.0 - s[i] / 2.0)) * (1.0 + 1e-11) &&
                  amin >= sqrt(i0 / (1.0 + s[i] / 2.0)) * (1.0 - 1e-11),
              "h w0 = %g: amplitude in [%g, %g], bounds [%g, %g]", s[i], amin, amax,
              sqrt(i0 / (1.0 + s[i] / 2.0)), sqrt(i0 / (1.0 - s[i] / 2.0)));
        /* Bounded but not constant: the bound is attained, not vacuous. */
        CHECK(amax / amin > 1.0 + s[i] / 4.0, "h w0 = %g: amplitude range %g", s[i], amax / amin);
    }
}

/* At s = 2 the eigenvalues are a double -1 and M = -I + N with N = M + I != 0, N^2 = 0 (a Jordan
 * block): M^n = (-1)^n (I - n N). From (1, 0): y_n = (-1)^n (1 + 2n), v_n = (-1)^n n h w0^2, a
 * linear growth; with h and w0 powers of two every operation is exact, so the test is equality.
 * Only the eigenvector direction v = 2 y / h stays bounded (it alternates sign). */
static void test_symplectic_at_two(void)
{
    static const double w0s[] = {1.0, 4.0}, hs[] = {2.0, 0.5};
    int i, k;
    for (i = 0; i < 2; ++i) {
        const double w0 = w0s[i], h = hs[i];
        run r;
        int exact = 1;
        double a500 = 0.0;
        if (!run_start(&r, &eom_method_symplectic_euler, w0, h, 1.0, 0.0))
            return;
        for (k = 1; k <= 1000; ++k) {
            const double sign = k % 2 == 0 ? 1.0 : -1.0;
            if (!run_step(&r))
                break;
            exact &= r.x[0] == sign * (1.0 + 2.0 * k) && r.x[1] == sign * k * h * w0 * w0;
            if (k == 500)
                a500 = amplitude(&r);
        }
        CHECK(exact && k == 1001, "w0 = %g, h = %g: not (-1)^n (1 + 2n, n h w0^2) at step %d", w0,
              h, k);
        /* Linear: the amplitude per step is the same at n = 500 and n = 1000 (to O(1/n)). */
        CHECK(fabs(amplitude(&r) / 1000.0 - a500 / 500.0) <= 2e-3 * a500 / 500.0,
              "growth not linear: %g vs %g per step", amplitude(&r) / 1000.0, a500 / 500.0);
        printf("symplectic euler at h w0 = 2 (w0 = %g): |x_1000| / |x_0| = %.6g (linear growth)\n",
               w0, amplitude(&r));

        if (!run_start(&r, &eom_method_symplectic_euler, w0, h, 1.0, 2.0 / h))
            return;
        exact = 1;
        for (k = 1; k <= 1000; ++k) {
            const double sign = k % 2 == 0 ? 1.0 : -1.0;
            if (!run_step(&r))
                break;
            exact &= r.x[0] == sign && r.x[1] == sign * 2.0 / h;
        }
        CHECK(exact && k == 1001, "eigenvector start not bounded (step %d)", k);
    }
}

/* Above 2 one eigenvalue is real with modulus |1 - s^2/2 - sqrt(s^2 (s^2 - 4))/2| > 1. */
static void test_symplectic_unbounded_above_two(void)
{
    static const double s[] = {2.01, 2.1, 2.5};
    int i, k;
    for (i = 0; i < 3; ++i) {
        const double lam =
            fabs(1.0 - s[i] * s[i] / 2.0 - sqrt(s[i] * s[i] * (s[i] * s[i] - 4.0)) / 2.0);
        run r;
        double a50 = 0.0, rate;
        if (!run_start(&r, &eom_method_symplectic_euler, 1.0, s[i], 1.0, 0.0))
            return;
        /* Measured from step 50, when the decaying eigenvector's share (|lambda|^-2n relative)
         * is gone, to step 150, before 4^150 ~ 2e90 would overflow the energy. */
        for (k = 1; k <= 150; ++k) {
            if (!run_step(&r))
                break;
            if (k == 50)
                a50 = amplitude(&r);
        }
        rate = pow(amplitude(&r) / a50, 1.0 / 100.0);
        CHECK(rate > 1.0 && fabs(rate - lam) <= 1e-9 * lam,
              "h w0 = %g: growth %.17g, |lambda| %.17g", s[i], rate, lam);
    }
}

int main(void)
{
    test_heun3_at_one();
    test_euler_family_grows();
    test_heun3_boundary();
    test_rk4_boundary();
    test_symplectic_bounded_below_two();
    test_symplectic_at_two();
    test_symplectic_unbounded_above_two();
    return test_exit_status("runtime_stability");
}
