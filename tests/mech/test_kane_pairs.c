/* test_kane_pairs.c - Kane's method against Lagrange's on the pairs of tests/mech/kane_pairs.def:
 * one mechanism, the same frames, masses, forces and torques, derived twice (<name>_l by
 * Lagrange, <name>_k by Kane). Two independent derivations must describe the same motion.
 *
 * At random states x_K = [q; u] of the Kane model, inputs and times, with x_L = [q; qdot] and
 * qdot = kinematic(x_K) (the Kane model's kinematic differential equations):
 *   accelerations  the Lagrange model's qdd at x_L against the Kane model's udot mapped through
 *                  the kinematic equations, qdd = Kq qdot + Ku udot + Kt, with Kq, Ku the Kane
 *                  model's own jac_x rows of qdot (exact) and Kt = d qdot / dt (a sixth-order
 *                  central difference in t, step 1e-3: truncation h^6 |d^7 qdot/dt^7| / 140,
 *                  some 1e-14 here, rounding some 2e-13; zero for speeds that do not depend on
 *                  t): relative error at most 1e-12 of |qdd|;
 *   rhs rows       the first NQ entries of the Kane rhs equal kinematic() exactly;
 *   Jacobians      when the speeds are the rates, x_K = x_L: jac_x and jac_u of the two models
 *                  agree entry by entry to 1e-12 of the matrix's largest entry. Otherwise the
 *                  identity qdd_L(x_L(x)) = Kq qdot + Ku udot + Kt holds for every x, so its
 *                  derivative does too: Ku (d udot/dx_j) from the Kane jac_x must equal
 *                  (d qdd_L/dx_L) (d x_L/dx_j) from the Lagrange jac_x and the Kane model's
 *                  kinematic rows, minus the derivative of Kq qdot + Ku udot0 + Kt at fixed udot0,
 *                  which is the only part taken by central differences (step 1e-5 in x_j: its
 *                  truncation and rounding are some 1e-9 of the terms, so the bound is 1e-6).
 * A spoiled Kane jac_x entry must fail the Jacobian check (the check can fail). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "eom_model.h"
#include "mech_util.h"

#define MAXX 16
#define MAXU 4
#define MAXP 16
#define POINTS 12

static unsigned long rng = 0x9e3779b97f4a7c15ul;

static double uniform(double lo, double hi) { return mech_uniform(&rng, lo, hi); }


typedef struct pair {
    const eom_model *L, *K;
    double params[MAXP];
} pair;

static void load_params(const eom_model *m, double *block)
{
    m->default_params(block);
}

/* qdot at (t, x) of the Kane model and its sixth-order central difference in t. */
static int kinematic_and_rate(const pair *pr, double t, const double *x, const double *u, double *qdot,
                              double *qdot_t)
{
    static const double weight[6] = {-1, 9, -45, 45, -9, 1}, offset[6] = {-3, -2, -1, 1, 2, 3};
    const eom_model *K = pr->K;
    const double h = 1e-3;
    double v[MAXX];
    int i, k, rc = K->kinematic(t, x, u, pr->params, qdot);
    for (i = 0; i < K->ncoords; ++i)
        qdot_t[i] = 0.0;
    for (k = 0; k < 6 && rc == EOM_OK; ++k) {
        rc = K->kinematic(t + offset[k] * h, x, u, pr->params, v);
        for (i = 0; i < K->ncoords; ++i)
            qdot_t[i] += weight[k] * v[i] / (60 * h);
    }
    return rc;
}

/* r = Kq qdot + Ku udot0 + Kt at x (udot0 fixed): the acceleration map without the udot that
 * depends on x. J is the Kane model's jac_x at x. */
static int acceleration_map(const pair *pr, double t, const double *x, const double *u, const double *udot0, double *r)
{
    const eom_model *K = pr->K;
    const int nq = K->ncoords, nx = K->nx;
    double J[MAXX * MAXX], qdot[MAXX], qdot_t[MAXX];
    int i, j, rc = kinematic_and_rate(pr, t, x, u, qdot, qdot_t);
    rc = rc ? rc : K->jac_x(t, x, u, pr->params, J);
    for (i = 0; i < nq; ++i) {
        double s = qdot_t[i];
        for (j = 0; j < nq; ++j)
            s += J[i * nx + j] * qdot[j];
        for (j = nq; j < nx; ++j)
            s += J[i * nx + j] * udot0[j - nq];
        r[i] = s;
    }
    return rc;
}

