/* eom_sim.c - see eom_sim.h. */
#include "eom_sim.h"
#include "eom_errors.h"
#include "eom_names.h"
#include "eom_vec.h"

#include <float.h>
#include "eom_math.h"
#include <stdlib.h>
#include <string.h>

/* The parameter block is stored as doubles so that it is aligned for the model's all-double
 * params struct; at least one double so that a model without parameters still gets a pointer. */
static size_t param_doubles(const eom_model *m)
{
    size_t n = (m->params_size + sizeof(eom_real) - 1) / sizeof(eom_real);
    return n > 0 ? n : 1;
}

static int model_ok(const eom_model *m)
{
    return m != NULL && m->nx >= 1 && m->nu >= 0 && m->np >= 0 && m->ny >= 0 && m->rhs != NULL &&
           m->x0 != NULL && (m->nu == 0 || m->u0 != NULL) && (m->ny == 0 || m->outputs != NULL) &&
           (m->np == 0 || m->param_offsets != NULL);
}

static int is_adaptive(const eom_method *method)
{
    return (method->flags & EOM_METHOD_ADAPTIVE) != 0u;
}

/* Doubles of the block before the step workspace: parameters, x0, x, u, y, atol, and for
 * fixed-step methods the growth check's two probe states. */
static size_t fixed_part(const eom_model *m, const eom_method *method)
{
    return param_doubles(m) + 3u * (size_t)m->nx + (size_t)m->nu + (size_t)m->ny +
           (is_adaptive(method) ? 0u : 2u * (size_t)m->nx);
}

size_t eom_sim_work_size(const eom_model *model, const eom_method *method)
{
    size_t step;
    if (!model_ok(model) || method == NULL)
        return 0;
    if (is_adaptive(method))
        step = eom_ode_work_size(method, model);
    else
        step = 2u * eom_stepper_work_size(method, model); /* the run's stepper and the probe's */
    if (step == 0)
        return 0;
    return fixed_part(model, method) + step;
}

static int bind_stepper(eom_sim *sim, eom_stepper *st, const eom_system *sys, eom_real *work,
                        size_t len)
{
    int rc = eom_stepper_init(st, sim->method, sys, work, len);
    if (rc != EOM_OK)
        eom_format_message(sim->message, sizeof sim->message,
                           "cannot bind method %s to model %s: %s", sim->method->name,
                           sim->model->name, eom_strerror(rc));
    return rc;
}

int eom_sim_init(eom_sim *sim, const eom_model *model, const eom_method *method, eom_real *work,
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
    sim->atol = work + off;
    off += (size_t)model->nx;
    sim->probe_full = sim->probe_half = NULL;
    if (!is_adaptive(method)) {
        sim->probe_full = work + off;
        sim->probe_half = work + off + model->nx;
        off += 2u * (size_t)model->nx;
    }

    memset(sim->params, 0, param_doubles(model) * sizeof(eom_real));
    if (model->default_params != NULL)
        model->default_params(sim->params);
    for (i = 0; i < model->nx; ++i)
        sim->x0[i] = sim->x[i] = model->x0[i];
    for (i = 0; i < model->nu; ++i)
        sim->u[i] = model->u0[i];
    sim->t = EOM_LIT(0.0);
    sim->warning[0] = '\0';
    sim->nstops = 0;
    sim->stop_index = -1;
    sim->stop_t = EOM_LIT(0.0);

    sys.model = model;
    sys.params = sim->params;
    sys.u = sim->u;
    memset(&sim->ode_opt, 0, sizeof sim->ode_opt);
    sim->ode_opt.rtol = EOM_LIT(1e-6);
    sim->ode_opt.atol = EOM_LIT(1e-9);
    for (i = 0; i < model->nx; ++i)
        sim->atol[i] = sim->ode_opt.atol;
    if (!is_adaptive(method)) {
        size_t probe_len = eom_stepper_work_size(method, model);
        rc = bind_stepper(sim, &sim->probe, &sys, work + off, probe_len);
        if (rc != EOM_OK)
            return rc;
        off += probe_len;
    }
    sim->step_work = work + off;
    sim->step_work_len = work_len - off;
    return bind_stepper(sim, &sim->stepper, &sys, work + off, work_len - off);
}

