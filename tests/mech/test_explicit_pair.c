/* test_explicit_pair.c - mass-matrix form against the symbolic explicit form. Each pair in
 * tests/mech/explicit_pair.def is one model emitted twice (the double pendulum, the top, the
 * helicopter, and a kitchen-sink model for every path of the kinematics and of the Newton-Euler
 * residual that the mass-matrix jac_x differentiates): `<name>_mm` computes M and f and
 * solves M qdd = f with the emitted Cholesky; `<name>_ex` has `option explicit` (qdd = M^-1 f
 * solved by GiNaC, its Jacobians differentiated from that). The two derivations share only the
 * model text, so rhs, jac_x and jac_u must agree at every random point to rounding.
 *
 * The pairs are linked from their own generated library (not eom_generated, whose registry this
 * program does not need). The helicopter pair is compiled in only with
 * -DEOM_MECH_EXPLICIT_HELICOPTER=ON (MECH_HAVE_HELI_EX): generating heli_ex takes minutes (see
 * tests/mech.cmake). At an exactly singular M (the top at theta = 0) the two forms fail
 * differently, as docs/c_api.md says: the mass-matrix form with EOM_ERR_SINGULAR_MASS (output
 * untouched), the explicit form with EOM_ERR_NONFINITE. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "dp_ex.h"
#include "dp_mm.h"
#include "eom_difftest.h"
#include "heli_mm.h"
#include "ks_ex.h"
#include "ks_mm.h"
#include "mech_util.h"
#include "top_ex.h"
#include "top_mm.h"
#ifdef MECH_HAVE_HELI_EX
#include "heli_ex.h"
#endif

/* The harness draws parameter blocks of the tested (_mm) model; the adapters hand the explicit
 * model a block of its own, filled by parameter NAME (the eom_rhs_fn signature has no context
 * pointer, hence the file-scope pair). */
static const eom_model *cur_mm, *cur_ex;

enum { MAX_PARAMS = 32 };

static int map_params(const void *p_mm, double *block)
{
    int i, j;
    if (cur_ex->params_size > sizeof(double) * MAX_PARAMS)
        return EOM_ERR_BAD_ARGUMENT;
    memset(block, 0, sizeof(double) * MAX_PARAMS);
    for (i = 0; i < cur_ex->np; ++i) {
        int found = 0;
        for (j = 0; j < cur_mm->np; ++j)
            if (strcmp(cur_ex->param_names[i], cur_mm->param_names[j]) == 0) {
                memcpy((char *)block + cur_ex->param_offsets[i],
                       (const char *)p_mm + cur_mm->param_offsets[j], sizeof(double));
                found = 1;
            }
        if (!found)
            return EOM_ERR_BAD_ARGUMENT;
    }
    return EOM_OK;
}

static int ex_rhs(double t, const double *x, const double *u, const void *p, double *y)
{
    double block[MAX_PARAMS];
    int rc = map_params(p, block);
    return rc != EOM_OK ? rc : cur_ex->rhs(t, x, u, block, y);
}

static int ex_jac_x(double t, const double *x, const double *u, const void *p, double *y)
{
    double block[MAX_PARAMS];
    int rc = map_params(p, block);
    return rc != EOM_OK ? rc : cur_ex->jac_x(t, x, u, block, y);
}

static int ex_jac_u(double t, const double *x, const double *u, const void *p, double *y)
{
    double block[MAX_PARAMS];
    int rc = map_params(p, block);
    return rc != EOM_OK ? rc : cur_ex->jac_u(t, x, u, block, y);
}

/* The two descriptors describe the same system: same sizes and names. */
static int same_interface(const eom_model *a, const eom_model *b)
{
    int i, ok = a->nx == b->nx && a->nu == b->nu && a->np == b->np && a->nq == b->nq;
    MECH_CHECK(ok, "%s and %s differ in size", a->name, b->name);
    for (i = 0; ok && i < a->nx; ++i)
        ok = strcmp(a->state_names[i], b->state_names[i]) == 0;
    for (i = 0; ok && i < a->nu; ++i)
        ok = strcmp(a->input_names[i], b->input_names[i]) == 0;
    MECH_CHECK(ok, "%s and %s differ in state or input names", a->name, b->name);
    return ok;
}

static void compare_pair(const eom_model *mm, const eom_model *ex, const double *xc,
                         double scale_x, double scale_u, unsigned long seed, const char *box)
{
    eom_difftest_options o;
    char label[128];
    double e[3] = {0, 0, 0};
    if (!same_interface(mm, ex))
        return;
    cur_mm = mm;
    cur_ex = ex;
    eom_difftest_defaults(&o);
    o.seed = seed;
    o.x_center = xc;
    o.scale_x = scale_x;
    o.scale_u = scale_u;
    o.scale_p = 0.3;
    snprintf(label, sizeof label, "%s rhs vs %s (%s)", mm->name, ex->name, box);
    e[0] = mech_difftest(label, mm, EOM_FN_RHS, 0, NULL, ex_rhs, &o);
    snprintf(label, sizeof label, "%s jac_x vs %s (%s)", mm->name, ex->name, box);
    e[1] = mech_difftest(label, mm, EOM_FN_JAC_X, 0, NULL, ex_jac_x, &o);
    if (mm->nu > 0) {
        snprintf(label, sizeof label, "%s jac_u vs %s (%s)", mm->name, ex->name, box);
        e[2] = mech_difftest(label, mm, EOM_FN_JAC_U, 0, NULL, ex_jac_u, &o);
    }
    printf("%s vs %s (%s): worst rel err rhs %.3g, jac_x %.3g, jac_u %.3g\n", mm->name, ex->name,
           box, e[0], e[1], e[2]);
}

