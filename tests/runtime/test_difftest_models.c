/* test_difftest_models.c - the generated oscillator and tank against hand-written transcriptions
 * of the exam's equations (tests/reference), through the diff-test harness; deliberately wrong
 * references must be caught with the right worst component; and the harness's own contract
 * (reproducible points, the box, the tolerance, NaN and error handling). */
#include "eom_difftest.h"
#include "eom_reference.h"
#include "oscillator.h"
#include "tank.h"
#include "test_util.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* ---- deliberately wrong references: one wrong term each ------------------------------------- */

/* v' = -w0 y: the square dropped. */
static int osc_wrong_rhs(double t, const double *x, const double *u, const void *p, double *xdot)
{
    int rc = oscillator_ref_rhs(t, x, u, p, xdot);
    xdot[1] = -((const oscillator_params *)p)->w0 * x[0];
    return rc;
}

/* Jacket heat term without its h: G/(rho_c cp_c Vc) (T - Tc). */
static int tank_wrong_rhs(double t, const double *x, const double *u, const void *p, double *xdot)
{
    const tank_params *q = p;
    int rc = tank_ref_rhs(t, x, u, p, xdot);
    xdot[2] = u[3] / (q->rho_c * q->Vc) * (u[4] - x[2]) +
              q->G / (q->rho_c * q->cp_c * q->Vc) * (x[1] - x[2]);
    return rc;
}

/* d(dT/dt)/dh with the wrong sign. */
static int tank_wrong_jac_x(double t, const double *x, const double *u, const void *p, double *J)
{
    int rc = tank_ref_jac_x(t, x, u, p, J);
    J[3 * 1 + 0] = -J[3 * 1 + 0];
    return rc;
}

/* d(dTc/dt)/dT3 one per cent too large. */
static int tank_wrong_jac_u(double t, const double *x, const double *u, const void *p, double *B)
{
    int rc = tank_ref_jac_u(t, x, u, p, B);
    B[5 * 2 + 4] *= 1.01;
    return rc;
}

/* heat with the inlet temperature T1 in place of T. */
static int tank_wrong_outputs(double t, const double *x, const double *u, const void *p, double *y)
{
    const tank_params *q = p;
    int rc = tank_ref_outputs(t, x, u, p, y);
    y[1] = q->G * x[0] * (u[2] - x[2]);
    return rc;
}

/* Differs from the reference by exactly a relative 1e-6 in every component. */
static int tank_scaled_rhs(double t, const double *x, const double *u, const void *p, double *xdot)
{
    int i, rc = tank_ref_rhs(t, x, u, p, xdot);
    for (i = 0; i < 3; ++i)
        xdot[i] *= 1.0 + 1e-6;
    return rc;
}

/* NaN in dT/dt only. */
static int tank_nan_rhs(double t, const double *x, const double *u, const void *p, double *xdot)
{
    int rc = tank_ref_rhs(t, x, u, p, xdot);
    xdot[1] = (double)NAN;
    return rc;
}

/* Forgets to write dTc/dt. */
static int tank_forgetful_rhs(double t, const double *x, const double *u, const void *p,
                              double *xdot)
{
    double full[3];
    int rc = tank_ref_rhs(t, x, u, p, full);
    xdot[0] = full[0];
    xdot[1] = full[1];
    return rc;
}

/* Fails once the level is above 1.05. */
static int tank_failing_rhs(double t, const double *x, const double *u, const void *p, double *xdot)
{
    if (x[0] > 1.05)
        return EOM_ERR_SINGULAR_MASS;
    return tank_ref_rhs(t, x, u, p, xdot);
}

static double *work_for(const eom_model *m)
{
    double *w = malloc(eom_difftest_work_size(m) * sizeof *w);
    CHECK(w != NULL, "out of memory");
    return w;
}

/* Runs one comparison that must pass and have compared every component at every point. */
static void expect_pass(const eom_model *m, eom_fn_kind kind, eom_rhs_fn ref, long entries)
{
    eom_difftest_options o;
    eom_difftest_report r;
    double *w = work_for(m);
    int rc;
    eom_difftest_defaults(&o);
    rc = eom_difftest_compare(m, kind, NULL, ref, &o, w, eom_difftest_work_size(m), &r);
    CHECK(rc == EOM_OK, "%s kind %d: rc %d: %s", m->name, (int)kind, rc, r.message);
    CHECK(r.pass, "%s", r.message);
    CHECK(r.points == o.points && r.compared == (long)o.points * entries,
          "%s kind %d: %d points, %ld components compared", m->name, (int)kind, r.points,
          r.compared);
    if (!r.pass)
        eom_difftest_print(stderr, m, &o, &r, w, eom_difftest_work_size(m));
    free(w);
}

