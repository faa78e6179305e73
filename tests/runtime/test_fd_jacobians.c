/* test_fd_jacobians.c - jac_x and jac_u of every model in eom_all_models against central finite
 * differences of its rhs, so that each model added to models.def is covered without a new test.
 * A model without a Jacobian is reported (not silently passed); jac_u of a model without inputs
 * has nothing to check. A deliberately wrong Jacobian proves the check can fail. */
#include "eom_difftest.h"
#include "test_util.h"

#include <stdlib.h>
#include <string.h>

static void check_model(const eom_model *m)
{
    eom_difftest_options o;
    eom_difftest_report r;
    size_t len = eom_difftest_work_size(m);
    double *w = malloc(len * sizeof *w);
    int rc;
    CHECK(w != NULL, "out of memory");
    if (w == NULL)
        return;
    eom_difftest_fd_defaults(&o);

    CHECK(m->jac_x != NULL, "model %s has no jac_x", m->name);
    if (m->jac_x != NULL) {
        rc = eom_difftest_fd(m, EOM_FN_JAC_X, NULL, NULL, &o, w, len, &r);
        CHECK(rc == EOM_OK && r.pass, "%s (rc %d)", r.message, rc);
        CHECK(r.compared == (long)o.points * m->nx * m->nx, "%s: %ld entries compared", m->name,
              r.compared);
        if (rc != EOM_OK || !r.pass)
            eom_difftest_print(stderr, m, &o, &r, w, len);
        else
            printf("%s\n", r.message);
    }
    if (m->nu > 0) {
        CHECK(m->jac_u != NULL, "model %s has inputs but no jac_u", m->name);
        if (m->jac_u != NULL) {
            rc = eom_difftest_fd(m, EOM_FN_JAC_U, NULL, NULL, &o, w, len, &r);
            CHECK(rc == EOM_OK && r.pass, "%s (rc %d)", r.message, rc);
            CHECK(r.compared == (long)o.points * m->nx * m->nu, "%s: %ld entries compared", m->name,
                  r.compared);
            if (rc != EOM_OK || !r.pass)
                eom_difftest_print(stderr, m, &o, &r, w, len);
            else
                printf("%s\n", r.message);
        }
    }
    free(w);
}

/* The model's own jac_x with entry (row, col) off by one part in 1e4: far below what a diff test
 * by eye would notice, far above the finite-difference noise. The function signature has no
 * context pointer, so the entry to spoil is passed in file-scope variables (test code only). */
static const eom_model *wrong_model;
static int wrong_row, wrong_col;

static int jac_x_off(double t, const double *x, const double *u, const void *p, double *J)
{
    int rc = wrong_model->jac_x(t, x, u, p, J);
    J[wrong_row * wrong_model->nx + wrong_col] *= 1.0 + 1e-4;
    return rc;
}

static void check_detects_wrong_entry(const char *name, int row, int col, const char *expect)
{
    const eom_model *m = test_model(name);
    eom_difftest_options o;
    eom_difftest_report r;
    size_t len;
    double *w;
    if (m == NULL)
        return;
    len = eom_difftest_work_size(m);
    w = malloc(len * sizeof *w);
    CHECK(w != NULL, "out of memory");
    if (w == NULL)
        return;
    wrong_model = m;
    wrong_row = row;
    wrong_col = col;
    eom_difftest_fd_defaults(&o);
    CHECK(eom_difftest_fd(m, EOM_FN_JAC_X, NULL, jac_x_off, &o, w, len, &r) == EOM_OK, "%s",
          r.message);
    CHECK(!r.pass && strcmp(r.worst_name, expect) == 0, "wrong entry %s not caught: %s", expect,
          r.message);
    printf("%s: a 1e-4 relative error in %s fails at %.3g x tolerance\n", name, expect,
           r.worst_ratio);
    free(w);
}

int main(void)
{
    int i;
    CHECK(eom_all_models_count >= 1, "empty registry");
    for (i = 0; i < eom_all_models_count; ++i) {
        CHECK(eom_all_models[i] != NULL, "registry entry %d is NULL", i);
        if (eom_all_models[i] != NULL)
            check_model(eom_all_models[i]);
    }
    check_detects_wrong_entry("tank", 2, 0, "jac_x[Tc][h]");
    check_detects_wrong_entry("oscillator", 1, 0, "jac_x[v][y]");
    return test_exit_status("runtime_fd_jacobians");
}
