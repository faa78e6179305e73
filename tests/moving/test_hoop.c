/* test_hoop.c - a bead on a hoop that turns at constant Omega about the vertical, written in the
 * hoop's turning base (tests/moving/hoop.def: hoop_l by Lagrange, x = [theta, theta_dot]; hoop_k
 * by Kane with the speed w = R theta_dot), against the analytic solution:
 *   theta_dd = (Omega^2 cos(theta) - g/R) sin(theta)      at random states, within 1e-12;
 *   T = m (R^2 theta_dot^2 + Omega^2 R^2 sin^2(theta)) / 2 (relative to inertial space) and
 *   U = -m g R cos(theta) of the energy function, within 1e-12;
 *   the Jacobi integral h = m R^2 theta_dot^2 / 2 - m Omega^2 R^2 sin^2(theta) / 2 - m g R cos(theta)
 *   conserved along a 10 s run of the runtime's RK4: relative drift below 1e-8 at step 1e-2, and
 *   about 2^4 times smaller at half the step (fourth order), while T + U, which the turning hoop
 *   works on, changes by more than 1e-2 of itself. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "eom_model.h"
#include "eom_stepper.h"
#include "hoop_k.h"
#include "hoop_l.h"
#include "mech_util.h"

typedef struct hoop {
    const eom_model *m;
    double p[8];
    double R, mass, g, Omega;
    double scale; /* the speed state is scale * theta_dot */
} hoop;

static double param(const hoop *h, const char *name)
{
    int i;
    for (i = 0; i < h->m->np; ++i)
        if (strcmp(h->m->param_names[i], name) == 0)
            return *(const double *)((const char *)h->p + h->m->param_offsets[i]);
    MECH_CHECK(0, "%s has no parameter %s", h->m->name, name);
    return 0.0;
}

static void load(hoop *h, const eom_model *m, int speed_is_arc)
{
    h->m = m;
    MECH_CHECK(m->params_size <= sizeof h->p && m->nx == 2, "%s: shapes", m->name);
    m->default_params(h->p);
    h->R = param(h, "R");
    h->mass = param(h, "m");
    h->g = param(h, "g");
    h->Omega = param(h, "Omega");
    h->scale = speed_is_arc ? h->R : 1.0;
}

static double jacobi(const hoop *h, const double *x)
{
    double th = x[0], thd = x[1] / h->scale, R = h->R, m = h->mass, W = h->Omega;
    return m * R * R * thd * thd / 2 - m * W * W * R * R * sin(th) * sin(th) / 2 - m * h->g * R * cos(th);
}

static void check_states(const hoop *h)
{
    double worst = 0.0, worst_e = 0.0;
    unsigned long seed = 12345;
    int k;
    for (k = 0; k < 50; ++k) {
        double x[2], xdot[2], T, U, th, thd, dd, R = h->R, m = h->mass, W = h->Omega;
        int rc;
        seed = seed * 6364136223846793005ul + 1442695040888963407ul;
        th = -3.0 + 6.0 * (double)(seed >> 11) / 9007199254740992.0;
        seed = seed * 6364136223846793005ul + 1442695040888963407ul;
        thd = -2.0 + 4.0 * (double)(seed >> 11) / 9007199254740992.0;
        x[0] = th;
        x[1] = h->scale * thd;
        rc = h->m->rhs(0.0, x, NULL, h->p, xdot);
        if (rc == EOM_OK)
            rc = h->m->energy(0.0, x, NULL, h->p, &T, &U);
        MECH_CHECK(rc == EOM_OK, "%s rc %d", h->m->name, rc);
        dd = (W * W * cos(th) - h->g / R) * sin(th);
        worst = fmax(worst, fabs(xdot[0] - thd) / fmax(1.0, fabs(thd)));
        worst = fmax(worst, fabs(xdot[1] / h->scale - dd) / fmax(1.0, fabs(dd)));
        worst_e = fmax(worst_e, fabs(T - m * (R * R * thd * thd + W * W * R * R * sin(th) * sin(th)) / 2));
        worst_e = fmax(worst_e, fabs(U + m * h->g * R * cos(th)));
    }
    printf("%s: theta_dd against the analytic one: %.2g; T, U: %.2g\n", h->m->name, worst, worst_e);
    MECH_CHECK(worst < 1e-12, "%s: theta_dd differs by %.3g", h->m->name, worst);
    MECH_CHECK(worst_e < 1e-12, "%s: T or U differ by %.3g", h->m->name, worst_e);
}

/* The largest relative change of the Jacobi integral, and of T + U, over 10 s at step dt. */
static void run(const hoop *h, double dt, double *drift, double *energy_change)
{
    eom_system sys;
    eom_stepper s;
    size_t len = eom_stepper_work_size(&eom_method_rk4, h->m);
    double *w = malloc(len * sizeof *w), x[2], J0, E0, T, U;
    long k, n = lround(10.0 / dt);
    int rc;
    *drift = *energy_change = -1.0;
    MECH_CHECK(len > 0 && w != NULL, "%s workspace", h->m->name);
    if (!w || len == 0) {
        free(w);
        return;
    }
    x[0] = h->m->x0[0];
    x[1] = h->m->x0[1];
    sys.model = h->m;
    sys.params = h->p;
    sys.u = NULL;
    rc = eom_stepper_init(&s, &eom_method_rk4, &sys, w, len);
    if (rc == EOM_OK)
        rc = h->m->energy(0.0, x, NULL, h->p, &T, &U);
    MECH_CHECK(rc == EOM_OK, "%s: init rc %d", h->m->name, rc);
    J0 = jacobi(h, x);
    E0 = T + U;
    *drift = *energy_change = 0.0;
    for (k = 0; k < n && rc == EOM_OK; ++k) {
        rc = eom_stepper_step(&s, (double)k * dt, dt, x);
        if (rc == EOM_OK)
            rc = h->m->energy((double)(k + 1) * dt, x, NULL, h->p, &T, &U);
        MECH_CHECK(rc == EOM_OK, "%s: step %ld rc %d", h->m->name, k, rc);
        *drift = fmax(*drift, fabs(jacobi(h, x) - J0) / fabs(J0));
        *energy_change = fmax(*energy_change, fabs(T + U - E0) / fabs(E0));
    }
    free(w);
}

static void check_jacobi(const hoop *h)
{
    double d1, d2, e1, e2;
    run(h, 1e-2, &d1, &e1);
    run(h, 5e-3, &d2, &e2);
    printf("%s: Jacobi integral drift over 10 s %.3g (h = 1e-2), %.3g (h = 5e-3), ratio %.1f; T + U changes by %.3g\n",
           h->m->name, d1, d2, d1 / d2, e1);
    MECH_CHECK(d1 >= 0.0 && d1 < 1e-8, "%s: drift %.3g", h->m->name, d1);
    MECH_CHECK(d1 / d2 > 10.0 && d1 / d2 < 24.0, "%s: drift ratio %.3g, expected about 16", h->m->name, d1 / d2);
    MECH_CHECK(e1 > 1e-2, "%s: T + U changes by only %.3g", h->m->name, e1);
}

int main(void)
{
    hoop l, k;
    load(&l, &hoop_l_model, 0);
    load(&k, &hoop_k_model, 1);
    check_states(&l);
    check_states(&k);
    check_jacobi(&l);
    check_jacobi(&k);
    return mech_exit("moving_hoop");
}