/* Runs one comparison that must fail with the given worst component, and checks the reported
 * values against the two functions evaluated afresh at the regenerated point. */
static void expect_worst(const eom_model *m, eom_fn_kind kind, eom_rhs_fn ref, const char *name,
                         int row, int col)
{
    eom_difftest_options o;
    eom_difftest_report r;
    eom_rhs_fn tested;
    double *w = work_for(m);
    double t, x[16], u[16], p[16], a[64], b[64];
    int rc, idx;
    eom_difftest_defaults(&o);
    rc = eom_difftest_compare(m, kind, NULL, ref, &o, w, eom_difftest_work_size(m), &r);
    CHECK(rc == EOM_OK, "rc %d: %s", rc, r.message);
    CHECK(!r.pass && r.failures > 0, "wrong reference passed: %s", r.message);
    CHECK(strcmp(r.worst_name, name) == 0, "worst component %s, expected %s", r.worst_name, name);
    CHECK(r.worst_row == row && r.worst_col == col, "worst (%d, %d), expected (%d, %d)",
          r.worst_row, r.worst_col, row, col);
    CHECK(strstr(r.message, name) != NULL, "message does not name %s: %s", name, r.message);

    rc = eom_difftest_point(m, &o, r.worst_point, &t, x, u, p);
    CHECK(rc == EOM_OK && t == r.worst_t, "point %d not reproduced", r.worst_point);
    tested = kind == EOM_FN_RHS     ? m->rhs
             : kind == EOM_FN_JAC_X ? m->jac_x
             : kind == EOM_FN_JAC_U ? m->jac_u
                                    : m->outputs;
    CHECK(tested(t, x, u, p, a) == 0 && ref(t, x, u, p, b) == 0, "re-evaluation failed");
    idx = col < 0 ? row : row * (kind == EOM_FN_JAC_X ? m->nx : m->nu) + col;
    CHECK(a[idx] == r.worst_tested && b[idx] == r.worst_reference,
          "reported values %.17g / %.17g, re-evaluated %.17g / %.17g", r.worst_tested,
          r.worst_reference, a[idx], b[idx]);
    CHECK(test_close(r.worst_rel_err, fabs(a[idx] - b[idx]) / fmax(fabs(a[idx]), fabs(b[idx])),
                     1e-15),
          "relative error %.17g", r.worst_rel_err);
    free(w);
}

static void test_models_match_references(void)
{
    const eom_model *osc = test_model("oscillator"), *tank = test_model("tank");
    if (osc == NULL || tank == NULL)
        return;
    expect_pass(osc, EOM_FN_RHS, oscillator_ref_rhs, 2);
    expect_pass(osc, EOM_FN_JAC_X, oscillator_ref_jac_x, 4);
    expect_pass(osc, EOM_FN_OUTPUTS, oscillator_ref_outputs, 1);
    expect_pass(tank, EOM_FN_RHS, tank_ref_rhs, 3);
    expect_pass(tank, EOM_FN_JAC_X, tank_ref_jac_x, 9);
    expect_pass(tank, EOM_FN_JAC_U, tank_ref_jac_u, 15);
    expect_pass(tank, EOM_FN_OUTPUTS, tank_ref_outputs, 2);
}

static void test_wrong_references_are_named(void)
{
    const eom_model *osc = test_model("oscillator"), *tank = test_model("tank");
    if (osc == NULL || tank == NULL)
        return;
    expect_worst(osc, EOM_FN_RHS, osc_wrong_rhs, "xdot[v]", 1, -1);
    expect_worst(tank, EOM_FN_RHS, tank_wrong_rhs, "xdot[Tc]", 2, -1);
    expect_worst(tank, EOM_FN_JAC_X, tank_wrong_jac_x, "jac_x[T][h]", 1, 0);
    expect_worst(tank, EOM_FN_JAC_U, tank_wrong_jac_u, "jac_u[Tc][T3]", 2, 4);
    expect_worst(tank, EOM_FN_OUTPUTS, tank_wrong_outputs, "y[heat]", 1, -1);
}

