/* test_articulated_pivot.c - the articulated spelling's pivot test d > tol M_ii (gen/emit/
 * articulated.h), the LDL^T factorization's relative test, against the mass-matrix spelling of
 * the same model and an analytic solution (tests/mech/articulated_pivot.def):
 *   coax and pair (M singular in exact arithmetic: two coaxial joints in a row): at 200 random
 *     states rhs, jac_x and jac_u of the articulated spelling, and rhs of coax's default spelling
 *     (which takes the recursion; mech_articulated_pivot_spelled checks which functions do),
 *     return what the mass-matrix spelling returns, which is EOM_ERR_SINGULAR_MASS at every state;
 *   chain (regular): EOM_OK everywhere and the same udot as the mass-matrix spelling to 1e-11;
 *   near (regular, d / M_11 = 1e-8): EOM_OK everywhere in both spellings, and udot equal to the
 *     analytic one to a tolerance from M's condition number (check_near);
 *   far (near with a bob on the hub's axis, so that rhs's cheap test against the diagonal bound
 *     fails and the exact test decides): the same as near;
 *   tight and slide (the first joint's diagonal bound equals M_11: a revolute and a prismatic
 *     joint): at 400 random parameter values with d / M_11 = r * 1e-13, r in [0.5, 0.97] or
 *     [1.03, 2], and random states, both spellings return EOM_ERR_SINGULAR_MASS exactly where
 *     r < 1, else udot equal to the analytic one (a bound below M_11 by more than the test's
 *     margin makes rhs pass where r is just below 1; check_tight). */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "chain_ab.h"
#include "chain_mm.h"
#include "coax_ab.h"
#include "coax_auto.h"
#include "coax_mm.h"
#include "far_ab.h"
#include "far_mm.h"
#include "mech_util.h"
#include "near_ab.h"
#include "near_mm.h"
#include "pair_ab.h"
#include "pair_mm.h"
#include "slide_ab.h"
#include "slide_mm.h"
#include "tight_ab.h"
#include "tight_mm.h"

#define POINTS 200
#define MAXX 32

static unsigned long state = 12345ul;

/* uniform in [-scale, scale] (a 32-bit LCG: reproducible, no libc rand) */
static double uniform(double scale)
{
    state = (state * 1103515245ul + 12345ul) & 0xfffffffful;
    return scale * (2.0 * (double)(state >> 8) / (double)(1ul << 24) - 1.0);
}

/* a random state: angles in [-pi, pi], rates in [-3, 3] */
static void random_state(const eom_model *m, double *x)
{
    int i;
    for (i = 0; i < m->nx; ++i) x[i] = uniform(i < m->nx / 2 ? 3.14159 : 3.0);
}

/* rc of the articulated spelling ab (rhs, jac_x, jac_u) and of the default one au (rhs, unless
 * NULL) against the mass-matrix spelling mm at random states, which must all be singular */
static void check_singular(const eom_model *ab, const eom_model *mm, const eom_model *au)
{
    double x[MAXX], out[MAXX * MAXX], p_ab[64], p_mm[64], p_au[64];
    int k, singular = 0, ok_ab = 0;
    MECH_CHECK(ab->nx <= MAXX && ab->params_size <= sizeof p_ab, "%s too large", ab->name);
    ab->default_params(p_ab);
    mm->default_params(p_mm);
    if (au) au->default_params(p_au);
    for (k = 0; k < POINTS; ++k) {
        int rc_mm, rc;
        random_state(ab, x);
        rc_mm = mm->rhs(0.0, x, mm->u0, p_mm, out);
        singular += rc_mm == EOM_ERR_SINGULAR_MASS;
        rc = ab->rhs(0.0, x, ab->u0, p_ab, out);
        ok_ab += rc == EOM_OK;
        MECH_CHECK(rc == rc_mm, "%s rhs at point %d: rc %d, %s %d", ab->name, k, rc, mm->name, rc_mm);
        if (au) {
            rc = au->rhs(0.0, x, au->u0, p_au, out);
            MECH_CHECK(rc == rc_mm, "%s rhs at point %d: rc %d, %s %d", au->name, k, rc, mm->name, rc_mm);
        }
        rc_mm = mm->jac_x(0.0, x, mm->u0, p_mm, out);
        rc = ab->jac_x(0.0, x, ab->u0, p_ab, out);
        MECH_CHECK(rc == rc_mm, "%s jac_x at point %d: rc %d, %s %d", ab->name, k, rc, mm->name, rc_mm);
        rc_mm = mm->jac_u(0.0, x, mm->u0, p_mm, out);
        rc = ab->jac_u(0.0, x, ab->u0, p_ab, out);
        MECH_CHECK(rc == rc_mm, "%s jac_u at point %d: rc %d, %s %d", ab->name, k, rc, mm->name, rc_mm);
    }
    /* M is singular in exact arithmetic at every state */
    MECH_CHECK(singular == POINTS, "%s rhs singular at %d of %d points", mm->name, singular, POINTS);
    printf("%s: mass-matrix rhs singular at %d of %d states, articulated rhs EOM_OK at %d\n", ab->name, singular,
           POINTS, ok_ab);
}

