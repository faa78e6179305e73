/* mech_util.c - see mech_util.h. */
#include "mech_util.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

int mech_failures = 0;

int mech_exit(const char *program)
{
    if (mech_failures == 0) {
        printf("%s: all checks passed\n", program);
        return 0;
    }
    fprintf(stderr, "%s: %d check(s) FAILED\n", program, mech_failures);
    return 1;
}

eom_model mech_view(const eom_model *base, int ny, const char *const *names, eom_out_fn fn)
{
    eom_model v = *base;
    v.ny = ny;
    v.output_names = names;
    v.outputs = fn;
    return v;
}

enum { VIEW_MAX_NQ = 8, VIEW_MAX_POINTS = 16, VIEW_NAME = 48 };
static const eom_model *viewed;
static char mf_name_text[VIEW_MAX_NQ * (VIEW_MAX_NQ + 1)][VIEW_NAME];
static char pos_name_text[3 * VIEW_MAX_POINTS][VIEW_NAME];
static const char *mf_names[VIEW_MAX_NQ * (VIEW_MAX_NQ + 1)], *pos_names[3 * VIEW_MAX_POINTS];
static const char *const energy_names[1] = {"T+U"};

static int view_mf(double t, const double *x, const double *u, const void *p, double *y)
{
    return viewed->mass_forcing(t, x, u, p, y, y + viewed->nspeeds * viewed->nspeeds);
}

static int view_energy(double t, const double *x, const double *u, const void *p, double *y)
{
    double T, U;
    int rc = viewed->energy(t, x, u, p, &T, &U);
    y[0] = T + U;
    return rc;
}

static int view_positions(double t, const double *x, const double *u, const void *p, double *y)
{
    return viewed->positions(t, x, u, p, y);
}

mech_views mech_model_views(const eom_model *m)
{
    mech_views v;
    const int nq = m->nspeeds;
    int i, j, k = 0;
    viewed = m;
    if (nq > VIEW_MAX_NQ || m->npoints > VIEW_MAX_POINTS) {
        MECH_CHECK(0, "%s: too large for the views", m->name);
        v.mass_forcing = mech_view(m, 0, mf_names, view_mf);
        v.energy = mech_view(m, 0, energy_names, view_energy);
        v.positions = mech_view(m, 0, pos_names, view_positions);
        return v;
    }
    for (i = 0; i < nq; ++i)
        for (j = 0; j < nq; ++j, ++k)
            snprintf(mf_name_text[k], VIEW_NAME, "M[%s,%s]", m->state_names[i], m->state_names[j]);
    for (i = 0; i < nq; ++i, ++k)
        snprintf(mf_name_text[k], VIEW_NAME, "f[%s]", m->state_names[i]);
    for (i = 0; i < k; ++i)
        mf_names[i] = mf_name_text[i];
    for (i = 0; i < m->npoints; ++i)
        for (j = 0; j < 3; ++j) {
            snprintf(pos_name_text[3 * i + j], VIEW_NAME, "%s.%c", m->point_names[i], "xyz"[j]);
            pos_names[3 * i + j] = pos_name_text[3 * i + j];
        }
    v.mass_forcing = mech_view(m, nq * (nq + 1), mf_names, view_mf);
    v.energy = mech_view(m, 1, energy_names, view_energy);
    v.positions = mech_view(m, 3 * m->npoints, pos_names, view_positions);
    return v;
}

static size_t entries_of(const eom_model *m, eom_fn_kind kind)
{
    switch (kind) {
    case EOM_FN_RHS:
        return (size_t)m->nx;
    case EOM_FN_JAC_X:
        return (size_t)m->nx * (size_t)m->nx;
    case EOM_FN_JAC_U:
        return (size_t)m->nx * (size_t)m->nu;
    case EOM_FN_OUTPUTS:
        return (size_t)m->ny;
    }
    return 0;
}

static double run(const char *label, const eom_model *m, eom_fn_kind kind, int fd,
                  eom_rhs_fn tested, eom_rhs_fn reference, const eom_difftest_options *o,
                  int expect_pass, const char *worst)
{
    eom_difftest_report r;
    size_t len = eom_difftest_work_size(m);
    double *w = malloc(len * sizeof *w);
    int rc;
    MECH_CHECK(w != NULL && len > 0, "%s: no workspace", label);
    if (w == NULL)
        return -1.0;
    if (fd)
        rc = eom_difftest_fd(m, kind, reference, tested, o, w, len, &r);
    else
        rc = eom_difftest_compare(m, kind, tested, reference, o, w, len, &r);
    MECH_CHECK(rc == EOM_OK, "%s: the comparison did not run (rc %d): %s", label, rc, r.message);
    if (rc != EOM_OK) {
        free(w);
        return -1.0;
    }
    MECH_CHECK(r.points == o->points, "%s: %d points evaluated, %d asked", label, r.points,
               o->points);
    MECH_CHECK(r.compared == (long)((size_t)o->points * entries_of(m, kind)),
               "%s: %ld components compared", label, r.compared);
    if (expect_pass) {
        MECH_CHECK(r.pass, "%s: %s", label, r.message);
        if (!r.pass)
            eom_difftest_print(stderr, m, o, &r, w, len);
        printf("%s: %d points, %ld components, worst %s: rel err %.3g, abs err %.3g (%.3g x "
               "tolerance)\n",
               label, r.points, r.compared, r.worst_name, r.worst_rel_err, r.worst_abs_err,
               r.worst_ratio);
    } else {
        MECH_CHECK(!r.pass, "%s: a deliberately wrong reference passed: %s", label, r.message);
        if (worst != NULL)
            MECH_CHECK(strcmp(r.worst_name, worst) == 0, "%s: worst component %s, expected %s",
                       label, r.worst_name, worst);
        printf("%s (wrong reference, must fail): %ld of %ld components fail, worst %s: tested "
               "%.10g, reference %.10g\n",
               label, r.failures, r.compared, r.worst_name, r.worst_tested, r.worst_reference);
    }
    free(w);
    return rc == EOM_OK ? r.worst_rel_err : -1.0;
}

double mech_difftest(const char *label, const eom_model *m, eom_fn_kind kind, int fd,
                     eom_rhs_fn tested, eom_rhs_fn reference, const eom_difftest_options *o)
{
    return run(label, m, kind, fd, tested, reference, o, 1, NULL);
}

void mech_difftest_must_fail(const char *label, const eom_model *m, eom_fn_kind kind, int fd,
                             eom_rhs_fn tested, eom_rhs_fn reference,
                             const eom_difftest_options *o, const char *worst)
{
    (void)run(label, m, kind, fd, tested, reference, o, 0, worst);
}

int mech_close(double a, double b, double tol)
{
    double s = fabs(a) > fabs(b) ? fabs(a) : fabs(b);
    if (s < 1.0)
        s = 1.0;
    return fabs(a - b) <= tol * s;
}

double mech_uniform(unsigned long *state, double lo, double hi)
{
    *state = *state * 6364136223846793005ul + 1442695040888963407ul;
    return lo + (hi - lo) * (double)((*state >> 11) & ((1ul << 53) - 1)) / 9007199254740992.0;
}
