/* eom_methods.c - the method descriptors, their registry, and the stepper that binds a method to
 * a system. */
#include "eom_erk.h"
#include "eom_implicit.h"
#include "eom_stepper.h"
#include "eom_symplectic.h"

#include <float.h>
#include "eom_math.h"
#include <string.h>

static size_t erk_work_size(const eom_method *method, const eom_model *model)
{
    size_t fixed = eom_erk_work_size(method->tableau, model->nx);
    size_t adapt = (method->flags & EOM_METHOD_ADAPTIVE) != 0u
                       ? eom_erk_adaptive_work_size(method->tableau, model->nx)
                       : 0u;
    return fixed > adapt ? fixed : adapt;
}

static int erk_step(eom_stepper *s, eom_real t, eom_real h, eom_real *x, eom_real *err)
{
    int rc = eom_erk_step(s->method->tableau, &s->sys, t, h, x, err, s->work, &s->stats);
    s->f0_state = 0; /* the fixed-step engine leaves no reusable slope behind */
    return rc;
}

static size_t symplectic_work_size(const eom_method *method, const eom_model *model)
{
    (void)method;
    return eom_symplectic_euler_work_size(model);
}

static int symplectic_step(eom_stepper *s, eom_real t, eom_real h, eom_real *x, eom_real *err)
{
    (void)err;
    return eom_symplectic_euler_step(&s->sys, t, h, x, s->work, &s->stats);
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
const eom_method eom_method_dopri5 = {
    .name = "dopri5",
    .description = "Dormand-Prince 5(4), adaptive, PI control, dense output (order 5)",
    .order = 5,
    .flags = EOM_METHOD_EMBEDDED | EOM_METHOD_DENSE | EOM_METHOD_ADAPTIVE,
    .tableau = &eom_rk_dopri5,
    .work_size = erk_work_size,
    .step = erk_step,
    .attempt = eom_erk_dopri5_attempt,
    .accept = eom_erk_accept,
    .dense = eom_erk_dopri5_dense};
const eom_method eom_method_dop853 = {
    .name = "dop853",
    .description = "Dormand-Prince 8(5,3) (DOP853), adaptive, dense output (order 8)",
    .order = 8,
    .flags = EOM_METHOD_EMBEDDED | EOM_METHOD_DENSE | EOM_METHOD_ADAPTIVE,
    .tableau = &eom_rk_dop853,
    .work_size = eom_erk_dop853_work_size,
    .step = erk_step,
    .attempt = eom_erk_dop853_attempt,
    .accept = eom_erk_dop853_accept,
    .dense = eom_erk_dop853_dense,
    .dense_prepare = eom_erk_dop853_dense_prepare};
const eom_method eom_method_vern8 = {
    .name = "vern8",
    .description = "Verner 8(7), adaptive, dense output (order 8)",
    .order = 8,
    .flags = EOM_METHOD_EMBEDDED | EOM_METHOD_DENSE | EOM_METHOD_ADAPTIVE,
    .tableau = &eom_rk_vern8,
    .work_size = eom_erk_verner_work_size,
    .step = erk_step,
    .attempt = eom_erk_verner_attempt,
    .accept = eom_erk_verner_accept,
    .dense = eom_erk_verner_dense,
    .dense_prepare = eom_erk_verner_dense_prepare};
const eom_method eom_method_vern9 = {
    .name = "vern9",
    .description = "Verner 9(8), adaptive, dense output (order 9)",
    .order = 9,
    .flags = EOM_METHOD_EMBEDDED | EOM_METHOD_DENSE | EOM_METHOD_ADAPTIVE,
    .tableau = &eom_rk_vern9,
    .work_size = eom_erk_verner_work_size,
    .step = erk_step,
    .attempt = eom_erk_verner_attempt,
    .accept = eom_erk_verner_accept,
    .dense = eom_erk_verner_dense,
    .dense_prepare = eom_erk_verner_dense_prepare};
const eom_method eom_method_implicit_euler = {
    .name = "implicit-euler",
    .description = "implicit (backward) Euler, fixed step, L-stable (order 1)",
    .order = 1,
    .flags = EOM_METHOD_IMPLICIT | EOM_METHOD_DENSE,
    .tableau = &eom_rk_implicit_euler,
    .work_size = eom_dirk_work_size,
    .step = eom_dirk_step,
    .dense = eom_dirk_dense};
const eom_method eom_method_trapezoid = {
    .name = "trapezoid",
    .description = "trapezoidal rule, fixed step, A-stable (order 2)",
    .order = 2,
    .flags = EOM_METHOD_IMPLICIT | EOM_METHOD_DENSE,
    .tableau = &eom_rk_trapezoid,
    .work_size = eom_dirk_work_size,
    .step = eom_dirk_step,
    .dense = eom_dirk_dense};
const eom_method eom_method_sdirk4 = {
    .name = "sdirk4",
    .description = "SDIRK 4(3), L-stable, stiffly accurate, adaptive (order 4)",
    .order = 4,
    .flags = EOM_METHOD_IMPLICIT | EOM_METHOD_EMBEDDED | EOM_METHOD_ADAPTIVE | EOM_METHOD_DENSE,
    .tableau = &eom_rk_sdirk4,
    .work_size = eom_dirk_work_size,
    .step = eom_dirk_step,
    .attempt = eom_dirk_attempt,
    .accept = eom_dirk_accept,
    .dense = eom_dirk_dense};
const eom_method eom_method_esdirk4 = {
    .name = "esdirk4",
    .description = "ESDIRK 4(3)6L[2]SA, stage order 2, L-stable, stiffly accurate, adaptive "
                   "(order 4)",
    .order = 4,
    .flags = EOM_METHOD_IMPLICIT | EOM_METHOD_EMBEDDED | EOM_METHOD_ADAPTIVE | EOM_METHOD_DENSE,
    .tableau = &eom_rk_esdirk4,
    .work_size = eom_dirk_work_size,
    .step = eom_dirk_step,
    .attempt = eom_dirk_attempt,
    .accept = eom_dirk_accept,
    .dense = eom_dirk_dense};
const eom_method eom_method_radau5 = {
    .name = "radau5",
    .description = "Radau IIA (RADAU5), L-stable, adaptive, dense output (order 5)",
    .order = 5,
    .flags = EOM_METHOD_IMPLICIT | EOM_METHOD_EMBEDDED | EOM_METHOD_ADAPTIVE | EOM_METHOD_DENSE,
    .tableau = &eom_rk_radau5,
    .work_size = eom_radau5_work_size,
    .step = eom_radau5_step,
    .attempt = eom_radau5_attempt,
    .accept = eom_radau5_accept,
    .dense = eom_radau5_dense};

const eom_method *const eom_methods[] = {
    &eom_method_euler,  &eom_method_midpoint,       &eom_method_heun3,
    &eom_method_rk4,    &eom_method_symplectic_euler, &eom_method_dopri5,
    &eom_method_dop853, &eom_method_vern8, &eom_method_vern9,
    &eom_method_implicit_euler, &eom_method_trapezoid, &eom_method_esdirk4,
    &eom_method_sdirk4, &eom_method_radau5};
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

void eom_stepper_reset(eom_stepper *s)
{
    if (s == NULL)
        return;
    s->f0_state = 0;
    s->have_prev = 0;
    s->h_prev = EOM_LIT(0.0);
    memset(&s->nw, 0, sizeof s->nw);
    s->nw.err_acc = EOM_LIT(1e-4);
    s->nw.beta_log_err_acc = EOM_ERK_PI_BETA * eom_mathop(log)(EOM_LIT(1e-4));
    s->nw.faccon = EOM_LIT(1.0);
}

int eom_stepper_init(eom_stepper *s, const eom_method *method, const eom_system *sys, eom_real *work,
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
    memset(&s->stats, 0, sizeof s->stats);
    s->rtol = EOM_TOL_DEFAULT;
    s->atol = EOM_TOL_DEFAULT;
    s->atol_vec = NULL;
    eom_stepper_reset(s);
    return EOM_OK;
}

int eom_stepper_step(eom_stepper *s, eom_real t, eom_real h, eom_real *x)
{
    if (s == NULL || x == NULL || s->method == NULL || !isfinite(t) || !isfinite(h) || h == EOM_LIT(0.0))
        return EOM_ERR_BAD_ARGUMENT;
    return s->method->step(s, t, h, x, NULL);
}

int eom_stepper_jacobian(eom_stepper *s, eom_real t, const eom_real *x, const eom_real *f0, eom_real *J,
                         eom_real *tmp)
{
    const eom_model *m = s->sys.model;
    const int n = m->nx;
    eom_real *xp = tmp, *fp = tmp + n;
    int i, j, rc;
    s->stats.jac_calls++;
    if (m->jac_x != NULL) {
        rc = m->jac_x(t, x, s->sys.u, s->sys.params, J);
        if (rc == EOM_OK) {
            for (i = 0; i < n * n; ++i)
                if (!isfinite(J[i]))
                    return EOM_ERR_NONFINITE;
        }
        return rc;
    }
    /* Forward differences, step sqrt(eps * max(1e-5, |x_j|)) as in RADAU5. */
    for (i = 0; i < n; ++i)
        if (!isfinite(f0[i]) || !isfinite(x[i]))
            return EOM_ERR_NONFINITE;
    for (j = 0; j < n; ++j)
        xp[j] = x[j];
    for (j = 0; j < n; ++j) {
        const eom_real delta = eom_mathop(sqrt)(EOM_REAL_EPSILON * eom_mathop(fmax)(EOM_LIT(1e-5), eom_mathop(fabs)(x[j])));
        xp[j] = x[j] + delta;
        rc = m->rhs(t, xp, s->sys.u, s->sys.params, fp);
        s->stats.rhs_calls++;
        xp[j] = x[j];
        if (rc != EOM_OK)
            return rc;
        for (i = 0; i < n; ++i) {
            J[i * n + j] = (fp[i] - f0[i]) / delta;
            if (!isfinite(J[i * n + j]))
                return EOM_ERR_NONFINITE;
        }
    }
    return EOM_OK;
}
