/* float_compare.c - float against double: reads float_dump's output (the models emitted with
 * eomgen --real float, at float states) and evaluates the double models of the same models.def
 * at the same floats (states, inputs and parameters rounded to float, so that only the float
 * evaluation differs).
 *
 * The bound, per function and normwise:
 *     ||y_float - y_double||_inf <= C (eps_f (1 + kappa) ||y_double||_inf + s)
 * with eps_f = FLT_EPSILON, C = 512, kappa = ||M||_inf ||M^-1||_inf of the mass matrix at that
 * state (0 for an explicit ODE model), and s the largest change of y_double when every state,
 * input and parameter is changed by a relative eps_f (four sign patterns): the condition of the
 * evaluation itself at that point. Why: the emitted entries are straight-line expressions, and
 * the rounding of their intermediate results acts like relative perturbations of a few eps_f of
 * the operands per operation (CSE keeps the chains tens of operations long; C allows for that
 * depth), which s measures at the data; near an equilibrium, where y is the small difference of
 * large terms (the helicopter's initial state: ||rhs|| = 1.5e-4 from terms of order 1), the error
 * is relative to the terms, which s sees and ||y|| does not. For a mass-matrix model the LDL^T
 * solve is backward stable, so the solution's relative error is the residual's times the
 * condition number of M (Higham, Accuracy and Stability of Numerical Algorithms, ch. 7): a model
 * whose M is ill-conditioned at a state is allowed more in proportion to its kappa, printed with
 * it, not by a wider constant. jac_x of a mass-matrix model solves with M n + 1 times, which the
 * same kappa covers.
 *
 * The simulation: 1000 RK4 steps of 1 ms of the double pendulum from its initial state, in float
 * and in double, agree in every state to 1000 * 4 eps_f of the state's size (1 + ||x||_inf): each
 * step adds the rounding of the update x + h/6 (k1 + 2 k2 + 2 k3 + k4), a few eps_f of x, and the
 * rhs's own error times h, far smaller; the errors add at most linearly over the steps while the
 * flow does not amplify them, which holds over one second from this swinging (not chaotic)
 * start. */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "eom_model.h"
#include "float_cases.h"

static const double kC = 512.0;
static const double kEpsF = (double)FLT_EPSILON;
static const double kSimulationBound = FLOAT_CASES_STEPS * 4 * (double)FLT_EPSILON;

static int failures;

static int read_array(const char *tag, int *status, double *v, int max)
{
    char got[32];
    int n, i;
    if (scanf("%31s %d %d", got, status, &n) != 3 || strcmp(got, tag) != 0 || n > max) {
        printf("FAIL: malformed float_dump output at '%s'\n", tag);
        exit(1);
    }
    for (i = 0; i < n; ++i)
        if (scanf("%lf", &v[i]) != 1) exit(1);
    return n;
}

static double norm_inf(const double *v, int n)
{
    double s = 0;
    int i;
    for (i = 0; i < n; ++i) s = fmax(s, fabs(v[i]));
    return s;
}

/* ||M||_inf ||M^-1||_inf by Gauss-Jordan elimination with partial pivoting (n <= MAX_NX). */
static double condition(const double *M0, int n)
{
    static double M[FLOAT_CASES_MAX_NX * FLOAT_CASES_MAX_NX], W[FLOAT_CASES_MAX_NX * FLOAT_CASES_MAX_NX];
    double norm = 0, inv = 0;
    int i, j, k;
    for (i = 0; i < n; ++i) {
        double row = 0;
        for (j = 0; j < n; ++j) {
            M[i * n + j] = M0[i * n + j];
            W[i * n + j] = i == j;
            row += fabs(M0[i * n + j]);
        }
        norm = fmax(norm, row);
    }
    for (k = 0; k < n; ++k) {
        int r = k;
        for (i = k + 1; i < n; ++i)
            if (fabs(M[i * n + k]) > fabs(M[r * n + k])) r = i;
        if (M[r * n + k] == 0) return INFINITY;
        for (j = 0; j < n; ++j) {
            double t = M[k * n + j]; M[k * n + j] = M[r * n + j]; M[r * n + j] = t;
            t = W[k * n + j]; W[k * n + j] = W[r * n + j]; W[r * n + j] = t;
        }
        for (i = 0; i < n; ++i) {
            double f;
            if (i == k) continue;
            f = M[i * n + k] / M[k * n + k];
            for (j = 0; j < n; ++j) M[i * n + j] -= f * M[k * n + j], W[i * n + j] -= f * W[k * n + j];
        }
    }
    for (i = 0; i < n; ++i) {
        double row = 0;
        for (j = 0; j < n; ++j) row += fabs(W[i * n + j] / M[i * n + i]);
        inv = fmax(inv, row);
    }
    return norm * inv;
}

