/* eom_implicit.c - see eom_implicit.h. */
#include "eom_implicit.h"
#include "eom_linalg.h"
#include "eom_vec.h"

#include <float.h>
#include "eom_math.h"

#define UROUND EOM_REAL_EPSILON
#define SZ(a) ((size_t)(a))

/* Scaled RMS norm: sqrt(1/n sum (v_i / sc_i)^2). */
static eom_real rms(int n, const eom_real *v, const eom_real *sc)
{
    eom_real acc = EOM_LIT(0.0);
    int i;
    for (i = 0; i < n; ++i) {
        eom_real r = v[i] / sc[i];
        acc += r * r;
    }
    return eom_mathop(sqrt)(acc / (eom_real)n);
}

static int eval_rhs(eom_stepper *s, eom_real t, const eom_real *x, eom_real *f)
{
    s->stats.rhs_calls++;
    return s->sys.model->rhs(t, x, s->sys.u, s->sys.params, f);
}

/* Jacobian at the step start (t, x) for a step of size h; f0 = f(t, x). */
static int fresh_jacobian(eom_stepper *s, eom_real t, eom_real h, const eom_real *x, const eom_real *f0,
                          eom_real *J, eom_real *tmp)
{
    int rc = eom_stepper_jacobian(s, t, x, f0, J, tmp);
    if (rc != EOM_OK)
        return rc;
    s->nw.jac_valid = 1;
    s->nw.jac_current = 1;
    s->nw.jac_stale = 0;
    s->nw.jac_age = 0;
    s->nw.h_jac = h;
    s->nw.lu_valid = 0;
    return EOM_OK;
}

/* ================================ DIRK ======================================================= */

/* Workspace: k (s n), g, z, arg, dz, fst, fprev, err, sc (8 n), J, LU (2 n^2), piv (n). */
size_t eom_dirk_work_size(const eom_method *method, const eom_model *model)
{
    const eom_rk_tableau *tab = method->tableau;
    size_t n = SZ(model->nx);
    if (tab == NULL || !eom_rk_tableau_is_diagonal(tab))
        return 0;
    return (SZ(tab->stages) + 9u) * n + 2u * n * n;
}

typedef struct dirk_ws {
    eom_real *k, *g, *z, *arg, *dz, *fst, *fprev, *err, *sc, *J, *lu, *piv;
} dirk_ws;

static dirk_ws dirk_layout(const eom_stepper *s)
{
    const size_t n = SZ(s->sys.model->nx), st = SZ(s->method->tableau->stages);
    eom_real *w = s->work;
    dirk_ws d;
    d.k = w, w += st * n;
    d.g = w, w += n;
    d.z = w, w += n;
    d.arg = w, w += n;
    d.dz = w, w += n;
    d.fst = w, w += n;
    d.fprev = w, w += n;
    d.err = w, w += n;
    d.sc = w, w += n;
    d.J = w, w += n * n;
    d.lu = w, w += n * n;
    d.piv = w;
    return d;
}

/* The common nonzero diagonal entry, or 0 for an explicit tableau; -1 when they differ. */
static eom_real dirk_gamma(const eom_rk_tableau *tab)
{
    eom_real gam = EOM_LIT(0.0);
    int i, s = tab->stages;
    for (i = 0; i < s; ++i) {
        eom_real d = tab->a[i * s + i];
        if (d != EOM_LIT(0.0)) {
            if (gam != EOM_LIT(0.0) && d != gam)
                return -EOM_LIT(1.0);
            gam = d;
        }
    }
    return gam;
}

/* The Jacobian is re-evaluated before an attempt when there is none, when Newton converged
 * slowly, failed or an error test failed with it (jac_stale), when it has served
 * DIRK_JAC_MAX_AGE accepted steps (CVODE's rule: its MSBJ is 51 steps), or when the attempt's
 * step size differs from the one it was evaluated for by more than a factor DIRK_JAC_H_RATIO
 * (CVODE's gamma-ratio rule, there for the Newton matrix). An old Jacobian that still makes
 * Newton converge can be far from the one at the current state: on Van der Pol's slow branch a
 * Jacobian from the previous relaxation lets every stage pass after one iteration while the step
 * grows a thousandfold and crosses the next relaxation (docs/runtime.md). */
#define DIRK_JAC_MAX_AGE 20
#define DIRK_JAC_H_RATIO EOM_LIT(4.0)
static int dirk_jacobian_due(const eom_newton_state *nw, eom_real h)
{
    eom_real r;
    if (!nw->jac_valid || nw->jac_stale || nw->jac_age >= DIRK_JAC_MAX_AGE)
        return 1;
    r = eom_mathop(fabs)(h / nw->h_jac);
    return r > DIRK_JAC_H_RATIO || r < EOM_LIT(1.0) / DIRK_JAC_H_RATIO;
}

