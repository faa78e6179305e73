/* eom_ode.c - see eom_ode.h. */
#include "eom_ode.h"
#include "eom_errors.h"
#include "eom_vec.h"

#include <float.h>
#include "eom_math.h"
#include <string.h>

/* The smallest step the adaptive driver takes where 16 eps |t| is smaller (t near 0): far below
 * any useful step, inside the normal range of eom_real. */
#ifdef EOM_REAL_IS_FLOAT
#define H_FLOOR EOM_LIT(1e-30)
#else
#define H_FLOOR EOM_LIT(1e-300)
#endif

static int is_adaptive(const eom_method *m)
{
    return (m->flags & EOM_METHOD_ADAPTIVE) != 0u && m->attempt != NULL && m->accept != NULL;
}

size_t eom_ode_work_size(const eom_method *method, const eom_model *model)
{
    size_t w = eom_stepper_work_size(method, model);
    if (w == 0)
        return 0;
    return w + 6u * (size_t)model->nx;
}

int eom_ode_init(eom_ode *o, const eom_method *method, const eom_system *sys,
                 const eom_ode_options *opt, eom_real *work, size_t work_len)
{
    size_t need, sw;
    int rc, nx;
    if (o == NULL)
        return EOM_ERR_BAD_ARGUMENT;
    memset(o, 0, sizeof *o);
    if (method == NULL || sys == NULL || sys->model == NULL)
        return EOM_ERR_BAD_ARGUMENT;
    need = eom_ode_work_size(method, sys->model);
    if (need == 0)
        return EOM_ERR_BAD_ARGUMENT;
    if (work == NULL || work_len < need)
        return EOM_ERR_NO_MEMORY;
    sw = eom_stepper_work_size(method, sys->model);
    rc = eom_stepper_init(&o->st, method, sys, work, sw);
    if (rc != EOM_OK)
        return rc;
    o->opt.rtol = EOM_LIT(1e-6);
    o->opt.atol = EOM_LIT(1e-9);
    o->opt.max_steps = 100000ul;
    if (opt != NULL) {
        o->opt = *opt;
        if (o->opt.max_steps == 0)
            o->opt.max_steps = 100000ul;
    }
    if (is_adaptive(method)) {
        if (!(o->opt.rtol > EOM_LIT(0.0)) || !(o->opt.atol > EOM_LIT(0.0)) || !isfinite(o->opt.rtol) ||
            !isfinite(o->opt.atol))
            return EOM_ERR_BAD_ARGUMENT;
        if (o->opt.atol_vec != NULL) {
            int i;
            for (i = 0; i < sys->model->nx; ++i)
                if (!(o->opt.atol_vec[i] > EOM_LIT(0.0)) || !isfinite(o->opt.atol_vec[i]))
                    return EOM_ERR_BAD_ARGUMENT;
        }
        o->st.rtol = o->opt.rtol;
        o->st.atol = o->opt.atol;
        o->st.atol_vec = o->opt.atol_vec;
    } else if (!(o->opt.h0 > EOM_LIT(0.0)) || !isfinite(o->opt.h0)) {
        return EOM_ERR_BAD_ARGUMENT;
    }
    if (!(o->opt.h_min >= EOM_LIT(0.0)) || !(o->opt.h_max >= EOM_LIT(0.0)) || !(o->opt.h0 >= EOM_LIT(0.0)) ||
        !isfinite(o->opt.h_min) || !isfinite(o->opt.h_max) ||
        (o->opt.h_max > EOM_LIT(0.0) && o->opt.h_min > o->opt.h_max))
        return EOM_ERR_BAD_ARGUMENT;
    nx = sys->model->nx;
    o->x = work + sw;
    o->x_old = o->x + nx;
    o->xnew = o->x_old + nx;
    o->f_old = o->xnew + nx;
    o->f_new = o->f_old + nx;
    o->tmp = o->f_new + nx;
    o->event_index = -1;
    return EOM_OK;
}

