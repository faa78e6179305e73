/* eom_verner.c - Verner's most efficient pairs through the adaptive driver, one implementation for
 * both (the method's tableau, eom_rk_vern8 or eom_rk_vern9, selects the pair). Error norm: the RMS
 * of the embedded estimate; PI control with exponent 1 / (order_hat + 1) - 0.75 beta, safety 0.9,
 * h_new / h in [1/3, 6].
 * - vern8, 8(7): workspace 22 nx (13 stage slopes, 8 dense-output stages, one stage argument);
 *   13 rhs calls per accepted step (f at the new point is the next step's first stage), 12 per
 *   rejected one; 8th-order dense output from 8 extra stages.
 * - vern9, 9(8): workspace 27 nx (16 + 10 + 1); 16 calls per accepted step, 15 per rejected one;
 *   9th-order dense output from 10 extra stages.
 * The extra stages are evaluated only when dense output is used. The first of them is f at the
 * new point, which the next step then reuses (7 and 9 extra calls in effect). */
#include "eom_erk.h"
#include "eom_erk_kernels.h"
#include "eom_erk_pair.h"
#include "eom_math.h"
#include "eom_vec.h"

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
/* the weights of verner_dense live on the stack: both pairs must fit */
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

static size_t verner_work_size(const eom_method *method, const eom_model *model)
{
    if (method == NULL || (method->tableau != &eom_rk_vern8 && method->tableau != &eom_rk_vern9))
        return 0;
    return eom_erk_slots_work_size(model, verner_slots(verner_of(method)));
}

static int verner_attempt(eom_stepper *s, eom_real t, eom_real h, const eom_real *x, eom_real *xnew,
                           eom_real *err_norm, eom_real *h_factor)
{
    const verner_pair *vp = verner_of(s->method);
    const int nx = s->sys.model->nx, st = vp->tab->stages;
    eom_real *k = s->work, *xs = s->work + (size_t)verner_slots(vp) * (size_t)nx;
    eom_real sq;
    /* slot `st` holds the first dense-output stage, f at the last step's end point */
    int rc = eom_erk_first_slope(s, t, x, k, st);
    if (rc != EOM_OK)
        return rc;
    rc = vp->stages(&s->sys, t, h, x, k, xs, xnew, &s->stats.rhs_calls);
    if (rc != EOM_OK)
        return rc;
    vp->combine(nx, h, s->atol, s->atol_vec, s->rtol, x, k, xnew, &sq);
    if (!eom_vec_all_finite(nx, xnew))
        return EOM_ERR_NONFINITE;
    return eom_erk_rms_control(s, h, nx, sq, vp->tab->order_hat, EOM_LIT(1.0) / EOM_LIT(6.0), EOM_LIT(3.0), err_norm, h_factor);
}

static void verner_accept(eom_stepper *s, eom_real t, eom_real h, const eom_real *x, const eom_real *xnew)
{
    (void)t;
    (void)x;
    (void)xnew;
    (void)h;
    eom_erk_accepted(s, EOM_ERK_F0_AT_END); /* f at the new point: from the dense-output stages, or the next attempt */
}

static int verner_dense_prepare(eom_stepper *s, eom_real t, eom_real h, const eom_real *x_old,
                                 const eom_real *x_new)
{
    const verner_pair *vp = verner_of(s->method);
    const eom_model *m = s->sys.model;
    const int nx = m->nx, st = vp->tab->stages, slots = verner_slots(vp);
    eom_real *xs = s->work + (size_t)slots * (size_t)nx;
    int rc;
    /* the first extra stage's row is b: f at the accepted state itself */
    rc = m->rhs(t + h, x_new, s->sys.u, s->sys.params, s->work + (size_t)st * (size_t)nx);
    s->stats.rhs_calls++;
    if (rc == EOM_OK)
        rc = eom_erk_extra_stages(s, t, h, x_old, xs, st + 1, vp->extras - 1, vp->extra_a + slots, slots,
                          vp->extra_c + 1);
    if (rc != EOM_OK)
        return rc;
    /* Slot `st` is the next step's first slope only while the step just accepted still ends where
     * it did: an event that cut it (the driver then forgets it, EOM_FORGET_STEP) or a later
     * attempt (EOM_ERK_F0_KEPT) leave the slot's point behind. */
    if (eom_erk_state(s)->f0 == EOM_ERK_F0_AT_END)
        eom_erk_state(s)->f0 = EOM_ERK_F0_SAVED;
    return EOM_OK;
}

static void verner_dense(const eom_stepper *s, eom_real theta, eom_real h, const eom_real *x_old,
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

const eom_method eom_method_vern8 = {
    .name = "vern8",
    .description = "Verner 8(7), adaptive, dense output (order 8)",
    .order = 8,
    .flags = EOM_METHOD_ADAPTIVE,
    .tableau = &eom_rk_vern8,
    .work_size = verner_work_size,
    .step = eom_erk_pair_step,
    .attempt = verner_attempt,
    .accept = verner_accept,
    .forget = eom_erk_forget,
    .dense = verner_dense,
    .dense_prepare = verner_dense_prepare};
const eom_method eom_method_vern9 = {
    .name = "vern9",
    .description = "Verner 9(8), adaptive, dense output (order 9)",
    .order = 9,
    .flags = EOM_METHOD_ADAPTIVE,
    .tableau = &eom_rk_vern9,
    .work_size = verner_work_size,
    .step = eom_erk_pair_step,
    .attempt = verner_attempt,
    .accept = verner_accept,
    .forget = eom_erk_forget,
    .dense = verner_dense,
    .dense_prepare = verner_dense_prepare};