/* All stages and the new state (in d.arg on return: xnew). Returns EOM_OK, EOM_ERR_NEWTON (with
 * the newton state updated) or the model's code. */
static int dirk_stages(eom_stepper *s, eom_real t, eom_real h, const eom_real *x, eom_real *xnew,
                       int maxit, eom_real kappa)
{
    const eom_rk_tableau *tab = s->method->tableau;
    const eom_model *m = s->sys.model;
    const int n = m->nx, st = tab->stages;
    const eom_real gam = dirk_gamma(tab);
    dirk_ws d = dirk_layout(s);
    int i, j, l, rc;
    eom_real theta_max = EOM_LIT(0.0);

    if (gam < EOM_LIT(0.0))
        return EOM_ERR_BAD_ARGUMENT;
    if (s->f0_state == 0) {
        rc = eval_rhs(s, t, x, d.fst);
        if (rc != EOM_OK)
            return rc;
        s->f0_state = 1;
    }
    for (l = 0; l < n; ++l)
        d.sc[l] = eom_stepper_atol(s, l) + s->rtol * eom_mathop(fabs)(x[l]);
    if (gam > EOM_LIT(0.0)) {
        if (dirk_jacobian_due(&s->nw, h)) {
            rc = fresh_jacobian(s, t, h, x, d.fst, d.J, d.arg); /* arg, dz: 2 n */
            if (rc != EOM_OK)
                return rc;
        }
        if (!s->nw.lu_valid || s->nw.h_lu != h) {
            for (l = 0; l < n * n; ++l)
                d.lu[l] = -h * gam * d.J[l];
            for (l = 0; l < n; ++l)
                d.lu[l * n + l] += EOM_LIT(1.0);
            s->stats.lu_count++;
            s->nw.lu_valid = 0;
            rc = eom_lu_factor(n, d.lu, d.piv);
            if (rc != EOM_OK) {
                s->stats.newton_failures++;
                return EOM_ERR_NEWTON;
            }
            s->nw.lu_valid = 1;
            s->nw.h_lu = h;
            /* A new matrix: no contraction rate is known for it, so the first iteration of the
             * next stage converges only on a small increment (CVODE resets its rate likewise). */
            s->nw.faccon = EOM_LIT(1.0);
        }
    }
    s->nw.newt = 0;
    for (i = 0; i < st; ++i) {
        const eom_real aii = tab->a[i * st + i], ti = t + tab->c[i] * h;
        eom_real *ki = d.k + SZ(i) * SZ(n);
        for (l = 0; l < n; ++l) {
            eom_real acc = EOM_LIT(0.0);
            for (j = 0; j < i; ++j)
                acc += tab->a[i * st + j] * d.k[SZ(j) * SZ(n) + SZ(l)];
            d.g[l] = h * acc;
        }
        if (aii == EOM_LIT(0.0)) {
            if (i == 0) {
                eom_vec_copy(n, d.fst, ki); /* f(t, x), known */
                continue;
            }
            for (l = 0; l < n; ++l)
                d.arg[l] = x[l] + d.g[l];
            rc = eval_rhs(s, ti, d.arg, ki);
            if (rc != EOM_OK)
                return rc;
            continue;
        } else {
            eom_real norm_old = EOM_LIT(0.0), eta = eom_mathop(pow)(eom_mathop(fmax)(s->nw.faccon, UROUND), EOM_LIT(0.8));
            int it, converged = 0;
            /* Start from the explicit part plus h a_ii times the latest slope. */
            const eom_real *kprev = i > 0 ? d.k + SZ(i - 1) * SZ(n) : d.fst;
            for (l = 0; l < n; ++l)
                d.z[l] = d.g[l] + h * aii * kprev[l];
            for (it = 0; it < maxit; ++it) {
                eom_real norm, theta;
                for (l = 0; l < n; ++l)
                    d.arg[l] = x[l] + d.z[l];
                rc = eval_rhs(s, ti, d.arg, ki);
                if (rc != EOM_OK)
                    return rc;
                for (l = 0; l < n; ++l)
                    d.dz[l] = d.g[l] + h * aii * ki[l] - d.z[l];
                eom_lu_solve(n, d.lu, d.piv, d.dz);
                s->stats.newton_iters++;
                s->nw.newt++;
                for (l = 0; l < n; ++l)
                    d.z[l] += d.dz[l];
                norm = rms(n, d.dz, d.sc);
                if (!isfinite(norm)) {
                    if (!eom_vec_all_finite(n, ki))
                        return EOM_ERR_NONFINITE; /* the rhs itself is not finite */
                    break;
                }
                if (it > 0) {
                    theta = norm_old > EOM_LIT(0.0) ? norm / norm_old : EOM_LIT(0.0);
                    if (theta > theta_max)
                        theta_max = theta;
                    if (theta >= EOM_LIT(0.99))
                        break; /* diverging */
                    eta = theta / (EOM_LIT(1.0) - theta);
                    /* Predicted not to converge within the remaining iterations. */
                    if (norm * eom_mathop(pow)(theta, (eom_real)(maxit - 1 - it)) / (EOM_LIT(1.0) - theta) > kappa &&
                        it + 1 < maxit && theta > EOM_LIT(0.5))
                        break;
                }
                if (eta * norm <= kappa || norm <= EOM_LIT(4.0) * UROUND) {
                    converged = 1;
                    break;
                }
                norm_old = norm;
            }
            s->nw.faccon = eta;
            if (!converged) {
                s->stats.newton_failures++;
                s->nw.theta = theta_max;
                if (!s->nw.jac_current)
                    s->nw.jac_stale = 1;
                return EOM_ERR_NEWTON;
            }
            for (l = 0; l < n; ++l)
                ki[l] = (d.z[l] - d.g[l]) / (h * aii);
        }
    }
    s->nw.theta = theta_max;
    for (l = 0; l < n; ++l) {
        eom_real acc = EOM_LIT(0.0);
        for (i = 0; i < st; ++i)
            acc += tab->b[i] * d.k[SZ(i) * SZ(n) + SZ(l)];
        xnew[l] = x[l] + h * acc;
    }
    if (!eom_vec_all_finite(n, xnew))
        return EOM_ERR_NONFINITE;
    return EOM_OK;
}

