/* eom_erk.c - see eom_erk.h. */
#include "eom_erk.h"
#include "eom_erk_kernels.h"
#include "eom_vec.h"

#include "eom_math.h"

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

size_t eom_erk_adaptive_work_size(const eom_rk_tableau *tab, int nx)
{
    if (tab == NULL || tab->bhat == NULL || tab->stages < 1 || tab->stages > EOM_ERK_MAX_STAGES ||
        nx < 1)
        return 0;
    return (size_t)(tab->stages + 1) * (size_t)nx;
}

/* First same as last: the last stage is evaluated at the new state. */
static int erk_fsal(const eom_rk_tableau *tab)
{
    int j, s = tab->stages;
    if (tab->c[s - 1] != EOM_LIT(1.0))
        return 0;
    for (j = 0; j < s; ++j)
        if (tab->a[(s - 1) * s + j] != tab->b[j])
            return 0;
    return 1;
}

/* The step loops below run once per rhs call, so on small models they cost as much as the model:
 * libm's fmax is an out-of-line call (it must order NaNs), and NaNs are caught by the finiteness
 * test of the new state anyway. */
static eom_real max2(eom_real a, eom_real b)
{
    return a > b ? a : b;
}
static eom_real min2(eom_real a, eom_real b)
{
    return a < b ? a : b;
}

/* out = x + h sum_{j < i} a_j k_j (i >= 1), for tableaus read as data (the shipped pairs use the
 * printed kernels of eom_erk_kernels.c instead). On small models this sum, not the model, is most
 * of a step, and what costs is latency: stage i cannot start before k_{i-1} is known. So the older
 * slopes are summed first, in two independent chains, and the newest slope is added last, alone
 * on the critical path. */
static void stage_argument(int nx, int i, const eom_real *a, eom_real h, const eom_real *x,
                           const eom_real *k, eom_real *out)
{
    const size_t stride = (size_t)nx;
    const eom_real h_last = h * a[i - 1];
    int j, n;
    for (n = 0; n < nx; ++n) {
        const eom_real *p = k + n;
        eom_real s0 = EOM_LIT(0.0), s1 = EOM_LIT(0.0);
        for (j = 0; j + 1 < i - 1; j += 2) {
            s0 += a[j] * p[(size_t)j * stride];
            s1 += a[j + 1] * p[(size_t)(j + 1) * stride];
        }
        if (j < i - 1)
            s0 += a[j] * p[(size_t)j * stride];
        out[n] = (x[n] + h * (s0 + s1)) + h_last * p[(size_t)(i - 1) * stride];
    }
}

/* Hairer's stabilized (PI) step-size control, shared by the explicit pairs: the step ratio is
 * 1 / fac with fac = err^expo / err_acc^beta / 0.9 held in [fac_min, fac_max], and no increase
 * right after a rejection; a rejected step shrinks by at most 1 / fac_max.
 *
 * On small models this is on the critical path of every step (the next stages wait for h), so it
 * is computed in the fewest dependent operations: the ratio itself, 0.9 err^-expo err_acc^beta,
 * from log_err (the callers take it from the pieces of err, beside err's own division and square
 * root) through one expf, without divisions. Single precision is plenty for a step ratio
 * (relative error about 1e-7) and costs half the latency of log and exp. err_acc^beta is kept as
 * beta log(err_acc) (pi_accept). */
static eom_real pi_step_factor(eom_stepper *s, eom_real err, float log_err, eom_real expo,
                             eom_real fac_min, eom_real fac_max)
{
    const eom_real safe = EOM_LIT(0.9);
    s->nw.err_last = err;
    s->nw.log_err_last = (eom_real)log_err;
    if (err <= EOM_LIT(1.0)) {
        const eom_real ratio =
            safe * (eom_real)expf((float)(s->nw.beta_log_err_acc - expo * (eom_real)log_err));
        const eom_real r = max2(EOM_LIT(1.0) / fac_max, min2(EOM_LIT(1.0) / fac_min, ratio));
        return s->nw.rejected ? min2(EOM_LIT(1.0), r) : r;
    }
    s->nw.rejected = 1;
    return max2(EOM_LIT(1.0) / fac_max, safe * (eom_real)expf((float)(-expo * (eom_real)log_err)));
}