int eom_sim_create(eom_sim *sim, const eom_model *model, const eom_method *method)
{
    size_t need;
    eom_real *block;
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
static eom_real *find_slot(eom_sim *sim, eom_sim_target target, const char *name)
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
    case EOM_SIM_ATOL:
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
        return sim->params + m->param_offsets[i] / sizeof(eom_real);
    case EOM_SIM_X0:
        return sim->x0 + i;
    case EOM_SIM_ATOL:
        return sim->atol + i;
    default:
        return sim->u + i;
    }
}

static int set_value(eom_sim *sim, eom_sim_target target, const char *name, eom_real value)
{
    eom_real *slot;
    if (sim == NULL || sim->model == NULL)
        return EOM_ERR_BAD_ARGUMENT;
    if (target == EOM_SIM_STOP_BELOW || target == EOM_SIM_STOP_ABOVE)
        return eom_sim_add_stop(sim, name, target == EOM_SIM_STOP_BELOW ? -1 : 1, value);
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
    if (target == EOM_SIM_ATOL) {
        int i;
        if (!(value > EOM_LIT(0.0))) {
            eom_format_message(sim->message, sizeof sim->message,
                               "the absolute tolerance of '%s' must be positive", name);
            return EOM_ERR_BAD_ARGUMENT;
        }
        if (sim->ode_opt.atol_vec == NULL) {
            for (i = 0; i < sim->model->nx; ++i)
                sim->atol[i] = sim->ode_opt.atol;
            sim->ode_opt.atol_vec = sim->atol;
        }
    }
    *slot = value;
    return EOM_OK;
}

int eom_sim_set_param(eom_sim *sim, const char *name, eom_real value)
{
    return set_value(sim, EOM_SIM_PARAM, name, value);
}

int eom_sim_set_x0(eom_sim *sim, const char *name, eom_real value)
{
    return set_value(sim, EOM_SIM_X0, name, value);
}

int eom_sim_set_input(eom_sim *sim, const char *name, eom_real value)
{
    return set_value(sim, EOM_SIM_INPUT, name, value);
}

int eom_sim_set_atol(eom_sim *sim, const char *name, eom_real value)
{
    return set_value(sim, EOM_SIM_ATOL, name, value);
}

/* The stop event's function: the distance of its state or output from its value. */
static int stop_g(void *ctx, eom_real t, const eom_real *x, eom_real *g)
{
    const eom_sim_stop *s = ctx;
    const eom_sim *sim = s->sim;
    int rc;
    if (!s->is_output) {
        *g = x[s->index] - s->value;
        return EOM_OK;
    }
    /* sim->y is scratch here: every sample recomputes it before the observer sees it. */
    rc = sim->model->outputs(t, x, sim->u, sim->params, sim->y);
    *g = sim->y[s->index] - s->value;
    return rc;
}

