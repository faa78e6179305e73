/* test_helicopter_difftest.c - the generated helicopter against the hand-written reference
 * tests/reference/helicopter_ref.c (docs/helicopter.md), at random points of the diff-test
 * harness: rhs, M and f, T + U, the three positions, and jac_x / jac_u against central finite
 * differences of the REFERENCE rhs (so the Jacobians are checked against something the generator
 * did not produce). Two printed typos of the exam (docs/helicopter.md, items 1 and 9) put into
 * the reference must make the comparison fail at the right component.
 *
 * Points: three boxes of the state (|epsilon| <= 1.3, away from the gimbal lock at +-pi/2; all
 * angles over a wide range; rates up to 5 rad/s), thrusts in [-3.8, 4.2] N, every parameter
 * +-30 % around the defaults (so m_f != m_b in general). */
#include <math.h>
#include <stdio.h>

#include "eom_difftest.h"
#include "helicopter.h"
#include "heli_ref_binding.h"
#include "mech_util.h"

static heli_ref_params ref_params(const void *p)
{
    return heli_ref_params_of((const helicopter_params *)p);
}

static int ref_rhs(double t, const double *x, const double *u, const void *p, double *xdot)
{
    heli_ref_params q = ref_params(p);
    return heli_ref_rhs(t, x, u, &q, xdot);
}

static int ref_mf(double t, const double *x, const double *u, const void *p, double *y)
{
    heli_ref_params q = ref_params(p);
    (void)t;
    return heli_ref_mass_forcing(x, u, &q, y, y + 9);
}

static int ref_energy(double t, const double *x, const double *u, const void *p, double *y)
{
    heli_ref_params q = ref_params(p);
    (void)t;
    (void)u;
    y[0] = heli_ref_energy(x, &q);
    return 0;
}

static int ref_pos(double t, const double *x, const double *u, const void *p, double *y)
{
    heli_ref_params q = ref_params(p);
    (void)t;
    (void)u;
    heli_ref_positions(x, &q, y, y + 3, y + 6);
    return 0;
}

/* Printed typo 1: y_b with +Lh sin(lambda) cos(p), i.e. 2 Lh sl cp more than the derived one. */
static int ref_pos_printed(double t, const double *x, const double *u, const void *p, double *y)
{
    const helicopter_params *g = p;
    int rc = ref_pos(t, x, u, p, y);
    y[4] += 2.0 * g->Lh * sin(x[0]) * cos(x[2]);
    return rc;
}

/* Printed error 9: tau_lambda = (F_b - F_f)(Lh se - La ce sp), which is the derived one plus
 * 2 F_f La ce sp. qdd then solves M qdd = f + that, with the reference's M. */
static int ref_rhs_printed(double t, const double *x, const double *u, const void *p, double *xdot)
{
    const helicopter_params *g = p;
    heli_ref_params q = ref_params(p);
    double M[9], f[3];
    int i;
    (void)t;
    heli_ref_mass_forcing(x, u, &q, M, f);
    f[0] += 2.0 * u[0] * g->La * cos(x[1]) * sin(x[2]);
    if (mech_solve(3, M, f) != 0)
        return EOM_ERR_SINGULAR_MASS;
    for (i = 0; i < 3; ++i) {
        xdot[i] = x[3 + i];
        xdot[3 + i] = f[i];
    }
    return 0;
}

typedef struct region {
    const char *name;
    double xc[HELICOPTER_NX];
    double scale_x;
} region;

static const region regions[3] = {
    {"box A", {0.0, 0.0, 0.0, 0.0, 0.0, 0.0}, 1.3},        /* all of q, qdot in [-1.3, 1.3] */
    {"box B", {3.0, 0.6, 2.0, 2.0, -2.0, 3.0}, 0.7},       /* epsilon in [-0.1, 1.3] */
    {"box C", {-2.0, -0.6, -2.5, -2.0, 2.0, -3.0}, 0.7}};  /* epsilon in [-1.3, 0.1] */

