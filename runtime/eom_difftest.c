/* eom_difftest.c - see eom_difftest.h. */
#include "eom_difftest.h"
#include "eom_errors.h"
#include "eom_names.h"

#include <float.h>
#include <math.h>
#include <stdint.h>
#include <string.h>

/* ---- points ---------------------------------------------------------------------------------- */

/* splitmix64 (Steele, Lea, Flood 2014): a full-period 64-bit generator whose output passes
 * BigCrush; seeding each point from its index makes any point reproducible on its own. */
static uint64_t splitmix64(uint64_t *state)
{
    uint64_t z = (*state += 0x9E3779B97F4A7C15u);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9u;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBu;
    return z ^ (z >> 31);
}

/* Uniform in [-1, 1): the top 53 bits as a fraction. */
static double uniform_pm1(uint64_t *state)
{
    double u01 = (double)(splitmix64(state) >> 11) * (1.0 / 9007199254740992.0);
    return 2.0 * u01 - 1.0;
}

static uint64_t point_state(const eom_difftest_options *o, int index)
{
    uint64_t st = (uint64_t)o->seed * 0xD1B54A32D192ED03u + (uint64_t)index;
    (void)splitmix64(&st); /* decorrelate neighbouring seeds and indices */
    return st;
}

/* States and inputs spread by at least scale in absolute terms, since their centre is often 0
 * (an angle, a torque) while the function is far from trivial there. */
static double spread(double centre, double scale, uint64_t *st)
{
    double width = scale * (fabs(centre) > 1.0 ? fabs(centre) : 1.0);
    return centre + width * uniform_pm1(st);
}

/* Parameters spread relative to their own size: a physical constant of 4e-4 (an inertia) must
 * not be moved by 0.1 through zero. A parameter whose default is 0 spreads by scale. */
static double spread_param(double centre, double scale, uint64_t *st)
{
    double width = scale * (centre != 0.0 ? fabs(centre) : 1.0);
    return centre + width * uniform_pm1(st);
}

/* The scale of a variable for finite differences: max(1, |v|). */
static double unit_scale(double v)
{
    return fabs(v) > 1.0 ? fabs(v) : 1.0;
}

static size_t param_doubles(const eom_model *m)
{
    size_t n = (m->params_size + sizeof(double) - 1) / sizeof(double);
    return n > 0 ? n : 1;
}

static double param_get(const void *block, size_t offset)
{
    double v;
    memcpy(&v, (const char *)block + offset, sizeof v);
    return v;
}

static void param_set(void *block, size_t offset, double v)
{
    memcpy((char *)block + offset, &v, sizeof v);
}

/* The centre parameter block: the caller's, or the model's defaults written into pc. */
static const void *param_centre(const eom_model *m, const eom_difftest_options *o, double *pc)
{
    if (o->p_center != NULL)
        return o->p_center;
    memset(pc, 0, param_doubles(m) * sizeof(double));
    if (m->default_params != NULL)
        m->default_params(pc);
    return pc;
}

/* Draws in a fixed order: t, the states, the inputs, the parameters in declaration order. */
static void draw_point(const eom_model *m, const eom_difftest_options *o, int index,
                       const void *pcentre, double *t, double *x, double *u, void *p)
{
    uint64_t st = point_state(o, index);
    const double *xc = o->x_center != NULL ? o->x_center : m->x0;
    const double *uc = o->u_center != NULL ? o->u_center : m->u0;
    double frac = 0.5 * (uniform_pm1(&st) + 1.0);
    int i;
    *t = o->t_min + (o->t_max - o->t_min) * frac;
    for (i = 0; i < m->nx; ++i)
        x[i] = spread(xc[i], o->scale_x, &st);
    for (i = 0; i < m->nu; ++i)
        u[i] = spread(uc[i], o->scale_u, &st);
    if (p != pcentre) /* eom_difftest_point draws in place around the defaults */
        memcpy(p, pcentre, m->params_size);
    for (i = 0; i < m->np; ++i) {
        size_t off = m->param_offsets[i];
        param_set(p, off, spread_param(param_get(pcentre, off), o->scale_p, &st));
    }
}

/* ---- shared set-up --------------------------------------------------------------------------- */

static size_t out_len(const eom_model *m)
{
    size_t nx = (size_t)m->nx, nu = (size_t)m->nu, ny = (size_t)m->ny;
    size_t l = nx * nx;
    if (nx * nu > l)
        l = nx * nu;
    if (ny > l)
        l = ny;
    return l;
}

