/* eom_erk.c - see eom_erk.h. */
#include "eom_erk.h"
#include "eom_vec.h"

size_t eom_erk_work_size(const eom_rk_tableau *tab, int nx)
{
    if (tab == NULL || tab->stages < 1 || nx < 1)
        return 0;
    return (size_t)(tab->stages + 1) * (size_t)nx;
}

int eom_erk_step(const eom_rk_tableau *tab, const eom_system *sys, double t, double h, double *x,
                 double *err, double *work, eom_step_stats *stats)
{
    const eom_model *m = sys->model;
    const int nx = m->nx, s = tab->stages;
    double *k = work;                           /* s stage slopes, k_i at k + i*nx */
    double *xs = work + (size_t)s * (size_t)nx; /* stage argument, then the new state */
    int i, j, n;

    /* The engine reads only the strict lower triangle: a nonzero diagonal would be silently
     * ignored, so an implicit tableau here is a caller error, not a different method. */
    for (i = 0; i < s; ++i)
        if (tab->a[i * s + i] != 0.0)
            return EOM_ERR_BAD_ARGUMENT;

    for (i = 0; i < s; ++i) {
        double *ki = k + (size_t)i * (size_t)nx;
        const double *arg = x; /* the first stage of an explicit method is evaluated at x itself */
        int rc;
        if (i > 0) {
            for (n = 0; n < nx; ++n) {
                double acc = 0.0;
                for (j = 0; j < i; ++j)
                    acc += tab->a[i * s + j] * k[(size_t)j * (size_t)nx + (size_t)n];
                xs[n] = x[n] + h * acc;
            }
            arg = xs;
        }
        rc = m->rhs(t + tab->c[i] * h, arg, sys->u, sys->params, ki);
        if (stats != NULL)
            stats->rhs_calls++;
        if (rc != EOM_OK)
            return rc;
    }

    for (n = 0; n < nx; ++n) {
        double acc = 0.0;
        for (i = 0; i < s; ++i)
            acc += tab->b[i] * k[(size_t)i * (size_t)nx + (size_t)n];
        xs[n] = x[n] + h * acc;
    }
    if (!eom_vec_all_finite(nx, xs))
        return EOM_ERR_NONFINITE;

    if (err != NULL && tab->bhat != NULL) {
        for (n = 0; n < nx; ++n) {
            double acc = 0.0;
            for (i = 0; i < s; ++i)
                acc += (tab->b[i] - tab->bhat[i]) * k[(size_t)i * (size_t)nx + (size_t)n];
            err[n] = h * acc;
        }
    }
    eom_vec_copy(nx, xs, x);
    if (stats != NULL)
        stats->steps++;
    return EOM_OK;
}

#include <math.h>

size_t eom_erk_adaptive_work_size(const eom_rk_tableau *tab, int nx)
{
    if (tab == NULL || tab->bhat == NULL || tab->stages < 1 || nx < 1)
        return 0;
    return (size_t)(tab->stages + 2) * (size_t)nx;
}

/* First same as last: the last stage is evaluated at the new state. */
static int erk_fsal(const eom_rk_tableau *tab)
{
    int j, s = tab->stages;
    if (tab->c[s - 1] != 1.0)
        return 0;
    for (j = 0; j < s; ++j)
        if (tab->a[(s - 1) * s + j] != tab->b[j])
            return 0;
    return 1;
}