typedef int (*evaluate_fn)(const eom_model *m, const double *x, const double *u, const void *p, double *y);
static int eval_rhs(const eom_model *m, const double *x, const double *u, const void *p, double *y) { return m->rhs(0.0, x, u, p, y); }
static int eval_jac_x(const eom_model *m, const double *x, const double *u, const void *p, double *y) { return m->jac_x(0.0, x, u, p, y); }
static int eval_jac_u(const eom_model *m, const double *x, const double *u, const void *p, double *y) { return m->jac_u(0.0, x, u, p, y); }

/* s of the bound: the largest change of y (n entries) when x, u and the parameters change by
 * eps_f relative, in four sign patterns. */
static double sensitivity(const eom_model *m, evaluate_fn f, const double *x, const double *u, const unsigned char *p,
                          const double *y, int n)
{
    static union { double align; unsigned char bytes[FLOAT_CASES_MAX_PARAMS]; } q;
    static double xs[FLOAT_CASES_MAX_NX], us[FLOAT_CASES_MAX_NX], ys[FLOAT_CASES_MAX_NX * FLOAT_CASES_MAX_NX];
    double s = 0;
    int pattern, i;
    for (pattern = 0; pattern < 4; ++pattern) {
        int k = 0;
        memcpy(q.bytes, p, m->params_size);
        for (i = 0; i < m->nx; ++i, ++k) xs[i] = x[i] * (1 + ((k * 7 + pattern) % 3 == 0 ? -kEpsF : kEpsF));
        for (i = 0; i < m->nu; ++i, ++k) us[i] = u[i] * (1 + ((k * 7 + pattern) % 3 == 0 ? -kEpsF : kEpsF));
        for (i = 0; i < m->np; ++i, ++k) {
            double v;
            memcpy(&v, q.bytes + m->param_offsets[i], sizeof v);
            v *= 1 + ((k * 7 + pattern) % 3 == 0 ? -kEpsF : kEpsF);
            memcpy(q.bytes + m->param_offsets[i], &v, sizeof v);
        }
        if (f(m, xs, us, q.bytes, ys) != EOM_OK) continue;
        for (i = 0; i < n; ++i) s = fmax(s, fabs(ys[i] - y[i]));
    }
    return s;
}

static void compare(const eom_model *m, int s, const char *fn, evaluate_fn f, int fstatus, const double *yf, const double *x,
                    const double *u, const unsigned char *p, int n, double kappa)
{
    static double yd[FLOAT_CASES_MAX_NX * FLOAT_CASES_MAX_NX];
    const char *model = m->name;
    const int dstatus = f(m, x, u, p, yd);
    double diff = 0, scale = norm_inf(yd, n), bound, sens;
    int i;
    if (fstatus != dstatus) {
        printf("FAIL: %s state %d %s: status %d in float, %d in double\n", model, s, fn, fstatus, dstatus);
        failures++;
        return;
    }
    if (dstatus != EOM_OK) return;
    for (i = 0; i < n; ++i) diff = fmax(diff, fabs(yf[i] - yd[i]));
    sens = sensitivity(m, f, x, u, p, yd, n);
    bound = kC * (kEpsF * (1 + kappa) * scale + sens);
    printf("%s %s state %d: error %.3g of %.3g = %.3g eps_f, kappa %.3g, s %.3g, bound %.3g: %s\n", model, fn, s, diff, scale,
           scale > 0 ? diff / scale / kEpsF : 0.0, kappa, sens, bound, diff <= bound ? "ok" : "FAIL");
    if (!(diff <= bound)) failures++;
}