static void check_chain(void)
{
    double x[MAXX], a[MAXX], b[MAXX], pa[64], pb[64], worst = 0.0;
    int k, i;
    const eom_model *ab = &chain_ab_model, *mm = &chain_mm_model;
    ab->default_params(pa);
    mm->default_params(pb);
    for (k = 0; k < POINTS; ++k) {
        int rc_ab, rc_mm;
        random_state(ab, x);
        rc_ab = ab->rhs(0.0, x, ab->u0, pa, a);
        rc_mm = mm->rhs(0.0, x, mm->u0, pb, b);
        MECH_CHECK(rc_ab == EOM_OK && rc_mm == EOM_OK, "chain rhs at point %d: rc %d (ab), %d (mm)", k, rc_ab, rc_mm);
        if (rc_ab != EOM_OK || rc_mm != EOM_OK) continue;
        for (i = 0; i < ab->nx; ++i) {
            const double scale = fmax(1.0, fmax(fabs(a[i]), fabs(b[i]))), err = fabs(a[i] - b[i]) / scale;
            if (err > worst) worst = err;
            MECH_CHECK(err <= 1e-11, "chain rhs at point %d, xdot[%d]: %.17g (ab) vs %.17g (mm)", k, i, a[i], b[i]);
        }
    }
    printf("chain: rhs EOM_OK at every state, worst rel err against the mass-matrix spelling %.3g\n", worst);
}

/* The analytic udot of near, far and tight: M = [[J + m L^2, m L^2], [m L^2, m L^2]] (the bob
 * turns by theta = q1 + q2 at L from the axis), f = (a J - m g L sin theta, -m g L sin theta), so
 * q1dd = a and q2dd = -(g / L) sin theta - a; tolerance 4 eps kappa max(1, |udot|_inf) with
 * kappa = (J + 2 m L^2)^2 / (J m L^2). Returns the error over the tolerance (> 1: a failure). */
static double near_error(const double *x, const double *xdot, double g, double mL2, double L, double J, double a)
{
    const double kappa = (J + 2.0 * mL2) * (J + 2.0 * mL2) / (J * mL2);
    const double ref0 = a, ref1 = -(g / L) * sin(x[0] + x[1]) - a;
    const double tol = 4.0 * DBL_EPSILON * kappa * fmax(1.0, fmax(fabs(ref0), fabs(ref1)));
    return fmax(fabs(xdot[2] - ref0), fabs(xdot[3] - ref1)) / tol;
}

/* near and far at random states: EOM_OK, udot as near_error says, and jac_x EOM_OK. */
static void check_near(const eom_model *m)
{
    double x[4], xdot[4], J_x[16], p[16], worst = 0.0;
    const double g = 9.81, ml2 = 1.0, J = 1e-8, a = 0.7, l = 1.0;
    int k;
    MECH_CHECK(m->nx == 4, "%s: nx %d", m->name, m->nx);
    m->default_params(p);
    for (k = 0; k < POINTS; ++k) {
        int rc;
        double err;
        random_state(m, x);
        rc = m->rhs(0.0, x, m->u0, p, xdot);
        MECH_CHECK(rc == EOM_OK, "%s rhs at point %d: rc %d", m->name, k, rc);
        if (rc != EOM_OK) continue;
        err = near_error(x, xdot, g, ml2, l, J, a);
        MECH_CHECK(err <= 1.0, "%s rhs at point %d: udot (%.17g, %.17g) off the analytic one by %.3g x tolerance", m->name, k,
                   xdot[2], xdot[3], err);
        worst = fmax(worst, err);
        rc = m->jac_x(0.0, x, m->u0, p, J_x);
        MECH_CHECK(rc == EOM_OK, "%s jac_x at point %d: rc %d", m->name, k, rc);
    }
    printf("%s: rhs EOM_OK at every state, worst error against the analytic udot %.3g x tolerance\n", m->name, worst);
}

