/* eom_sim.c - see eom_sim.h. */
#include "eom_sim.h"
#include "eom_errors.h"
#include "eom_names.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

/* The parameter block is stored as doubles so that it is aligned for the model's all-double
 * params struct; at least one double so that a model without parameters still gets a pointer. */
static size_t param_doubles(const eom_model *m)
{
    size_t n = (m->params_size + sizeof(double) - 1) / sizeof(double);
    return n > 0 ? n : 1;
}

static int model_ok(const eom_model *m)
{
    return m != NULL && m->nx >= 1 && m->nu >= 0 && m->np >= 0 && m->ny >= 0 && m->rhs != NULL &&
           m->x0 != NULL && (m->nu == 0 || m->u0 != NULL) && (m->ny == 0 || m->outputs != NULL) &&
           (m->np == 0 || m->param_offsets != NULL);
}

size_t eom_sim_work_size(const eom_model *model, const eom_method *method)
{
    size_t step;
    if (!model_ok(model) || method == NULL)
        return 0;
    step = (method->flags & EOM_METHOD_ADAPTIVE) != 0u ? eom_ode_work_size(method, model)
                                                         : eom_stepper_work_size(method, model);
    if (step == 0)
        return 0;
    return param_doubles(model) + 2u * (size_t)model->nx + (size_t)model->nu + (size_t)model->ny +
           step;
}

int eom_sim_init(eom_sim *sim, const eom_model *model, const eom_method *method, double *work,
                 size_t work_len)
{
    size_t need, off = 0;
    eom_system sys;
    int i, rc;
    if (sim == NULL)
        return EOM_ERR_BAD_ARGUMENT;
    sim->message[0] = '\0';
    sim->owned = NULL;
    if (!model_ok(model) || method == NULL) {
        eom_format_message(sim->message, sizeof sim->message,
                           "incomplete model descriptor or no method");
        return EOM_ERR_BAD_ARGUMENT;
    }
    need = eom_sim_work_size(model, method);
    if (need == 0) {
        eom_format_message(sim->message, sizeof sim->message,
                           "method %s cannot integrate model %s%s", method->name, model->name,
                           (method->flags & EOM_METHOD_SECOND_ORDER) != 0u
                               ? ": it needs a second-order model (x = [q; qdot])"
                               : "");
        return EOM_ERR_BAD_ARGUMENT;
    }
    if (work == NULL || work_len < need) {
        eom_format_message(sim->message, sizeof sim->message, "workspace of %lu doubles, need %lu",
                           (unsigned long)work_len, (unsigned long)need);
        return EOM_ERR_NO_MEMORY;
    }
    sim->model = model;
    sim->method = method;
    sim->params = work + off;
    off += param_doubles(model);
    sim->x0 = work + off;
    off += (size_t)model->nx;
    sim->x = work + off;
    off += (size_t)model->nx;
    sim->u = model->nu > 0 ? work + off : NULL;
    off += (size_t)model->nu;
    sim->y = model->ny > 0 ? work + off : NULL;
    off += (size_t)model->ny;

    memset(sim->params, 0, param_doubles(model) * sizeof(double));
    if (model->default_params != NULL)
        model->default_params(sim->params);
    for (i = 0; i < model->nx; ++i)
        sim->x0[i] = sim->x[i] = model->x0[i];
    for (i = 0; i < model->nu; ++i)
        sim->u[i] = model->u0[i];
    sim->t = 0.0;

    sys.model = model;
    sys.params = sim->params;
    sys.u = sim->u;
    sim->step_work = work + off;
    sim->step_work_len = work_len - off;
    memset(&sim->ode_opt, 0, sizeof sim->ode_opt);
    sim->ode_opt.rtol = 1e-6;
    sim->ode_opt.atol = 1e-9;
    rc = eom_stepper_init(&sim->stepper, method, &sys, work + off, work_len - off);
    if (rc != EOM_OK)
        eom_format_message(sim->message, sizeof sim->message,
                           "cannot bind method %s to model %s: %s", method->name, model->name,
                           eom_strerror(rc));
    return rc;
}

int eom_sim_create(eom_sim *sim, const eom_model *model, const eom_method *method)
{
    size_t need;
    double *block;
    int rc;
    if (sim == NULL)
        return EOM_ERR_BAD_ARGUMENT;
    sim->owned = NULL;
    need = eom_sim_work_size(model, method);
    if (need == 0)
        return eom_sim_init(sim, model, method, NULL, 0); /* reports why */
    block = malloc(need * sizeof *block);
    if (block == NULL) {
        eom_format_message(sim->message, sizeof sim->message, "out of memory");
        return EOM_ERR_NO_MEMORY;
    }
    rc = eom_sim_init(sim, model, method, block, need);
    if (rc != EOM_OK) {
        free(block);
        return rc;
    }
    sim->owned = block;
    return EOM_OK;
}