int eom_ode_reset(eom_ode *o, eom_real t0, const eom_real *x0, eom_real t_stop)
{
    if (o == NULL || o->st.method == NULL || x0 == NULL || !isfinite(t0) || !isfinite(t_stop) ||
        t_stop < t0 || !eom_vec_all_finite(o->st.sys.model->nx, x0))
        return EOM_ERR_BAD_ARGUMENT;
    eom_vec_copy(o->st.sys.model->nx, x0, o->x);
    o->t = t0;
    o->t_old = t0;
    o->t_stop = t_stop;
    o->h = EOM_LIT(0.0);
    o->h_last = EOM_LIT(0.0);
    o->dense_valid = 0;
    o->dense_prepared = 0;
    o->started = 0;
    o->need_f = 1;
    o->consecutive_failures = 0;
    o->attempts = 0;
    o->events = NULL;
    o->nevents = 0;
    o->event_pending = 0;
    o->event_index = -1;
    o->event_count = 0;
    o->stopped = 0;
    o->message[0] = '\0';
    memset(&o->st.stats, 0, sizeof o->st.stats);
    eom_stepper_reset(&o->st);
    return EOM_OK;
}

static int eval_events_of(const eom_event *events, int n, eom_real t, const eom_real *x, eom_real *g)
{
    int i, rc;
    for (i = 0; i < n; ++i) {
        rc = events[i].g(events[i].ctx, t, x, &g[i]);
        if (rc != EOM_OK)
            return rc;
        if (!isfinite(g[i]))
            return EOM_ERR_NONFINITE;
    }
    return EOM_OK;
}

static int eval_events(eom_ode *o, eom_real t, const eom_real *x, eom_real *g)
{
    return eval_events_of(o->events, o->nevents, t, x, g);
}

int eom_ode_set_events(eom_ode *o, const eom_event *events, int n)
{
    eom_real g[EOM_ODE_MAX_EVENTS];
    int i, rc;
    if (o == NULL || n < 0 || n > EOM_ODE_MAX_EVENTS || (n > 0 && events == NULL))
        return EOM_ERR_BAD_ARGUMENT;
    for (i = 0; i < n; ++i)
        if (events[i].g == NULL)
            return EOM_ERR_BAD_ARGUMENT;
    /* evaluated before they are installed: on failure the events watched stay as they were */
    rc = eval_events_of(events, n, o->t, o->x, g);
    if (rc != EOM_OK) {
        eom_format_message(o->message, sizeof o->message,
                           "event function failed at t = %.17g: %s", (double)o->t, eom_strerror(rc));
        return rc;
    }
    o->events = events;
    o->nevents = n;
    for (i = 0; i < n; ++i)
        o->g_old[i] = g[i];
    return EOM_OK;
}

/* Scaled RMS norm with weights atol_i + rtol |x_i|. */
static eom_real wrms(const eom_ode *o, const eom_real *v, const eom_real *x)
{
    const int n = o->st.sys.model->nx;
    eom_real acc = EOM_LIT(0.0);
    int i;
    for (i = 0; i < n; ++i) {
        eom_real r = v[i] / (eom_stepper_atol(&o->st, i) + o->st.rtol * eom_mathop(fabs)(x[i]));
        acc += r * r;
    }
    return eom_mathop(sqrt)(acc / (eom_real)n);
}

static int rhs(eom_ode *o, eom_real t, const eom_real *x, eom_real *f)
{
    o->st.stats.rhs_calls++;
    return o->st.sys.model->rhs(t, x, o->st.sys.u, o->st.sys.params, f);
}