/* The combined tolerance: a relative difference of exactly 1e-6 fails at rel_tol 1e-9 with that
 * relative error reported, and passes at rel_tol 2e-6. */
static void test_tolerance(void)
{
    const eom_model *tank = test_model("tank");
    eom_difftest_options o;
    eom_difftest_report r;
    double *w;
    if (tank == NULL)
        return;
    w = work_for(tank);
    eom_difftest_defaults(&o);
    CHECK(eom_difftest_compare(tank, EOM_FN_RHS, tank_scaled_rhs, tank_ref_rhs, &o, w,
                               eom_difftest_work_size(tank), &r) == EOM_OK,
          "%s", r.message);
    /* All but the few components so close to zero (dh/dt near the level's equilibrium) that
     * abs_tol covers a 1e-6 relative difference. */
    CHECK(!r.pass && r.failures > r.compared - r.compared / 100, "%ld of %ld failed", r.failures,
          r.compared);
    CHECK(fabs(r.worst_rel_err - 1e-6) < 1e-9, "worst relative error %.17g", r.worst_rel_err);
    o.rel_tol = 2e-6;
    CHECK(eom_difftest_compare(tank, EOM_FN_RHS, tank_scaled_rhs, tank_ref_rhs, &o, w,
                               eom_difftest_work_size(tank), &r) == EOM_OK &&
              r.pass,
          "%s", r.message);
    CHECK(r.worst_ratio > 0.4 && r.worst_ratio <= 0.5 + 1e-6, "worst ratio %g", r.worst_ratio);
    free(w);
}

/* Same seed, same points and report; another seed, other points; the box is as documented. */
static void test_points(void)
{
    const eom_model *tank = test_model("tank");
    eom_difftest_options o, o2;
    eom_difftest_report r1, r2;
    tank_params pc, p;
    double *w, t, t2, x[3], u[5], lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
    int k, i, outside = 0;
    if (tank == NULL)
        return;
    w = work_for(tank);
    eom_difftest_defaults(&o);
    eom_difftest_compare(tank, EOM_FN_RHS, NULL, tank_wrong_rhs, &o, w,
                         eom_difftest_work_size(tank), &r1);
    eom_difftest_compare(tank, EOM_FN_RHS, NULL, tank_wrong_rhs, &o, w,
                         eom_difftest_work_size(tank), &r2);
    CHECK(r1.worst_point == r2.worst_point && r1.worst_tested == r2.worst_tested &&
              r1.worst_reference == r2.worst_reference,
          "two runs with one seed differ");
    o2 = o;
    o2.seed = 2;
    eom_difftest_point(tank, &o, 7, &t, x, u, &p);
    eom_difftest_point(tank, &o2, 7, &t2, x, u, &p);
    CHECK(t != t2, "seeds 1 and 2 gave the same point 7");

    for (k = 0; k < 2000; ++k) {
        eom_difftest_point(tank, &o, k, &t, x, u, &p);
        outside += t < o.t_min || t > o.t_max;
        for (i = 0; i < 3; ++i) {
            double c = tank->x0[i], half = o.scale_x * fmax(fabs(c), 1.0);
            outside += x[i] < c - half || x[i] > c + half;
            lo[i] = fmin(lo[i], (x[i] - c) / half);
            hi[i] = fmax(hi[i], (x[i] - c) / half);
        }
        for (i = 0; i < 5; ++i) {
            double c = tank->u0[i], half = o.scale_u * fmax(fabs(c), 1.0);
            outside += u[i] < c - half || u[i] > c + half;
        }
        /* parameters spread relative to themselves: Vc = 0.1 stays in [0.09, 0.11] */
        outside +=
            p.rho < 900 || p.rho > 1100 || p.G < 1800 || p.G > 2200 || p.Vc < 0.09 || p.Vc > 0.11;
    }
    CHECK(outside == 0, "%d draws outside the box", outside);
    for (i = 0; i < 3; ++i)
        CHECK(lo[i] < -0.99 && hi[i] > 0.99, "state %d spans only [%g, %g] of [-1, 1]", i, lo[i],
              hi[i]);

    /* Scale 0 pins; a caller's centre is used. */
    tank_default_params(&pc);
    pc.G = 5000.0;
    o.scale_x = o.scale_p = 0.0;
    o.p_center = &pc;
    eom_difftest_point(tank, &o, 3, &t, x, u, &p);
    CHECK(x[0] == 1.0 && x[1] == 340.0 && x[2] == 300.0, "scale 0 did not pin the state");
    CHECK(p.G == 5000.0 && p.rho == 1000.0, "caller's parameter centre not used (G = %g)", p.G);
    free(w);
}

