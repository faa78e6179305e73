/* eom_radau5.c - the three-stage Radau IIA method of order 5.
 *
 * Radau IIA engine (order 5, three stages), as Hairer-Wanner's RADAU5: the 3n stage system is
 * transformed with T (T^-1 A^-1 T = diag(gamma, [alpha -beta; beta alpha])) into one real and
 * one complex n x n system; simplified Newton with the rate-based stopping test, starting values
 * extrapolated from the previous step's collocation polynomial, the embedded error estimate
 * (I - h gamma0 J)^-1 (...), Gustafsson's predictive step control, and refactorization only when
 * the step size changes (kept when the proposal lies in [1, 1.2] h) or Newton was slow.
 */
#include "eom_linalg.h"
#include "eom_math.h"
#include "eom_newton.h"
#include "eom_vec.h"

#define UROUND EOM_REAL_EPSILON
#define SZ(a) ((size_t)(a))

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

/* Workspace: z1..z3, f1..f3, cont1..cont3, y0, arg, e, f2e, scal (15 n), J, E1, E2r, E2i
 * (4 n^2), piv1, piv2 (2 n). */
static size_t radau5_work_size(const eom_method *method, const eom_model *model)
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
    if (!eom_newton_of(s)->f0_valid) {
        rc = eom_newton_rhs(s, t, x, r.y0);
        if (rc != EOM_OK)
            return rc;
        eom_newton_of(s)->f0_valid = 1;
    }
    if (!eom_newton_of(s)->jac_valid || eom_newton_of(s)->jac_stale) {
        rc = eom_newton_fresh_jacobian(s, t, h, x, r.y0, r.J, r.e);
        if (rc != EOM_OK)
            return rc;
    }
    fac1 = u1 / h;
    alphn = alph / h;
    betan = beta / h;
    if (!eom_newton_of(s)->lu_valid || eom_newton_of(s)->h_lu != h) {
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
        eom_newton_of(s)->lu_valid = 0;
        if (eom_lu_factor(n, r.E1, r.piv1) != EOM_OK ||
            eom_lu_factor_complex(n, r.E2r, r.E2i, r.piv2) != EOM_OK) {
            s->stats.newton_failures++;
            *h_factor = EOM_LIT(0.5);
            return EOM_ERR_NEWTON;
        }
        eom_newton_of(s)->lu_valid = 1;
        eom_newton_of(s)->h_lu = h;
    }
    /* Starting values: the previous step's collocation polynomial, extrapolated. */
    if (eom_newton_of(s)->have_prev) {
        const eom_real c3q = h / eom_newton_of(s)->h_prev, c1q = RC1 * c3q, c2q = RC2 * c3q;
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
    eom_newton_of(s)->faccon = eom_mathop(pow)(eom_mathop(fmax)(eom_newton_of(s)->faccon, UROUND), EOM_LIT(0.8));
    theta = eom_newton_of(s)->theta;
    for (newt = 0;;) {
        eom_real dyno = EOM_LIT(0.0);
        if (newt >= nit) {
            *h_factor = EOM_LIT(0.5);
            break;
        }
        for (l = 0; l < n; ++l)
            r.arg[l] = x[l] + r.z1[l];
        if ((rc = eom_newton_rhs(s, t + RC1 * h, r.arg, r.z1)) != EOM_OK)
            return rc;
        for (l = 0; l < n; ++l)
            r.arg[l] = x[l] + r.z2[l];
        if ((rc = eom_newton_rhs(s, t + RC2 * h, r.arg, r.z2)) != EOM_OK)
            return rc;
        for (l = 0; l < n; ++l)
            r.arg[l] = x[l] + r.z3[l];
        if ((rc = eom_newton_rhs(s, t + h, r.arg, r.z3)) != EOM_OK)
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
                eom_newton_of(s)->faccon = theta / (EOM_LIT(1.0) - theta);
                dyth = eom_newton_of(s)->faccon * dyno * eom_mathop(pow)(theta, (eom_real)(nit - 1 - newt)) / fnewt;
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
        if (eom_newton_of(s)->faccon * dyno <= fnewt) {
            eom_newton_of(s)->theta = theta;
            eom_newton_of(s)->newt = newt;
            return EOM_OK;
        }
    }
    eom_newton_of(s)->theta = theta;
    eom_newton_of(s)->newt = newt;
    s->stats.newton_failures++;
    if (!eom_newton_of(s)->jac_current)
        eom_newton_of(s)->jac_stale = 1;
    return EOM_ERR_NEWTON;
}

static void radau5_accept(eom_stepper *s, eom_real t, eom_real h, const eom_real *x,
                          const eom_real *xnew);

