/* test_articulated_pivot.c - the articulated spelling's pivot test d > tol M_ii (gen/emit/
 * articulated.h), the LDL^T factorization's relative test, against the mass-matrix spelling of
 * the same model and an analytic solution (tests/mech/articulated_pivot.def):
 *   coax and pair (M singular in exact arithmetic: two coaxial joints in a row): at 200 random
 *     states rhs, jac_x and jac_u of the articulated spelling, and rhs of coax's default spelling
 *     (which takes the recursion; mech_articulated_pivot_spelled checks which functions do),
 *     return what the mass-matrix spelling returns, which is EOM_ERR_SINGULAR_MASS at every state;
 *   chain (regular): EOM_OK everywhere and the same udot as the mass-matrix spelling to 1e-11;
 *   near (regular, d / M_11 = 1e-8): EOM_OK everywhere in both spellings, and udot equal to the
 *     analytic one to a tolerance from M's condition number (check_near). */
#include <float.h>
#include <math.h>
#include <stdio.h>

#include "chain_ab.h"
#include "chain_mm.h"
#include "coax_ab.h"
#include "coax_auto.h"
#include "coax_mm.h"
#include "mech_util.h"
#include "near_ab.h"
#include "near_mm.h"
#include "pair_ab.h"
#include "pair_mm.h"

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

/* near: M = [[J + m l^2, m l^2], [m l^2, m l^2]] (the pendulum turns by theta = q1 + q2 about the
 * hub's axis), f = (a J - m g l sin theta, -m g l sin theta), so exactly q1dd = a and
 * q2dd = -(g / l) sin theta - a. A backward-stable solve's error is about eps kappa |udot| with
 * kappa = |M|_inf |M^-1|_inf = (J + 2 m l^2)^2 / (J m l^2) (4e8 here): the tolerance is
 * 4 eps kappa max(1, |udot|_inf), in each spelling; their pivot d / M_11 is J / (J + m l^2). */
static void check_near(const eom_model *m)
{
    double x[4], xdot[4], J_x[16], p[16], worst = 0.0;
    const double g = 9.81, ml2 = 1.0, J = 1e-8, a = 0.7, l = 1.0;
    const double kappa = (J + 2.0 * ml2) * (J + 2.0 * ml2) / (J * ml2);
    int k;
    MECH_CHECK(m->nx == 4, "%s: nx %d", m->name, m->nx);
    m->default_params(p);
    for (k = 0; k < POINTS; ++k) {
        int rc;
        double ref[2], tol;
        random_state(m, x);
        rc = m->rhs(0.0, x, m->u0, p, xdot);
        MECH_CHECK(rc == EOM_OK, "%s rhs at point %d: rc %d", m->name, k, rc);
        if (rc != EOM_OK) continue;
        ref[0] = a;
        ref[1] = -(g / l) * sin(x[0] + x[1]) - a;
        tol = 4.0 * DBL_EPSILON * kappa * fmax(1.0, fmax(fabs(ref[0]), fabs(ref[1])));
        MECH_CHECK(fabs(xdot[2] - ref[0]) <= tol && fabs(xdot[3] - ref[1]) <= tol,
                   "%s rhs at point %d: udot (%.17g, %.17g), analytic (%.17g, %.17g), tol %.3g", m->name, k, xdot[2],
                   xdot[3], ref[0], ref[1], tol);
        worst = fmax(worst, fmax(fabs(xdot[2] - ref[0]), fabs(xdot[3] - ref[1])) / tol);
        rc = m->jac_x(0.0, x, m->u0, p, J_x);
        MECH_CHECK(rc == EOM_OK, "%s jac_x at point %d: rc %d", m->name, k, rc);
    }
    printf("%s: rhs EOM_OK at every state, worst error against the analytic udot %.3g x tolerance\n", m->name, worst);
}

int main(void)
{
    check_singular(&coax_ab_model, &coax_mm_model, &coax_auto_model);
    check_singular(&pair_ab_model, &pair_mm_model, NULL);
    check_chain();
    check_near(&near_ab_model);
    check_near(&near_mm_model);
    return mech_exit("mech_articulated_pivot");
}