/* logf(v) with v first held in [1e-30, 1e30] (a double outside float's range must not be
 * converted): every step ratio from an error outside that range is already at a limit. */
static float log_clamped(eom_real v)
{
    return logf((float)min2(EOM_LIT(1e30), max2(EOM_LIT(1e-30), v)));
}

/* The error exponent of the PI control for an embedded order p: 1 / (p + 1) - 0.75 beta. */
static eom_real pi_exponent(int order_hat)
{
    return EOM_LIT(1.0) / (eom_real)(order_hat + 1) - EOM_LIT(0.75) * EOM_ERK_PI_BETA;
}

/* After an accepted step: err_acc = max(err, 1e-4) (Hairer's floor), kept as beta log(err_acc). */
static void pi_accept(eom_stepper *s)
{
    s->nw.beta_log_err_acc = EOM_ERK_PI_BETA * max2(s->nw.log_err_last, eom_mathop(log)(EOM_LIT(1e-4)));
    s->nw.rejected = 0;
}

/* k_1 = f(t, x) into k: copied from the slope the last accepted step left in slot `saved`
 * (f0_state 2: f at its end point), kept (1), or evaluated (0, and 3: a step was just accepted
 * whose dense-output stages, when computed, provide f at its end point; the Verner pairs). */
static int first_slope(eom_stepper *s, eom_real t, const eom_real *x, eom_real *k, int saved)
{
    const int nx = s->sys.model->nx;
    if (s->f0_state == 2)
        eom_vec_copy(nx, k + (size_t)saved * (size_t)nx, k);
    if (s->f0_state == 0 || s->f0_state == 3) {
        int rc = s->sys.model->rhs(t, x, s->sys.u, s->sys.params, k);
        s->stats.rhs_calls++;
        if (rc != EOM_OK)
            return rc;
    }
    s->f0_state = 1;
    return EOM_OK;
}

int eom_erk_attempt(eom_stepper *s, eom_real t, eom_real h, const eom_real *x, eom_real *xnew,
                    eom_real *err_norm, eom_real *h_factor)
{
    const eom_rk_tableau *tab = s->method->tableau;
    const eom_model *m = s->sys.model;
    const int nx = m->nx, st = tab->stages, fsal = erk_fsal(tab);
    const eom_real expo = pi_exponent(tab->order_hat);
    eom_real *k = s->work, *xs = s->work + (size_t)st * (size_t)nx;
    eom_real e[EOM_ERK_MAX_STAGES], acc, err = EOM_LIT(0.0);
    int i, n, rc;

    if (st > EOM_ERK_MAX_STAGES)
        return EOM_ERR_BAD_ARGUMENT;
    for (i = 0; i < st; ++i)
        e[i] = h * (tab->b[i] - tab->bhat[i]);
    rc = first_slope(s, t, x, k, st - 1);
    if (rc != EOM_OK)
        return rc;
    for (i = 1; i < st; ++i) {
        eom_real *arg = (i == st - 1 && fsal) ? xnew : xs;
        stage_argument(nx, i, tab->a + i * st, h, x, k, arg);
        rc = m->rhs(t + tab->c[i] * h, arg, s->sys.u, s->sys.params, k + (size_t)i * (size_t)nx);
        s->stats.rhs_calls++;
        if (rc != EOM_OK)
            return rc;
    }
    if (!fsal)
        for (n = 0; n < nx; ++n) {
            acc = EOM_LIT(0.0);
            for (i = 0; i < st; ++i)
                acc += tab->b[i] * k[(size_t)i * (size_t)nx + (size_t)n];
            xnew[n] = x[n] + h * acc;
        }
    if (!eom_vec_all_finite(nx, xnew))
        return EOM_ERR_NONFINITE;
    for (n = 0; n < nx; ++n) {
        const eom_real sk = eom_stepper_atol(s, n) + s->rtol * max2(eom_mathop(fabs)(x[n]), eom_mathop(fabs)(xnew[n]));
        acc = EOM_LIT(0.0);
        for (i = 0; i < st; ++i)
            acc += e[i] * k[(size_t)i * (size_t)nx + (size_t)n];
        acc /= sk;
        err += acc * acc;
    }
    err = eom_mathop(sqrt)(err / (eom_real)nx);
    if (!isfinite(err))
        return EOM_ERR_NONFINITE;
    *err_norm = err;
    *h_factor = pi_step_factor(s, err, log_clamped(err), expo, EOM_LIT(0.1), EOM_LIT(5.0));
    return EOM_OK;
}