static void dirk_after_accept(eom_stepper *s, eom_real theta_limit)
{
    const eom_rk_tableau *tab = s->method->tableau;
    const int n = s->sys.model->nx;
    dirk_ws d = dirk_layout(s);
    /* Stiffly accurate: the last stage slope is f at the new point; keep the old one for the
     * Hermite dense output. */
    eom_vec_copy(n, d.fst, d.fprev);
    eom_vec_copy(n, d.k + SZ(tab->stages - 1) * SZ(n), d.fst);
    s->f0_state = 1;
    s->nw.jac_current = 0;
    s->nw.jac_age++;
    if (s->nw.theta > theta_limit)
        s->nw.jac_stale = 1;
    s->stats.steps++;
}

int eom_dirk_step(eom_stepper *s, eom_real t, eom_real h, eom_real *x, eom_real *err)
{
    const int n = s->sys.model->nx;
    dirk_ws d = dirk_layout(s);
    int rc, attempt;
    (void)err;
    for (attempt = 0; attempt < 2; ++attempt) {
        rc = dirk_stages(s, t, h, x, d.err, 10, EOM_LIT(0.01));
        if (rc != EOM_ERR_NEWTON || s->nw.jac_current)
            break;
        s->nw.jac_stale = 1; /* retry once with a Jacobian at this step's start */
    }
    if (rc != EOM_OK)
        return rc;
    dirk_after_accept(s, EOM_LIT(0.3));
    eom_vec_copy(n, d.err, x);
    return EOM_OK;
}

/* The step grows by at most this factor per accepted step (RADAU5 allows 8): a bounded growth
 * keeps a step from outrunning the Jacobian and the error estimate across a fast transition;
 * on the stiff test set it costs no work (tests/runtime/test_stiff_set.c). */
#define DIRK_MAX_GROWTH EOM_LIT(4.0)

