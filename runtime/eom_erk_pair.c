/* eom_erk_pair.c - see eom_erk_pair.h; the table-driven adaptive engine is eom_erk.h's. */
#include "eom_erk.h"
#include "eom_erk_pair.h"
#include "eom_math.h"
#include "eom_vec.h"

/* The state lives in the stepper's opaque block (eom_stepper.h), which must hold it. */
typedef char eom_erk_state_fits[sizeof(eom_erk_pair_state) <= sizeof(eom_method_state) ? 1 : -1];

eom_erk_pair_state *eom_erk_state(eom_stepper *s)
{
    return (eom_erk_pair_state *)(void *)&s->state;
}

void eom_erk_forget(eom_stepper *s, eom_forget what)
{
    eom_erk_pair_state *st = eom_erk_state(s);
    switch (what) {
    case EOM_FORGET_ALL: /* err_acc = 1e-4, Hairer's floor, as the first step's memory */
        st->f0 = EOM_ERK_F0_NONE;
        st->rejected = 0;
        st->err_last = EOM_LIT(0.0);
        st->log_err_last = EOM_LIT(0.0);
        st->beta_log_err_acc = EOM_ERK_PI_BETA * eom_mathop(log)(EOM_LIT(1e-4));
        break;
    case EOM_FORGET_ATTEMPT: /* a failed attempt may have overwritten the saved slot */
        if (st->f0 == EOM_ERK_F0_SAVED)
            st->f0 = EOM_ERK_F0_NONE;
        break;
    case EOM_FORGET_STEP: /* the saved end-point slope belongs to the uncut step */
        st->f0 = EOM_ERK_F0_NONE;
        break;
    }
}

int eom_erk_pair_step(eom_stepper *s, eom_real t, eom_real h, eom_real *x, eom_real *err)
{
    int rc = eom_erk_step(s->method->tableau, &s->sys, t, h, x, err, s->work, &s->stats);
    eom_erk_state(s)->f0 = EOM_ERK_F0_NONE;
    return rc;
}

size_t eom_erk_adaptive_work_size(const eom_rk_tableau *tab, int nx)
{
    if (tab == NULL || tab->bhat == NULL || tab->stages < 1 || tab->stages > EOM_ERK_MAX_STAGES ||
        nx < 1)
        return 0;
    return (size_t)(tab->stages + 1) * (size_t)nx;
}

int eom_erk_fsal(const eom_rk_tableau *tab)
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
eom_real eom_erk_pi_factor(eom_stepper *s, eom_real err, float log_err, eom_real expo,
                             eom_real fac_min, eom_real fac_max)
{
    const eom_real safe = EOM_LIT(0.9);
    eom_erk_state(s)->err_last = err;
    eom_erk_state(s)->log_err_last = (eom_real)log_err;
    if (err <= EOM_LIT(1.0)) {
        const eom_real ratio =
            safe * (eom_real)expf((float)(eom_erk_state(s)->beta_log_err_acc - expo * (eom_real)log_err));
        const eom_real r = max2(EOM_LIT(1.0) / fac_max, min2(EOM_LIT(1.0) / fac_min, ratio));
        return eom_erk_state(s)->rejected ? min2(EOM_LIT(1.0), r) : r;
    }
    eom_erk_state(s)->rejected = 1;
    return max2(EOM_LIT(1.0) / fac_max, safe * (eom_real)expf((float)(-expo * (eom_real)log_err)));
}

/* logf(v) with v first held in [1e-30, 1e30] (a double outside float's range must not be
 * converted): every step ratio from an error outside that range is already at a limit. */
float eom_erk_log_clamped(eom_real v)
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
    eom_erk_state(s)->beta_log_err_acc = EOM_ERK_PI_BETA * max2(eom_erk_state(s)->log_err_last, eom_mathop(log)(EOM_LIT(1e-4)));
    eom_erk_state(s)->rejected = 0;
}