int eom_erk_attempt(eom_stepper *s, double t, double h, const double *x, double *xnew,
                    double *err_norm, double *h_factor)
{
    const eom_rk_tableau *tab = s->method->tableau;
    const eom_model *m = s->sys.model;
    const int nx = m->nx, st = tab->stages;
    const double beta = 0.04, safe = 0.9;
    const double expo = 1.0 / (double)(tab->order_hat + 1) - 0.75 * beta;
    double *k = s->work, *xs = s->work + (size_t)st * (size_t)nx, *e = xs + nx;
    double acc, err = 0.0, fac11, fac;
    int i, j, n, rc;

    if (s->f0_state == 2)
        eom_vec_copy(nx, k + (size_t)(st - 1) * (size_t)nx, k);
    if (s->f0_state == 0) {
        rc = m->rhs(t, x, s->sys.u, s->sys.params, k);
        s->stats.rhs_calls++;
        if (rc != EOM_OK)
            return rc;
    }
    s->f0_state = 1;
    for (i = 1; i < st; ++i) {
        double *ki = k + (size_t)i * (size_t)nx;
        double *arg = (i == st - 1 && erk_fsal(tab)) ? xnew : xs;
        for (n = 0; n < nx; ++n) {
            acc = 0.0;
            for (j = 0; j < i; ++j)
                acc += tab->a[i * st + j] * k[(size_t)j * (size_t)nx + (size_t)n];
            arg[n] = x[n] + h * acc;
        }
        rc = m->rhs(t + tab->c[i] * h, arg, s->sys.u, s->sys.params, ki);
        s->stats.rhs_calls++;
        if (rc != EOM_OK)
            return rc;
    }
    if (!erk_fsal(tab))
        for (n = 0; n < nx; ++n) {
            acc = 0.0;
            for (i = 0; i < st; ++i)
                acc += tab->b[i] * k[(size_t)i * (size_t)nx + (size_t)n];
            xnew[n] = x[n] + h * acc;
        }
    if (!eom_vec_all_finite(nx, xnew))
        return EOM_ERR_NONFINITE;
    for (n = 0; n < nx; ++n) {
        double sk = s->atol + s->rtol * fmax(fabs(x[n]), fabs(xnew[n]));
        acc = 0.0;
        for (i = 0; i < st; ++i)
            acc += (tab->b[i] - tab->bhat[i]) * k[(size_t)i * (size_t)nx + (size_t)n];
        e[n] = h * acc / sk;
        err += e[n] * e[n];
    }
    err = sqrt(err / (double)nx);
    if (!isfinite(err))
        return EOM_ERR_NONFINITE;
    *err_norm = err;
    s->nw.err_last = err;
    fac11 = pow(err, expo);
    if (err <= 1.0) {
        fac = fac11 / pow(s->nw.err_acc, beta);
        fac = fmax(0.1, fmin(5.0, fac / safe));
        *h_factor = 1.0 / fac;
        if (s->nw.rejected && *h_factor > 1.0)
            *h_factor = 1.0;
    } else {
        *h_factor = 1.0 / fmin(5.0, fac11 / safe);
        s->nw.rejected = 1;
    }
    return EOM_OK;
}

void eom_erk_accept(eom_stepper *s, double t, double h, const double *x, const double *xnew)
{
    (void)t;
    (void)x;
    (void)xnew;
    s->nw.err_acc = fmax(s->nw.err_last, 1e-4);
    s->nw.rejected = 0;
    s->h_prev = h;
    s->f0_state = erk_fsal(s->method->tableau) ? 2 : 0;
    s->stats.steps++;
}

void eom_erk_dopri5_dense(const eom_stepper *s, double theta, double h, const double *x_old,
                          const double *x_new, double *out)
{
    const int nx = s->sys.model->nx;
    const double *k = s->work, *d = eom_rk_dopri5_dense;
    const double th1 = 1.0 - theta;
    int n, i;
    for (n = 0; n < nx; ++n) {
        const double ydiff = x_new[n] - x_old[n];
        const double bspl = h * k[n] - ydiff;
        const double r4 = ydiff - h * k[(size_t)6 * (size_t)nx + (size_t)n] - bspl;
        double r5 = 0.0;
        for (i = 0; i < 7; ++i)
            r5 += d[i] * k[(size_t)i * (size_t)nx + (size_t)n];
        r5 *= h;
        out[n] = x_old[n] + theta * (ydiff + th1 * (bspl + theta * (r4 + th1 * r5)));
    }
}

/* ---- DOP853 ---------------------------------------------------------------------------------- */
enum { DOP853_SLOTS = 16 };

size_t eom_erk_dop853_work_size(const eom_method *method, const eom_model *model)
{
    (void)method;
    if (model == NULL || model->nx < 1)
        return 0;
    return (size_t)(DOP853_SLOTS + 1) * (size_t)model->nx;
}