static double max_abs(const double *v, int n)
{
    double m = 0.0;
    int i;
    for (i = 0; i < n; ++i)
        m = fmax(m, fabs(v[i]));
    return m;
}

/* The Kane jac_x as tested: the model's own, or one with a spoiled entry. */
static int spoil_row = -1, spoil_col = -1;
static int kane_jac_x(const pair *pr, double t, const double *x, const double *u, double *J)
{
    int rc = pr->K->jac_x(t, x, u, pr->params, J);
    if (spoil_row >= 0)
        J[spoil_row * pr->K->nx + spoil_col] *= 1.0 + 1e-4;
    return rc;
}

/* Returns the worst Jacobian-identity error relative to its bound (> 1: failed), or -1. */
static double check_point(const pair *pr, const double *x, const double *u, double t, int report)
{
    const eom_model *L = pr->L, *K = pr->K;
    const int nq = K->ncoords, nxk = K->nx, nxl = L->nx, ns = K->nspeeds, nu = K->nu;
    double xl[MAXX], xdl[MAXX], xdk[MAXX], qdot[MAXX], qdot_t[MAXX], qdd[MAXX], JL[MAXX * MAXX], JK[MAXX * MAXX];
    double udot[MAXX], worst_ratio = 0.0;
    int i, j;
    if (kinematic_and_rate(pr, t, x, u, qdot, qdot_t) != EOM_OK || max_abs(qdot, nq) > 50)
        return -1;  /* near a singular point of the speeds' definition: draw again */
    for (i = 0; i < nq; ++i) {
        xl[i] = x[i];
        xl[nq + i] = qdot[i];
    }
    if (L->rhs(t, xl, u, pr->params, xdl) != EOM_OK || K->rhs(t, x, u, pr->params, xdk) != EOM_OK)
        return -1;
    if (L->jac_x(t, xl, u, pr->params, JL) != EOM_OK || kane_jac_x(pr, t, x, u, JK) != EOM_OK)
        return -1;
    for (i = 0; i < nq; ++i)
        MECH_CHECK(xdk[i] == qdot[i], "%s: rhs row %d is %.17g, kinematic %.17g", K->name, i, xdk[i], qdot[i]);
    for (i = 0; i < ns; ++i)
        udot[i] = xdk[nq + i];
    /* accelerations */
    for (i = 0; i < nq; ++i) {
        double s = qdot_t[i];
        for (j = 0; j < nq; ++j)
            s += JK[i * nxk + j] * qdot[j];
        for (j = 0; j < ns; ++j)
            s += JK[i * nxk + nq + j] * udot[j];
        qdd[i] = s;
    }
    if (report) {
        double e = 0.0, scale = max_abs(xdl + nq, nq);
        for (i = 0; i < nq; ++i)
            e = fmax(e, fabs(qdd[i] - xdl[nq + i]));
        MECH_CHECK(e <= 1e-12 * scale, "%s vs %s: accelerations differ by %.3g (|qdd| %.3g) at t = %g", K->name,
                   L->name, e, scale, t);
    }
    if (K->nq == K->ncoords && K->nq > 0) {  /* speeds are the rates: the same equations */
        double BL[MAXX * MAXU], BK[MAXX * MAXU], s = max_abs(JL, nxl * nxl), e = 0.0;
        for (i = 0; i < nxl * nxl; ++i)
            e = fmax(e, fabs(JL[i] - JK[i]));
        worst_ratio = e / (1e-12 * s);
        if (nu > 0 && L->jac_u(t, xl, u, pr->params, BL) == EOM_OK && K->jac_u(t, x, u, pr->params, BK) == EOM_OK) {
            double sb = max_abs(BL, nxl * nu), eb = 0.0;
            for (i = 0; i < nxl * nu; ++i)
                eb = fmax(eb, fabs(BL[i] - BK[i]));
            if (report)
                MECH_CHECK(eb <= 1e-12 * sb, "%s vs %s: jac_u differs by %.3g (largest %.3g)", K->name, L->name, eb, sb);
        }
        return worst_ratio;
    }
    /* the derivative of the acceleration identity, column by column */
    for (j = 0; j < nxk; ++j) {
        double dxl[MAXX], lhs[MAXX], rhs_[MAXX], xp[MAXX], xm[MAXX], rp[MAXX], rm[MAXX], scale = 0.0;
        const double h = 1e-5 * fmax(1.0, fabs(x[j]));
        for (i = 0; i < nq; ++i) {  /* d x_L / d x_j = [e_j (q part); Kq/Ku column j] */
            dxl[i] = j < nq && i == j ? 1.0 : 0.0;
            dxl[nq + i] = JK[i * nxk + j];
        }
        memcpy(xp, x, sizeof(double) * (size_t)nxk);
        memcpy(xm, x, sizeof(double) * (size_t)nxk);
        xp[j] += h;
        xm[j] -= h;
        if (acceleration_map(pr, t, xp, u, udot, rp) != EOM_OK || acceleration_map(pr, t, xm, u, udot, rm) != EOM_OK)
            return -1;
        for (i = 0; i < nq; ++i) {
            double a = 0.0, b = 0.0, fd = (rp[i] - rm[i]) / (2 * h);
            int k;
            for (k = 0; k < nxl; ++k)
                a += JL[(nq + i) * nxl + k] * dxl[k];
            for (k = 0; k < ns; ++k)
                b += JK[i * nxk + nq + k] * JK[(nq + k) * nxk + j];
            lhs[i] = b;
            rhs_[i] = a - fd;
            scale = fmax(scale, fmax(fabs(a), fmax(fabs(fd), fabs(b))));
        }
        for (i = 0; i < nq; ++i)
            worst_ratio = fmax(worst_ratio, fabs(lhs[i] - rhs_[i]) / (1e-6 * fmax(scale, 1e-300)));
    }
    return worst_ratio;
}

