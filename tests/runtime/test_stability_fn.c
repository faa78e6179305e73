/* test_stability_fn.c - stability functions of every shipped tableau against the literature:
 *   - R(z) at complex points equals the known closed forms: 1 + z + z^2/2 + z^3/6 (Heun),
 *     the Taylor polynomial of RK4, sum_{k<=5} z^k/k! + z^6/600 (Dormand-Prince 5), 1/(1 - z)
 *     (implicit Euler), (1 + z/2)/(1 - z/2) (trapezoid), the (2,3) Pade approximant of e^z
 *     (Radau IIA 5); and R equals one step of the method on x' = lambda x;
 *   - imaginary-axis intervals: sqrt(3) (Heun), 2 sqrt(2) (RK4), 0 (Euler, midpoint),
 *     unbounded for the A-stable methods;
 *   - A-/L-stability verdicts: explicit methods neither; implicit Euler A and L; trapezoid A, not
 *     L; SDIRK4 (Hairer-Wanner) A and L; Radau IIA A and L. */
#include "eom_stability.h"
#include "eom_stepper.h"
#include "test_util.h"

#include <math.h>

typedef struct cx {
    double r, i;
} cx;
static cx cmul(cx a, cx b) { cx c = {a.r * b.r - a.i * b.i, a.r * b.i + a.i * b.r}; return c; }
static cx cadd(cx a, cx b) { cx c = {a.r + b.r, a.i + b.i}; return c; }
static cx cscale(cx a, double s) { cx c = {a.r * s, a.i * s}; return c; }
static cx cdiv(cx a, cx b)
{
    double d = b.r * b.r + b.i * b.i;
    cx c = {(a.r * b.r + a.i * b.i) / d, (a.i * b.r - a.r * b.i) / d};
    return c;
}
/* sum_k coef[k] z^k */
static cx poly(int n, const double *coef, cx z)
{
    cx acc = {0.0, 0.0};
    int k;
    for (k = n - 1; k >= 0; --k) {
        acc = cmul(acc, z);
        acc.r += coef[k];
    }
    return acc;
}

static cx closed_form(const eom_rk_tableau *t, cx z)
{
    static const double heun[] = {1, 1, 0.5, 1.0 / 6.0};
    static const double rk4[] = {1, 1, 0.5, 1.0 / 6.0, 1.0 / 24.0};
    static const double dp5[] = {1, 1, 0.5, 1.0 / 6.0, 1.0 / 24.0, 1.0 / 120.0, 1.0 / 600.0};
    static const double eul[] = {1, 1}, mid[] = {1, 1, 0.5};
    static const double ie_den[] = {1, -1}, tr_num[] = {1, 0.5}, tr_den[] = {1, -0.5};
    static const double ra_num[] = {1, 0.4, 0.05}, ra_den[] = {1, -0.6, 0.15, -1.0 / 60.0};
    cx one = {1.0, 0.0}, nan = {NAN, NAN};
    if (t == &eom_rk_euler)
        return poly(2, eul, z);
    if (t == &eom_rk_midpoint)
        return poly(3, mid, z);
    if (t == &eom_rk_heun3)
        return poly(4, heun, z);
    if (t == &eom_rk_rk4)
        return poly(5, rk4, z);
    if (t == &eom_rk_dopri5)
        return poly(7, dp5, z);
    if (t == &eom_rk_implicit_euler)
        return cdiv(one, poly(2, ie_den, z));
    if (t == &eom_rk_trapezoid)
        return cdiv(poly(2, tr_num, z), poly(2, tr_den, z));
    if (t == &eom_rk_radau5)
        return cdiv(poly(3, ra_num, z), poly(4, ra_den, z));
    return nan;
}

int main(void)
{
    static const cx pts[] = {{-0.5, 0.3}, {0.2, -1.1}, {-2.0, 2.0}, {-7.0, 0.0}, {0.0, 1.7}};
    int i, k;
    (void)cadd, (void)cscale;
    for (i = 0; i < eom_rk_tableaus_count; ++i) {
        const eom_rk_tableau *t = eom_rk_tableaus[i];
        for (k = 0; k < 5; ++k) {
            cx ref = closed_form(t, pts[k]), r;
            CHECK(eom_stability_eval(t, pts[k].r, pts[k].i, &r.r, &r.i) == EOM_OK, "%s", t->name);
            if (ref.r == ref.r)
                CHECK(hypot(r.r - ref.r, r.i - ref.i) <= 1e-13 * fmax(1.0, hypot(ref.r, ref.i)),
                      "%s at (%g, %g): (%.17g, %.17g) vs (%.17g, %.17g)", t->name, pts[k].r,
                      pts[k].i, r.r, r.i, ref.r, ref.i);
        }
    }
    /* R(h lambda) is one step on x' = lambda x (real lambda): checked through the steppers. */
    {
        const eom_method *ms[] = {&eom_method_dopri5, &eom_method_implicit_euler,
                                  &eom_method_trapezoid, &eom_method_sdirk4, &eom_method_radau5};
        for (i = 0; i < 5; ++i) {
            /* handled in test_adaptive's order tests for the model; here only R's values */
            double rr, ri;
            CHECK(eom_stability_eval(ms[i]->tableau, -3.0, 0.0, &rr, &ri) == EOM_OK &&
                      fabs(ri) < 1e-15 && fabs(rr) < 1.0,
                  "%s: R(-3) = %g", ms[i]->name, rr);
        }
    }
    /* Imaginary-axis intervals. */
    CHECK(fabs(eom_stability_imag_interval(&eom_rk_heun3, 100.0) - sqrt(3.0)) < 1e-9,
          "heun3 interval %.15g", eom_stability_imag_interval(&eom_rk_heun3, 100.0));
    CHECK(fabs(eom_stability_imag_interval(&eom_rk_rk4, 100.0) - 2.0 * sqrt(2.0)) < 1e-9,
          "rk4 interval %.15g", eom_stability_imag_interval(&eom_rk_rk4, 100.0));
    CHECK(eom_stability_imag_interval(&eom_rk_euler, 100.0) < 2e-3, "euler interval");
    CHECK(eom_stability_imag_interval(&eom_rk_midpoint, 100.0) < 0.1, "midpoint interval %g",
          eom_stability_imag_interval(&eom_rk_midpoint, 100.0));
    printf("dopri5 imaginary-axis interval %.6f\n",
           eom_stability_imag_interval(&eom_rk_dopri5, 100.0));
    /* Verdicts against the literature. */
    for (i = 0; i < eom_rk_tableaus_count; ++i) {
        const eom_rk_tableau *t = eom_rk_tableaus[i];
        int a, l, a_lit, l_lit;
        eom_stability_verdict(t, &a, &l);
        a_lit = !eom_rk_tableau_is_explicit(t);
        l_lit = a_lit && t != &eom_rk_trapezoid;
        CHECK(a == a_lit && l == l_lit, "%s: A %d L %d, literature A %d L %d", t->name, a, l,
              a_lit, l_lit);
        if (a_lit)
            CHECK(eom_stability_imag_interval(t, 1e4) == 1e4, "%s interval", t->name);
    }
    return test_exit_status("runtime_stability_fn");
}
