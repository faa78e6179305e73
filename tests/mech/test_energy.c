/* test_energy.c - conservation of T + U for the conservative mechanical models, integrated with
 * the runtime's fixed-step classical RK4 through its stepper API: the heavy symmetric top (top),
 * the double pendulum without joint torques, and the helicopter with both rotors off. Over 10 s
 * the relative drift max_t |E(t) - E(0)| / |E(0)| must stay below 1e-8, and halving the step must
 * shrink it by about 2^4 (RK4 is fourth order), so a drift that is small for another reason
 * (a model whose energy does not move at all, or an integrator of another order) fails.
 * Energy is the generated m_energy; the trajectory the generated m_rhs. The same for a double
 * pendulum whose masses and inertia change with the angles (vm_energy of
 * tests/mech/variable_mass.def, without gravity, whose weight m(q) g has no potential): T is
 * conserved only if f has the terms of the changing masses and inertia. And the 8-body tree of
 * scripts/tree.sh (rigid bodies with full inertia hung by a ball joint, branches), so that the
 * script that writes bench/'s 40-body tree keeps writing a model that generates and conserves
 * energy. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "double_pendulum.h"
#include "eom_stepper.h"
#include "helicopter.h"
#include "mech_util.h"
#include "top.h"
#include "tree_8.h"
#include "vm_energy.h"

/* max over the steps of |E - E0| / |E0| for n = t_end / h steps from x0; -1 on failure. */
static double drift(const eom_method *method, const eom_model *m, const void *p, const double *u,
                    const double *x0, double h, double t_end)
{
    eom_system sys;
    eom_stepper s;
    size_t len = eom_stepper_work_size(method, m);
    double *w = malloc((len + (size_t)m->nx) * sizeof *w);
    double *x, T = 0.0, U = 0.0, E0, worst = 0.0;
    long k, n = lround(t_end / h);
    int rc;
    MECH_CHECK(len > 0 && w != NULL, "%s: %s workspace", m->name, method->name);
    if (w == NULL || len == 0) {
        free(w);
        return -1.0;
    }
    x = w + len;
    for (k = 0; k < m->nx; ++k)
        x[k] = x0[k];
    sys.model = m;
    sys.params = p;
    sys.u = u;
    rc = eom_stepper_init(&s, method, &sys, w, len);
    MECH_CHECK(rc == EOM_OK, "%s: eom_stepper_init rc %d", m->name, rc);
    rc = rc == EOM_OK ? m->energy(0.0, x, u, p, &T, &U) : rc;
    MECH_CHECK(rc == EOM_OK, "%s: energy rc %d", m->name, rc);
    E0 = T + U;
    for (k = 0; k < n && rc == EOM_OK; ++k) {
        double e;
        rc = eom_stepper_step(&s, (double)k * h, h, x);
        MECH_CHECK(rc == EOM_OK, "%s: step %ld (t = %g, h = %g) rc %d", m->name, k,
                   (double)k * h, h, rc);
        if (rc == EOM_OK)
            rc = m->energy((double)(k + 1) * h, x, u, p, &T, &U);
        e = fabs(T + U - E0) / fabs(E0);
        if (e > worst)
            worst = e;
    }
    MECH_CHECK(rc == EOM_OK && s.stats.steps == (unsigned long)n, "%s: %lu steps of %ld", m->name,
               s.stats.steps, n);
    free(w);
    return rc == EOM_OK ? worst : -1.0;
}

/* The drift at h and at h/2 over 10 s: the first below 1e-8, the ratio d(h) / d(h/2) in
 * [lo, hi]. */
static void check_model(const char *label, const eom_model *m, const void *p, const double *u,
                        const double *x0, double h, double lo, double hi)
{
    const double t_end = 10.0;
    double d1 = drift(&eom_method_rk4, m, p, u, x0, h, t_end);
    double d2 = drift(&eom_method_rk4, m, p, u, x0, h / 2.0, t_end);
    double ratio = d1 / d2;
    printf("%s: relative energy drift over %g s: %.3g (h = %g), %.3g (h = %g); ratio %.2f "
           "(observed order %.2f)\n",
           label, t_end, d1, h, d2, h / 2.0, ratio, log2(ratio));
    MECH_CHECK(d1 >= 0.0 && d1 < 1e-8, "%s: drift %.3g at h = %g", label, d1, h);
    MECH_CHECK(ratio > lo && ratio < hi, "%s: drift ratio %.3g when h halves, expected in (%g, %g)",
               label, ratio, lo, hi);
}