int eom_erk_dop853_attempt(eom_stepper *s, double t, double h, const double *x, double *xnew,
                           double *err_norm, double *h_factor)
{
    const eom_rk_tableau *tab = &eom_rk_dop853;
    const eom_model *m = s->sys.model;
    const int nx = m->nx, st = tab->stages; /* 12 */
    const double safe = 0.9, expo = 1.0 / 8.0;
    double *k = s->work, *xs = s->work + (size_t)DOP853_SLOTS * (size_t)nx;
    double acc, e5 = 0.0, e3 = 0.0, deno, err, fac11, fac;
    int i, j, n, rc;

    if (s->f0_state == 2)
        eom_vec_copy(nx, k + (size_t)st * (size_t)nx, k);
    if (s->f0_state == 0) {
        rc = m->rhs(t, x, s->sys.u, s->sys.params, k);
        s->stats.rhs_calls++;
        if (rc != EOM_OK)
            return rc;
    }
    s->f0_state = 1;
    s->have_prev = 0;
    for (i = 1; i < st; ++i) {
        for (n = 0; n < nx; ++n) {
            acc = 0.0;
            for (j = 0; j < i; ++j)
                acc += tab->a[i * st + j] * k[(size_t)j * (size_t)nx + (size_t)n];
            xs[n] = x[n] + h * acc;
        }
        rc = m->rhs(t + tab->c[i] * h, xs, s->sys.u, s->sys.params,
                    k + (size_t)i * (size_t)nx);
        s->stats.rhs_calls++;
        if (rc != EOM_OK)
            return rc;
    }
    for (n = 0; n < nx; ++n) {
        double d5 = 0.0, d3 = 0.0, sk;
        acc = 0.0;
        for (i = 0; i < st; ++i) {
            const double ki = k[(size_t)i * (size_t)nx + (size_t)n];
            acc += tab->b[i] * ki;
            d5 += (tab->b[i] - tab->bhat[i]) * ki;
            d3 += (tab->b[i] - eom_rk_dop853_bhat3[i]) * ki;
        }
        xnew[n] = x[n] + h * acc;
        sk = s->atol + s->rtol * fmax(fabs(x[n]), fabs(xnew[n]));
        e5 += (d5 / sk) * (d5 / sk);
        e3 += (d3 / sk) * (d3 / sk);
    }
    if (!eom_vec_all_finite(nx, xnew))
        return EOM_ERR_NONFINITE;
    deno = e5 + 0.01 * e3;
    if (!(deno > 0.0))
        deno = 1.0;
    err = fabs(h) * e5 * sqrt(1.0 / ((double)nx * deno));
    if (!isfinite(err))
        return EOM_ERR_NONFINITE;
    *err_norm = err;
    s->nw.err_last = err;
    fac11 = pow(err, expo);
    if (err <= 1.0) {
        fac = fmax(1.0 / 6.0, fmin(3.0, fac11 / safe));
        *h_factor = 1.0 / fac;
        if (s->nw.rejected && *h_factor > 1.0)
            *h_factor = 1.0;
        /* Stage 13: f at the new point (next first stage, dense output). */
        rc = m->rhs(t + h, xnew, s->sys.u, s->sys.params, k + (size_t)st * (size_t)nx);
        s->stats.rhs_calls++;
        if (rc != EOM_OK)
            return rc;
    } else {
        *h_factor = 1.0 / fmin(3.0, fac11 / safe);
        s->nw.rejected = 1;
    }
    return EOM_OK;
}

void eom_erk_dop853_accept(eom_stepper *s, double t, double h, const double *x,
                           const double *xnew)
{
    (void)t;
    (void)x;
    (void)xnew;
    s->nw.err_acc = fmax(s->nw.err_last, 1e-4);
    s->nw.rejected = 0;
    s->h_prev = h;
    s->f0_state = 2;
    s->have_prev = 0; /* dense stages not computed yet */
    s->stats.steps++;
}

int eom_erk_dop853_dense_prepare(eom_stepper *s, double t, double h, const double *x_old,
                                 const double *x_new)
{
    const eom_model *m = s->sys.model;
    const int nx = m->nx;
    double *k = s->work, *xs = s->work + (size_t)DOP853_SLOTS * (size_t)nx;
    int e, j, n, rc;
    (void)x_new;
    if (s->have_prev)
        return EOM_OK;
    for (e = 0; e < 3; ++e) {
        const int i = 13 + e;
        const double *a = eom_rk_dop853_extra_a + 16 * e;
        for (n = 0; n < nx; ++n) {
            double acc = 0.0;
            for (j = 0; j < i; ++j)
                acc += a[j] * k[(size_t)j * (size_t)nx + (size_t)n];
            xs[n] = x_old[n] + h * acc;
        }
        rc = m->rhs(t + eom_rk_dop853_extra_c[e] * h, xs, s->sys.u, s->sys.params,
                    k + (size_t)i * (size_t)nx);
        s->stats.rhs_calls++;
        if (rc != EOM_OK)
            return rc;
    }
    s->have_prev = 1;
    return EOM_OK;
}

void eom_erk_dop853_dense(const eom_stepper *s, double theta, double h, const double *x_old,
                          const double *x_new, double *out)
{
    const int nx = s->sys.model->nx;
    const double *k = s->work, *d = eom_rk_dop853_dense;
    const double th1 = 1.0 - theta;
    int n, i, r;
    for (n = 0; n < nx; ++n) {
        const double ydiff = x_new[n] - x_old[n];
        const double bspl = h * k[n] - ydiff;
        const double r4 = ydiff - h * k[(size_t)12 * (size_t)nx + (size_t)n] - bspl;
        double rc[4], conpar;
        for (r = 0; r < 4; ++r) {
            double acc = 0.0;
            for (i = 0; i < DOP853_SLOTS; ++i)
                acc += d[16 * r + i] * k[(size_t)i * (size_t)nx + (size_t)n];
            rc[r] = h * acc;
        }
        conpar = rc[0] + theta * (rc[1] + th1 * (rc[2] + theta * rc[3]));
        out[n] = x_old[n] + theta * (ydiff + th1 * (bspl + theta * (r4 + th1 * conpar)));
    }
}