int eom_dirk_attempt(eom_stepper *s, eom_real t, eom_real h, const eom_real *x, eom_real *xnew,
                     eom_real *err_norm, eom_real *h_factor)
{
    const eom_rk_tableau *tab = s->method->tableau;
    const int n = s->sys.model->nx, st = tab->stages;
    const eom_real safe = EOM_LIT(0.9), expo = EOM_LIT(1.0) / (eom_real)(tab->order_hat + 1);
    dirk_ws d = dirk_layout(s);
    eom_real err, fac, quot;
    int i, l, rc;

    rc = dirk_stages(s, t, h, x, xnew, 7, EOM_LIT(0.03));
    if (rc == EOM_ERR_NEWTON) {
        *h_factor = EOM_LIT(0.5);
        s->nw.rejected = 1;
        return rc;
    }
    if (rc != EOM_OK)
        return rc;
    /* Embedded estimate, filtered by (I - h gamma J)^-1 so that it stays bounded for stiff
     * components. */
    for (l = 0; l < n; ++l) {
        eom_real acc = EOM_LIT(0.0);
        for (i = 0; i < st; ++i)
            acc += (tab->b[i] - tab->bhat[i]) * d.k[SZ(i) * SZ(n) + SZ(l)];
        d.err[l] = h * acc;
    }
    eom_lu_solve(n, d.lu, d.piv, d.err);
    for (l = 0; l < n; ++l)
        d.sc[l] = eom_stepper_atol(s, l) + s->rtol * eom_mathop(fmax)(eom_mathop(fabs)(x[l]), eom_mathop(fabs)(xnew[l]));
    err = eom_mathop(fmax)(rms(n, d.err, d.sc), EOM_LIT(1e-10));
    *err_norm = err;
    s->nw.err_last = err;
    fac = eom_mathop(fmin)(safe, safe * (eom_real)(2 * 7 + 1) / (eom_real)(s->nw.newt + 2 * 7));
    quot = eom_mathop(fmax)(EOM_LIT(1.0) / DIRK_MAX_GROWTH, eom_mathop(fmin)(EOM_LIT(5.0), eom_mathop(pow)(err, expo) / fac));
    if (err <= EOM_LIT(1.0)) {
        if (s->nw.h_acc > EOM_LIT(0.0)) { /* Gustafsson's predictive controller */
            eom_real facgus = (s->nw.h_acc / h) * eom_mathop(pow)(err * err / s->nw.err_acc, expo) / safe;
            quot = eom_mathop(fmax)(quot, eom_mathop(fmax)(EOM_LIT(1.0) / DIRK_MAX_GROWTH, eom_mathop(fmin)(EOM_LIT(5.0), facgus)));
        }
        *h_factor = EOM_LIT(1.0) / quot;
        if (s->nw.rejected && *h_factor > EOM_LIT(1.0))
            *h_factor = EOM_LIT(1.0);
        if (*h_factor >= EOM_LIT(1.0) && *h_factor <= EOM_LIT(1.2))
            *h_factor = EOM_LIT(1.0); /* keep h and the LU factors */
    } else {
        *h_factor = s->nw.h_acc > EOM_LIT(0.0) ? EOM_LIT(1.0) / quot : EOM_LIT(0.1);
        if (!s->nw.jac_current)
            s->nw.jac_stale = 1;
        s->nw.rejected = 1;
    }
    return EOM_OK;
}

void eom_dirk_accept(eom_stepper *s, eom_real t, eom_real h, const eom_real *x, const eom_real *xnew)
{
    (void)t;
    (void)x;
    (void)xnew;
    s->nw.err_acc = eom_mathop(fmax)(EOM_LIT(1e-2), s->nw.err_last);
    s->nw.h_acc = h;
    s->nw.rejected = 0;
    s->h_prev = h;
    dirk_after_accept(s, EOM_LIT(0.1));
}

/* Cubic Hermite interpolation between (x_old, f_old) and (x_new, f_new). */
static void hermite(int n, eom_real theta, eom_real h, const eom_real *x0, const eom_real *f0,
                    const eom_real *x1, const eom_real *f1, eom_real *out)
{
    const eom_real t2 = theta * theta, t3 = t2 * theta;
    const eom_real h00 = EOM_LIT(2.0) * t3 - EOM_LIT(3.0) * t2 + EOM_LIT(1.0), h10 = t3 - EOM_LIT(2.0) * t2 + theta;
    const eom_real h01 = -EOM_LIT(2.0) * t3 + EOM_LIT(3.0) * t2, h11 = t3 - t2;
    int l;
    for (l = 0; l < n; ++l)
        out[l] = h00 * x0[l] + h01 * x1[l] + h * (h10 * f0[l] + h11 * f1[l]);
}

void eom_dirk_dense(const eom_stepper *s, eom_real theta, eom_real h, const eom_real *x_old,
                    const eom_real *x_new, eom_real *out)
{
    dirk_ws d = dirk_layout(s);
    hermite(s->sys.model->nx, theta, h, x_old, d.fprev, x_new, d.fst, out);
}

/* ================================ Radau IIA 5 ================================================ */

#define SQ6 EOM_LIT(2.4494897427831780982)
#define RC1 ((EOM_LIT(4.0) - SQ6) / EOM_LIT(10.0))
#define RC2 ((EOM_LIT(4.0) + SQ6) / EOM_LIT(10.0))
#define RC1M1 (RC1 - EOM_LIT(1.0))
#define RC2M1 (RC2 - EOM_LIT(1.0))
#define RC1MC2 (RC1 - RC2)
#define RDD1 (-(EOM_LIT(13.0) + EOM_LIT(7.0) * SQ6) / EOM_LIT(3.0))
#define RDD2 ((-EOM_LIT(13.0) + EOM_LIT(7.0) * SQ6) / EOM_LIT(3.0))
#define RDD3 (-EOM_LIT(1.0) / EOM_LIT(3.0))

