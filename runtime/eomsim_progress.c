/* eomsim_progress.c - see eomsim_progress.h. */
#define _POSIX_C_SOURCE 200809L

#include "eomsim_progress.h"

#include <time.h>
#include <unistd.h>

double eomsim_wall_seconds(void)
{
    struct timespec ts;
    if (clock_gettime(CLOCK_MONOTONIC, &ts) != 0)
        return 0.0;
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

int eomsim_stderr_is_terminal(void)
{
    return isatty(STDERR_FILENO);
}

void eomsim_progress_init(eomsim_progress *p, eom_observer_fn inner, void *inner_ctx, FILE *out,
                          const eom_sim_span *span)
{
    p->inner = inner;
    p->inner_ctx = inner_ctx;
    p->out = out;
    p->t_end = span->t_end;
    p->h = span->h;
    p->start = eomsim_wall_seconds();
    p->last = 0.0;
    p->width = 0;
}

static void print_line(eomsim_progress *p, const eom_sim *sim, double t)
{
    /* An adaptive run counts in its driver until it ends; a fixed-step one in its stepper. */
    const int adaptive = (sim->method->flags & EOM_METHOD_ADAPTIVE) != 0;
    const eom_step_stats *s = adaptive ? &sim->ode.st.stats : &sim->stepper.stats;
    const double h = adaptive ? sim->ode.h_last : p->h;
    int n = fprintf(p->out, "\reomsim: t = %.6g of %.6g, steps %lu, rhs calls %lu, h = %.3g", t,
                    p->t_end, s->steps, s->rhs_calls, h);
    if (n > 0) {
        int pad = p->width - n;
        for (; pad > 0; --pad)
            fputc(' ', p->out);
        p->width = n;
    }
    fflush(p->out);
}

int eomsim_progress_observer(void *ctx, const eom_sim *sim, double t, const double *x,
                             const double *y)
{
    eomsim_progress *p = ctx;
    if (p->out != NULL) {
        const double now = eomsim_wall_seconds();
        if (now - p->start >= EOMSIM_PROGRESS_AFTER && now - p->last >= EOMSIM_PROGRESS_EVERY) {
            print_line(p, sim, t);
            p->last = now;
        }
    }
    return p->inner(p->inner_ctx, sim, t, x, y);
}

void eomsim_progress_finish(eomsim_progress *p)
{
    int i;
    if (p->out == NULL || p->width == 0)
        return;
    fputc('\r', p->out);
    for (i = 1; i < p->width; ++i)
        fputc(' ', p->out);
    fputc('\r', p->out);
    fflush(p->out);
    p->width = 0;
}