void eom_sim_destroy(eom_sim *sim)
{
    if (sim == NULL)
        return;
    free(sim->owned);
    sim->owned = NULL;
}

/* The named slot of one of the model's tables, or NULL with a message naming the known ones. */
static double *find_slot(eom_sim *sim, eom_sim_target target, const char *name)
{
    const eom_model *m = sim->model;
    const char *const *names;
    const char *what;
    char known[160];
    int n, i;
    switch (target) {
    case EOM_SIM_PARAM:
        names = m->param_names, n = m->np, what = "parameter";
        break;
    case EOM_SIM_X0:
        names = m->state_names, n = m->nx, what = "state";
        break;
    default:
        names = m->input_names, n = m->nu, what = "input";
        break;
    }
    i = eom_name_index(names, n, name);
    if (i < 0) {
        eom_name_list(names, n, known, sizeof known);
        eom_format_message(sim->message, sizeof sim->message, "model %s has no %s '%s' (%ss: %s)",
                           m->name, what, name, what, known);
        return NULL;
    }
    switch (target) {
    case EOM_SIM_PARAM:
        /* param_offsets are byte offsets into the all-double params struct. */
        return sim->params + m->param_offsets[i] / sizeof(double);
    case EOM_SIM_X0:
        return sim->x0 + i;
    default:
        return sim->u + i;
    }
}

static int set_value(eom_sim *sim, eom_sim_target target, const char *name, double value)
{
    double *slot;
    if (sim == NULL || sim->model == NULL)
        return EOM_ERR_BAD_ARGUMENT;
    sim->message[0] = '\0';
    if (name == NULL) {
        eom_format_message(sim->message, sizeof sim->message, "no name given");
        return EOM_ERR_BAD_ARGUMENT;
    }
    slot = find_slot(sim, target, name);
    if (slot == NULL)
        return EOM_ERR_BAD_ARGUMENT;
    if (!isfinite(value)) {
        eom_format_message(sim->message, sizeof sim->message, "value of '%s' is not finite", name);
        return EOM_ERR_BAD_ARGUMENT;
    }
    *slot = value;
    return EOM_OK;
}

int eom_sim_set_param(eom_sim *sim, const char *name, double value)
{
    return set_value(sim, EOM_SIM_PARAM, name, value);
}

int eom_sim_set_x0(eom_sim *sim, const char *name, double value)
{
    return set_value(sim, EOM_SIM_X0, name, value);
}

int eom_sim_set_input(eom_sim *sim, const char *name, double value)
{
    return set_value(sim, EOM_SIM_INPUT, name, value);
}

int eom_sim_get_param(const eom_sim *sim, const char *name, double *value)
{
    int i;
    if (sim == NULL || sim->model == NULL || value == NULL)
        return EOM_ERR_BAD_ARGUMENT;
    i = eom_name_index(sim->model->param_names, sim->model->np, name);
    if (i < 0)
        return EOM_ERR_BAD_ARGUMENT;
    *value = sim->params[sim->model->param_offsets[i] / sizeof(double)];
    return EOM_OK;
}

int eom_sim_assign(eom_sim *sim, eom_sim_target target, const char *assignment)
{
    char name[128];
    const char *eq;
    char *end;
    size_t len;
    double value;
    if (sim == NULL || sim->model == NULL)
        return EOM_ERR_BAD_ARGUMENT;
    if (assignment == NULL || (eq = strchr(assignment, '=')) == NULL || eq == assignment) {
        eom_format_message(sim->message, sizeof sim->message, "expected name=value, got '%s'",
                           assignment != NULL ? assignment : "");
        return EOM_ERR_BAD_ARGUMENT;
    }
    len = (size_t)(eq - assignment);
    if (len >= sizeof name) {
        eom_format_message(sim->message, sizeof sim->message, "name too long in '%s'", assignment);
        return EOM_ERR_BAD_ARGUMENT;
    }
    memcpy(name, assignment, len);
    name[len] = '\0';
    errno = 0;
    value = strtod(eq + 1, &end);
    if (end == eq + 1 || *end != '\0' || errno == ERANGE) {
        eom_format_message(sim->message, sizeof sim->message, "bad number '%s' for %s", eq + 1,
                           name);
        return EOM_ERR_BAD_ARGUMENT;
    }
    return set_value(sim, target, name, value);
}

static int observe(eom_sim *sim, double t, eom_observer_fn observer, void *ctx)
{
    const eom_model *m = sim->model;
    int rc;
    if (m->ny > 0) {
        rc = m->outputs(t, sim->x, sim->u, sim->params, sim->y);
        if (rc != EOM_OK) {
            eom_format_message(sim->message, sizeof sim->message,
                               "outputs of %s failed at t = %.17g: %s", m->name, t,
                               eom_strerror(rc));
            return rc;
        }
    }
    if (observer == NULL)
        return EOM_OK;
    rc = observer(ctx, sim, t, sim->x, sim->y);
    if (rc != EOM_OK)
        eom_format_message(
            sim->message, sizeof sim->message, "%s at t = %.17g",
            rc == EOM_ERR_IO ? "writing output failed" : "the observer stopped the run", t);
    return rc;
}

