/* test_double_pendulum_difftest.c - the generated double pendulum against the hand-written
 * reference tests/reference/double_pendulum_ref.c, at random points of the diff-test harness:
 * rhs, M and f, T + U, the positions of both bobs (the reference's plane x, y are the generated
 * x, y; the generated z must be exactly 0: the model is planar in x-y), and jac_x / jac_u
 * against central finite differences of the REFERENCE rhs. Two classic slips put into the
 * reference (absolute instead of relative angle for link 2; 2 q1' q2' + q2'^2 with the 2 lost)
 * must make the comparison fail.
 *
 * Points: two boxes (all angles and rates in [-3, 3]; large angles with fast rates), torques in
 * [-2, 2], every parameter +-30 % around the defaults. */
#include <math.h>
#include <stdio.h>

#include "double_pendulum.h"
#include "double_pendulum_ref.h"
#include "eom_difftest.h"
#include "mech_util.h"

static dpend_ref_params ref_params(const void *p)
{
    const double_pendulum_params *g = p;
    dpend_ref_params q;
    q.l1 = g->l1;
    q.l2 = g->l2;
    q.m1 = g->m1;
    q.m2 = g->m2;
    q.g = g->g;
    return q;
}

static int ref_rhs(double t, const double *x, const double *u, const void *p, double *xdot)
{
    dpend_ref_params q = ref_params(p);
    return dpend_ref_rhs(t, x, u, &q, xdot);
}

static int ref_mf(double t, const double *x, const double *u, const void *p, double *y)
{
    dpend_ref_params q = ref_params(p);
    (void)t;
    return dpend_ref_mass_forcing(x, u, &q, y, y + 4);
}

static int ref_energy(double t, const double *x, const double *u, const void *p, double *y)
{
    dpend_ref_params q = ref_params(p);
    (void)t;
    (void)u;
    y[0] = dpend_ref_energy(x, &q);
    return 0;
}

/* The plane positions, with z = 0. */
static int ref_pos(double t, const double *x, const double *u, const void *p, double *y)
{
    dpend_ref_params q = ref_params(p);
    double r1[2], r2[2];
    (void)t;
    (void)u;
    dpend_ref_positions(x, &q, r1, r2);
    y[0] = r1[0];
    y[1] = r1[1];
    y[2] = 0.0;
    y[3] = r2[0];
    y[4] = r2[1];
    y[5] = 0.0;
    return 0;
}

/* Slip 1: q2 taken as the absolute angle of link 2. */
static int ref_pos_absolute(double t, const double *x, const double *u, const void *p, double *y)
{
    const double_pendulum_params *g = p;
    int rc = ref_pos(t, x, u, p, y);
    y[3] = y[0] + g->l2 * sin(x[1]);
    y[4] = y[1] - g->l2 * cos(x[1]);
    return rc;
}

/* Slip 2: f1 with m2 l1 l2 sin q2 (q1' q2' + q2'^2), one q1' q2' short. */
static int ref_rhs_lost_two(double t, const double *x, const double *u, const void *p, double *xdot)
{
    const double_pendulum_params *g = p;
    dpend_ref_params q = ref_params(p);
    double M[4], f[2];
    (void)t;
    dpend_ref_mass_forcing(x, u, &q, M, f);
    f[0] -= g->m2 * g->l1 * g->l2 * sin(x[1]) * x[2] * x[3];
    if (mech_solve(2, M, f) != 0)
        return EOM_ERR_SINGULAR_MASS;
    xdot[0] = x[2];
    xdot[1] = x[3];
    xdot[2] = f[0];
    xdot[3] = f[1];
    return 0;
}

typedef struct region {
    const char *name;
    double xc[DOUBLE_PENDULUM_NX];
    double scale_x;
} region;

static const region regions[2] = {
    {"box A", {0.0, 0.0, 0.0, 0.0}, 3.0},      /* q and qdot in [-3, 3] */
    {"box B", {2.5, -2.0, 4.0, -4.0}, 0.6}};   /* large angles, fast */

static void options_for(eom_difftest_options *o, const region *g, int fd, unsigned long seed)
{
    if (fd)
        eom_difftest_fd_defaults(o);
    else
        eom_difftest_defaults(o);
    o->seed = seed;
    o->x_center = g->xc;
    o->scale_x = g->scale_x;
    o->scale_u = 2.0; /* u0 = 0: torques in [-2, 2] */
    o->scale_p = 0.3;
}

