/* test_routh.c - models with cyclic coordinates eliminated by Routh's method (routh.def):
 *  - top_routh's equation for theta against the classical one of the heavy symmetric top,
 *    written from the textbook Routhian with the momenta p_psi, p_phi, at random states;
 *  - each reduced model against its full model: the full model integrated from a state whose
 *    momenta (dT/dqdot of the full model's own energy, by central differences, exact for T
 *    quadratic in the rates) are the reduced model's C gives
 *    the same trajectories of the remaining coordinates (same RK4, same step), the solved rates
 *    (outputs) equal the full model's rates, and the difference shrinks as h^4;
 *  - the reduced energy (the full T + U) against the full model's at the same motion, and its
 *    conservation along the reduced simulation of the conservative top;
 *  - rhs, jac_x and jac_u of the reduced models against finite differences;
 *  - bead_routh, whose only point turns with the cyclic angle (so it has no named point, and its
 *    C has no arrays of size 0), against r'' = C^2 / (m^2 r^3) - k (r - 1) / m by hand. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "co1_full.h"
#include "co1_routh.h"
#include "co_full.h"
#include "bead_routh.h"
#include "co_routh.h"
#include "mech_util.h"
#include "rpend_full.h"
#include "rpend_routh.h"
#include "top_full.h"
#include "top_routh.h"
#include "turn_full.h"
#include "turn_routh.h"

static unsigned long rng_state = 12345;
static double uniform(double lo, double hi) { return mech_uniform(&rng_state, lo, hi); }

/* The classical nutation equation of the heavy symmetric top (Goldstein, Classical Mechanics,
 * sec. 5.7): with I = I1 + m l^2 about the pivot, the Routhian
 * R = I/2 theta'^2 - (p_psi - p_phi cos theta)^2 / (2 I sin^2 theta) - p_phi^2/(2 I3) - m g l cos theta
 * gives I theta'' = (p_psi - p_phi cos)(p_psi cos - p_phi) / (I sin^3) + m g l sin. */
static double textbook_theta_ddot(const top_routh_params *p, double theta)
{
    double I = p->I1 + p->m * p->l * p->l, s = sin(theta), c = cos(theta);
    double a = p->Cpsi - p->Cphi * c;
    return (a * (p->Cpsi * c - p->Cphi) / (I * s * s * s) + p->m * p->g * p->l * s) / I;
}

static void check_textbook_top(void)
{
    int k;
    double worst = 0.0;
    for (k = 0; k < 200; ++k) {
        top_routh_params p;
    top_routh_default_params(&p);
        double x[2], xdot[2], ref;
        p.Cpsi = uniform(-0.01, 0.01);
        p.Cphi = uniform(-0.01, 0.01);
        p.l = uniform(0.01, 0.1);
        x[0] = uniform(0.2, 2.9);
        x[1] = uniform(-3.0, 3.0);
        MECH_CHECK(top_routh_rhs(0.0, x, NULL, &p, xdot) == EOM_OK, "top_routh rhs at theta %g", x[0]);
        ref = textbook_theta_ddot(&p, x[0]);
        MECH_CHECK(xdot[0] == x[1], "theta' = theta_dot");
        MECH_CHECK(mech_close(xdot[1], ref, 1e-11), "theta'' %.17g, textbook %.17g at theta %g", xdot[1], ref, x[0]);
        worst = fmax(worst, fabs(xdot[1] - ref) / fmax(1.0, fabs(ref)));
    }
    printf("top_routh theta'' vs the textbook Routhian equation: 200 states, worst rel err %.2e\n", worst);
}