/* Random points; returns the worst ratio of the Jacobian check (<= 1 passes). */
static double check_pair(pair *pr, int report)
{
    const eom_model *L = pr->L, *K = pr->K;
    double worst = 0.0;
    int k, got = 0, draws = 0;
    rng = 0x9e3779b97f4a7c15ul;
    MECH_CHECK(K->ncoords == L->ncoords && K->nu == L->nu && K->np == L->np && L->nq == L->ncoords,
               "%s and %s do not match", K->name, L->name);
    if (K->nx > MAXX || L->nx > MAXX || K->nu > MAXU || (size_t)K->np > MAXP)
        return 99.0;
    load_params(K, pr->params);
    while (got < POINTS && draws < 20 * POINTS) {
        double x[MAXX], u[MAXU], t = uniform(0.0, 2.0), r;
        ++draws;
        for (k = 0; k < K->nx; ++k)
            x[k] = uniform(-1.0, 1.0);
        for (k = 0; k < K->nu; ++k)
            u[k] = uniform(-1.0, 1.0);
        r = check_point(pr, x, u, t, report);
        if (r < 0)
            continue;
        ++got;
        worst = fmax(worst, r);
    }
    MECH_CHECK(got == POINTS, "%s: only %d of %d points could be evaluated", K->name, got, POINTS);
    return worst;
}

int main(void)
{
    static const char *const names[][2] = {{"dp_l", "dp_k"}, {"heli_l", "heli_k"}, {"top_l", "top_k"},
                                           {"body_l", "body_k"}, {"spring_l", "spring_k"}, {"mix_l", "mix_k"},
                                           {"mix_l", "mix_n"}};
    size_t i;
    pair pr;
    for (i = 0; i < sizeof names / sizeof names[0]; ++i) {
        double worst;
        pr.L = mech_find(names[i][0]);
        pr.K = mech_find(names[i][1]);
        if (!pr.L || !pr.K)
            continue;
        worst = check_pair(&pr, 1);
        MECH_CHECK(worst <= 1.0, "%s vs %s: Jacobians differ, %.3g x the bound", pr.K->name, pr.L->name, worst);
        printf("%s vs %s: accelerations agree to 1e-12, Jacobians within %.3g of the bound (%s)\n", pr.K->name,
               pr.L->name, worst, pr.K->nq ? "speeds = rates, direct" : "through the kinematic equations");
    }
    /* a 1e-4 relative error in one entry of a Kane jac_x must fail */
    pr.L = mech_find("body_l");
    pr.K = mech_find("body_k");
    if (pr.L && pr.K) {
        double worst;
        spoil_row = pr.K->ncoords;      /* d w1dot / d w3: gyroscopic, nonzero for this inertia */
        spoil_col = pr.K->ncoords + 2;
        worst = check_pair(&pr, 0);
        spoil_row = spoil_col = -1;
        MECH_CHECK(worst > 1.0, "a spoiled jac_x entry of body_k passed (%.3g x the bound)", worst);
        printf("body_k with a spoiled jac_x entry: %.3g x the bound (fails, as it must)\n", worst);
    }
    return mech_exit("mech_kane_pairs");
}