/* The error norm of the pairs whose kernels return the sum of squares sq of the scaled
 * estimate (dopri5, vern8, vern9): err = |h| sqrt(sq / nx), and the PI step ratio from it. */
static int rms_step_control(eom_stepper *s, eom_real h, int nx, eom_real sq, int order_hat,
                            eom_real fac_min, eom_real fac_max, eom_real *err_norm, eom_real *h_factor)
{
    const eom_real mean_sq = sq / (eom_real)nx, err = eom_mathop(fabs)(h) * eom_mathop(sqrt)(mean_sq);
    if (!isfinite(err))
        return EOM_ERR_NONFINITE;
    *err_norm = err;
    *h_factor = pi_step_factor(s, err, 0.5f * log_clamped(h * h * mean_sq), pi_exponent(order_hat),
                               fac_min, fac_max);
    return EOM_OK;
}

int eom_erk_dopri5_attempt(eom_stepper *s, eom_real t, eom_real h, const eom_real *x, eom_real *xnew,
                           eom_real *err_norm, eom_real *h_factor)
{
    const int nx = s->sys.model->nx;
    eom_real *k = s->work, *xs = s->work + (size_t)7 * (size_t)nx;
    eom_real sq;
    int rc = first_slope(s, t, x, k, 6);
    if (rc != EOM_OK)
        return rc;
    rc = eom_erk_kernel_dopri5_stages(&s->sys, t, h, x, k, xs, xnew, &s->stats.rhs_calls);
    if (rc != EOM_OK)
        return rc;
    if (!eom_vec_all_finite(nx, xnew))
        return EOM_ERR_NONFINITE;
    eom_erk_kernel_dopri5_combine(nx, h, s->atol, s->atol_vec, s->rtol, x, k, xnew, &sq);
    return rms_step_control(s, h, nx, sq, eom_rk_dopri5.order_hat, EOM_LIT(0.1), EOM_LIT(5.0), err_norm, h_factor);
}

/* The bookkeeping of an accepted step of an explicit pair; f0_state says where the next step's
 * first slope comes from (first_slope). The dense-output stages of the new step are not
 * computed yet. */
static void accepted(eom_stepper *s, eom_real h, int f0_state)
{
    pi_accept(s);
    s->h_prev = h;
    s->f0_state = f0_state;
    s->have_prev = 0;
    s->stats.steps++;
}

void eom_erk_accept(eom_stepper *s, eom_real t, eom_real h, const eom_real *x, const eom_real *xnew)
{
    (void)t;
    (void)x;
    (void)xnew;
    accepted(s, h, erk_fsal(s->method->tableau) ? 2 : 0);
}

void eom_erk_dopri5_dense(const eom_stepper *s, eom_real theta, eom_real h, const eom_real *x_old,
                          const eom_real *x_new, eom_real *out)
{
    const int nx = s->sys.model->nx;
    const eom_real *k = s->work, *d = eom_rk_dopri5_dense;
    const eom_real th1 = EOM_LIT(1.0) - theta;
    int n, i;
    for (n = 0; n < nx; ++n) {
        const eom_real ydiff = x_new[n] - x_old[n];
        const eom_real bspl = h * k[n] - ydiff;
        const eom_real r4 = ydiff - h * k[(size_t)6 * (size_t)nx + (size_t)n] - bspl;
        eom_real r5 = EOM_LIT(0.0);
        for (i = 0; i < 7; ++i)
            r5 += d[i] * k[(size_t)i * (size_t)nx + (size_t)n];
        r5 *= h;
        out[n] = x_old[n] + theta * (ydiff + th1 * (bspl + theta * (r4 + th1 * r5)));
    }
}

/* ---- DOP853 ---------------------------------------------------------------------------------- */
enum { DOP853_SLOTS = 16 };

/* slots stage slopes and one stage argument of nx each */
static size_t slots_work_size(const eom_model *model, int slots)
{
    if (model == NULL || model->nx < 1)
        return 0;
    return (size_t)(slots + 1) * (size_t)model->nx;
}

