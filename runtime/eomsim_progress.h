/* eomsim_progress.h - eomsim's progress line and wall clock.
 *
 * An observer that passes every sample on to another one and, once the run has taken longer than
 * EOMSIM_PROGRESS_AFTER seconds of wall time, rewrites one line on stderr at most every
 * EOMSIM_PROGRESS_EVERY seconds: simulated time out of the end time, accepted steps, rhs calls
 * and the current step size (the last accepted step of an adaptive method). The line is updated
 * at output samples (every --every-th step, or every output time of an adaptive run), and erased
 * when the run ends. eomsim enables it only when stderr is a terminal and --quiet is not given.
 * POSIX (clock_gettime, isatty): eomsim's, not the C99 runtime's.
 */
#ifndef EOMSIM_PROGRESS_H
#define EOMSIM_PROGRESS_H

#include <stdio.h>

#include "eom_sim.h"

#define EOMSIM_PROGRESS_AFTER 1.0
#define EOMSIM_PROGRESS_EVERY 0.25

typedef struct eomsim_progress {
    eom_observer_fn inner;
    void *inner_ctx;
    FILE *out;      /* stderr, or NULL: no progress line */
    double t_end;
    double h;       /* the step of a fixed-step run */
    double start;   /* wall seconds at eomsim_progress_init */
    double last;    /* wall seconds of the last line, or 0 before the first */
    int width;      /* characters of the line on screen, for erasing it */
} eomsim_progress;

/* Monotonic wall-clock seconds (from an arbitrary origin). */
double eomsim_wall_seconds(void);

/* 1 when stderr is a terminal. */
int eomsim_stderr_is_terminal(void);

void eomsim_progress_init(eomsim_progress *p, eom_observer_fn inner, void *inner_ctx, FILE *out,
                          const eom_sim_span *span);

/* eom_observer_fn with ctx = eomsim_progress *: the inner observer's code. */
int eomsim_progress_observer(void *ctx, const eom_sim *sim, double t, const double *x,
                             const double *y);

/* Erases the line, if one was written. */
void eomsim_progress_finish(eomsim_progress *p);

#endif