static void options_for(eom_difftest_options *o, const region *g, int fd, unsigned long seed)
{
    if (fd)
        eom_difftest_fd_defaults(o);
    else
        eom_difftest_defaults(o);
    o->seed = seed;
    o->x_center = g->xc;
    o->scale_x = g->scale_x;
    o->scale_u = 4.0; /* u0 = 0.2305 +- 4 N */
    o->scale_p = 0.3;
}

int main(void)
{
    mech_views views = mech_model_views(&helicopter_model);
    eom_model mf = views.mass_forcing, en = views.energy, po = views.positions;
    eom_difftest_options o;
    double worst[6] = {0, 0, 0, 0, 0, 0};
    int k;
    char label[96];

    for (k = 0; k < 3; ++k) {
        const region *g = &regions[k];
        double e;
        options_for(&o, g, 0, 11ul + (unsigned long)k);
        snprintf(label, sizeof label, "helicopter rhs vs reference (%s)", g->name);
        e = mech_difftest(label, &helicopter_model, EOM_FN_RHS, 0, NULL, ref_rhs, &o);
        worst[0] = fmax(worst[0], e);
        snprintf(label, sizeof label, "helicopter M, f vs reference (%s)", g->name);
        e = mech_difftest(label, &mf, EOM_FN_OUTPUTS, 0, NULL, ref_mf, &o);
        worst[1] = fmax(worst[1], e);
        snprintf(label, sizeof label, "helicopter T+U vs reference (%s)", g->name);
        e = mech_difftest(label, &en, EOM_FN_OUTPUTS, 0, NULL, ref_energy, &o);
        worst[2] = fmax(worst[2], e);
        snprintf(label, sizeof label, "helicopter positions vs reference (%s)", g->name);
        e = mech_difftest(label, &po, EOM_FN_OUTPUTS, 0, NULL, ref_pos, &o);
        worst[3] = fmax(worst[3], e);

        options_for(&o, g, 1, 21ul + (unsigned long)k);
        snprintf(label, sizeof label, "helicopter jac_x vs FD of reference rhs (%s)", g->name);
        e = mech_difftest(label, &helicopter_model, EOM_FN_JAC_X, 1, NULL, ref_rhs, &o);
        worst[4] = fmax(worst[4], e);
        snprintf(label, sizeof label, "helicopter jac_u vs FD of reference rhs (%s)", g->name);
        e = mech_difftest(label, &helicopter_model, EOM_FN_JAC_U, 1, NULL, ref_rhs, &o);
        worst[5] = fmax(worst[5], e);
    }
    printf("helicopter worst rel err over all boxes: rhs %.3g, M/f %.3g, T+U %.3g, positions %.3g, "
           "jac_x (FD) %.3g, jac_u (FD) %.3g\n",
           worst[0], worst[1], worst[2], worst[3], worst[4], worst[5]);

    /* The exam's printed errors, put into the reference, are caught where they sit. */
    options_for(&o, &regions[0], 0, 31ul);
    mech_difftest_must_fail("helicopter positions vs printed y_b", &po, EOM_FN_OUTPUTS, 0, NULL,
                            ref_pos_printed, &o, "y[back_rotor.y]");
    mech_difftest_must_fail("helicopter rhs vs printed tau_lambda", &helicopter_model, EOM_FN_RHS,
                            0, NULL, ref_rhs_printed, &o, NULL);
    /* ... and the wrong rhs is also inconsistent with the generated Jacobian's u-column. */
    options_for(&o, &regions[0], 1, 32ul);
    mech_difftest_must_fail("helicopter jac_u vs FD of printed-tau_lambda rhs", &helicopter_model,
                            EOM_FN_JAC_U, 1, NULL, ref_rhs_printed, &o, NULL);
    return mech_exit("mech_helicopter_difftest");
}