/* z of both bobs is exactly 0 at every point of the comparison (not merely below abs_tol). */
static void check_planar(const eom_difftest_options *o)
{
    int k, bad = 0;
    for (k = 0; k < o->points; ++k) {
        double t, x[DOUBLE_PENDULUM_NX], u[DOUBLE_PENDULUM_NU], r[3 * DOUBLE_PENDULUM_NPOINTS];
        double_pendulum_params p;
        int rc = eom_difftest_point(&double_pendulum_model, o, k, &t, x, u, &p);
        MECH_CHECK(rc == EOM_OK, "point %d: rc %d", k, rc);
        rc = double_pendulum_positions(t, x, u, &p, r);
        MECH_CHECK(rc == EOM_OK, "positions at point %d: rc %d", k, rc);
        if (!(r[2] == 0.0 && r[5] == 0.0) && bad++ == 0)
            MECH_CHECK(0, "point %d: z of the bobs %g, %g (must be 0)", k, r[2], r[5]);
    }
    printf("double pendulum: z of both bobs exactly 0 at %d points\n", o->points);
}

int main(void)
{
    mech_views views = mech_model_views(&double_pendulum_model);
    eom_model mf = views.mass_forcing, en = views.energy, po = views.positions;
    eom_difftest_options o;
    double worst[6] = {0, 0, 0, 0, 0, 0};
    int k;
    char label[96];

    MECH_CHECK(DOUBLE_PENDULUM_NPOINTS == 2, "%d named points, expected bob1 and bob2",
               DOUBLE_PENDULUM_NPOINTS);
    for (k = 0; k < 2; ++k) {
        const region *g = &regions[k];
        double e;
        options_for(&o, g, 0, 41ul + (unsigned long)k);
        snprintf(label, sizeof label, "double pendulum rhs vs reference (%s)", g->name);
        e = mech_difftest(label, &double_pendulum_model, EOM_FN_RHS, 0, NULL, ref_rhs, &o);
        worst[0] = fmax(worst[0], e);
        snprintf(label, sizeof label, "double pendulum M, f vs reference (%s)", g->name);
        e = mech_difftest(label, &mf, EOM_FN_OUTPUTS, 0, NULL, ref_mf, &o);
        worst[1] = fmax(worst[1], e);
        snprintf(label, sizeof label, "double pendulum T+U vs reference (%s)", g->name);
        e = mech_difftest(label, &en, EOM_FN_OUTPUTS, 0, NULL, ref_energy, &o);
        worst[2] = fmax(worst[2], e);
        snprintf(label, sizeof label, "double pendulum positions vs reference (%s)", g->name);
        e = mech_difftest(label, &po, EOM_FN_OUTPUTS, 0, NULL, ref_pos, &o);
        worst[3] = fmax(worst[3], e);
        check_planar(&o);

        options_for(&o, g, 1, 51ul + (unsigned long)k);
        snprintf(label, sizeof label, "double pendulum jac_x vs FD of reference rhs (%s)", g->name);
        e = mech_difftest(label, &double_pendulum_model, EOM_FN_JAC_X, 1, NULL, ref_rhs, &o);
        worst[4] = fmax(worst[4], e);
        snprintf(label, sizeof label, "double pendulum jac_u vs FD of reference rhs (%s)", g->name);
        e = mech_difftest(label, &double_pendulum_model, EOM_FN_JAC_U, 1, NULL, ref_rhs, &o);
        worst[5] = fmax(worst[5], e);
    }
    printf("double pendulum worst rel err over all boxes: rhs %.3g, M/f %.3g, T+U %.3g, "
           "positions %.3g, jac_x (FD) %.3g, jac_u (FD) %.3g\n",
           worst[0], worst[1], worst[2], worst[3], worst[4], worst[5]);

    options_for(&o, &regions[0], 0, 61ul);
    mech_difftest_must_fail("double pendulum positions vs absolute-angle reference", &po,
                            EOM_FN_OUTPUTS, 0, NULL, ref_pos_absolute, &o, NULL);
    mech_difftest_must_fail("double pendulum rhs vs reference with 2 q1' q2' as q1' q2'",
                            &double_pendulum_model, EOM_FN_RHS, 0, NULL, ref_rhs_lost_two, &o,
                            NULL);
    options_for(&o, &regions[0], 1, 62ul);
    mech_difftest_must_fail("double pendulum jac_x vs FD of that rhs", &double_pendulum_model,
                            EOM_FN_JAC_X, 1, NULL, ref_rhs_lost_two, &o, NULL);
    return mech_exit("mech_double_pendulum_difftest");
}