static int radau5_step(eom_stepper *s, eom_real t, eom_real h, eom_real *x, eom_real *err)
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
        if (rc != EOM_ERR_NEWTON || eom_newton_of(s)->jac_current)
            break;
        eom_newton_of(s)->jac_stale = 1;
    }
    if (rc != EOM_OK)
        return rc;
    for (l = 0; l < n; ++l)
        r.e[l] = x[l] + r.z3[l];
    if (!eom_vec_all_finite(n, r.e))
        return EOM_ERR_NONFINITE;
    radau5_accept(s, t, h, x, r.e);
    eom_newton_of(s)->rejected = 0;
    eom_vec_copy(n, r.e, x);
    if (eom_newton_of(s)->theta > EOM_LIT(0.1))
        eom_newton_of(s)->jac_stale = 1;
    return EOM_OK;
}

static int radau5_attempt(eom_stepper *s, eom_real t, eom_real h, const eom_real *x, eom_real *xnew,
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
        eom_newton_of(s)->rejected = 1;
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
    err = eom_mathop(fmax)(eom_newton_rms(n, r.e, r.scal), EOM_LIT(1e-10));
    if (err >= EOM_LIT(1.0) && (!eom_newton_of(s)->have_prev || eom_newton_of(s)->rejected)) {
        /* One more evaluation removes the estimate's growth for very stiff components. */
        for (l = 0; l < n; ++l)
            r.arg[l] = x[l] + r.e[l];
        if ((rc = eom_newton_rhs(s, t, r.arg, r.e)) != EOM_OK)
            return rc;
        for (l = 0; l < n; ++l)
            r.e[l] += r.f2e[l];
        eom_lu_solve(n, r.E1, r.piv1, r.e);
        err = eom_mathop(fmax)(eom_newton_rms(n, r.e, r.scal), EOM_LIT(1e-10));
    }
    *err_norm = err;
    eom_newton_of(s)->err_last = err;
    for (l = 0; l < n; ++l)
        xnew[l] = x[l] + r.z3[l];
    if (!eom_vec_all_finite(n, xnew))
        return EOM_ERR_NONFINITE;
    fac = eom_mathop(fmin)(safe, safe * (eom_real)(1 + 2 * nit) / (eom_real)(eom_newton_of(s)->newt + 2 * nit));
    quot = eom_mathop(fmax)(EOM_LIT(0.125), eom_mathop(fmin)(EOM_LIT(5.0), eom_mathop(pow)(err, EOM_LIT(0.25)) / fac));
    if (err < EOM_LIT(1.0)) {
        if (eom_newton_of(s)->h_acc > EOM_LIT(0.0)) {
            eom_real facgus = (eom_newton_of(s)->h_acc / h) * eom_mathop(pow)(err * err / eom_newton_of(s)->err_acc, EOM_LIT(0.25)) / safe;
            quot = eom_mathop(fmax)(quot, eom_mathop(fmax)(EOM_LIT(0.125), eom_mathop(fmin)(EOM_LIT(5.0), facgus)));
        }
        *h_factor = EOM_LIT(1.0) / quot;
        if (eom_newton_of(s)->rejected && *h_factor > EOM_LIT(1.0))
            *h_factor = EOM_LIT(1.0);
        if (eom_newton_of(s)->theta <= thet && *h_factor >= EOM_LIT(1.0) && *h_factor <= EOM_LIT(1.2))
            *h_factor = EOM_LIT(1.0); /* keep h: the LU factors stay valid */
    } else {
        *h_factor = eom_newton_of(s)->have_prev ? EOM_LIT(1.0) / quot : EOM_LIT(0.1);
        eom_newton_of(s)->rejected = 1;
        if (!eom_newton_of(s)->jac_current)
            eom_newton_of(s)->jac_stale = 1;
    }
    return EOM_OK;
}

static void radau5_accept(eom_stepper *s, eom_real t, eom_real h, const eom_real *x, const eom_real *xnew)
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
    eom_newton_of(s)->have_prev = 1;
    eom_newton_of(s)->h_prev = h;
    eom_newton_of(s)->f0_valid = 0; /* f at the new point: evaluated at the next step's start */
    eom_newton_of(s)->err_acc = eom_mathop(fmax)(EOM_LIT(1e-2), eom_newton_of(s)->err_last);
    eom_newton_of(s)->h_acc = h;
    eom_newton_of(s)->rejected = 0;
    eom_newton_of(s)->jac_current = 0;
    if (eom_newton_of(s)->theta > EOM_LIT(0.001))
        eom_newton_of(s)->jac_stale = 1;
    s->stats.steps++;
}

static void radau5_dense(const eom_stepper *s, eom_real theta, eom_real h, const eom_real *x_old,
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

const eom_method eom_method_radau5 = {
    .name = "radau5",
    .description = "Radau IIA (RADAU5), L-stable, adaptive, dense output (order 5)",
    .order = 5,
    .flags = EOM_METHOD_IMPLICIT | EOM_METHOD_ADAPTIVE,
    .tableau = &eom_rk_radau5,
    .work_size = radau5_work_size,
    .step = radau5_step,
    .attempt = radau5_attempt,
    .accept = radau5_accept,
    .forget = eom_newton_forget,
    .dense = radau5_dense};
