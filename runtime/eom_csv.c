/* eom_csv.c - see eom_csv.h. */
#include "eom_csv.h"
#include "eom_names.h"

void eom_csv_init(eom_csv *w, FILE *file)
{
    w->file = file;
    w->header_written = 0;
}

static int write_header(FILE *f, const eom_model *m)
{
    int i;
    if (fputc('t', f) == EOF)
        return EOM_ERR_IO;
    for (i = 0; i < m->nx; ++i)
        if (fprintf(f, ",%s", eom_name_at(m->state_names, m->nx, i)) < 0)
            return EOM_ERR_IO;
    for (i = 0; i < m->ny; ++i)
        if (fprintf(f, ",%s", eom_name_at(m->output_names, m->ny, i)) < 0)
            return EOM_ERR_IO;
    return fputc('\n', f) == EOF ? EOM_ERR_IO : EOM_OK;
}

int eom_csv_observer(void *ctx, const eom_sim *sim, double t, const double *x, const double *y)
{
    eom_csv *w = ctx;
    const eom_model *m;
    int i;
    if (w == NULL || w->file == NULL || sim == NULL || sim->model == NULL)
        return EOM_ERR_BAD_ARGUMENT;
    m = sim->model;
    if (!w->header_written) {
        if (write_header(w->file, m) != EOM_OK)
            return EOM_ERR_IO;
        w->header_written = 1;
    }
    if (fprintf(w->file, "%.17g", t) < 0)
        return EOM_ERR_IO;
    for (i = 0; i < m->nx; ++i)
        if (fprintf(w->file, ",%.17g", x[i]) < 0)
            return EOM_ERR_IO;
    for (i = 0; i < m->ny; ++i)
        if (fprintf(w->file, ",%.17g", y[i]) < 0)
            return EOM_ERR_IO;
    return fputc('\n', w->file) == EOF ? EOM_ERR_IO : EOM_OK;
}