static void test_bad_values_and_errors(void)
{
    const eom_model *tank = test_model("tank"), *osc = test_model("oscillator");
    eom_difftest_options o;
    eom_difftest_report r;
    double *w;
    FILE *f;
    char buf[2048];
    size_t n;
    int rc;
    if (tank == NULL || osc == NULL)
        return;
    w = work_for(tank);
    eom_difftest_defaults(&o);

    rc = eom_difftest_compare(tank, EOM_FN_RHS, NULL, tank_nan_rhs, &o, w,
                              eom_difftest_work_size(tank), &r);
    CHECK(rc == EOM_OK && !r.pass && strcmp(r.worst_name, "xdot[T]") == 0,
          "NaN not reported as worst: %s", r.message);
    CHECK(r.failures == o.points, "%ld failures for %d NaNs", r.failures, o.points);

    rc = eom_difftest_compare(tank, EOM_FN_RHS, tank_forgetful_rhs, tank_ref_rhs, &o, w,
                              eom_difftest_work_size(tank), &r);
    CHECK(rc == EOM_OK && !r.pass && strcmp(r.worst_name, "xdot[Tc]") == 0,
          "unwritten component not caught: %s", r.message);

    rc = eom_difftest_compare(tank, EOM_FN_RHS, NULL, tank_failing_rhs, &o, w,
                              eom_difftest_work_size(tank), &r);
    CHECK(rc == EOM_ERR_SINGULAR_MASS, "error code of the reference not returned: %d", rc);
    CHECK(strstr(r.message, "reference") != NULL && r.worst_point >= 0, "%s", r.message);

    rc = eom_difftest_compare(tank, EOM_FN_RHS, NULL, tank_ref_rhs, &o, w,
                              eom_difftest_work_size(tank) - 1, &r);
    CHECK(rc == EOM_ERR_NO_MEMORY, "short workspace accepted: %d", rc);
    rc = eom_difftest_compare(osc, EOM_FN_JAC_U, NULL, oscillator_ref_rhs, &o, w,
                              eom_difftest_work_size(tank), &r);
    CHECK(rc == EOM_ERR_NO_FUNCTION, "jac_u of a model without inputs: %d", rc);
    rc =
        eom_difftest_compare(tank, EOM_FN_RHS, NULL, NULL, &o, w, eom_difftest_work_size(tank), &r);
    CHECK(rc == EOM_ERR_BAD_ARGUMENT, "NULL reference accepted: %d", rc);
    o.points = 0;
    rc = eom_difftest_compare(tank, EOM_FN_RHS, NULL, tank_ref_rhs, &o, w,
                              eom_difftest_work_size(tank), &r);
    CHECK(rc == EOM_ERR_BAD_ARGUMENT, "0 points accepted: %d", rc);

    /* The printed report names the component and the point's values by name. */
    eom_difftest_defaults(&o);
    eom_difftest_compare(tank, EOM_FN_JAC_X, NULL, tank_wrong_jac_x, &o, w,
                         eom_difftest_work_size(tank), &r);
    f = tmpfile();
    CHECK(f != NULL, "tmpfile failed");
    if (f != NULL) {
        eom_difftest_print(f, tank, &o, &r, w, eom_difftest_work_size(tank));
        rewind(f);
        n = fread(buf, 1, sizeof buf - 1, f);
        buf[n] = '\0';
        fclose(f);
        CHECK(strstr(buf, "jac_x[T][h]") != NULL && strstr(buf, "state h = ") != NULL &&
                  strstr(buf, "input T1 = ") != NULL && strstr(buf, "param Vc = ") != NULL,
              "printed report incomplete:\n%s", buf);
    }
    free(w);
}

int main(void)
{
    test_models_match_references();
    test_wrong_references_are_named();
    test_tolerance();
    test_points();
    test_bad_values_and_errors();
    return test_exit_status("runtime_difftest_models");
}