/* Hairer's starting step (HINIT): two rhs calls. */
static int initial_step(eom_ode *o, eom_real hmax, eom_real *h_out)
{
    const int n = o->st.sys.model->nx, iord = o->st.method->order;
    eom_real dnf, dny, h, der2, der12, h1;
    int i, rc;
    rc = rhs(o, o->t, o->x, o->f_old);
    if (rc != EOM_OK)
        return rc;
    dnf = wrms(o, o->f_old, o->x);
    dny = wrms(o, o->x, o->x);
    h = (dnf <= EOM_LIT(1e-10) || dny <= EOM_LIT(1e-10)) ? EOM_LIT(1e-6) : EOM_LIT(0.01) * dny / dnf;
    h = eom_mathop(fmin)(h, hmax);
    for (i = 0; i < n; ++i)
        o->xnew[i] = o->x[i] + h * o->f_old[i];
    rc = rhs(o, o->t + h, o->xnew, o->f_new);
    if (rc != EOM_OK)
        return rc;
    for (i = 0; i < n; ++i)
        o->tmp[i] = o->f_new[i] - o->f_old[i];
    der2 = wrms(o, o->tmp, o->x) / h;
    der12 = eom_mathop(fmax)(der2, eom_mathop(sqrt)(dnf));
    h1 = der12 <= EOM_LIT(1e-15) ? eom_mathop(fmax)(EOM_LIT(1e-6), h * EOM_LIT(1e-3)) : eom_mathop(pow)(EOM_LIT(0.01) / der12, EOM_LIT(1.0) / (eom_real)iord);
    *h_out = eom_mathop(fmin)(eom_mathop(fmin)(EOM_LIT(100.0) * h, h1), hmax);
    return EOM_OK;
}

/* "METHOD on MODEL at t = T (WHERE): WHAT", WHERE the step size attempted or, before the first
 * step, the evaluations that choose it. */
static void fail_where(eom_ode *o, int rc, const char *where, const char *what)
{
    eom_format_message(o->message, sizeof o->message, "%s on %s at t = %.17g (%s): %s",
                       o->st.method->name, o->st.sys.model->name, (double)o->t, where,
                       what != NULL ? what : eom_strerror(rc));
}

static void fail(eom_ode *o, int rc, const char *what)
{
    char where[32];
    eom_format_message(where, sizeof where, "h = %.3g", (double)o->h);
    fail_where(o, rc, where, what);
}

/* Locate the earliest event in the last step; returns its index or -1, the time in *te. */
static int locate_events(eom_ode *o, const eom_real *g_new, eom_real *te, int *rc_out)
{
    int i, best = -1, it, rc;
    eom_real tbest = o->t;
    *rc_out = EOM_OK;
    for (i = 0; i < o->nevents; ++i) {
        const eom_event *ev = &o->events[i];
        eom_real ga = o->g_old[i], gb = g_new[i], ta = o->t_old, tb = o->t, g;
        int side = 0;
        int rising = ga < EOM_LIT(0.0) && gb >= EOM_LIT(0.0), falling = ga > EOM_LIT(0.0) && gb <= EOM_LIT(0.0);
        if (!((rising && ev->direction >= 0) || (falling && ev->direction <= 0)))
            continue;
        /* Illinois variant of regula falsi on g(dense(t)), keeping tb at or past the crossing
         * (g <= 0 falling, g >= 0 rising) and ta before it: g may reach 0 and stay there (a
         * clamped g, or a step ending on the surface), so a zero is past, not a side of its own. */
        for (it = 0; it < 200 && tb - ta > EOM_LIT(4.0) * EOM_REAL_EPSILON * eom_mathop(fmax)(eom_mathop(fabs)(ta), eom_mathop(fabs)(tb)); ++it) {
            eom_real tm = tb - gb * (tb - ta) / (gb - ga);
            if (!(tm > ta && tm < tb))
                tm = EOM_LIT(0.5) * (ta + tb);
            rc = eom_ode_dense(o, tm, o->tmp);
            if (rc == EOM_OK)
                rc = ev->g(ev->ctx, tm, o->tmp, &g);
            if (rc == EOM_OK && !isfinite(g))
                rc = EOM_ERR_NONFINITE;
            if (rc != EOM_OK) {
                *rc_out = rc;
                return -1;
            }
            if (falling ? g <= EOM_LIT(0.0) : g >= EOM_LIT(0.0)) {
                tb = tm, gb = g;
                if (side == 1)
                    ga *= EOM_LIT(0.5);
                side = 1;
            } else {
                ta = tm, ga = g;
                if (side == -1)
                    gb *= EOM_LIT(0.5);
                side = -1;
            }
        }
        /* tb: the first point at or past the crossing. */
        if (best < 0 || tb < tbest)
            best = i, tbest = tb;
    }
    *te = tbest;
    return best;
}

