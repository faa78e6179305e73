/* A jac_x large enough to be emitted in pieces (one function per column of the bracket G, see
 * gen/emit.cpp) must still be the Jacobian of the rhs: checked against central differences, and
 * the model's energy must be conserved by the rhs it belongs to (d(T+U)/dt = 0 along xdot). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "eom_difftest.h"
#include "nlink_planar_15.h"

static double energy(const eom_model *m, const double *x, const void *p)
{
    double T, U;
    if (m->energy(0.0, x, m->u0, p, &T, &U) != EOM_OK)
        exit(1);
    return T + U;
}

/* d(T+U)/dt = sum_i dE/dx_i xdot_i must vanish along the rhs (no forces do work): checked by
 * central differences along xdot, relative to the sum of the magnitudes of the terms. T and U
 * come from the Lagrangian derivation, the rhs from whichever spelling the generator chose (on
 * this chain the Newton-Euler one), so this is an independent check of the accelerations. */
static int energy_is_conserved(const eom_model *m)
{
    enum { NX = 2 * NLINK_PLANAR_15_NQ, POINTS = 40 };
    nlink_planar_15_params p;
    double x[NX], xdot[NX], xp[NX], xm[NX], worst = 0.0;
    const double h = 1e-6;
    unsigned seed = 4242u;
    int k, i, j;
    m->default_params(&p);
    for (k = 0; k < POINTS; ++k) {
        double dE, terms = 0.0;
        for (i = 0; i < NX; ++i) {
            seed = seed * 1103515245u + 12345u;
            x[i] = m->x0[i] + 1.6 * ((double)(seed >> 8 & 0xffff) / 65535.0 - 0.5);
        }
        if (m->rhs(0.0, x, m->u0, &p, xdot) != EOM_OK)
            return 0;
        for (i = 0; i < NX; ++i) {
            xp[i] = x[i] + h * xdot[i];
            xm[i] = x[i] - h * xdot[i];
        }
        dE = (energy(m, xp, &p) - energy(m, xm, &p)) / (2.0 * h);
        for (j = 0; j < NX; ++j) {
            double e_plus, e_minus;
            for (i = 0; i < NX; ++i)
                xp[i] = xm[i] = x[i];
            xp[j] += h * xdot[j];
            xm[j] -= h * xdot[j];
            e_plus = energy(m, xp, &p);
            e_minus = energy(m, xm, &p);
            terms += fabs(e_plus - e_minus) / (2.0 * h);
        }
        if (fabs(dE) / terms > worst)
            worst = fabs(dE) / terms;
    }
    printf("%s: d(T+U)/dt along the rhs at %d points: worst %.2g of the sum of its terms\n", m->name,
           POINTS, worst);
    return worst < 1e-6;
}

int main(void)
{
    const eom_model *m = &nlink_planar_15_model;
    eom_difftest_options o;
    eom_difftest_report r;
    size_t len = eom_difftest_work_size(m);
    double *work = malloc(sizeof(double) * len);
    int rc, failed = 0;
    if (!work) return 1;
    eom_difftest_fd_defaults(&o);
    o.points = 40;
    o.scale_x = 0.8;
    rc = eom_difftest_fd(m, EOM_FN_JAC_X, NULL, NULL, &o, work, len, &r);
    if (rc != EOM_OK || !r.pass) {
        eom_difftest_print(stderr, m, &o, &r, work, len);
        failed = 1;
    } else {
        printf("%s: pieced jac_x matches central differences at %d points (%ld entries), worst %s rel err %.2g\n",
               m->name, r.points, r.compared, r.worst_name, r.worst_rel_err);
    }
    free(work);
    if (!energy_is_conserved(m)) {
        fprintf(stderr, "%s: the rhs does not conserve T + U\n", m->name);
        failed = 1;
    }
    return failed;
}
