/* eom_dopri5.c - Dormand-Prince 5(4) (Hairer's DOPRI5) through the adaptive driver: its
 * printed kernels (eom_erk_kernels.c), first same as last, PI control (eom_erk_pair.h), and
 * DOPRI5's fourth-order continuous extension. Workspace 8 nx: 7 stage slopes (the seventh is f at
 * the new point, the next step's first slope) and one stage argument. */
#include "eom_erk.h"
#include "eom_erk_kernels.h"
#include "eom_erk_pair.h"
#include "eom_math.h"
#include "eom_vec.h"

static size_t dopri5_work_size(const eom_method *method, const eom_model *model)
{
    return eom_erk_adaptive_work_size(method->tableau, model->nx);
}

static int dopri5_attempt(eom_stepper *s, eom_real t, eom_real h, const eom_real *x, eom_real *xnew,
                           eom_real *err_norm, eom_real *h_factor)
{
    const int nx = s->sys.model->nx;
    eom_real *k = s->work, *xs = s->work + (size_t)7 * (size_t)nx;
    eom_real sq;
    int rc = eom_erk_first_slope(s, t, x, k, 6);
    if (rc != EOM_OK)
        return rc;
    rc = eom_erk_kernel_dopri5_stages(&s->sys, t, h, x, k, xs, xnew, &s->stats.rhs_calls);
    if (rc != EOM_OK)
        return rc;
    if (!eom_vec_all_finite(nx, xnew))
        return EOM_ERR_NONFINITE;
    eom_erk_kernel_dopri5_combine(nx, h, s->atol, s->atol_vec, s->rtol, x, k, xnew, &sq);
    return eom_erk_rms_control(s, h, nx, sq, eom_rk_dopri5.order_hat, EOM_LIT(0.1), EOM_LIT(5.0), err_norm, h_factor);
}

static void dopri5_dense(const eom_stepper *s, eom_real theta, eom_real h, const eom_real *x_old,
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

const eom_method eom_method_dopri5 = {
    .name = "dopri5",
    .description = "Dormand-Prince 5(4), adaptive, PI control, dense output (order 5)",
    .order = 5,
    .flags = EOM_METHOD_ADAPTIVE,
    .tableau = &eom_rk_dopri5,
    .work_size = dopri5_work_size,
    .step = eom_erk_pair_step,
    .attempt = dopri5_attempt,
    .accept = eom_erk_accept,
    .forget = eom_erk_forget,
    .dense = dopri5_dense};