size_t eom_erk_dop853_work_size(const eom_method *method, const eom_model *model)
{
    (void)method;
    return slots_work_size(model, DOP853_SLOTS);
}

int eom_erk_dop853_attempt(eom_stepper *s, eom_real t, eom_real h, const eom_real *x, eom_real *xnew,
                           eom_real *err_norm, eom_real *h_factor)
{
    const eom_model *m = s->sys.model;
    const int nx = m->nx;
    eom_real *k = s->work, *xs = s->work + (size_t)DOP853_SLOTS * (size_t)nx;
    eom_real sq[2], deno, err;
    int rc;

    rc = first_slope(s, t, x, k, 12);
    if (rc != EOM_OK)
        return rc;
    s->have_prev = 0;
    rc = eom_erk_kernel_dop853_stages(&s->sys, t, h, x, k, xs, xnew, &s->stats.rhs_calls);
    if (rc != EOM_OK)
        return rc;
    eom_erk_kernel_dop853_combine(nx, h, s->atol, s->atol_vec, s->rtol, x, k, xnew, sq);
    if (!eom_vec_all_finite(nx, xnew))
        return EOM_ERR_NONFINITE;
    deno = sq[0] + EOM_LIT(0.01) * sq[1];
    if (!(deno > EOM_LIT(0.0)))
        deno = EOM_LIT(1.0);
    deno *= (eom_real)nx;
    err = eom_mathop(fabs)(h) * sq[0] * eom_mathop(sqrt)(EOM_LIT(1.0) / deno);
    if (!isfinite(err))
        return EOM_ERR_NONFINITE;
    *err_norm = err;
    /* Hairer's stabilized (PI) control with his DOP853 exponents; beta = 0.04 is the top of the
     * range he recommends. It cut rejected steps on the double pendulum without costing accuracy
     * (bench/integrators.md). */
    *h_factor = pi_step_factor(s, err, log_clamped(eom_mathop(fabs)(h) * sq[0]) - 0.5f * log_clamped(deno),
                               EOM_LIT(0.125) - EOM_LIT(0.2) * EOM_ERK_PI_BETA, EOM_LIT(1.0) / EOM_LIT(6.0), EOM_LIT(3.0));
    if (err <= EOM_LIT(1.0)) {
        /* Stage 13: f at the new point (next first stage, dense output). */
        rc = m->rhs(t + h, xnew, s->sys.u, s->sys.params, k + (size_t)12 * (size_t)nx);
        s->stats.rhs_calls++;
        if (rc != EOM_OK)
            return rc;
    }
    return EOM_OK;
}

void eom_erk_dop853_accept(eom_stepper *s, eom_real t, eom_real h, const eom_real *x,
                           const eom_real *xnew)
{
    (void)t;
    (void)x;
    (void)xnew;
    accepted(s, h, 2); /* slot 12 is f at the new point */
}

/* Dense-output stages first .. first + count - 1 into their slots: stage first + e is f at
 * t + c[e] h and x_old + h sum_{j < first + e} a[stride e + j] k_j. */
static int extra_stages(eom_stepper *s, eom_real t, eom_real h, const eom_real *x_old, eom_real *xs,
                        int first, int count, const eom_real *a, int stride, const eom_real *c)
{
    const eom_model *m = s->sys.model;
    const int nx = m->nx;
    eom_real *k = s->work;
    int e, j, n, rc;
    for (e = 0; e < count; ++e) {
        const int i = first + e;
        const eom_real *row = a + stride * e;
        for (n = 0; n < nx; ++n) {
            eom_real acc = EOM_LIT(0.0);
            for (j = 0; j < i; ++j)
                acc += row[j] * k[(size_t)j * (size_t)nx + (size_t)n];
            xs[n] = x_old[n] + h * acc;
        }
        rc = m->rhs(t + c[e] * h, xs, s->sys.u, s->sys.params, k + (size_t)i * (size_t)nx);
        s->stats.rhs_calls++;
        if (rc != EOM_OK)
            return rc;
    }
    return EOM_OK;
}