/* About 2^4: within a factor 1.5 of 16 (observed order between 3.4 and 4.6); neither a
 * third-order (8) nor a fifth-order (32) method passes. */
#define ORDER4_LO (16.0 / 1.5)
#define ORDER4_HI (16.0 * 1.5)

int main(void)
{
    {
        top_params p;
        top_default_params(&p);
        /* From theta = 0.6 the top nutates down to theta = 2.75 with psi_dot up to 20 rad/s:
         * h = 1e-3 drifts by 4e-7, so the step is 2.5e-4. */
        check_model("top (default x0)", &top_model, &p, NULL, top_x0, 2.5e-4, ORDER4_LO,
                    ORDER4_HI);
    }
    {
        double_pendulum_params p;
        const double u[2] = {0.0, 0.0};
        const double x1[4] = {1.2, -0.8, 0.5, 1.0};
        double_pendulum_default_params(&p);
        /* Large amplitude (nonlinear): the fourth-order energy error dominates. */
        check_model("double pendulum (x0 = 1.2, -0.8, 0.5, 1)", &double_pendulum_model, &p, u,
                    x1, 0.002, ORDER4_LO, ORDER4_HI);
        /* The default x0 (0.5, -0.3) swings gently, close to a linear oscillator, on which RK4's
         * energy error per step is O(h^6) (|R(i w h)|^2 = 1 - (w h)^6 / 72 + ...): the drift is
         * between fourth and fifth order there, ratio between 16 / 1.5 and 32 * 1.5. */
        check_model("double pendulum (default x0)", &double_pendulum_model, &p, u,
                    double_pendulum_x0, 0.004, ORDER4_LO, 32.0 * 1.5);
    }
    {
        helicopter_params p;
        const double u[2] = {0.0, 0.0};
        const double x1[6] = {0.3, 0.4, -0.5, 0.8, -1.2, 2.0};
        helicopter_default_params(&p);
        check_model("helicopter (rotors off)", &helicopter_model, &p, u, x1, 0.004, ORDER4_LO,
                    ORDER4_HI);
        p.m_f = 0.8;
        p.m_b = 0.6;
        check_model("helicopter (rotors off, m_f 0.8, m_b 0.6)", &helicopter_model, &p, u, x1,
                    0.004, ORDER4_LO, ORDER4_HI);

        /* The measurement can fail: the same start with the rotors on (they do work), and a
         * second-order method, whose drift only quarters when h halves. */
        {
            const double thrust[2] = {0.3, 0.2};
            double d = drift(&eom_method_rk4, &helicopter_model, &p, thrust, x1, 0.004, 10.0);
            double m1 = drift(&eom_method_midpoint, &helicopter_model, &p, u, x1, 0.004, 10.0);
            double m2 = drift(&eom_method_midpoint, &helicopter_model, &p, u, x1, 0.002, 10.0);
            printf("helicopter controls: with thrust (0.3, 0.2) N the energy changes by %.3g; "
                   "midpoint drifts %.3g, %.3g (ratio %.2f)\n",
                   d, m1, m2, m1 / m2);
            MECH_CHECK(d > 1e-2, "thrust does work, but T + U moved by only %.3g", d);
            MECH_CHECK(!(m1 / m2 > ORDER4_LO), "midpoint drift ratio %.3g passes as fourth order",
                       m1 / m2);
        }
    }
    {
        vm_energy_params p;
        vm_energy_default_params(&p);
        check_model("double pendulum with m(q), I(q) (vm_energy)", &vm_energy_model, &p, NULL,
                    vm_energy_x0, 0.002, ORDER4_LO, ORDER4_HI);
    }
    {
        tree_8_params p;
        tree_8_default_params(&p);
        check_model("8-body tree (scripts/tree.sh 1, default x0)", &tree_8_model, &p, NULL, tree_8_x0, 0.002,
                    ORDER4_LO, ORDER4_HI);
    }
    return mech_exit("mech_energy");
}