static void check_bead(void)
{
    int k;
    double worst = 0.0;
    MECH_CHECK(bead_routh_model.npoints == 0 && bead_routh_model.point_names == NULL && bead_routh_model.point_parents == NULL,
               "bead_routh: no named point, and the descriptor's point arrays NULL");
    for (k = 0; k < 200; ++k) {
        bead_routh_params p;
        double x[2], xdot[2], ref;
        bead_routh_default_params(&p);
        p.C = uniform(-3.0, 3.0);
        p.m = uniform(0.5, 2.0);
        p.k = uniform(0.0, 10.0);
        x[0] = uniform(0.3, 3.0);
        x[1] = uniform(-2.0, 2.0);
        MECH_CHECK(bead_routh_rhs(0.0, x, NULL, &p, xdot) == EOM_OK, "bead_routh rhs at r %g", x[0]);
        ref = p.C * p.C / (p.m * p.m * x[0] * x[0] * x[0]) - p.k * (x[0] - 1.0) / p.m;
        MECH_CHECK(xdot[0] == x[1], "r' = r_dot");
        MECH_CHECK(mech_close(xdot[1], ref, 1e-12), "r'' %.17g, by hand %.17g at r %g", xdot[1], ref, x[0]);
        worst = fmax(worst, fabs(xdot[1] - ref) / fmax(1.0, fabs(ref)));
    }
    printf("bead_routh r'' vs the hand-derived equation: 200 states, worst rel err %.2e\n", worst);
}

typedef int (*rhs_fn)(double t, const double *x, const double *u, const void *p, double *xdot);