int eom_erk_dop853_dense_prepare(eom_stepper *s, eom_real t, eom_real h, const eom_real *x_old,
                                 const eom_real *x_new)
{
    eom_real *xs = s->work + (size_t)DOP853_SLOTS * (size_t)s->sys.model->nx;
    int rc;
    (void)x_new;
    if (s->have_prev)
        return EOM_OK;
    rc = extra_stages(s, t, h, x_old, xs, 13, 3, eom_rk_dop853_extra_a, 16,
                      eom_rk_dop853_extra_c);
    if (rc != EOM_OK)
        return rc;
    s->have_prev = 1;
    return EOM_OK;
}

void eom_erk_dop853_dense(const eom_stepper *s, eom_real theta, eom_real h, const eom_real *x_old,
                          const eom_real *x_new, eom_real *out)
{
    const int nx = s->sys.model->nx;
    const eom_real *k = s->work, *d = eom_rk_dop853_dense;
    const eom_real th1 = EOM_LIT(1.0) - theta;
    int n, i, r;
    for (n = 0; n < nx; ++n) {
        const eom_real ydiff = x_new[n] - x_old[n];
        const eom_real bspl = h * k[n] - ydiff;
        const eom_real r4 = ydiff - h * k[(size_t)12 * (size_t)nx + (size_t)n] - bspl;
        eom_real rc[4], conpar;
        for (r = 0; r < 4; ++r) {
            eom_real acc = EOM_LIT(0.0);
            for (i = 0; i < DOP853_SLOTS; ++i)
                acc += d[16 * r + i] * k[(size_t)i * (size_t)nx + (size_t)n];
            rc[r] = h * acc;
        }
        conpar = rc[0] + theta * (rc[1] + th1 * (rc[2] + theta * rc[3]));
        out[n] = x_old[n] + theta * (ydiff + th1 * (bspl + theta * (r4 + th1 * conpar)));
    }
}

/* ---- Verner's pairs: vern8 (8(7), 13 stages), vern9 (9(8), 16 stages) -------------------------- */
/* Both run the same way: printed stage kernels, the RMS of the embedded estimate, and a dense
 * output whose first extra stage is f at the new point; that stage is the next step's first slope
 * when dense output was used, and evaluated by the next attempt otherwise. */
typedef struct verner_pair {
    const eom_rk_tableau *tab;
    int (*stages)(const eom_system *sys, eom_real t, eom_real h, const eom_real *x, eom_real *k,
                  eom_real *xs, eom_real *xnew, unsigned long *rhs_calls);
    void (*combine)(int nx, eom_real h, eom_real atol, const eom_real *atol_vec, eom_real rtol,
                    const eom_real *x, const eom_real *k, eom_real *xnew, eom_real *sq);
    const eom_real *extra_a, *extra_c; /* extra stages: rows of `slots` entries, and their nodes */
    const eom_real *dense;             /* order - 1 coefficients per slot (eom_tableau.h) */
    int extras;                      /* extra stages; the first is f at the new point */
} verner_pair;

enum { VERNER_MAX_SLOTS = 26 };
/* the weights of eom_erk_verner_dense live on the stack: both pairs must fit */
typedef char verner_slots_fit[(13 + 8 <= VERNER_MAX_SLOTS && 16 + 10 <= VERNER_MAX_SLOTS) ? 1 : -1];

static const verner_pair vern8_pair = {&eom_rk_vern8,          eom_erk_kernel_vern8_stages,
                                       eom_erk_kernel_vern8_combine, eom_rk_vern8_extra_a,
                                       eom_rk_vern8_extra_c,   eom_rk_vern8_dense, 8};
static const verner_pair vern9_pair = {&eom_rk_vern9,          eom_erk_kernel_vern9_stages,
                                       eom_erk_kernel_vern9_combine, eom_rk_vern9_extra_a,
                                       eom_rk_vern9_extra_c,   eom_rk_vern9_dense, 10};

static const verner_pair *verner_of(const eom_method *method)
{
    return method->tableau == &eom_rk_vern8 ? &vern8_pair : &vern9_pair;
}

static int verner_slots(const verner_pair *vp)
{
    return vp->tab->stages + vp->extras;
}

size_t eom_erk_verner_work_size(const eom_method *method, const eom_model *model)
{
    if (method == NULL || (method->tableau != &eom_rk_vern8 && method->tableau != &eom_rk_vern9))
        return 0;
    return slots_work_size(model, verner_slots(verner_of(method)));
}