/* Number of steps for the span: exact multiples of h (to a relative 1e-9, which absorbs the
 * rounding of t_end - t0 and of the decimal h) take that many full steps; otherwise one more,
 * shorter step lands on t_end. */
static long step_count(const eom_sim_span *span)
{
    double r = (span->t_end - span->t0) / span->h;
    double nearest = floor(r + 0.5);
    if (fabs(r - nearest) <= 1e-9 * (nearest > 1.0 ? nearest : 1.0))
        return (long)nearest;
    return (long)ceil(r);
}

/* Adaptive methods: the driver chooses the steps; the grid points are dense-output samples. */
static int run_adaptive(eom_sim *sim, const eom_sim_span *span, long n, eom_observer_fn observer,
                        void *ctx)
{
    eom_system sys;
    long k;
    int rc;
    sys.model = sim->model;
    sys.params = sim->params;
    sys.u = sim->u;
    rc = eom_ode_init(&sim->ode, sim->method, &sys, &sim->ode_opt, sim->step_work,
                      sim->step_work_len);
    if (rc == EOM_OK)
        rc = eom_ode_reset(&sim->ode, span->t0, sim->x0, span->t_end);
    if (rc != EOM_OK) {
        eom_format_message(sim->message, sizeof sim->message,
                           "cannot start %s on %s: %s (check rtol, atol and h0)",
                           sim->method->name, sim->model->name, eom_strerror(rc));
        return rc;
    }
    for (k = 1; k <= n && rc == EOM_OK; ++k) {
        double t_next = k == n ? span->t_end : span->t0 + (double)k * span->h;
        if (k % span->every != 0 && k != n)
            continue;
        rc = eom_ode_advance(&sim->ode, t_next, sim->x);
        if (rc != EOM_OK) {
            int i;
            sim->t = sim->ode.t;
            for (i = 0; i < sim->model->nx; ++i)
                sim->x[i] = sim->ode.x[i];
            eom_format_message(sim->message, sizeof sim->message, "%s", sim->ode.message);
            break;
        }
        sim->t = t_next;
        rc = observe(sim, sim->t, observer, ctx);
    }
    sim->stepper.stats = sim->ode.st.stats;
    return rc;
}

int eom_sim_run(eom_sim *sim, const eom_sim_span *span, eom_observer_fn observer, void *ctx)
{
    const eom_model *m;
    long n, k;
    int i, rc;
    if (sim == NULL || sim->model == NULL)
        return EOM_ERR_BAD_ARGUMENT;
    m = sim->model;
    sim->message[0] = '\0';
    if (span == NULL || !isfinite(span->t0) || !isfinite(span->t_end) || !isfinite(span->h) ||
        span->h <= 0.0 || span->t_end < span->t0 || span->every < 1) {
        eom_format_message(sim->message, sizeof sim->message,
                           "bad time span: need finite t0 <= t_end, h > 0 and every >= 1");
        return EOM_ERR_BAD_ARGUMENT;
    }
    /* Time is t0 + k*h, never a running sum, so that rounding does not accumulate; the step count
     * must stay well inside the range where k*h is exact in a long and a double. */
    if ((span->t_end - span->t0) / span->h > 1e15) {
        eom_format_message(sim->message, sizeof sim->message,
                           "too many steps: (t_end - t0)/h > 1e15");
        return EOM_ERR_BAD_ARGUMENT;
    }
    n = step_count(span);
    for (i = 0; i < m->nx; ++i)
        sim->x[i] = sim->x0[i];
    sim->t = span->t0;
    sim->stepper.stats.steps = sim->stepper.stats.rhs_calls = sim->stepper.stats.jac_calls = 0;

    rc = observe(sim, sim->t, observer, ctx);
    if (rc != EOM_OK)
        return rc;
    if ((sim->method->flags & EOM_METHOD_ADAPTIVE) != 0u)
        return run_adaptive(sim, span, n, observer, ctx);
    for (k = 1; k <= n; ++k) {
        double t_next = k == n ? span->t_end : span->t0 + (double)k * span->h;
        rc = eom_stepper_step(&sim->stepper, sim->t, t_next - sim->t, sim->x);
        if (rc != EOM_OK) {
            eom_format_message(sim->message, sizeof sim->message,
                               "%s step %ld of %s from t = %.17g failed: %s", sim->method->name, k,
                               m->name, sim->t, eom_strerror(rc));
            return rc;
        }
        sim->t = t_next;
        if (k % span->every == 0 || k == n) {
            rc = observe(sim, sim->t, observer, ctx);
            if (rc != EOM_OK)
                return rc;
        }
    }
    return EOM_OK;
}