/* n steps of classical RK4 of size h from x (nx <= 8) */
static int rk4(const eom_model *m, const void *p, const double *u, double *x, double h, long n)
{
    double k1[8], k2[8], k3[8], k4[8], y[8];
    long s;
    int i, nx = m->nx;
    for (s = 0; s < n; ++s) {
        double t = (double)s * h;
        if (m->rhs(t, x, u, p, k1) != EOM_OK) return 1;
        for (i = 0; i < nx; ++i) y[i] = x[i] + 0.5 * h * k1[i];
        if (m->rhs(t + 0.5 * h, y, u, p, k2) != EOM_OK) return 1;
        for (i = 0; i < nx; ++i) y[i] = x[i] + 0.5 * h * k2[i];
        if (m->rhs(t + 0.5 * h, y, u, p, k3) != EOM_OK) return 1;
        for (i = 0; i < nx; ++i) y[i] = x[i] + h * k3[i];
        if (m->rhs(t + h, y, u, p, k4) != EOM_OK) return 1;
        for (i = 0; i < nx; ++i) x[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    }
    return 0;
}

/* The full model with nq coordinates, of which cyc[0..nc) are cyclic, against the reduced one
 * (its states: the other coordinates, then their rates; its outputs: the cyclic rates in order).
 * full_x0: the full initial state; set_C stores the momenta into the reduced parameters.
 * Returns the largest difference of the remaining states after t_end with step h. */
static double compare_full(const eom_model *full, const void *pf, const eom_model *red, void *pr, const double *u,
                           const double *full_x0, int nc, const int *cyc, void (*set_C)(void *, const double *),
                           double h, double t_end, double *rate_diff)
{
    int nq = full->nx / 2, i, j, r = 0;
    double xf[8], xr[8], pm[4], y[4];
    long n = lround(t_end / h);
    double worst = 0.0;
    memcpy(xf, full_x0, (size_t)full->nx * sizeof *xf);
    for (i = 0; i < nc; ++i) { /* p_c = dT/dqdot_c: a central difference, exact for T quadratic in the rates */
        double Tp, Tm, U, v = xf[nq + cyc[i]];
        xf[nq + cyc[i]] = v + 1.0;
        MECH_CHECK(full->energy(0.0, xf, u, pf, &Tp, &U) == EOM_OK, "%s energy", full->name);
        xf[nq + cyc[i]] = v - 1.0;
        MECH_CHECK(full->energy(0.0, xf, u, pf, &Tm, &U) == EOM_OK, "%s energy", full->name);
        xf[nq + cyc[i]] = v;
        pm[i] = (Tp - Tm) / 2.0;
    }
    set_C(pr, pm);
    for (i = 0; i < nq; ++i) {
        int is_cyc = 0;
        for (j = 0; j < nc; ++j) is_cyc |= cyc[j] == i;
        if (is_cyc) continue;
        xr[r] = xf[i];
        xr[r + red->nx / 2] = xf[nq + i];
        ++r;
    }
    MECH_CHECK(rk4(full, pf, u, xf, h, n) == 0 && rk4(red, pr, u, xr, h, n) == 0, "%s and %s integrate", full->name, red->name);
    r = 0;
    for (i = 0; i < nq; ++i) {
        int is_cyc = 0;
        for (j = 0; j < nc; ++j) is_cyc |= cyc[j] == i;
        if (is_cyc) continue;
        worst = fmax(worst, fabs(xr[r] - xf[i]));
        worst = fmax(worst, fabs(xr[r + red->nx / 2] - xf[nq + i]));
        ++r;
    }
    MECH_CHECK(red->outputs(t_end, xr, u, pr, y) == EOM_OK, "%s outputs", red->name);
    *rate_diff = 0.0;
    for (i = 0; i < nc; ++i) *rate_diff = fmax(*rate_diff, fabs(y[i] - xf[nq + cyc[i]]) / fmax(1.0, fabs(xf[nq + cyc[i]])));
    return worst;
}

static void set_top_C(void *p, const double *C)
{
    ((top_routh_params *)p)->Cpsi = C[0];
    ((top_routh_params *)p)->Cphi = C[1];
}

static void set_rpend_C(void *p, const double *C) { ((rpend_routh_params *)p)->C = C[0]; }

static void set_turn_C(void *p, const double *C) { ((turn_routh_params *)p)->C = C[0]; }

static void set_co_C(void *p, const double *C) { ((co_routh_params *)p)->C = C[0]; }

static void set_co1_C(void *p, const double *C) { ((co1_routh_params *)p)->C = C[0]; }

static void check_against_full(const char *what, const eom_model *full, const void *pf, const eom_model *red, void *pr,
                               const double *u, const double *x0, int nc, const int *cyc,
                               void (*set_C)(void *, const double *), double h)
{
    double rate1, rate2;
    double d1 = compare_full(full, pf, red, pr, u, x0, nc, cyc, set_C, 2.0 * h, 2.0, &rate1);
    double d2 = compare_full(full, pf, red, pr, u, x0, nc, cyc, set_C, h, 2.0, &rate2);
    printf("%s: reduced vs full after 2 s, RK4 h = %g: %.2e, h = %g: %.2e (ratio %.1f); cyclic rates %.2e\n", what, 2.0 * h, d1,
           h, d2, d1 / d2, rate2);
    MECH_CHECK(d2 < 1e-9, "%s: remaining states differ by %.3g", what, d2);
    MECH_CHECK(rate2 < 1e-9, "%s: solved cyclic rates differ from the full model's by %.3g", what, rate2);
    /* the difference is the two discretizations' (RK4 does not keep the momentum, which is not a
     * linear invariant): it vanishes with h, at least as h^3.3, where a difference of the models
     * would stay */
    MECH_CHECK(d1 / d2 > 10.0, "%s: difference ratio %.3g: it does not vanish with h", what, d1 / d2);
}

/* The reduced energy is the full T + U: at a state of the full motion and at the reduced state
 * with the momenta it has; and the top's reduced simulation conserves it. */
static void check_energy(void)
{
    top_full_params pf;
    top_full_default_params(&pf);
    top_routh_params pr;
    top_routh_default_params(&pr);
    double xf[6] = {0.3, 0.9, -0.4, 0.7, -0.2, 25.0}, M[9], f[3], Tf, Uf, Tr, Ur, xr[2] = {0.9, -0.2}, drift[2], h;
    int j, s;
    top_full_mass_forcing(0.0, xf, NULL, &pf, M, f);
    pr.Cpsi = pr.Cphi = 0.0;
    for (j = 0; j < 3; ++j) {
        pr.Cpsi += M[0 * 3 + j] * xf[3 + j];
        pr.Cphi += M[2 * 3 + j] * xf[3 + j];
    }
    top_full_energy(0.0, xf, NULL, &pf, &Tf, &Uf);
    top_routh_energy(0.0, xr, NULL, &pr, &Tr, &Ur);
    MECH_CHECK(mech_close(Tr, Tf, 1e-13) && mech_close(Ur, Uf, 1e-13), "top energy: reduced T %.17g U %.17g, full T %.17g U %.17g",
               Tr, Ur, Tf, Uf);
    for (h = 2e-4; h > 0.9e-4; h /= 2.0) {
        double x[2] = {0.9, -0.2}, worst = 0.0, T0 = Tr, U0 = Ur, T, U;
        for (s = 0; s < 100; ++s) {
            MECH_CHECK(rk4(&top_routh_model, &pr, NULL, x, h, lround(0.05 / h)) == 0, "top_routh integrates");
            top_routh_energy(0.0, x, NULL, &pr, &T, &U);
            worst = fmax(worst, fabs(T + U - T0 - U0) / fabs(T0 + U0));
        }
        drift[h < 1.5e-4] = worst;
    }
    printf("top_routh energy: equals top_full's; relative drift over 5 s, RK4 h = 2e-4: %.2e, h = 1e-4: %.2e (ratio %.1f)\n",
           drift[0], drift[1], drift[0] / drift[1]);
    MECH_CHECK(drift[1] < 1e-9, "top_routh: T + U drifts by %.3g", drift[1]);
    MECH_CHECK(drift[0] / drift[1] > 10.0, "top_routh: drift ratio %.3g: it does not vanish with h as RK4's error",
               drift[0] / drift[1]);
}

static void check_jacobians(const eom_model *m)
{
    eom_difftest_options o;
    char text[128];
    eom_difftest_fd_defaults(&o);
    o.scale_x = 0.3;
    snprintf(text, sizeof text, "%s jac_x vs finite differences", m->name);
    mech_difftest(text, m, EOM_FN_JAC_X, 1, NULL, NULL, &o);
    if (m->nu > 0) {
        snprintf(text, sizeof text, "%s jac_u vs finite differences", m->name);
        mech_difftest(text, m, EOM_FN_JAC_U, 1, NULL, NULL, &o);
    }
}

int main(void)
{
    top_full_params tf;
    top_full_default_params(&tf);
    top_routh_params tr;
    top_routh_default_params(&tr);
    rpend_full_params rf;
    rpend_full_default_params(&rf);
    rpend_routh_params rr;
    rpend_routh_default_params(&rr);
    turn_full_params uf;
    turn_routh_params ur;
    const int top_cyc[2] = {0, 2}, rpend_cyc[1] = {2}, turn_cyc[1] = {1};
    const double turn_x0[4] = {0.8, 0.0, 0.3, 20.0};
    const double top_x0[6] = {0.0, 0.6, 0.0, 0.5, 0.0, 30.0}, rpend_x0[6] = {0.3, 0.7, 0.0, 0.4, 0.1, 25.0}, tau = 0.1;
    check_textbook_top();
    check_against_full("top (psi, phi cyclic)", &top_full_model, &tf, &top_routh_model, &tr, NULL, top_x0, 2, top_cyc, set_top_C,
                       1e-4);
    check_against_full("rpend (phi cyclic, torque and damper on theta)", &rpend_full_model, &rf, &rpend_routh_model, &rr, &tau,
                       rpend_x0, 1, rpend_cyc, set_rpend_C, 1e-3);
    turn_full_default_params(&uf);
    turn_routh_default_params(&ur);
    check_against_full("turn (phi cyclic, T linear in its rate, frame turning with t)", &turn_full_model, &uf, &turn_routh_model,
                       &ur, NULL, turn_x0, 1, turn_cyc, set_turn_C, 1e-3);
    {
        /* the CO rotor in SI units (M ~ 1e-46) and in units of 1: the same reduction */
        co_full_params cf;
        co_routh_params cr;
        co1_full_params c1f;
        co1_routh_params c1r;
        const int co_cyc[1] = {1};
        const double co_x0[4] = {0.7, 0.0, 0.3, 2.0};
        co_full_default_params(&cf);
        co_routh_default_params(&cr);
        co1_full_default_params(&c1f);
        co1_routh_default_params(&c1r);
        check_against_full("CO rotor in SI units (ph cyclic, M_ph,ph ~ 1e-46)", &co_full_model, &cf, &co_routh_model, &cr, NULL,
                           co_x0, 1, co_cyc, set_co_C, 1e-3);
        check_against_full("CO rotor in units of 1 (ph cyclic)", &co1_full_model, &c1f, &co1_routh_model, &c1r, NULL, co_x0, 1,
                           co_cyc, set_co1_C, 1e-3);
    }
    check_energy();
    check_bead();
    check_jacobians(&top_routh_model);
    check_jacobians(&rpend_routh_model);
    check_jacobians(&turn_routh_model);
    return mech_exit("routh");
}
