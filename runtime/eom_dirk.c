/* eom_dirk.c - the diagonally implicit Runge-Kutta methods: implicit Euler, the trapezoidal rule,
 * SDIRK4 and ESDIRK4, one engine fed their tableaus.
 *
 * DIRK engine (implicit Euler, trapezoidal rule, ESDIRK4, SDIRK4): any diagonally implicit
 * tableau whose nonzero diagonal entries are all equal (gamma); stages with a zero diagonal are
 * explicit. Each implicit stage is solved by simplified Newton with the matrix I - h gamma J,
 * whose LU factors are kept between steps and stages; the Jacobian is refreshed by the rules of
 * eom_implicit.c (convergence rate, failures, age, step-size ratio). Adaptive use needs the
 * embedded weights bhat; the error estimate is filtered through (I - h gamma J)^-1 as in
 * Hairer-Wanner's SDIRK4, and dense output is cubic Hermite (all shipped DIRKs are stiffly
 * accurate, so the last stage slope is f(x_new)).
 */
#include "eom_linalg.h"
#include "eom_math.h"
#include "eom_newton.h"
#include "eom_vec.h"

#define UROUND EOM_REAL_EPSILON
#define SZ(a) ((size_t)(a))

/* Workspace: k (s n), g, z, arg, dz, fst, fprev, err, sc (8 n), J, LU (2 n^2), piv (n). */
static size_t dirk_work_size(const eom_method *method, const eom_model *model)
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
    if (!eom_newton_of(s)->f0_valid) {
        rc = eom_newton_rhs(s, t, x, d.fst);
        if (rc != EOM_OK)
            return rc;
        eom_newton_of(s)->f0_valid = 1;
    }
    for (l = 0; l < n; ++l)
        d.sc[l] = eom_stepper_atol(s, l) + s->rtol * eom_mathop(fabs)(x[l]);
    if (gam > EOM_LIT(0.0)) {
        if (dirk_jacobian_due(eom_newton_of(s), h)) {
            rc = eom_newton_fresh_jacobian(s, t, h, x, d.fst, d.J, d.arg); /* arg, dz: 2 n */
            if (rc != EOM_OK)
                return rc;
        }
        if (!eom_newton_of(s)->lu_valid || eom_newton_of(s)->h_lu != h) {
            for (l = 0; l < n * n; ++l)
                d.lu[l] = -h * gam * d.J[l];
            for (l = 0; l < n; ++l)
                d.lu[l * n + l] += EOM_LIT(1.0);
            s->stats.lu_count++;
            eom_newton_of(s)->lu_valid = 0;
            rc = eom_lu_factor(n, d.lu, d.piv);
            if (rc != EOM_OK) {
                s->stats.newton_failures++;
                return EOM_ERR_NEWTON;
            }
            eom_newton_of(s)->lu_valid = 1;
            eom_newton_of(s)->h_lu = h;
            /* A new matrix: no contraction rate is known for it, so the first iteration of the
             * next stage converges only on a small increment (CVODE resets its rate likewise). */
            eom_newton_of(s)->faccon = EOM_LIT(1.0);
        }
    }
    eom_newton_of(s)->newt = 0;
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
            rc = eom_newton_rhs(s, ti, d.arg, ki);
            if (rc != EOM_OK)
                return rc;
            continue;
        } else {
            eom_real norm_old = EOM_LIT(0.0), eta = eom_mathop(pow)(eom_mathop(fmax)(eom_newton_of(s)->faccon, UROUND), EOM_LIT(0.8));
            int it, converged = 0;
            /* Start from the explicit part plus h a_ii times the latest slope. */
            const eom_real *kprev = i > 0 ? d.k + SZ(i - 1) * SZ(n) : d.fst;
            for (l = 0; l < n; ++l)
                d.z[l] = d.g[l] + h * aii * kprev[l];
            for (it = 0; it < maxit; ++it) {
                eom_real norm, theta;
                for (l = 0; l < n; ++l)
                    d.arg[l] = x[l] + d.z[l];
                rc = eom_newton_rhs(s, ti, d.arg, ki);
                if (rc != EOM_OK)
                    return rc;
                for (l = 0; l < n; ++l)
                    d.dz[l] = d.g[l] + h * aii * ki[l] - d.z[l];
                eom_lu_solve(n, d.lu, d.piv, d.dz);
                s->stats.newton_iters++;
                eom_newton_of(s)->newt++;
                for (l = 0; l < n; ++l)
                    d.z[l] += d.dz[l];
                norm = eom_newton_rms(n, d.dz, d.sc);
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
            eom_newton_of(s)->faccon = eta;
            if (!converged) {
                s->stats.newton_failures++;
                eom_newton_of(s)->theta = theta_max;
                if (!eom_newton_of(s)->jac_current)
                    eom_newton_of(s)->jac_stale = 1;
                return EOM_ERR_NEWTON;
            }
            for (l = 0; l < n; ++l)
                ki[l] = (d.z[l] - d.g[l]) / (h * aii);
        }
    }
    eom_newton_of(s)->theta = theta_max;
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
    eom_newton_of(s)->f0_valid = 1;
    eom_newton_of(s)->jac_current = 0;
    eom_newton_of(s)->jac_age++;
    if (eom_newton_of(s)->theta > theta_limit)
        eom_newton_of(s)->jac_stale = 1;
    s->stats.steps++;
}