size_t eom_difftest_work_size(const eom_model *m)
{
    if (m == NULL || m->nx < 1 || m->nu < 0 || m->ny < 0)
        return 0;
    /* see layout below */
    return 2 * param_doubles(m) + (size_t)m->nx + (size_t)(m->nu > 0 ? m->nu : 1) + 2 * out_len(m) +
           2 * (size_t)m->nx;
}

/* Workspace: centre and point parameter blocks, x, u, the tested and reference results, one rhs
 * evaluation (f) and a per-row maximum (fmax), both nx. */
typedef struct layout {
    double *pc, *pp, *x, *u, *a, *b, *f, *fmax;
} layout;

static void split_work(const eom_model *m, double *work, layout *w)
{
    size_t pd = param_doubles(m), l = out_len(m);
    w->pc = work;
    w->pp = w->pc + pd;
    w->x = w->pp + pd;
    w->u = w->x + m->nx;
    w->a = w->u + (m->nu > 0 ? m->nu : 1);
    w->b = w->a + l;
    w->f = w->b + l;
    w->fmax = w->f + m->nx;
}

void eom_difftest_defaults(eom_difftest_options *o)
{
    o->seed = 1;
    o->points = 500;
    o->scale_x = o->scale_u = o->scale_p = 0.1;
    o->x_center = NULL;
    o->u_center = NULL;
    o->p_center = NULL;
    o->t_min = 0.0;
    o->t_max = 1.0;
    o->abs_tol = 1e-12;
    o->rel_tol = 1e-9;
}

void eom_difftest_fd_defaults(eom_difftest_options *o)
{
    eom_difftest_defaults(o);
    o->points = 200;
    o->rel_tol = 1e-6;
}

static const char *kind_prefix(eom_fn_kind kind)
{
    switch (kind) {
    case EOM_FN_RHS:
        return "xdot";
    case EOM_FN_JAC_X:
        return "jac_x";
    case EOM_FN_JAC_U:
        return "jac_u";
    default:
        return "y";
    }
}

void eom_difftest_component_name(const eom_model *m, eom_fn_kind kind, int row, int col, char *buf,
                                 size_t len)
{
    const char *p = kind_prefix(kind);
    if (len == 0)
        return;
    switch (kind) {
    case EOM_FN_RHS:
        eom_format_message(buf, len, "%s[%s]", p, eom_name_at(m->state_names, m->nx, row));
        break;
    case EOM_FN_JAC_X:
        eom_format_message(buf, len, "%s[%s][%s]", p, eom_name_at(m->state_names, m->nx, row),
                           eom_name_at(m->state_names, m->nx, col));
        break;
    case EOM_FN_JAC_U:
        eom_format_message(buf, len, "%s[%s][%s]", p, eom_name_at(m->state_names, m->nx, row),
                           eom_name_at(m->input_names, m->nu, col));
        break;
    default:
        eom_format_message(buf, len, "%s[%s]", p, eom_name_at(m->output_names, m->ny, row));
        break;
    }
}

/* Entries of a kind's result and its column count (1 for vectors); 0 for an unknown kind. */
static size_t kind_size(const eom_model *m, eom_fn_kind kind, int *cols)
{
    *cols = 1;
    switch (kind) {
    case EOM_FN_RHS:
        return (size_t)m->nx;
    case EOM_FN_JAC_X:
        *cols = m->nx;
        return (size_t)m->nx * (size_t)m->nx;
    case EOM_FN_JAC_U:
        *cols = m->nu;
        return (size_t)m->nx * (size_t)m->nu;
    case EOM_FN_OUTPUTS:
        return (size_t)m->ny;
    }
    return 0;
}

static eom_rhs_fn model_fn(const eom_model *m, eom_fn_kind kind)
{
    switch (kind) {
    case EOM_FN_RHS:
        return m->rhs;
    case EOM_FN_JAC_X:
        return m->jac_x;
    case EOM_FN_JAC_U:
        return m->jac_u;
    case EOM_FN_OUTPUTS:
        return m->outputs;
    }
    return NULL;
}

static int options_ok(const eom_model *m, const eom_difftest_options *o)
{
    return o != NULL && o->points >= 1 && isfinite(o->t_min) && isfinite(o->t_max) &&
           o->t_min <= o->t_max && o->scale_x >= 0.0 && o->scale_u >= 0.0 && o->scale_p >= 0.0 &&
           isfinite(o->scale_x) && isfinite(o->scale_u) && isfinite(o->scale_p) &&
           o->abs_tol >= 0.0 && o->rel_tol >= 0.0 && (o->abs_tol > 0.0 || o->rel_tol > 0.0) &&
           m->x0 != NULL && (m->nu == 0 || m->u0 != NULL || o->u_center != NULL) &&
           (m->np == 0 || m->param_offsets != NULL);
}

