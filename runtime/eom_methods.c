/* eom_methods.c - the method descriptors of version 1, their registry, and the stepper that binds
 * a method to a system. */
#include "eom_erk.h"
#include "eom_stepper.h"
#include "eom_symplectic.h"

#include <math.h>
#include <string.h>

static size_t erk_work_size(const eom_method *method, const eom_model *model)
{
    return eom_erk_work_size(method->tableau, model->nx);
}

static int erk_step(const eom_method *method, const eom_system *sys, double t, double h, double *x,
                    double *err, double *work, eom_step_stats *stats)
{
    return eom_erk_step(method->tableau, sys, t, h, x, err, work, stats);
}

static size_t symplectic_work_size(const eom_method *method, const eom_model *model)
{
    (void)method;
    return eom_symplectic_euler_work_size(model);
}

static int symplectic_step(const eom_method *method, const eom_system *sys, double t, double h,
                           double *x, double *err, double *work, eom_step_stats *stats)
{
    (void)method;
    (void)err;
    return eom_symplectic_euler_step(sys, t, h, x, work, stats);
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
const eom_method eom_method_symplectic_euler = {
    .name = "symplectic-euler",
    .description = "semi-implicit (symplectic) Euler, second-order models only (order 1)",
    .order = 1,
    .flags = EOM_METHOD_SECOND_ORDER,
    .work_size = symplectic_work_size,
    .step = symplectic_step};

const eom_method *const eom_methods[] = {&eom_method_euler, &eom_method_midpoint, &eom_method_heun3,
                                         &eom_method_rk4, &eom_method_symplectic_euler};
const int eom_methods_count = (int)(sizeof eom_methods / sizeof eom_methods[0]);

const eom_method *eom_method_find(const char *name)
{
    int i;
    if (name == NULL)
        return NULL;
    for (i = 0; i < eom_methods_count; ++i)
        if (strcmp(eom_methods[i]->name, name) == 0)
            return eom_methods[i];
    return NULL;
}

size_t eom_stepper_work_size(const eom_method *method, const eom_model *model)
{
    if (method == NULL || model == NULL || method->work_size == NULL || model->nx < 1)
        return 0;
    return method->work_size(method, model);
}

int eom_stepper_init(eom_stepper *s, const eom_method *method, const eom_system *sys, double *work,
                     size_t work_len)
{
    const eom_model *m;
    size_t need;
    if (s == NULL || method == NULL || method->step == NULL || sys == NULL || sys->model == NULL)
        return EOM_ERR_BAD_ARGUMENT;
    m = sys->model;
    if (m->nx < 1 || m->rhs == NULL || (m->np > 0 && sys->params == NULL) ||
        (m->nu > 0 && sys->u == NULL))
        return EOM_ERR_BAD_ARGUMENT;
    if ((method->flags & EOM_METHOD_NEEDS_JAC) != 0u && m->jac_x == NULL)
        return EOM_ERR_NO_FUNCTION;
    need = eom_stepper_work_size(method, m);
    if (need == 0)
        return EOM_ERR_BAD_ARGUMENT; /* the method cannot integrate this model */
    if (work == NULL || work_len < need)
        return EOM_ERR_NO_MEMORY;
    s->method = method;
    s->sys = *sys;
    s->work = work;
    s->work_len = work_len;
    s->stats.steps = 0;
    s->stats.rhs_calls = 0;
    s->stats.jac_calls = 0;
    return EOM_OK;
}

int eom_stepper_step(eom_stepper *s, double t, double h, double *x)
{
    if (s == NULL || x == NULL || s->method == NULL || !isfinite(t) || !isfinite(h) || h == 0.0)
        return EOM_ERR_BAD_ARGUMENT;
    return s->method->step(s->method, &s->sys, t, h, x, NULL, s->work, &s->stats);
}
