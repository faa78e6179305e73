/* eom_csv.h - an eom_sim observer that writes one CSV row per sample.
 *
 * The first call writes the header `t,<state names>,<output names>`; every value is printed with
 * %.17g, which round-trips a double exactly, so a CSV file is as precise as the run.
 */
#ifndef EOM_CSV_H
#define EOM_CSV_H

#include <stdio.h>

#include "eom_sim.h"

typedef struct eom_csv {
    FILE *file;
    int header_written;
} eom_csv;

void eom_csv_init(eom_csv *w, FILE *file);

/* eom_observer_fn with ctx = eom_csv *. Returns EOM_ERR_IO when writing fails. */
int eom_csv_observer(void *ctx, const eom_sim *sim, double t, const double *x, const double *y);

#endif
