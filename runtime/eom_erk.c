/* eom_erk.c - see eom_erk.h: the fixed-step explicit engine and the methods that are nothing but
 * a tableau on it (euler, midpoint, heun3, rk4). They keep no state between steps. */
#include "eom_erk.h"
#include "eom_math.h"
#include "eom_vec.h"

size_t eom_erk_work_size(const eom_rk_tableau *tab, int nx)
{
    if (tab == NULL || tab->stages < 1 || nx < 1)
        return 0;
    return (size_t)(tab->stages + 1) * (size_t)nx;
}

int eom_erk_step(const eom_rk_tableau *tab, const eom_system *sys, eom_real t, eom_real h, eom_real *x,
                 eom_real *err, eom_real *work, eom_step_stats *stats)
{
    const eom_model *m = sys->model;
    const int nx = m->nx, s = tab->stages;
    eom_real *k = work;                           /* s stage slopes, k_i at k + i*nx */
    eom_real *xs = work + (size_t)s * (size_t)nx; /* stage argument, then the new state */
    int i, j, n;

    /* The engine reads only the strict lower triangle: a nonzero diagonal would be silently
     * ignored, so an implicit tableau here is a caller error, not a different method. */
    for (i = 0; i < s; ++i)
        if (tab->a[i * s + i] != EOM_LIT(0.0))
            return EOM_ERR_BAD_ARGUMENT;

    for (i = 0; i < s; ++i) {
        eom_real *ki = k + (size_t)i * (size_t)nx;
        const eom_real *arg = x; /* the first stage of an explicit method is evaluated at x itself */
        int rc;
        if (i > 0) {
            for (n = 0; n < nx; ++n) {
                eom_real acc = EOM_LIT(0.0);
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
        eom_real acc = EOM_LIT(0.0);
        for (i = 0; i < s; ++i)
            acc += tab->b[i] * k[(size_t)i * (size_t)nx + (size_t)n];
        xs[n] = x[n] + h * acc;
    }
    if (!eom_vec_all_finite(nx, xs))
        return EOM_ERR_NONFINITE;

    if (err != NULL && tab->bhat != NULL) {
        for (n = 0; n < nx; ++n) {
            eom_real acc = EOM_LIT(0.0);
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

static size_t erk_work_size(const eom_method *method, const eom_model *model)
{
    return eom_erk_work_size(method->tableau, model->nx);
}

static int erk_step(eom_stepper *s, eom_real t, eom_real h, eom_real *x, eom_real *err)
{
    return eom_erk_step(s->method->tableau, &s->sys, t, h, x, err, s->work, &s->stats);
}

const eom_method eom_method_euler = {.name = "euler",
                                     .description = "explicit Euler (order 1)",
                                     .order = 1,
                                     .tableau = &eom_rk_euler,
                                     .work_size = erk_work_size,
                                     .step = erk_step};
const eom_method eom_method_midpoint = {.name = "midpoint",
                                        .description =
                                            "modified Euler / explicit midpoint (order 2)",
                                        .order = 2,
                                        .tableau = &eom_rk_midpoint,
                                        .work_size = erk_work_size,
                                        .step = erk_step};
const eom_method eom_method_heun3 = {.name = "heun3",
                                     .description = "Heun's third-order Runge-Kutta (order 3)",
                                     .order = 3,
                                     .tableau = &eom_rk_heun3,
                                     .work_size = erk_work_size,
                                     .step = erk_step};
const eom_method eom_method_rk4 = {.name = "rk4",
                                   .description = "classical Runge-Kutta (order 4)",
                                   .order = 4,
                                   .tableau = &eom_rk_rk4,
                                   .work_size = erk_work_size,
                                   .step = erk_step};