int eom_sim_add_stop(eom_sim *sim, const char *name, int direction, eom_real value)
{
    const eom_model *m;
    eom_sim_stop *s;
    eom_event *e;
    int i, is_output = 0;
    if (sim == NULL || sim->model == NULL)
        return EOM_ERR_BAD_ARGUMENT;
    m = sim->model;
    sim->message[0] = '\0';
    if (name == NULL || (direction != 1 && direction != -1)) {
        eom_format_message(sim->message, sizeof sim->message,
                           "a stop needs a name and the direction -1 or +1");
        return EOM_ERR_BAD_ARGUMENT;
    }
    if (!is_adaptive(sim->method)) {
        eom_format_message(sim->message, sizeof sim->message,
                           "stop events need an adaptive method (dopri5, dop853, ...), not %s",
                           sim->method->name);
        return EOM_ERR_BAD_ARGUMENT;
    }
    i = eom_name_index(m->state_names, m->nx, name);
    if (i < 0) {
        i = eom_name_index(m->output_names, m->ny, name);
        is_output = 1;
    }
    if (i < 0) {
        char states[160], outputs[160];
        eom_name_list(m->state_names, m->nx, states, sizeof states);
        eom_name_list(m->output_names, m->ny, outputs, sizeof outputs);
        eom_format_message(sim->message, sizeof sim->message,
                           "model %s has no state or output '%s' (states: %s; outputs: %s)",
                           m->name, name, states, outputs);
        return EOM_ERR_BAD_ARGUMENT;
    }
    if (!isfinite(value)) {
        eom_format_message(sim->message, sizeof sim->message, "value of '%s' is not finite", name);
        return EOM_ERR_BAD_ARGUMENT;
    }
    if (sim->nstops >= EOM_SIM_MAX_STOPS) {
        eom_format_message(sim->message, sizeof sim->message, "more than %d stop events",
                           EOM_SIM_MAX_STOPS);
        return EOM_ERR_BAD_ARGUMENT;
    }
    s = &sim->stops[sim->nstops];
    s->sim = sim;
    s->index = i;
    s->is_output = is_output;
    s->value = value;
    e = &sim->stop_events[sim->nstops];
    e->g = stop_g;
    e->direction = direction;
    e->terminal = 1;
    e->action = NULL;
    e->ctx = s;
    sim->nstops++;
    return EOM_OK;
}

const char *eom_sim_stop_name(const eom_sim *sim, int i)
{
    const eom_model *m;
    if (sim == NULL || i < 0 || i >= sim->nstops)
        return "?";
    m = sim->model;
    return sim->stops[i].is_output ? eom_name_at(m->output_names, m->ny, sim->stops[i].index)
                                   : eom_name_at(m->state_names, m->nx, sim->stops[i].index);
}

/* Length of the run of decimal digits at s. */
static size_t digits(const char *s)
{
    size_t n = 0;
    while (s[n] >= '0' && s[n] <= '9')
        ++n;
    return n;
}

int eom_sim_parse_number(const char *text, eom_real *value)
{
    const char *p = text;
    size_t int_digits, frac_digits = 0, i;
    int nonzero = 0;
    char *end;
    double v; /* strtod reads a double; the range test is eom_real's */
    if (p == NULL || value == NULL)
        return EOM_ERR_BAD_ARGUMENT;
    if (*p == '+' || *p == '-')
        ++p;
    int_digits = digits(p);
    for (i = 0; i < int_digits; ++i)
        nonzero |= p[i] != '0';
    p += int_digits;
    if (*p == '.') {
        frac_digits = digits(++p);
        for (i = 0; i < frac_digits; ++i)
            nonzero |= p[i] != '0';
        p += frac_digits;
    }
    if (int_digits + frac_digits == 0)
        return EOM_ERR_BAD_ARGUMENT;
    if (*p == 'e' || *p == 'E') {
        ++p;
        if (*p == '+' || *p == '-')
            ++p;
        if (digits(p) == 0)
            return EOM_ERR_BAD_ARGUMENT;
        p += digits(p);
    }
    if (*p != '\0')
        return EOM_ERR_BAD_ARGUMENT;
    /* strtod must read all of it: in a locale whose decimal point is not '.' it stops early. */
    v = strtod(text, &end);
    if (end != p || !(fabs(v) <= (double)EOM_REAL_MAX) ||
        (nonzero && fabs(v) < (double)EOM_REAL_MIN))
        return EOM_ERR_BAD_ARGUMENT;
    *value = (eom_real)v;
    return EOM_OK;
}

int eom_sim_get_param(const eom_sim *sim, const char *name, eom_real *value)
{
    int i;
    if (sim == NULL || sim->model == NULL || value == NULL)
        return EOM_ERR_BAD_ARGUMENT;
    i = eom_name_index(sim->model->param_names, sim->model->np, name);
    if (i < 0)
        return EOM_ERR_BAD_ARGUMENT;
    *value = sim->params[sim->model->param_offsets[i] / sizeof(eom_real)];
    return EOM_OK;
}