/* The parameter called name in the parameter block p of m. */
static double *param(const eom_model *m, double *p, const char *name)
{
    int k;
    for (k = 0; k < m->np; ++k)
        if (strcmp(m->param_names[k], name) == 0) return p + m->param_offsets[k] / sizeof(double);
    MECH_CHECK(0, "%s has no parameter %s", m->name, name);
    return p;
}

/* tight (a pendulum, the bob 2 l from the axis: M_11 = J + 4 m l^2, d = J) and slide (M_11 =
 * ms + m, d = ms): with small / (small + W) = r * 1e-13 (the LDL^T threshold; small = J, W =
 * 4 m l^2, or small = ms, W = m) the pivot test fails exactly where r < 1, in either spelling
 * (d against 1e-13 M_11, or d_2 = M_22 small / M_11 against 1e-13 M_22). The exact decision near
 * r = 1 is rounding (M_22 small / M_11 loses 3 digits), so r keeps 3 % away from it. Where the
 * test passes, udot is near's (near_error; slide's gravity is across its rails: g = 0 there). */
static void check_tight(const eom_model *ab, const eom_model *mm, const char *small)
{
    const int slide = strcmp(small, "ms") == 0;
    int k, singular = 0, wrong = 0;
    double worst = 0.0;
    for (k = 0; k < 2 * POINTS; ++k) {
        double pa[16], pm[16], x[4], xa[4], xm[4];
        const double m = 1.25 + uniform(0.75), l = 1.25 + uniform(0.75), u = uniform(1.0);
        const double r = u < 0.0 ? 0.735 + 0.235 * (2.0 * u + 1.0) : 1.515 + 0.485 * (2.0 * u - 1.0);
        const double W = slide ? m : 4.0 * m * l * l, rel = r * 1e-13, J = rel * W / (1.0 - rel);
        int rc_ab, rc_mm, expected = r < 1.0 ? EOM_ERR_SINGULAR_MASS : EOM_OK;
        ab->default_params(pa);
        mm->default_params(pm);
        *param(ab, pa, "m") = *param(mm, pm, "m") = m;
        *param(ab, pa, small) = *param(mm, pm, small) = J;
        if (!slide) *param(ab, pa, "l") = *param(mm, pm, "l") = l;
        random_state(ab, x);
        rc_ab = ab->rhs(0.0, x, ab->u0, pa, xa);
        rc_mm = mm->rhs(0.0, x, mm->u0, pm, xm);
        MECH_CHECK(rc_ab == expected && rc_mm == expected, "%s at point %d (r = %.4f): rc %d, %s %d, expected %d", ab->name, k, r,
                   rc_ab, mm->name, rc_mm, expected);
        singular += expected == EOM_ERR_SINGULAR_MASS;
        wrong += rc_ab != expected || rc_mm != expected;
        if (expected == EOM_OK && rc_ab == EOM_OK && rc_mm == EOM_OK) {
            const double g = slide ? 0.0 : *param(ab, pa, "g"), a = *param(ab, pa, "a"), L = slide ? 1.0 : 2.0 * l;
            const double ea = near_error(x, xa, g, W, L, J, a), em = near_error(x, xm, g, W, L, J, a);
            MECH_CHECK(ea <= 1.0 && em <= 1.0, "%s at point %d: udot off the analytic one by %.3g, %s %.3g x tolerance", ab->name, k,
                       ea, mm->name, em);
            worst = fmax(worst, fmax(ea, em));
        }
    }
    MECH_CHECK(singular > POINTS / 2 && singular < 3 * POINTS / 2, "%s: %d singular of %d", ab->name, singular, 2 * POINTS);
    printf("%s: %d states (%d singular), rc not as predicted at %d, worst udot error %.3g x tolerance\n", ab->name, 2 * POINTS,
           singular, wrong, worst);
}

int main(void)
{
    check_singular(&coax_ab_model, &coax_mm_model, &coax_auto_model);
    check_singular(&pair_ab_model, &pair_mm_model, NULL);
    check_chain();
    check_near(&near_ab_model);
    check_near(&near_mm_model);
    check_near(&far_ab_model);
    check_near(&far_mm_model);
    check_tight(&tight_ab_model, &tight_mm_model, "J");
    check_tight(&slide_ab_model, &slide_mm_model, "ms");
    return mech_exit("mech_articulated_pivot");
}