static int dirk_step(eom_stepper *s, eom_real t, eom_real h, eom_real *x, eom_real *err)
{
    const int n = s->sys.model->nx;
    dirk_ws d = dirk_layout(s);
    int rc, attempt;
    (void)err;
    for (attempt = 0; attempt < 2; ++attempt) {
        rc = dirk_stages(s, t, h, x, d.err, 10, EOM_LIT(0.01));
        if (rc != EOM_ERR_NEWTON || eom_newton_of(s)->jac_current)
            break;
        eom_newton_of(s)->jac_stale = 1; /* retry once with a Jacobian at this step's start */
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

static int dirk_attempt(eom_stepper *s, eom_real t, eom_real h, const eom_real *x, eom_real *xnew,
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
        eom_newton_of(s)->rejected = 1;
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
    err = eom_mathop(fmax)(eom_newton_rms(n, d.err, d.sc), EOM_LIT(1e-10));
    *err_norm = err;
    eom_newton_of(s)->err_last = err;
    fac = eom_mathop(fmin)(safe, safe * (eom_real)(2 * 7 + 1) / (eom_real)(eom_newton_of(s)->newt + 2 * 7));
    quot = eom_mathop(fmax)(EOM_LIT(1.0) / DIRK_MAX_GROWTH, eom_mathop(fmin)(EOM_LIT(5.0), eom_mathop(pow)(err, expo) / fac));
    if (err <= EOM_LIT(1.0)) {
        if (eom_newton_of(s)->h_acc > EOM_LIT(0.0)) { /* Gustafsson's predictive controller */
            eom_real facgus = (eom_newton_of(s)->h_acc / h) * eom_mathop(pow)(err * err / eom_newton_of(s)->err_acc, expo) / safe;
            quot = eom_mathop(fmax)(quot, eom_mathop(fmax)(EOM_LIT(1.0) / DIRK_MAX_GROWTH, eom_mathop(fmin)(EOM_LIT(5.0), facgus)));
        }
        *h_factor = EOM_LIT(1.0) / quot;
        if (eom_newton_of(s)->rejected && *h_factor > EOM_LIT(1.0))
            *h_factor = EOM_LIT(1.0);
        if (*h_factor >= EOM_LIT(1.0) && *h_factor <= EOM_LIT(1.2))
            *h_factor = EOM_LIT(1.0); /* keep h and the LU factors */
    } else {
        *h_factor = eom_newton_of(s)->h_acc > EOM_LIT(0.0) ? EOM_LIT(1.0) / quot : EOM_LIT(0.1);
        if (!eom_newton_of(s)->jac_current)
            eom_newton_of(s)->jac_stale = 1;
        eom_newton_of(s)->rejected = 1;
    }
    return EOM_OK;
}

static void dirk_accept(eom_stepper *s, eom_real t, eom_real h, const eom_real *x, const eom_real *xnew)
{
    (void)t;
    (void)x;
    (void)xnew;
    eom_newton_of(s)->err_acc = eom_mathop(fmax)(EOM_LIT(1e-2), eom_newton_of(s)->err_last);
    eom_newton_of(s)->h_acc = h;
    eom_newton_of(s)->rejected = 0;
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

static void dirk_dense(const eom_stepper *s, eom_real theta, eom_real h, const eom_real *x_old,
                    const eom_real *x_new, eom_real *out)
{
    dirk_ws d = dirk_layout(s);
    hermite(s->sys.model->nx, theta, h, x_old, d.fprev, x_new, d.fst, out);
}

const eom_method eom_method_implicit_euler = {
    .name = "implicit-euler",
    .description = "implicit (backward) Euler, fixed step, L-stable (order 1)",
    .order = 1,
    .flags = EOM_METHOD_IMPLICIT,
    .tableau = &eom_rk_implicit_euler,
    .work_size = dirk_work_size,
    .step = dirk_step,
    .forget = eom_newton_forget,
    .dense = dirk_dense};
const eom_method eom_method_trapezoid = {
    .name = "trapezoid",
    .description = "trapezoidal rule, fixed step, A-stable (order 2)",
    .order = 2,
    .flags = EOM_METHOD_IMPLICIT,
    .tableau = &eom_rk_trapezoid,
    .work_size = dirk_work_size,
    .step = dirk_step,
    .forget = eom_newton_forget,
    .dense = dirk_dense};
const eom_method eom_method_sdirk4 = {
    .name = "sdirk4",
    .description = "SDIRK 4(3), L-stable, stiffly accurate, adaptive (order 4)",
    .order = 4,
    .flags = EOM_METHOD_IMPLICIT | EOM_METHOD_ADAPTIVE,
    .tableau = &eom_rk_sdirk4,
    .work_size = dirk_work_size,
    .step = dirk_step,
    .attempt = dirk_attempt,
    .accept = dirk_accept,
    .forget = eom_newton_forget,
    .dense = dirk_dense};
const eom_method eom_method_esdirk4 = {
    .name = "esdirk4",
    .description = "ESDIRK 4(3)6L[2]SA, stage order 2, L-stable, stiffly accurate, adaptive "
                   "(order 4)",
    .order = 4,
    .flags = EOM_METHOD_IMPLICIT | EOM_METHOD_ADAPTIVE,
    .tableau = &eom_rk_esdirk4,
    .work_size = dirk_work_size,
    .step = dirk_step,
    .attempt = dirk_attempt,
    .accept = dirk_accept,
    .forget = eom_newton_forget,
    .dense = dirk_dense};