int eom_ode_step(eom_ode *o)
{
    const eom_method *m;
    const int nx = o != NULL && o->st.sys.model != NULL ? o->st.sys.model->nx : 0;
    eom_real h, err = EOM_LIT(0.0), fac = EOM_LIT(1.0);
    int rc, adaptive;
    if (o == NULL || o->st.method == NULL)
        return EOM_ERR_BAD_ARGUMENT;
    m = o->st.method;
    adaptive = is_adaptive(m);
    if (o->stopped || o->event_pending || o->t >= o->t_stop)
        return EOM_ERR_BAD_ARGUMENT;
    o->message[0] = '\0';
    if (!o->started) {
        eom_real hmax = o->opt.h_max > EOM_LIT(0.0) ? o->opt.h_max : o->t_stop - o->t;
        if (adaptive) {
            if (o->opt.h0 > EOM_LIT(0.0))
                o->h = o->opt.h0;
            else if ((rc = initial_step(o, hmax, &o->h)) != EOM_OK) {
                fail_where(o, rc, "evaluating the rhs to choose the first step, before any step", NULL);
                return rc;
            }
        } else {
            o->h = o->opt.h0;
        }
        o->started = 1;
    }
    if (!adaptive && m->dense == NULL && o->need_f) {
        rc = rhs(o, o->t, o->x, o->f_new);
        if (rc != EOM_OK) {
            fail(o, rc, NULL);
            return rc;
        }
        o->need_f = 0;
    }
    for (;;) {
        const eom_real left = o->t_stop - o->t;
        const eom_real h_round = EOM_LIT(16.0) * EOM_REAL_EPSILON * eom_mathop(fabs)(o->t); /* h below this moves t by ~0 */
        const eom_real hmin = o->opt.h_min > h_round ? o->opt.h_min : (h_round > H_FLOOR ? h_round : H_FLOOR);
        int last = 0;
        if (o->attempts >= o->opt.max_steps) {
            fail(o, EOM_ERR_MAX_STEPS, "step budget exhausted");
            return EOM_ERR_MAX_STEPS;
        }
        h = o->h;
        if (o->opt.h_max > EOM_LIT(0.0) && h > o->opt.h_max)
            h = o->opt.h_max;
        if (h >= left || (adaptive && h * EOM_LIT(1.01) >= left) ||
            (!adaptive && left - h <= EOM_LIT(1e-9) * h)) {
            h = left;
            last = 1;
        }
        if (h < hmin && !last) {
            o->h = h;
            fail(o, EOM_ERR_STEP_UNDERFLOW, "step size fell below the minimum");
            return EOM_ERR_STEP_UNDERFLOW;
        }
        o->attempts++;
        /* an attempt overwrites the stage slopes that the last step's dense output reads: from
         * here until a step is accepted there is none (eom_ode_dense: EOM_ERR_BAD_ARGUMENT) */
        o->dense_valid = 0;
        o->dense_prepared = 0;
        if (adaptive) {
            rc = m->attempt(&o->st, o->t, h, o->x, o->xnew, &err, &fac);
        } else {
            eom_vec_copy(nx, o->x, o->xnew);
            rc = m->step(&o->st, o->t, h, o->xnew, NULL);
            err = EOM_LIT(0.0);
            fac = EOM_LIT(1.0);
        }
        if (rc == EOM_ERR_NEWTON || rc == EOM_ERR_NONFINITE) {
            o->st.stats.rejected++;
            if (++o->consecutive_failures >= 20 || !adaptive) {
                o->h = h;
                fail(o, rc,
                     rc == EOM_ERR_NEWTON ? "Newton iteration did not converge"
                                          : "non-finite state");
                return rc;
            }
            o->h = h * (rc == EOM_ERR_NEWTON ? fac : EOM_LIT(0.25));
            eom_stepper_forget(&o->st, EOM_FORGET_ATTEMPT);
            continue;
        }
        if (rc != EOM_OK) {
            o->h = h;
            fail(o, rc, NULL);
            return rc;
        }
        if (adaptive && !(err <= EOM_LIT(1.0))) {
            o->st.stats.rejected++;
            o->h = h * fac;
            continue;
        }
        /* Accepted. */
        o->consecutive_failures = 0;
        if (adaptive)
            m->accept(&o->st, o->t, h, o->x, o->xnew);
        o->dense_prepared = 0;
        if (m->dense_prepare != NULL && o->nevents > 0) {
            /* events read the dense output of every step */
            rc = m->dense_prepare(&o->st, o->t, h, o->x, o->xnew);
            if (rc != EOM_OK) {
                o->h = h;
                fail(o, rc, NULL);
                return rc;
            }
            o->dense_prepared = 1;
        }
        eom_vec_copy(nx, o->x, o->x_old);
        eom_vec_copy(nx, o->xnew, o->x);
        o->t_old = o->t;
        o->t = last ? o->t_stop : o->t + h;
        o->h_last = h;
        o->dense_valid = 1;
        if (!adaptive && m->dense == NULL) {
            eom_vec_copy(nx, o->f_new, o->f_old);
            rc = rhs(o, o->t, o->x, o->f_new);
            if (rc != EOM_OK) {
                fail(o, rc, NULL);
                return rc;
            }
        }
        if (adaptive && !last)
            o->h = h * fac;
        else if (adaptive)
            o->h = eom_mathop(fmax)(o->h, h); /* the next run (if any) starts from a sensible size */
        break;
    }
    if (o->nevents > 0) {
        eom_real g_new[EOM_ODE_MAX_EVENTS], te;
        int k;
        rc = eval_events(o, o->t, o->x, g_new);
        if (rc == EOM_OK) {
            k = locate_events(o, g_new, &te, &rc);
            if (rc == EOM_OK && k >= 0) {
                rc = eom_ode_dense(o, te, o->tmp);
                if (rc == EOM_OK) {
                    /* The step now ends at the event; dense output keeps the full polynomial. */
                    eom_vec_copy(nx, o->tmp, o->x);
                    o->t = te;
                    o->event_pending = 1;
                    o->event_index = k;
                    o->event_t = te;
                    o->event_count++;
                    rc = eval_events(o, o->t, o->x, g_new);
                    g_new[k] = EOM_LIT(0.0); /* on the surface: no event until it is left */
                    /* The step's end slopes and history belong to the uncut step. */
                    eom_stepper_forget(&o->st, EOM_FORGET_STEP);
                    o->dense_prepared = 0;
                    o->need_f = 1;
                }
            }
        }
        if (rc != EOM_OK) {
            fail(o, rc, "event function failed");
            return rc;
        }
        memcpy(o->g_old, g_new, sizeof(eom_real) * (size_t)o->nevents);
    }
    return EOM_OK;
}