static const eom_model *named(const char *name)
{
    int k;
    for (k = 0; k < eom_all_models_count; ++k)
        if (strcmp(eom_all_models[k]->name, name) == 0) return eom_all_models[k];
    return NULL;
}

/* The model's parameters at their defaults rounded to float, as the float build holds them. */
static void float_params(const eom_model *m, unsigned char *p)
{
    int i;
    m->default_params(p);
    for (i = 0; i < m->np; ++i) {
        double v;
        memcpy(&v, p + m->param_offsets[i], sizeof v);
        v = (float)v;
        memcpy(p + m->param_offsets[i], &v, sizeof v);
    }
}

int main(void)
{
    static union { double align; unsigned char bytes[FLOAT_CASES_MAX_PARAMS]; } p;
    static double x[FLOAT_CASES_MAX_NX], u[FLOAT_CASES_MAX_NX], yf[FLOAT_CASES_MAX_NX * FLOAT_CASES_MAX_NX],
        M[FLOAT_CASES_MAX_NX * FLOAT_CASES_MAX_NX], f[FLOAT_CASES_MAX_NX];
    char word[32], name[128];
    int s, models = 0, cases = 0;
    while (scanf("%31s", word) == 1) {
        const eom_model *m;
        int st, fs, n, nx, nu, i;
        double kappa = 0;
        if (strcmp(word, "simulation") == 0) {
            double scale, diff = 0;
            m = named("double_pendulum");
            n = 0;
            if (scanf("%d %d", &fs, &n) != 2 || m == NULL || n != m->nx) return 1;
            for (i = 0; i < n; ++i)
                if (scanf("%lf", &yf[i]) != 1) return 1;
            float_params(m, p.bytes);
            for (i = 0; i < m->nx; ++i) x[i] = (float)m->x0[i];
            for (i = 0; i < m->nu; ++i) u[i] = (float)m->u0[i];
            st = EOM_OK;
            for (s = 0; s < FLOAT_CASES_STEPS && st == EOM_OK; ++s) st = rk4_step(m, p.bytes, u, FLOAT_CASES_STEP, x);
            scale = 1 + norm_inf(x, n);
            for (i = 0; i < n; ++i) diff = fmax(diff, fabs(yf[i] - x[i]));
            printf("double_pendulum RK4 1 s: status %d/%d, error %.3g of %.3g: %s\n", fs, st, diff, scale,
                   fs == st && diff <= kSimulationBound * scale ? "ok" : "FAIL");
            if (!(fs == st && diff <= kSimulationBound * scale)) failures++;
            continue;
        }
        if (strcmp(word, "model") != 0 || scanf("%127s %d", name, &s) != 2) {
            printf("FAIL: malformed float_dump output at '%s'\n", word);
            return 1;
        }
        if ((m = named(name)) == NULL) {
            printf("FAIL: model %s of the float build is not in the double one\n", name);
            return 1;
        }
        models += s == 0;
        cases++;
        nx = read_array("x", &st, x, FLOAT_CASES_MAX_NX);
        nu = read_array("u", &st, u, FLOAT_CASES_MAX_NX);
        if (nx != m->nx || nu != m->nu) return 1;
        float_params(m, p.bytes);
        if (m->mass_forcing != NULL && m->mass_forcing(0.0, x, u, p.bytes, M, f) == EOM_OK) kappa = condition(M, m->nspeeds);
        n = read_array("rhs", &fs, yf, FLOAT_CASES_MAX_NX);
        compare(m, s, "rhs", eval_rhs, fs, yf, x, u, p.bytes, n, kappa);
        n = read_array("jac_x", &fs, yf, FLOAT_CASES_MAX_NX * FLOAT_CASES_MAX_NX);
        compare(m, s, "jac_x", eval_jac_x, fs, yf, x, u, p.bytes, n, kappa);
        n = read_array("jac_u", &fs, yf, FLOAT_CASES_MAX_NX * FLOAT_CASES_MAX_NX);
        if (m->jac_u) compare(m, s, "jac_u", eval_jac_u, fs, yf, x, u, p.bytes, n, kappa);
    }
    printf("%d models, %d states\n", models, cases);
    if (models != eom_all_models_count) {
        printf("FAIL: the float build has %d of the %d models\n", models, eom_all_models_count);
        failures++;
    }
    return failures ? 1 : 0;
}