static void report_reset(eom_difftest_report *r)
{
    r->pass = 0;
    r->points = 0;
    r->compared = 0;
    r->failures = 0;
    r->worst_point = -1;
    r->worst_row = -1;
    r->worst_col = -1;
    r->worst_name[0] = '\0';
    r->worst_t = 0.0;
    r->worst_tested = r->worst_reference = 0.0;
    r->worst_abs_err = r->worst_rel_err = r->worst_ratio = 0.0;
    r->message[0] = '\0';
}

/* Common argument checks; on success *size and *cols describe the kind's result. */
static int prepare(const eom_model *m, eom_fn_kind kind, const eom_difftest_options *o,
                   double *work, size_t work_len, eom_difftest_report *r, size_t *size, int *cols)
{
    if (r == NULL)
        return EOM_ERR_BAD_ARGUMENT;
    report_reset(r);
    if (m == NULL || m->nx < 1 || m->nu < 0 || m->ny < 0 || !options_ok(m, o)) {
        eom_format_message(r->message, sizeof r->message, "bad model descriptor or options");
        return EOM_ERR_BAD_ARGUMENT;
    }
    *size = kind_size(m, kind, cols);
    if (*size == 0) {
        eom_format_message(r->message, sizeof r->message,
                           "%s of model %s has no entries to compare", kind_prefix(kind), m->name);
        return kind >= EOM_FN_RHS && kind <= EOM_FN_OUTPUTS ? EOM_ERR_NO_FUNCTION
                                                            : EOM_ERR_BAD_ARGUMENT;
    }
    if (work == NULL || work_len < eom_difftest_work_size(m)) {
        eom_format_message(r->message, sizeof r->message, "workspace of %lu doubles, need %lu",
                           (unsigned long)work_len, (unsigned long)eom_difftest_work_size(m));
        return EOM_ERR_NO_MEMORY;
    }
    return EOM_OK;
}

/* Record one comparison; the tolerance scale is passed in so that both tests share this. */
static void record(const eom_model *m, eom_fn_kind kind, eom_difftest_report *r, int point,
                   double t, int row, int col, double a, double b, double scale,
                   const eom_difftest_options *o)
{
    double diff = fabs(a - b);
    double mag = fabs(a) > fabs(b) ? fabs(a) : fabs(b);
    double tol = o->abs_tol + o->rel_tol * scale;
    double ratio;
    if (!isfinite(a) || !isfinite(b))
        ratio =
            (double)INFINITY; /* a NaN is never "close"; it is always the worst until another NaN */
    else
        ratio = diff == 0.0 ? 0.0 : diff / tol;
    r->compared++;
    if (!(ratio <= 1.0))
        r->failures++;
    if (r->worst_point < 0 || ratio > r->worst_ratio) {
        r->worst_point = point;
        r->worst_row = row;
        r->worst_col = col;
        r->worst_t = t;
        r->worst_tested = a;
        r->worst_reference = b;
        r->worst_abs_err = diff;
        r->worst_rel_err = mag > 0.0 ? diff / mag : 0.0;
        r->worst_ratio = ratio;
        eom_difftest_component_name(m, kind, row, col, r->worst_name, sizeof r->worst_name);
    }
}

static void summarize(const eom_model *m, eom_difftest_report *r, const char *what)
{
    r->pass = r->failures == 0;
    if (r->worst_point < 0) {
        eom_format_message(r->message, sizeof r->message, "%s: nothing compared", what);
        return;
    }
    eom_format_message(
        r->message, sizeof r->message,
        "%s: %s %s: %ld of %ld components outside tolerance over %d points; worst %s at "
        "point %d (t = %.6g): tested %.17g, reference %.17g, rel err %.3g (%.3g x tolerance)",
        m->name, what, r->pass ? "passed" : "FAILED", r->failures, r->compared, r->points,
        r->worst_name, r->worst_point, r->worst_t, r->worst_tested, r->worst_reference,
        r->worst_rel_err, r->worst_ratio);
}

static int call_failed(const eom_model *m, eom_difftest_report *r, const char *which, int point,
                       double t, int rc)
{
    r->worst_point = point;
    r->worst_t = t;
    eom_format_message(r->message, sizeof r->message,
                       "%s function of %s returned %s at point %d (t = %.6g)", which, m->name,
                       eom_error_name(rc), point, t);
    return rc;
}