/* k_1 = f(t, x) into k: copied from slot `saved`, kept, or evaluated (eom_erk_f0). */
int eom_erk_first_slope(eom_stepper *s, eom_real t, const eom_real *x, eom_real *k, int saved)
{
    const int nx = s->sys.model->nx;
    eom_erk_pair_state *st = eom_erk_state(s);
    if (st->f0 == EOM_ERK_F0_SAVED)
        eom_vec_copy(nx, k + (size_t)saved * (size_t)nx, k);
    if (st->f0 == EOM_ERK_F0_NONE || st->f0 == EOM_ERK_F0_AT_END) {
        int rc = s->sys.model->rhs(t, x, s->sys.u, s->sys.params, k);
        s->stats.rhs_calls++;
        if (rc != EOM_OK)
            return rc;
    }
    st->f0 = EOM_ERK_F0_KEPT;
    return EOM_OK;
}

int eom_erk_attempt(eom_stepper *s, eom_real t, eom_real h, const eom_real *x, eom_real *xnew,
                    eom_real *err_norm, eom_real *h_factor)
{
    const eom_rk_tableau *tab = s->method->tableau;
    const eom_model *m = s->sys.model;
    const int nx = m->nx, st = tab->stages, fsal = eom_erk_fsal(tab);
    const eom_real expo = pi_exponent(tab->order_hat);
    eom_real *k = s->work, *xs = s->work + (size_t)st * (size_t)nx;
    eom_real e[EOM_ERK_MAX_STAGES], acc, err = EOM_LIT(0.0);
    int i, n, rc;

    if (st > EOM_ERK_MAX_STAGES)
        return EOM_ERR_BAD_ARGUMENT;
    for (i = 0; i < st; ++i)
        e[i] = h * (tab->b[i] - tab->bhat[i]);
    rc = eom_erk_first_slope(s, t, x, k, st - 1);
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
    *h_factor = eom_erk_pi_factor(s, err, eom_erk_log_clamped(err), expo, EOM_LIT(0.1), EOM_LIT(5.0));
    return EOM_OK;
}

/* The error norm of the pairs whose kernels return the sum of squares sq of the scaled
 * estimate (dopri5, vern8, vern9): err = |h| sqrt(sq / nx), and the PI step ratio from it. */
int eom_erk_rms_control(eom_stepper *s, eom_real h, int nx, eom_real sq, int order_hat,
                            eom_real fac_min, eom_real fac_max, eom_real *err_norm, eom_real *h_factor)
{
    const eom_real mean_sq = sq / (eom_real)nx, err = eom_mathop(fabs)(h) * eom_mathop(sqrt)(mean_sq);
    if (!isfinite(err))
        return EOM_ERR_NONFINITE;
    *err_norm = err;
    *h_factor = eom_erk_pi_factor(s, err, 0.5f * eom_erk_log_clamped(h * h * mean_sq), pi_exponent(order_hat),
                               fac_min, fac_max);
    return EOM_OK;
}

void eom_erk_accepted(eom_stepper *s, eom_erk_f0 f0)
{
    pi_accept(s);
    eom_erk_state(s)->f0 = f0;
    s->stats.steps++;
}

void eom_erk_accept(eom_stepper *s, eom_real t, eom_real h, const eom_real *x, const eom_real *xnew)
{
    (void)t;
    (void)x;
    (void)xnew;
    (void)h;
    eom_erk_accepted(s, eom_erk_fsal(s->method->tableau) ? EOM_ERK_F0_SAVED : EOM_ERK_F0_NONE);
}

size_t eom_erk_slots_work_size(const eom_model *model, int slots)
{
    if (model == NULL || model->nx < 1)
        return 0;
    return (size_t)(slots + 1) * (size_t)model->nx;
}

/* Stage first + e is f at t + c[e] h and x_old + h sum_{j < first + e} a[stride e + j] k_j. */
int eom_erk_extra_stages(eom_stepper *s, eom_real t, eom_real h, const eom_real *x_old, eom_real *xs,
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
