/* eom_csv.h - an eom_sim observer that writes one CSV row per sample.
 *
 * The first call writes the header: the column names of eom_columns.h, `t,<state names>,<output
 * names>`, and with eom_csv_set_extra the inputs, `T,U` and `<point>.x,<point>.y,<point>.z`.
 * Every value is printed with %.17g, which round-trips a double exactly, so a CSV file is as
 * precise as the run.
 */
#ifndef EOM_CSV_H
#define EOM_CSV_H

#include <stddef.h>
#include <stdio.h>

#include "eom_sim.h"

typedef struct eom_csv {
    FILE *file;
    int header_written;
    int extra;      /* the extra columns of eom_columns.h */
    eom_real *points; /* 3 npoints doubles for the positions (extra columns of mechanical models) */
    size_t points_len;
} eom_csv;

void eom_csv_init(eom_csv *w, FILE *file);

/* Adds the extra columns; points (len doubles, at least 3 npoints for a mechanical model, may be
 * NULL for the others) is scratch for m->positions and must outlive the run. */
void eom_csv_set_extra(eom_csv *w, eom_real *points, size_t len);

/* eom_observer_fn with ctx = eom_csv *. Returns EOM_ERR_IO when writing fails, EOM_ERR_NO_MEMORY
 * when the points buffer is too small, or the code of the model's energy or positions function. */
int eom_csv_observer(void *ctx, const eom_sim *sim, eom_real t, const eom_real *x, const eom_real *y);

#endif