/* ---- exact comparison ------------------------------------------------------------------------ */

int eom_difftest_compare(const eom_model *m, eom_fn_kind kind, eom_rhs_fn tested,
                         eom_rhs_fn reference, const eom_difftest_options *o, double *work,
                         size_t work_len, eom_difftest_report *r)
{
    layout w;
    const void *pcentre;
    size_t size, e;
    int cols, k, rc;
    char what[48];

    rc = prepare(m, kind, o, work, work_len, r, &size, &cols);
    if (rc != EOM_OK)
        return rc;
    if (tested == NULL)
        tested = model_fn(m, kind);
    if (tested == NULL || reference == NULL) {
        eom_format_message(r->message, sizeof r->message, "no %s function to compare",
                           tested == NULL ? "tested" : "reference");
        return tested == NULL ? EOM_ERR_NO_FUNCTION : EOM_ERR_BAD_ARGUMENT;
    }
    split_work(m, work, &w);
    pcentre = param_centre(m, o, w.pc);
    for (k = 0; k < o->points; ++k) {
        double t;
        draw_point(m, o, k, pcentre, &t, w.x, w.u, w.pp);
        /* Poison the outputs so that an entry a function forgets to write cannot pass by
         * matching stale values from the previous point. */
        for (e = 0; e < size; ++e)
            w.a[e] = w.b[e] = (double)NAN;
        rc = tested(t, w.x, w.u, w.pp, w.a);
        if (rc != EOM_OK)
            return call_failed(m, r, "tested", k, t, rc);
        rc = reference(t, w.x, w.u, w.pp, w.b);
        if (rc != EOM_OK)
            return call_failed(m, r, "reference", k, t, rc);
        r->points++;
        for (e = 0; e < size; ++e) {
            double mag = fabs(w.a[e]) > fabs(w.b[e]) ? fabs(w.a[e]) : fabs(w.b[e]);
            int row = (int)(e / (size_t)cols);
            int col = kind == EOM_FN_JAC_X || kind == EOM_FN_JAC_U ? (int)(e % (size_t)cols) : -1;
            record(m, kind, r, k, t, row, col, w.a[e], w.b[e], mag, o);
        }
    }
    eom_format_message(what, sizeof what, "diff test of %s", kind_prefix(kind));
    summarize(m, r, what);
    return EOM_OK;
}

/* ---- finite differences ---------------------------------------------------------------------- */