/* RADAU5's transformation (Hairer & Wanner, radau5.f); T32 = 1, T33 = 0. */
static const eom_real RT[9] = {EOM_LIT(9.1232394870892942792e-02), -EOM_LIT(0.14125529502095420843),
                             -EOM_LIT(3.0029194105147424492e-02), EOM_LIT(0.24171793270710701896),
                             EOM_LIT(0.20412935229379993199),     EOM_LIT(0.38294211275726193779),
                             EOM_LIT(0.96604818261509293619),     EOM_LIT(1.0),
                             EOM_LIT(0.0)};
static const eom_real RTI[9] = {EOM_LIT(4.3255798900631553510),     EOM_LIT(0.33919925181580986954),
                              EOM_LIT(0.54177053993587487119),    -EOM_LIT(4.1787185915519047273),
                              -EOM_LIT(0.32768282076106238708),   EOM_LIT(0.47662355450055045196),
                              -EOM_LIT(0.50287263494578687595),   EOM_LIT(2.5719269498556054292),
                              -EOM_LIT(0.59603920482822492497)};

static void radau_eigen(eom_real *u1, eom_real *alph, eom_real *beta)
{
    const eom_real c81 = eom_mathop(cbrt)(EOM_LIT(81.0)), c9 = eom_mathop(cbrt)(EOM_LIT(9.0));
    eom_real g = (EOM_LIT(6.0) + c81 - c9) / EOM_LIT(30.0), a = (EOM_LIT(12.0) - c81 + c9) / EOM_LIT(60.0),
           b = (c81 + c9) * eom_mathop(sqrt)(EOM_LIT(3.0)) / EOM_LIT(60.0), cno = a * a + b * b;
    *u1 = EOM_LIT(1.0) / g;
    *alph = a / cno;
    *beta = b / cno;
}

void eom_radau5_transform(eom_real T[9], eom_real TI[9], eom_real *gamma, eom_real *alpha, eom_real *beta)
{
    int i;
    for (i = 0; i < 9; ++i)
        T[i] = RT[i], TI[i] = RTI[i];
    radau_eigen(gamma, alpha, beta);
}

/* Workspace: z1..z3, f1..f3, cont1..cont3, y0, arg, e, f2e, scal (15 n), J, E1, E2r, E2i
 * (4 n^2), piv1, piv2 (2 n). */
size_t eom_radau5_work_size(const eom_method *method, const eom_model *model)
{
    size_t n = SZ(model->nx);
    (void)method;
    return 17u * n + 4u * n * n;
}

typedef struct radau_ws {
    eom_real *z1, *z2, *z3, *f1, *f2, *f3, *cont, *y0, *arg, *e, *f2e, *scal;
    eom_real *J, *E1, *E2r, *E2i, *piv1, *piv2;
} radau_ws;

static radau_ws radau_layout(const eom_stepper *s)
{
    const size_t n = SZ(s->sys.model->nx);
    eom_real *w = s->work;
    radau_ws r;
    r.z1 = w, w += n;
    r.z2 = w, w += n;
    r.z3 = w, w += n;
    r.f1 = w, w += n;
    r.f2 = w, w += n;
    r.f3 = w, w += n;
    r.cont = w, w += 3u * n;
    r.y0 = w, w += n;
    r.arg = w, w += n;
    r.e = w, w += n;
    r.f2e = w, w += n;
    r.scal = w, w += n;
    r.J = w, w += n * n;
    r.E1 = w, w += n * n;
    r.E2r = w, w += n * n;
    r.E2i = w, w += n * n;
    r.piv1 = w, w += n;
    r.piv2 = w;
    return r;
}

/* Newton for the stage increments Z; on success z1..z3 hold them. Tolerances: scal.
 * Returns EOM_OK, EOM_ERR_NEWTON (*h_factor set) or the model's code. */