int eom_sim_assign(eom_sim *sim, eom_sim_target target, const char *assignment)
{
    char name[128];
    const char *eq;
    size_t len;
    eom_real value;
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
    if (eom_sim_parse_number(eq + 1, &value) != EOM_OK) {
        eom_format_message(sim->message, sizeof sim->message, "bad number '%s' for %s", eq + 1,
                           name);
        return EOM_ERR_BAD_ARGUMENT;
    }
    return set_value(sim, target, name, value);
}

static int observe(eom_sim *sim, eom_real t, eom_observer_fn observer, void *ctx)
{
    const eom_model *m = sim->model;
    int rc;
    if (m->ny > 0) {
        rc = m->outputs(t, sim->x, sim->u, sim->params, sim->y);
        if (rc != EOM_OK) {
            eom_format_message(sim->message, sizeof sim->message,
                               "outputs of %s failed at t = %.17g: %s", m->name, (double)t,
                               eom_strerror(rc));
            return rc;
        }
    }
    /* The steppers refuse non-finite states and generated outputs functions return
     * EOM_ERR_NONFINITE themselves; a hand-written descriptor may not, and no sample with a NaN
     * or an infinity reaches the observer. */
    if (!eom_vec_all_finite(m->nx, sim->x) || !eom_vec_all_finite(m->ny, sim->y)) {
        eom_format_message(sim->message, sizeof sim->message, "%s of %s not finite at t = %.17g",
                           eom_vec_all_finite(m->nx, sim->x) ? "outputs" : "state", m->name, (double)t);
        return EOM_ERR_NONFINITE;
    }
    if (observer == NULL)
        return EOM_OK;
    rc = observer(ctx, sim, t, sim->x, sim->y);
    if (rc != EOM_OK)
        eom_format_message(
            sim->message, sizeof sim->message, "%s at t = %.17g",
            rc == EOM_ERR_IO ? "writing output failed" : "the observer stopped the run", (double)t);
    return rc;
}

/* Number of steps for the span: exact multiples of h (to a relative 1e-9, which absorbs the
 * rounding of t_end - t0 and of the decimal h) take that many full steps; otherwise one more,
 * shorter step lands on t_end. */
static long step_count(const eom_sim_span *span)
{
    eom_real r = (span->t_end - span->t0) / span->h;
    eom_real nearest = eom_mathop(floor)(r + EOM_LIT(0.5));
    if (eom_mathop(fabs)(r - nearest) <= EOM_LIT(1e-9) * (nearest > EOM_LIT(1.0) ? nearest : EOM_LIT(1.0)))
        return (long)nearest;
    return (long)eom_mathop(ceil)(r);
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
    if (rc == EOM_OK && sim->nstops > 0)
        rc = eom_ode_set_events(&sim->ode, sim->stop_events, sim->nstops);
    if (rc != EOM_OK) {
        eom_format_message(sim->message, sizeof sim->message,
                           "cannot start %s on %s: %s (check rtol, atol and h0)",
                           sim->method->name, sim->model->name, eom_strerror(rc));
        return rc;
    }
    for (k = 1; k <= n && rc == EOM_OK; ++k) {
        eom_real t_next = k == n ? span->t_end : span->t0 + (eom_real)k * span->h;
        if (k % span->every != 0 && k != n)
            continue;
        rc = eom_ode_advance(&sim->ode, t_next, sim->x);
        if (rc != EOM_OK) {
            int i;
            sim->t = sim->ode.t;
            for (i = 0; i < sim->model->nx; ++i)
                sim->x[i] = sim->ode.x[i];
            if (rc == EOM_ERR_STEP_UNDERFLOW)
                eom_format_message(sim->message, sizeof sim->message,
                                   "%s; the solution may blow up here, or the tolerances (rtol "
                                   "%.3g, atol %.3g) be too tight",
                                   sim->ode.message, (double)sim->ode_opt.rtol, (double)sim->ode_opt.atol);
            else
                eom_format_message(sim->message, sizeof sim->message, "%s", sim->ode.message);
            break;
        }
        if (sim->ode.stopped) {
            sim->stop_index = sim->ode.event_index;
            sim->stop_t = sim->t = sim->ode.t;
            rc = observe(sim, sim->t, observer, ctx);
            break;
        }
        sim->t = t_next;
        rc = observe(sim, sim->t, observer, ctx);
    }
    sim->stepper.stats = sim->ode.st.stats;
    return rc;
}