int eom_difftest_fd(const eom_model *m, eom_fn_kind kind, eom_rhs_fn rhs, eom_jac_fn jac,
                    const eom_difftest_options *o, double *work, size_t work_len,
                    eom_difftest_report *r)
{
    layout w;
    const void *pcentre;
    size_t size;
    int cols, k, i, j, rc;
    const double cbrt_eps = cbrt(DBL_EPSILON);
    char what[48];

    rc = prepare(m, kind, o, work, work_len, r, &size, &cols);
    if (rc != EOM_OK)
        return rc;
    if (kind != EOM_FN_JAC_X && kind != EOM_FN_JAC_U) {
        eom_format_message(r->message, sizeof r->message,
                           "finite differences check jac_x or jac_u only");
        return EOM_ERR_BAD_ARGUMENT;
    }
    if (rhs == NULL)
        rhs = m->rhs;
    if (jac == NULL)
        jac = model_fn(m, kind);
    if (rhs == NULL || jac == NULL) {
        eom_format_message(r->message, sizeof r->message, "model %s has no %s", m->name,
                           rhs == NULL ? "rhs" : kind_prefix(kind));
        return EOM_ERR_NO_FUNCTION;
    }
    split_work(m, work, &w);
    pcentre = param_centre(m, o, w.pc);
    for (k = 0; k < o->points; ++k) {
        double t;
        double *v; /* the vector differentiated against: x or u */
        size_t e;
        draw_point(m, o, k, pcentre, &t, w.x, w.u, w.pp);
        for (e = 0; e < size; ++e)
            w.a[e] = (double)NAN;
        rc = jac(t, w.x, w.u, w.pp, w.a);
        if (rc != EOM_OK)
            return call_failed(m, r, "Jacobian", k, t, rc);
        v = kind == EOM_FN_JAC_X ? w.x : w.u;
        /* All columns first (into b), since the tolerance of row i needs the whole row. */
        for (i = 0; i < m->nx; ++i)
            w.fmax[i] = 0.0; /* largest |f_i| over this point's evaluations */
        for (j = 0; j < cols; ++j) {
            const double vj = v[j];
            const double sj = unit_scale(vj);
            double vp, vm, span;
            /* Make the steps exactly representable so that the divisor is the true distance. */
            vp = vj + cbrt_eps * sj;
            vm = vj - cbrt_eps * sj;
            span = (vp - vj) + (vj - vm);
            v[j] = vp;
            rc = rhs(t, w.x, w.u, w.pp, w.f);
            for (i = 0; rc == EOM_OK && i < m->nx; ++i) {
                w.b[(size_t)i * (size_t)cols + (size_t)j] = w.f[i];
                w.fmax[i] = fmax(w.fmax[i], fabs(w.f[i]));
            }
            if (rc == EOM_OK) {
                v[j] = vm;
                rc = rhs(t, w.x, w.u, w.pp, w.f);
            }
            v[j] = vj;
            if (rc != EOM_OK)
                return call_failed(m, r, "rhs", k, t, rc);
            for (i = 0; i < m->nx; ++i) {
                double *d = &w.b[(size_t)i * (size_t)cols + (size_t)j];
                *d = (*d - w.f[i]) / span;
                w.fmax[i] = fmax(w.fmax[i], fabs(w.f[i]));
            }
        }
        /* Row scale: |f_i| plus the change of f_i over one unit of every variable's scale,
         * sum_j |D_ij| s_j. Rounding in f_i is relative to the terms f_i is made of, and this
         * sum sees those terms even where they cancel in f_i itself (a cyclic coordinate whose
         * true derivative is 0 still moves every trigonometric term). */
        for (i = 0; i < m->nx; ++i) {
            double row = w.fmax[i];
            for (j = 0; j < cols; ++j)
                row += fabs(w.b[(size_t)i * (size_t)cols + (size_t)j]) * unit_scale(v[j]);
            for (j = 0; j < cols; ++j) {
                const double a = w.a[(size_t)i * (size_t)cols + (size_t)j];
                const double d = w.b[(size_t)i * (size_t)cols + (size_t)j];
                double scale = row / unit_scale(v[j]);
                if (fabs(a) > scale)
                    scale = fabs(a);
                if (fabs(d) > scale)
                    scale = fabs(d);
                record(m, kind, r, k, t, i, j, a, d, scale, o);
            }
        }
        r->points++;
    }
    eom_format_message(what, sizeof what, "finite-difference check of %s", kind_prefix(kind));
    summarize(m, r, what);
    return EOM_OK;
}

/* ---- reproduction ---------------------------------------------------------------------------- */

int eom_difftest_point(const eom_model *m, const eom_difftest_options *o, int index, double *t,
                       double *x, double *u, void *p)
{
    if (m == NULL || m->nx < 1 || !options_ok(m, o) || index < 0 || t == NULL || x == NULL ||
        p == NULL || (m->nu > 0 && u == NULL))
        return EOM_ERR_BAD_ARGUMENT;
    /* Without a caller's centre, p first holds the defaults and is perturbed in place (each
     * parameter's slot is read before it is written). */
    if (o->p_center == NULL) {
        memset(p, 0, m->params_size);
        if (m->default_params != NULL)
            m->default_params(p);
        draw_point(m, o, index, p, t, x, u, p);
    } else {
        draw_point(m, o, index, o->p_center, t, x, u, p);
    }
    return EOM_OK;
}

void eom_difftest_print(FILE *f, const eom_model *m, const eom_difftest_options *o,
                        const eom_difftest_report *r, double *work, size_t work_len)
{
    layout w;
    double t;
    int i;
    if (f == NULL || r == NULL)
        return;
    fprintf(f, "%s\n", r->message);
    if (m == NULL || o == NULL || r->worst_point < 0 || work == NULL ||
        work_len < eom_difftest_work_size(m) || !options_ok(m, o))
        return;
    split_work(m, work, &w);
    if (eom_difftest_point(m, o, r->worst_point, &t, w.x, w.u, w.pp) != EOM_OK)
        return;
    fprintf(f, "  point %d: t = %.17g\n", r->worst_point, t);
    for (i = 0; i < m->nx; ++i)
        fprintf(f, "    state %s = %.17g\n", eom_name_at(m->state_names, m->nx, i), w.x[i]);
    for (i = 0; i < m->nu; ++i)
        fprintf(f, "    input %s = %.17g\n", eom_name_at(m->input_names, m->nu, i), w.u[i]);
    for (i = 0; i < m->np; ++i)
        fprintf(f, "    param %s = %.17g\n", eom_name_at(m->param_names, m->np, i),
                param_get(w.pp, m->param_offsets[i]));
}