static int radau_newton(eom_stepper *s, eom_real t, eom_real h, const eom_real *x, int nit,
                        eom_real fnewt, eom_real *h_factor)
{
    const int n = s->sys.model->nx;
    radau_ws r = radau_layout(s);
    eom_real u1, alph, beta, fac1, alphn, betan, dynold = EOM_LIT(0.0), thqold = EOM_LIT(0.0), theta;
    int l, rc, newt;

    radau_eigen(&u1, &alph, &beta);
    if (s->f0_state == 0) {
        rc = eval_rhs(s, t, x, r.y0);
        if (rc != EOM_OK)
            return rc;
        s->f0_state = 1;
    }
    if (!s->nw.jac_valid || s->nw.jac_stale) {
        rc = fresh_jacobian(s, t, h, x, r.y0, r.J, r.e);
        if (rc != EOM_OK)
            return rc;
    }
    fac1 = u1 / h;
    alphn = alph / h;
    betan = beta / h;
    if (!s->nw.lu_valid || s->nw.h_lu != h) {
        for (l = 0; l < n * n; ++l) {
            r.E1[l] = -r.J[l];
            r.E2r[l] = -r.J[l];
            r.E2i[l] = EOM_LIT(0.0);
        }
        for (l = 0; l < n; ++l) {
            r.E1[l * n + l] += fac1;
            r.E2r[l * n + l] += alphn;
            r.E2i[l * n + l] += betan;
        }
        s->stats.lu_count++;
        s->nw.lu_valid = 0;
        if (eom_lu_factor(n, r.E1, r.piv1) != EOM_OK ||
            eom_lu_factor_complex(n, r.E2r, r.E2i, r.piv2) != EOM_OK) {
            s->stats.newton_failures++;
            *h_factor = EOM_LIT(0.5);
            return EOM_ERR_NEWTON;
        }
        s->nw.lu_valid = 1;
        s->nw.h_lu = h;
    }
    /* Starting values: the previous step's collocation polynomial, extrapolated. */
    if (s->have_prev) {
        const eom_real c3q = h / s->h_prev, c1q = RC1 * c3q, c2q = RC2 * c3q;
        for (l = 0; l < n; ++l) {
            const eom_real ak1 = r.cont[l], ak2 = r.cont[n + l], ak3 = r.cont[2 * n + l];
            const eom_real z1 = c1q * (ak1 + (c1q - RC2M1) * (ak2 + (c1q - RC1M1) * ak3));
            const eom_real z2 = c2q * (ak1 + (c2q - RC2M1) * (ak2 + (c2q - RC1M1) * ak3));
            const eom_real z3 = c3q * (ak1 + (c3q - RC2M1) * (ak2 + (c3q - RC1M1) * ak3));
            r.z1[l] = z1, r.z2[l] = z2, r.z3[l] = z3;
            r.f1[l] = RTI[0] * z1 + RTI[1] * z2 + RTI[2] * z3;
            r.f2[l] = RTI[3] * z1 + RTI[4] * z2 + RTI[5] * z3;
            r.f3[l] = RTI[6] * z1 + RTI[7] * z2 + RTI[8] * z3;
        }
    } else {
        for (l = 0; l < n; ++l)
            r.z1[l] = r.z2[l] = r.z3[l] = r.f1[l] = r.f2[l] = r.f3[l] = EOM_LIT(0.0);
    }
    s->nw.faccon = eom_mathop(pow)(eom_mathop(fmax)(s->nw.faccon, UROUND), EOM_LIT(0.8));
    theta = s->nw.theta;
    for (newt = 0;;) {
        eom_real dyno = EOM_LIT(0.0);
        if (newt >= nit) {
            *h_factor = EOM_LIT(0.5);
            break;
        }
        for (l = 0; l < n; ++l)
            r.arg[l] = x[l] + r.z1[l];
        if ((rc = eval_rhs(s, t + RC1 * h, r.arg, r.z1)) != EOM_OK)
            return rc;
        for (l = 0; l < n; ++l)
            r.arg[l] = x[l] + r.z2[l];
        if ((rc = eval_rhs(s, t + RC2 * h, r.arg, r.z2)) != EOM_OK)
            return rc;
        for (l = 0; l < n; ++l)
            r.arg[l] = x[l] + r.z3[l];
        if ((rc = eval_rhs(s, t + h, r.arg, r.z3)) != EOM_OK)
            return rc;
        for (l = 0; l < n; ++l) {
            const eom_real a1 = r.z1[l], a2 = r.z2[l], a3 = r.z3[l];
            const eom_real s2 = -r.f2[l], s3 = -r.f3[l];
            r.z1[l] = RTI[0] * a1 + RTI[1] * a2 + RTI[2] * a3 - r.f1[l] * fac1;
            r.z2[l] = RTI[3] * a1 + RTI[4] * a2 + RTI[5] * a3 + s2 * alphn - s3 * betan;
            r.z3[l] = RTI[6] * a1 + RTI[7] * a2 + RTI[8] * a3 + s3 * alphn + s2 * betan;
        }
        eom_lu_solve(n, r.E1, r.piv1, r.z1);
        eom_lu_solve_complex(n, r.E2r, r.E2i, r.piv2, r.z2, r.z3);
        ++newt;
        s->stats.newton_iters++;
        for (l = 0; l < n; ++l) {
            const eom_real a = r.z1[l] / r.scal[l], b = r.z2[l] / r.scal[l],
                         c = r.z3[l] / r.scal[l];
            dyno += a * a + b * b + c * c;
        }
        dyno = eom_mathop(sqrt)(dyno / (eom_real)(3 * n));
        if (!isfinite(dyno) && !eom_vec_all_finite(n, r.f1))
            return EOM_ERR_NONFINITE;
        if (!isfinite(dyno)) {
            *h_factor = EOM_LIT(0.5);
            break;
        }
        if (newt > 1 && newt < nit) {
            const eom_real thq = dyno / dynold;
            theta = newt == 2 ? thq : eom_mathop(sqrt)(thq * thqold);
            thqold = thq;
            if (theta < EOM_LIT(0.99)) {
                eom_real dyth;
                s->nw.faccon = theta / (EOM_LIT(1.0) - theta);
                dyth = s->nw.faccon * dyno * eom_mathop(pow)(theta, (eom_real)(nit - 1 - newt)) / fnewt;
                if (dyth >= EOM_LIT(1.0)) {
                    const eom_real qnewt = eom_mathop(fmax)(EOM_LIT(1e-4), eom_mathop(fmin)(EOM_LIT(20.0), dyth));
                    *h_factor = EOM_LIT(0.8) * eom_mathop(pow)(qnewt, -EOM_LIT(1.0) / (EOM_LIT(4.0) + (eom_real)(nit - 1 - newt)));
                    break;
                }
            } else {
                *h_factor = EOM_LIT(0.5);
                break;
            }
        }
        dynold = eom_mathop(fmax)(dyno, UROUND);
        for (l = 0; l < n; ++l) {
            r.f1[l] += r.z1[l];
            r.f2[l] += r.z2[l];
            r.f3[l] += r.z3[l];
            r.z1[l] = RT[0] * r.f1[l] + RT[1] * r.f2[l] + RT[2] * r.f3[l];
            r.z2[l] = RT[3] * r.f1[l] + RT[4] * r.f2[l] + RT[5] * r.f3[l];
            r.z3[l] = RT[6] * r.f1[l] + r.f2[l];
        }
        if (s->nw.faccon * dyno <= fnewt) {
            s->nw.theta = theta;
            s->nw.newt = newt;
            return EOM_OK;
        }
    }
    s->nw.theta = theta;
    s->nw.newt = newt;
    s->stats.newton_failures++;
    if (!s->nw.jac_current)
        s->nw.jac_stale = 1;
    return EOM_ERR_NEWTON;
}