int eom_erk_verner_attempt(eom_stepper *s, eom_real t, eom_real h, const eom_real *x, eom_real *xnew,
                           eom_real *err_norm, eom_real *h_factor)
{
    const verner_pair *vp = verner_of(s->method);
    const int nx = s->sys.model->nx, st = vp->tab->stages;
    eom_real *k = s->work, *xs = s->work + (size_t)verner_slots(vp) * (size_t)nx;
    eom_real sq;
    /* slot `st` holds the first dense-output stage, f at the last step's end point */
    int rc = first_slope(s, t, x, k, st);
    if (rc != EOM_OK)
        return rc;
    s->have_prev = 0;
    rc = vp->stages(&s->sys, t, h, x, k, xs, xnew, &s->stats.rhs_calls);
    if (rc != EOM_OK)
        return rc;
    vp->combine(nx, h, s->atol, s->atol_vec, s->rtol, x, k, xnew, &sq);
    if (!eom_vec_all_finite(nx, xnew))
        return EOM_ERR_NONFINITE;
    return rms_step_control(s, h, nx, sq, vp->tab->order_hat, EOM_LIT(1.0) / EOM_LIT(6.0), EOM_LIT(3.0), err_norm, h_factor);
}

void eom_erk_verner_accept(eom_stepper *s, eom_real t, eom_real h, const eom_real *x, const eom_real *xnew)
{
    (void)t;
    (void)x;
    (void)xnew;
    accepted(s, h, 3); /* f at the new point: from the dense-output stages, or the next attempt */
}

int eom_erk_verner_dense_prepare(eom_stepper *s, eom_real t, eom_real h, const eom_real *x_old,
                                 const eom_real *x_new)
{
    const verner_pair *vp = verner_of(s->method);
    const eom_model *m = s->sys.model;
    const int nx = m->nx, st = vp->tab->stages, slots = verner_slots(vp);
    eom_real *xs = s->work + (size_t)slots * (size_t)nx;
    int rc;
    if (s->have_prev)
        return EOM_OK;
    /* the first extra stage's row is b: f at the accepted state itself */
    rc = m->rhs(t + h, x_new, s->sys.u, s->sys.params, s->work + (size_t)st * (size_t)nx);
    s->stats.rhs_calls++;
    if (rc == EOM_OK)
        rc = extra_stages(s, t, h, x_old, xs, st + 1, vp->extras - 1, vp->extra_a + slots, slots,
                          vp->extra_c + 1);
    if (rc != EOM_OK)
        return rc;
    s->have_prev = 1;
    /* Slot `st` is the next step's first slope only while the step just accepted still ends where
     * it did: an event that cut it (the driver then sets f0_state 0) or a later attempt (1)
     * leave the slot's point behind. */
    if (s->f0_state == 3)
        s->f0_state = 2;
    return EOM_OK;
}

void eom_erk_verner_dense(const eom_stepper *s, eom_real theta, eom_real h, const eom_real *x_old,
                          const eom_real *x_new, eom_real *out)
{
    const verner_pair *vp = verner_of(s->method);
    const int nx = s->sys.model->nx, st = vp->tab->stages, slots = verner_slots(vp);
    const int terms = vp->tab->order - 1;
    const eom_real *k = s->work, *d = vp->dense;
    const eom_real u = EOM_LIT(2.0) * theta - EOM_LIT(1.0);
    eom_real w[VERNER_MAX_SLOTS];
    int n, i, j;
    (void)x_new;
    for (i = 0; i < slots; ++i) {
        eom_real acc = d[terms * i + terms - 1];
        for (j = terms - 2; j >= 0; --j)
            acc = acc * u + d[terms * i + j];
        w[i] = h * theta * ((i < st ? vp->tab->b[i] : EOM_LIT(0.0)) + (theta - EOM_LIT(1.0)) * acc);
    }
    for (n = 0; n < nx; ++n) {
        eom_real acc = EOM_LIT(0.0);
        for (i = 0; i < slots; ++i)
            acc += w[i] * k[(size_t)i * (size_t)nx + (size_t)n];
        out[n] = x_old[n] + acc;
    }
}