int eom_ode_prepare_dense(eom_ode *o)
{
    const eom_method *m;
    int rc;
    if (o == NULL || o->st.method == NULL)
        return EOM_ERR_BAD_ARGUMENT;
    m = o->st.method;
    if (m->dense_prepare == NULL || !o->dense_valid || o->dense_prepared)
        return EOM_OK;
    rc = m->dense_prepare(&o->st, o->t_old, o->h_last, o->x_old, o->xnew);
    if (rc != EOM_OK)
        fail(o, rc, "dense output stages failed");
    else
        o->dense_prepared = 1;
    return rc;
}

int eom_ode_dense(const eom_ode *o, eom_real t, eom_real *out)
{
    const eom_method *m;
    int nx;
    eom_real theta, tend;
    if (o == NULL || out == NULL || o->st.method == NULL)
        return EOM_ERR_BAD_ARGUMENT;
    m = o->st.method;
    nx = o->st.sys.model->nx;
    if (t == o->t) {
        eom_vec_copy(nx, o->x, out);
        return EOM_OK;
    }
    tend = o->t_old + o->h_last;
    if (!o->dense_valid || !(t >= o->t_old && t <= tend))
        return EOM_ERR_BAD_ARGUMENT;
    /* After an event the step was cut at o->t: the polynomial (x_old .. xnew) still spans the
     * whole step. */
    theta = (t - o->t_old) / o->h_last;
    if (m->dense_prepare != NULL && !o->dense_prepared)
        return EOM_ERR_BAD_ARGUMENT; /* eom_ode_prepare_dense first */
    if (m->dense != NULL) {
        m->dense(&o->st, theta, o->h_last, o->x_old, o->xnew, out);
    } else {
        /* Cubic Hermite on the end points and slopes. */
        const eom_real t2 = theta * theta, t3 = t2 * theta, h = o->h_last;
        const eom_real h00 = EOM_LIT(2.0) * t3 - EOM_LIT(3.0) * t2 + EOM_LIT(1.0), h10 = t3 - EOM_LIT(2.0) * t2 + theta;
        const eom_real h01 = -EOM_LIT(2.0) * t3 + EOM_LIT(3.0) * t2, h11 = t3 - t2;
        int i;
        for (i = 0; i < nx; ++i)
            out[i] = h00 * o->x_old[i] + h01 * o->xnew[i] +
                     h * (h10 * o->f_old[i] + h11 * o->f_new[i]);
    }
    return EOM_OK;
}

