/* eom_methods.c - the registry of the methods (each defined in its own file) and the stepper that
 * binds a method to a system. */
#include "eom_stepper.h"

#include <float.h>
#include "eom_math.h"
#include <string.h>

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
    memset(&s->state, 0, sizeof s->state);
    eom_stepper_forget(s, EOM_FORGET_ALL);
}

void eom_stepper_forget(eom_stepper *s, eom_forget what)
{
    if (s != NULL && s->method != NULL && s->method->forget != NULL)
        s->method->forget(s, what);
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
