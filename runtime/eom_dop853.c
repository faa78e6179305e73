/* eom_dop853.c - Dormand-Prince 8(5,3) (Hairer's DOP853) through the adaptive driver: workspace
 * 17 nx (16 stage slopes, stage 13 = f at the new point, reused as the next first stage; one stage
 * argument). Error norm as DOP853: err5^2 / sqrt(err5^2 + 0.01 err3^2) from the 5th- and
 * 3rd-order estimates; Hairer's stabilized (PI) control, exponent 1/8 - 0.2 beta with beta =
 * EOM_ERK_PI_BETA, safety 0.9, h_new / h in [1/3, 6] (no increase right after a rejection). f at
 * the new point is evaluated only for attempts that pass the error test (12 rhs calls per
 * accepted step, 11 per rejected one); the three dense-output stages only when dense output is
 * used. */
#include "eom_erk.h"
#include "eom_erk_kernels.h"
#include "eom_erk_pair.h"
#include "eom_math.h"
#include "eom_vec.h"

enum { DOP853_SLOTS = 16 };

static size_t dop853_work_size(const eom_method *method, const eom_model *model)
{
    (void)method;
    return eom_erk_slots_work_size(model, DOP853_SLOTS);
}

static int dop853_attempt(eom_stepper *s, eom_real t, eom_real h, const eom_real *x, eom_real *xnew,
                           eom_real *err_norm, eom_real *h_factor)
{
    const eom_model *m = s->sys.model;
    const int nx = m->nx;
    eom_real *k = s->work, *xs = s->work + (size_t)DOP853_SLOTS * (size_t)nx;
    eom_real sq[2], deno, err;
    int rc;

    rc = eom_erk_first_slope(s, t, x, k, 12);
    if (rc != EOM_OK)
        return rc;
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
    *h_factor = eom_erk_pi_factor(s, err, eom_erk_log_clamped(eom_mathop(fabs)(h) * sq[0]) - 0.5f * eom_erk_log_clamped(deno),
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

static void dop853_accept(eom_stepper *s, eom_real t, eom_real h, const eom_real *x,
                           const eom_real *xnew)
{
    (void)t;
    (void)x;
    (void)xnew;
    (void)h;
    eom_erk_accepted(s, EOM_ERK_F0_SAVED); /* slot 12 is f at the new point */
}

static int dop853_dense_prepare(eom_stepper *s, eom_real t, eom_real h, const eom_real *x_old,
                                 const eom_real *x_new)
{
    eom_real *xs = s->work + (size_t)DOP853_SLOTS * (size_t)s->sys.model->nx;
    int rc;
    (void)x_new;
    rc = eom_erk_extra_stages(s, t, h, x_old, xs, 13, 3, eom_rk_dop853_extra_a, 16,
                      eom_rk_dop853_extra_c);
    if (rc != EOM_OK)
        return rc;
    return EOM_OK;
}

static void dop853_dense(const eom_stepper *s, eom_real theta, eom_real h, const eom_real *x_old,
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

const eom_method eom_method_dop853 = {
    .name = "dop853",
    .description = "Dormand-Prince 8(5,3) (DOP853), adaptive, dense output (order 8)",
    .order = 8,
    .flags = EOM_METHOD_ADAPTIVE,
    .tableau = &eom_rk_dop853,
    .work_size = dop853_work_size,
    .step = eom_erk_pair_step,
    .attempt = dop853_attempt,
    .accept = dop853_accept,
    .forget = eom_erk_forget,
    .dense = dop853_dense,
    .dense_prepare = dop853_dense_prepare};