int eom_radau5_step(eom_stepper *s, eom_real t, eom_real h, eom_real *x, eom_real *err)
{
    const int n = s->sys.model->nx;
    radau_ws r = radau_layout(s);
    eom_real hf;
    int rc, attempt, l;
    (void)err;
    for (l = 0; l < n; ++l)
        r.scal[l] = eom_stepper_atol(s, l) + s->rtol * eom_mathop(fabs)(x[l]);
    for (attempt = 0; attempt < 2; ++attempt) {
        rc = radau_newton(s, t, h, x, 12, EOM_LIT(0.01), &hf);
        if (rc != EOM_ERR_NEWTON || s->nw.jac_current)
            break;
        s->nw.jac_stale = 1;
    }
    if (rc != EOM_OK)
        return rc;
    for (l = 0; l < n; ++l)
        r.e[l] = x[l] + r.z3[l];
    if (!eom_vec_all_finite(n, r.e))
        return EOM_ERR_NONFINITE;
    eom_radau5_accept(s, t, h, x, r.e);
    s->nw.rejected = 0;
    eom_vec_copy(n, r.e, x);
    if (s->nw.theta > EOM_LIT(0.1))
        s->nw.jac_stale = 1;
    return EOM_OK;
}

int eom_radau5_attempt(eom_stepper *s, eom_real t, eom_real h, const eom_real *x, eom_real *xnew,
                       eom_real *err_norm, eom_real *h_factor)
{
    const int n = s->sys.model->nx, nit = 7;
    const eom_real safe = EOM_LIT(0.9), thet = EOM_LIT(0.001);
    radau_ws r = radau_layout(s);
    /* RADAU5 reads the tolerances as rtol' = 0.1 rtol^(2/3), atol' = rtol' atol / rtol, which
     * makes the global error of the order of the requested rtol. */
    const eom_real rtol = EOM_LIT(0.1) * eom_mathop(pow)(s->rtol, EOM_LIT(2.0) / EOM_LIT(3.0)), aq = rtol / s->rtol;
    const eom_real fnewt = eom_mathop(fmax)(EOM_LIT(10.0) * UROUND / rtol, eom_mathop(fmin)(EOM_LIT(0.03), eom_mathop(sqrt)(rtol)));
    eom_real err, fac, quot, u1, alph, beta;
    int l, rc;

    for (l = 0; l < n; ++l)
        r.scal[l] = aq * eom_stepper_atol(s, l) + rtol * eom_mathop(fabs)(x[l]);
    rc = radau_newton(s, t, h, x, nit, fnewt, h_factor);
    if (rc == EOM_ERR_NEWTON) {
        s->nw.rejected = 1;
        return rc;
    }
    if (rc != EOM_OK)
        return rc;
    /* Error estimate (ESTRAD): (fac1 I - J)^-1 (f0 + (e1 z1 + e2 z2 + e3 z3) / h). */
    radau_eigen(&u1, &alph, &beta);
    for (l = 0; l < n; ++l) {
        r.f2e[l] = (RDD1 * r.z1[l] + RDD2 * r.z2[l] + RDD3 * r.z3[l]) / h;
        r.e[l] = r.f2e[l] + r.y0[l];
    }
    eom_lu_solve(n, r.E1, r.piv1, r.e);
    err = eom_mathop(fmax)(rms(n, r.e, r.scal), EOM_LIT(1e-10));
    if (err >= EOM_LIT(1.0) && (!s->have_prev || s->nw.rejected)) {
        /* One more evaluation removes the estimate's growth for very stiff components. */
        for (l = 0; l < n; ++l)
            r.arg[l] = x[l] + r.e[l];
        if ((rc = eval_rhs(s, t, r.arg, r.e)) != EOM_OK)
            return rc;
        for (l = 0; l < n; ++l)
            r.e[l] += r.f2e[l];
        eom_lu_solve(n, r.E1, r.piv1, r.e);
        err = eom_mathop(fmax)(rms(n, r.e, r.scal), EOM_LIT(1e-10));
    }
    *err_norm = err;
    s->nw.err_last = err;
    for (l = 0; l < n; ++l)
        xnew[l] = x[l] + r.z3[l];
    if (!eom_vec_all_finite(n, xnew))
        return EOM_ERR_NONFINITE;
    fac = eom_mathop(fmin)(safe, safe * (eom_real)(1 + 2 * nit) / (eom_real)(s->nw.newt + 2 * nit));
    quot = eom_mathop(fmax)(EOM_LIT(0.125), eom_mathop(fmin)(EOM_LIT(5.0), eom_mathop(pow)(err, EOM_LIT(0.25)) / fac));
    if (err < EOM_LIT(1.0)) {
        if (s->nw.h_acc > EOM_LIT(0.0)) {
            eom_real facgus = (s->nw.h_acc / h) * eom_mathop(pow)(err * err / s->nw.err_acc, EOM_LIT(0.25)) / safe;
            quot = eom_mathop(fmax)(quot, eom_mathop(fmax)(EOM_LIT(0.125), eom_mathop(fmin)(EOM_LIT(5.0), facgus)));
        }
        *h_factor = EOM_LIT(1.0) / quot;
        if (s->nw.rejected && *h_factor > EOM_LIT(1.0))
            *h_factor = EOM_LIT(1.0);
        if (s->nw.theta <= thet && *h_factor >= EOM_LIT(1.0) && *h_factor <= EOM_LIT(1.2))
            *h_factor = EOM_LIT(1.0); /* keep h: the LU factors stay valid */
    } else {
        *h_factor = s->have_prev ? EOM_LIT(1.0) / quot : EOM_LIT(0.1);
        s->nw.rejected = 1;
        if (!s->nw.jac_current)
            s->nw.jac_stale = 1;
    }
    return EOM_OK;
}