static eom_real norm_inf(int n, const eom_real *v)
{
    eom_real m = EOM_LIT(0.0);
    int i;
    for (i = 0; i < n; ++i)
        m = eom_mathop(fmax)(m, eom_mathop(fabs)(v[i]));
    return m;
}

/* The growth check of fixed-step runs (eom_sim.h). */
typedef struct growth_watch {
    eom_real reference; /* max-norm of x0, or of the first nonzero state; 0 until there is one */
    long steps;       /* steps taken since the reference state */
    eom_real next;      /* the max-norm at which the next probe runs */
    int done;         /* a warning was issued */
} growth_watch;

static void growth_init(growth_watch *g, const eom_sim *sim)
{
    g->reference = norm_inf(sim->model->nx, sim->x0);
    g->steps = 0;
    g->next = g->reference * EOM_SIM_GROWTH_FACTOR;
    g->done = 0;
}

/* What one step of h and two of h/2 from (sim->t, sim->x) on the probe stepper say: *d, the
 * max-norm of their difference over the larger of their max-norms, and *dlog, the log of the
 * ratio of their max-norms (their growth rates' difference). Returns 0, or 1 when a step fails. */
static int probe(eom_sim *sim, eom_real h, eom_real *d, eom_real *dlog)
{
    const int nx = sim->model->nx;
    eom_real *full = sim->probe_full, *half = sim->probe_half, diff = EOM_LIT(0.0), nf, nh;
    int i, rc;
    eom_vec_copy(nx, sim->x, full);
    eom_vec_copy(nx, sim->x, half);
    eom_stepper_reset(&sim->probe);
    rc = eom_stepper_step(&sim->probe, sim->t, h, full);
    eom_stepper_reset(&sim->probe);
    if (rc == EOM_OK)
        rc = eom_stepper_step(&sim->probe, sim->t, EOM_LIT(0.5) * h, half);
    if (rc == EOM_OK)
        rc = eom_stepper_step(&sim->probe, sim->t + EOM_LIT(0.5) * h, EOM_LIT(0.5) * h, half);
    if (rc != EOM_OK)
        return 1;
    for (i = 0; i < nx; ++i)
        diff = eom_mathop(fmax)(diff, eom_mathop(fabs)(full[i] - half[i]));
    nf = norm_inf(nx, full);
    nh = norm_inf(nx, half);
    *d = nf > EOM_LIT(0.0) || nh > EOM_LIT(0.0) ? diff / eom_mathop(fmax)(nf, nh) : EOM_LIT(0.0);
    *dlog = nf > EOM_LIT(0.0) && nh > EOM_LIT(0.0) ? eom_mathop(fabs)(eom_mathop(log)(nf / nh)) : EOM_REAL_INF;
    return 0;
}

/* After a step of the run: probes when the state has grown past g->next, and warns when the
 * probe's steps disagree (the local error is a sizeable part of the state) or their growth
 * rates differ by more than EOM_SIM_UNRESOLVED of the run's mean log-growth per step (halving
 * the step would change the growth seen so far, G, by a factor above G^EOM_SIM_UNRESOLVED). */
