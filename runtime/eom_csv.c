/* eom_csv.c - see eom_csv.h. */
#include "eom_csv.h"
#include "eom_columns.h"

void eom_csv_init(eom_csv *w, FILE *file)
{
    w->file = file;
    w->header_written = 0;
    w->extra = 0;
    w->points = NULL;
    w->points_len = 0;
}

void eom_csv_set_extra(eom_csv *w, eom_real *points, size_t len)
{
    w->extra = 1;
    w->points = points;
    w->points_len = len;
}

static int write_header(FILE *f, const eom_model *m, int extra)
{
    int i, n = eom_columns_count(m, extra);
    for (i = 0; i < n; ++i) {
        eom_column c;
        eom_column_at(m, extra, i, &c);
        if ((i > 0 && fputc(',', f) == EOF) || eom_column_print_name(f, &c) != EOM_OK)
            return EOM_ERR_IO;
    }
    return fputc('\n', f) == EOF ? EOM_ERR_IO : EOM_OK;
}

/* T, U and the positions at (t, x), when the extra columns hold them. */
static int mechanics(eom_csv *w, const eom_sim *sim, eom_real t, const eom_real *x, eom_real *T,
                     eom_real *U)
{
    const eom_model *m = sim->model;
    int rc;
    *T = *U = EOM_LIT(0.0);
    if (!w->extra || !eom_columns_mechanical(m))
        return EOM_OK;
    if (w->points == NULL || w->points_len < (size_t)(3 * m->npoints))
        return EOM_ERR_NO_MEMORY;
    rc = m->energy(t, x, sim->u, sim->params, T, U);
    return rc != EOM_OK ? rc : m->positions(t, x, sim->u, sim->params, w->points);
}

static eom_real value(const eom_csv *w, const eom_sim *sim, const eom_column *c, eom_real t,
                    const eom_real *x, const eom_real *y, eom_real T, eom_real U)
{
    switch (c->kind) {
    case EOM_COLUMN_TIME: return t;
    case EOM_COLUMN_OUTPUT: return y[c->index];
    case EOM_COLUMN_INPUT: return sim->u[c->index];
    case EOM_COLUMN_KINETIC: return T;
    case EOM_COLUMN_POTENTIAL: return U;
    case EOM_COLUMN_POSITION: return w->points[3 * c->index + c->axis];
    default: return x[c->index];
    }
}

int eom_csv_observer(void *ctx, const eom_sim *sim, eom_real t, const eom_real *x, const eom_real *y)
{
    eom_csv *w = ctx;
    const eom_model *m;
    eom_real T, U;
    int i, n, rc;
    if (w == NULL || w->file == NULL || sim == NULL || sim->model == NULL)
        return EOM_ERR_BAD_ARGUMENT;
    m = sim->model;
    if (!w->header_written) {
        if (write_header(w->file, m, w->extra) != EOM_OK)
            return EOM_ERR_IO;
        w->header_written = 1;
    }
    rc = mechanics(w, sim, t, x, &T, &U);
    if (rc != EOM_OK)
        return rc;
    n = eom_columns_count(m, w->extra);
    for (i = 0; i < n; ++i) {
        eom_column c;
        eom_column_at(m, w->extra, i, &c);
        if (fprintf(w->file, i > 0 ? ",%.17g" : "%.17g", (double)value(w, sim, &c, t, x, y, T, U)) < 0)
            return EOM_ERR_IO;
    }
    return fputc('\n', w->file) == EOF ? EOM_ERR_IO : EOM_OK;
}