void eom_radau5_accept(eom_stepper *s, eom_real t, eom_real h, const eom_real *x, const eom_real *xnew)
{
    const int n = s->sys.model->nx;
    radau_ws r = radau_layout(s);
    int l;
    (void)t;
    (void)x;
    (void)xnew;
    for (l = 0; l < n; ++l) {
        const eom_real z1 = r.z1[l], z2 = r.z2[l], z3 = r.z3[l];
        const eom_real c1 = (z2 - z3) / RC2M1, ak = (z1 - z2) / RC1MC2;
        const eom_real acont3 = (ak - z1 / RC1) / RC2, c2 = (ak - c1) / RC1M1;
        r.cont[l] = c1;
        r.cont[n + l] = c2;
        r.cont[2 * n + l] = c2 - acont3;
    }
    s->have_prev = 1;
    s->h_prev = h;
    s->f0_state = 0; /* f at the new point: evaluated at the next step's start */
    s->nw.err_acc = eom_mathop(fmax)(EOM_LIT(1e-2), s->nw.err_last);
    s->nw.h_acc = h;
    s->nw.rejected = 0;
    s->nw.jac_current = 0;
    if (s->nw.theta > EOM_LIT(0.001))
        s->nw.jac_stale = 1;
    s->stats.steps++;
}

void eom_radau5_dense(const eom_stepper *s, eom_real theta, eom_real h, const eom_real *x_old,
                      const eom_real *x_new, eom_real *out)
{
    const int n = s->sys.model->nx;
    radau_ws r = radau_layout(s);
    const eom_real sv = theta - EOM_LIT(1.0); /* (t - t_new) / h */
    int l;
    (void)h;
    (void)x_old;
    for (l = 0; l < n; ++l)
        out[l] = x_new[l] + sv * (r.cont[l] + (sv - RC2M1) * (r.cont[n + l] +
                                                             (sv - RC1M1) * r.cont[2 * n + l]));
}