static void growth_check(growth_watch *g, eom_sim *sim, eom_real h)
{
    const eom_real size = norm_inf(sim->model->nx, sim->x);
    eom_real d = EOM_REAL_INF, dlog = EOM_REAL_INF, growth, mean_rate;
    int failed;
    if (g->done)
        return;
    if (g->reference == EOM_LIT(0.0)) {
        g->reference = size;
        g->next = size * EOM_SIM_GROWTH_FACTOR;
        return;
    }
    g->steps++;
    if (!(size > g->next))
        return;
    growth = size / g->reference;
    mean_rate = eom_mathop(log)(growth) / (eom_real)g->steps;
    failed = probe(sim, h, &d, &dlog);
    if (!failed && d <= EOM_SIM_UNRESOLVED && dlog <= EOM_SIM_UNRESOLVED * mean_rate) {
        g->next = size * EOM_SIM_GROWTH_FACTOR;
        return;
    }
    g->done = 1;
    if (failed)
        eom_format_message(sim->warning, sizeof sim->warning,
                           "%s with h = %.3g does not resolve %s: by t = %.6g the state grew "
                           "%.2g times, and a step of h from there fails (past the stability "
                           "limit? use a smaller step or an adaptive method)",
                           sim->method->name, (double)h, sim->model->name, (double)sim->t, (double)growth);
    else
        eom_format_message(sim->warning, sizeof sim->warning,
                           "%s with h = %.3g does not resolve %s: by t = %.6g the state grew "
                           "%.2g times; a step of h and two of h/2 differ by %.2g of the state, "
                           "their growth by %.2g of the mean per step (past the stability limit? "
                           "use a smaller step or an adaptive method)",
                           sim->method->name, (double)h, sim->model->name, (double)sim->t, (double)growth, (double)d,
                           (double)(dlog / mean_rate));
}

int eom_sim_run(eom_sim *sim, const eom_sim_span *span, eom_observer_fn observer, void *ctx)
{
    const eom_model *m;
    growth_watch growth;
    long n, k;
    int i, rc;
    if (sim == NULL || sim->model == NULL)
        return EOM_ERR_BAD_ARGUMENT;
    m = sim->model;
    sim->message[0] = '\0';
    if (span == NULL || !isfinite(span->t0) || !isfinite(span->t_end) || !isfinite(span->h) ||
        span->h <= EOM_LIT(0.0) || span->t_end < span->t0 || span->every < 1) {
        eom_format_message(sim->message, sizeof sim->message,
                           "bad time span: need finite t0 <= t_end, h > 0 and every >= 1");
        return EOM_ERR_BAD_ARGUMENT;
    }
    /* Time is t0 + k*h, never a running sum, so that rounding does not accumulate; the step count
     * must stay well inside the range where k*h is exact in a long and a double. */
    if ((span->t_end - span->t0) / span->h > EOM_LIT(1e15)) {
        eom_format_message(sim->message, sizeof sim->message,
                           "too many steps: (t_end - t0)/h > 1e15");
        return EOM_ERR_BAD_ARGUMENT;
    }
    n = step_count(span);
    for (i = 0; i < m->nx; ++i)
        sim->x[i] = sim->x0[i];
    sim->t = span->t0;
    /* x0 and the parameters may have changed since the last run: nothing carried between steps
     * (f at the step start, a Jacobian, LU factors) is valid any more. */
    eom_stepper_reset(&sim->stepper);
    memset(&sim->stepper.stats, 0, sizeof sim->stepper.stats);
    sim->warning[0] = '\0';
    sim->stop_index = -1;

    rc = observe(sim, sim->t, observer, ctx);
    if (rc != EOM_OK)
        return rc;
    if (is_adaptive(sim->method))
        return run_adaptive(sim, span, n, observer, ctx);
    growth_init(&growth, sim);
    for (k = 1; k <= n; ++k) {
        eom_real t_next = k == n ? span->t_end : span->t0 + (eom_real)k * span->h;
        rc = eom_stepper_step(&sim->stepper, sim->t, t_next - sim->t, sim->x);
        if (rc != EOM_OK) {
            eom_format_message(sim->message, sizeof sim->message,
                               "%s step %ld of %s from t = %.17g failed: %s", sim->method->name, k,
                               m->name, (double)sim->t, eom_strerror(rc));
            return rc;
        }
        sim->t = t_next;
        growth_check(&growth, sim, span->h);
        if (k % span->every == 0 || k == n) {
            rc = observe(sim, sim->t, observer, ctx);
            if (rc != EOM_OK)
                return rc;
        }
    }
    return EOM_OK;
}