/* Run the pending event's action; restart when it changed the state. */
static int handle_event(eom_ode *o)
{
    const eom_event *ev = &o->events[o->event_index];
    const int nx = o->st.sys.model->nx;
    int rc = 0, changed = 0, i;
    o->event_pending = 0;
    if (ev->action != NULL) {
        eom_vec_copy(nx, o->x, o->tmp);
        rc = ev->action(ev->ctx, o->t, o->x);
        if (rc != 0 && rc != 1) {
            fail(o, rc, "event action failed");
            return rc;
        }
        for (i = 0; i < nx; ++i)
            if (o->x[i] != o->tmp[i])
                changed = 1;
        if (!eom_vec_all_finite(nx, o->x)) {
            fail(o, EOM_ERR_NONFINITE, "event action made the state non-finite");
            return EOM_ERR_NONFINITE;
        }
    }
    if (rc == 1 || ev->terminal) {
        o->stopped = 1;
        return EOM_OK;
    }
    if (changed) {
        /* A new initial value problem from (t, x): forget slopes, Jacobian, history, and let
         * the adaptive methods choose a new first step. */
        eom_stepper_reset(&o->st);
        o->started = 0;
        o->need_f = 1;
        rc = eval_events(o, o->t, o->x, o->g_old);
        if (rc != EOM_OK) {
            fail(o, rc, "event function failed");
            return rc;
        }
        o->g_old[o->event_index] = EOM_LIT(0.0); /* on the surface: no event until it is left */
    }
    return EOM_OK;
}

int eom_ode_advance(eom_ode *o, eom_real t_out, eom_real *x_out)
{
    int rc;
    if (o == NULL || x_out == NULL || !isfinite(t_out) || t_out > o->t_stop)
        return EOM_ERR_BAD_ARGUMENT;
    for (;;) {
        if (o->stopped) {
            eom_vec_copy(o->st.sys.model->nx, o->x, x_out);
            return EOM_OK;
        }
        /* an event at t_out itself is handled before t_out is returned: a terminal one stops
         * there, an action's state is the state at t_out */
        if (o->event_pending && t_out >= o->t) {
            rc = handle_event(o);
            if (rc != EOM_OK)
                return rc;
            continue;
        }
        if (t_out <= o->t) {
            if (t_out < o->t && !(o->dense_valid && t_out >= o->t_old))
                return EOM_ERR_BAD_ARGUMENT;
            if (t_out < o->t) {
                rc = eom_ode_prepare_dense(o);
                if (rc != EOM_OK)
                    return rc;
            }
            return eom_ode_dense(o, t_out, x_out);
        }
        rc = eom_ode_step(o);
        if (rc != EOM_OK)
            return rc;
    }
}