/* At a singular M: mass-matrix form EOM_ERR_SINGULAR_MASS with the output untouched, explicit
 * form EOM_ERR_NONFINITE (it divides by det M = 0). */
static void check_singular(const eom_model *mm, const eom_model *ex, const double *x,
                           const double *u)
{
    double pm[MAX_PARAMS], pe[MAX_PARAMS], out[64];
    int k, rc, untouched = 1;
    cur_mm = mm;
    cur_ex = ex;
    mm->default_params(pm);
    MECH_CHECK(map_params(pm, pe) == EOM_OK, "%s: parameters", ex->name);
    for (k = 0; k < 64; ++k)
        out[k] = -12345.0;
    rc = mm->rhs(0.0, x, u, pm, out);
    MECH_CHECK(rc == EOM_ERR_SINGULAR_MASS, "%s rhs at singular M: rc %d", mm->name, rc);
    rc = mm->jac_x(0.0, x, u, pm, out);
    MECH_CHECK(rc == EOM_ERR_SINGULAR_MASS, "%s jac_x at singular M: rc %d", mm->name, rc);
    for (k = 0; k < 64; ++k)
        untouched = untouched && out[k] == -12345.0;
    MECH_CHECK(untouched, "%s: output written although SINGULAR_MASS", mm->name);
    rc = ex->rhs(0.0, x, u, pe, out);
    MECH_CHECK(rc == EOM_ERR_NONFINITE, "%s rhs at singular M: rc %d", ex->name, rc);
    rc = ex->jac_x(0.0, x, u, pe, out);
    MECH_CHECK(rc == EOM_ERR_NONFINITE, "%s jac_x at singular M: rc %d", ex->name, rc);
    printf("%s / %s at singular M: SINGULAR_MASS / NONFINITE as documented\n", mm->name,
           ex->name);
}

int main(void)
{
    {
        static const double a[4] = {0.0, 0.0, 0.0, 0.0};
        static const double b[4] = {2.5, -2.0, 4.0, -4.0};
        compare_pair(&dp_mm_model, &dp_ex_model, a, 3.0, 2.0, 71ul, "box A");
        compare_pair(&dp_mm_model, &dp_ex_model, b, 0.6, 2.0, 72ul, "box B");
    }
    {
        /* theta away from 0 and pi, where z-x-z Euler angles make M singular */
        static const double a[6] = {0.0, 1.2, 0.0, 0.0, 0.0, 0.0};      /* theta in [0.3, 2.1] */
        static const double b[6] = {2.0, 1.6, -2.0, 3.0, -3.0, 30.0};   /* theta in [0.8, 2.4] */
        static const double sing[6] = {0.3, 0.0, 0.2, 0.5, 0.1, 30.0};  /* theta = 0 */
        compare_pair(&top_mm_model, &top_ex_model, a, 0.75, 0.0, 73ul, "box A");
        compare_pair(&top_mm_model, &top_ex_model, b, 0.5, 0.0, 74ul, "box B");
        check_singular(&top_mm_model, &top_ex_model, sing, NULL);
    }
    {
        /* the prismatic joint and the moving points are exercised far from x0 too */
        static const double a[6] = {0.3, 0.5, -0.4, 0.2, -0.1, 0.3};
        static const double b[6] = {-2.0, -1.5, 2.5, 3.0, -2.0, -3.0};
        compare_pair(&ks_mm_model, &ks_ex_model, a, 1.0, 2.0, 78ul, "box A");
        compare_pair(&ks_mm_model, &ks_ex_model, b, 0.8, 2.0, 79ul, "box B");
    }
#ifdef MECH_HAVE_HELI_EX
    {
        static const double a[6] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
        static const double b[6] = {3.0, 0.6, 2.0, 2.0, -2.0, 3.0};
        static const double c[6] = {-2.0, -0.6, -2.5, -2.0, 2.0, -3.0};
        compare_pair(&heli_mm_model, &heli_ex_model, a, 1.3, 4.0, 75ul, "box A");
        compare_pair(&heli_mm_model, &heli_ex_model, b, 0.7, 4.0, 76ul, "box B");
        compare_pair(&heli_mm_model, &heli_ex_model, c, 0.7, 4.0, 77ul, "box C");
        /* No singular check here: cos(epsilon) is never exactly 0 in double, so det M is tiny
         * but not 0 and the explicit form returns huge finite numbers (test_errors.c covers the
         * mass-matrix form at epsilon = pi/2). */
    }
#else
    printf("helicopter pair not compiled (configure with -DEOM_MECH_EXPLICIT_HELICOPTER=ON)\n");
#endif
    return mech_exit("mech_explicit_pair");
}
