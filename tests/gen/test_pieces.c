/* A jac_x large enough to be emitted in pieces (the columns of the bracket G as one function cut
 * into piece functions that share a workspace, gen/emit/emit.cpp and function_splitter.h) must
 * still be the Jacobian of the rhs: checked against central differences, and
 * the model's energy must be conserved by the rhs it belongs to (d(T+U)/dt = 0 along xdot); its
 * mass_forcing's M (the Newton-Euler spelling, as every model beyond kNestedMaxCoordinates that
 * has the residual; in pieces at this size) must be the Hessian of T in the rates. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "eom_difftest.h"
#include "nlink_planar_20.h"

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
    enum { NX = 2 * NLINK_PLANAR_20_NQ, POINTS = 40 };
    nlink_planar_20_params p;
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

/* M of mass_forcing against the kinetic energy, which is quadratic in qdot: by polarization,
 * M_ij = T(e_i + e_j) - T(e_i) - T(e_j) + T(0) at unit rates e_i, exactly up to rounding. T comes
 * from the Lagrangian derivation's sum over the masses, mass_forcing's M from the Newton-Euler
 * residual differentiated by the accelerations (the spelling a model of this size takes), so the
 * two are independent. Relative to the largest |M_ij|, at random q. */
static int mass_matrix_matches_energy(const eom_model *m)
{
    enum { N = NLINK_PLANAR_20_NQ, NX = 2 * N, POINTS = 10 };
    nlink_planar_20_params p;
    static double M[N * N], f[N], T[N][N];
    double x[NX], T0, U, worst = 0.0;
    unsigned seed = 777u;
    int k, i, j;
    m->default_params(&p);
    for (k = 0; k < POINTS; ++k) {
        double largest = 0.0;
        for (i = 0; i < N; ++i) {
            seed = seed * 1103515245u + 12345u;
            x[i] = 2.0 * ((double)(seed >> 8 & 0xffff) / 65535.0 - 0.5);
            x[N + i] = 0.0;
        }
        if (m->mass_forcing(0.0, x, m->u0, &p, M, f) != EOM_OK || m->energy(0.0, x, m->u0, &p, &T0, &U) != EOM_OK)
            return 0;
        for (i = 0; i < N; ++i)
            for (j = 0; j <= i; ++j) {
                x[N + i] += 1.0;
                x[N + j] += 1.0;
                if (m->energy(0.0, x, m->u0, &p, &T[i][j], &U) != EOM_OK)
                    return 0;
                x[N + i] = x[N + j] = 0.0;
            }
        for (i = 0; i < N * N; ++i)
            if (fabs(M[i]) > largest)
                largest = fabs(M[i]);
        for (i = 0; i < N; ++i)
            for (j = 0; j <= i; ++j) {
                /* T[i][i] = T(2 e_i) = 4 T(e_i) - 3 T(0) */
                double Ti = (T[i][i] - T0) / 4.0 + T0, Tj = (T[j][j] - T0) / 4.0 + T0;
                double want = i == j ? 2.0 * (Ti - T0) : T[i][j] - Ti - Tj + T0;
                double err = fabs(M[i * N + j] - want) / largest;
                if (err > worst)
                    worst = err;
                if (fabs(M[i * N + j] - M[j * N + i]) > 0.0)
                    return 0;
            }
    }
    printf("%s: mass_forcing's M against the polarized kinetic energy at %d points: worst %.2g of max |M|\n", m->name,
           POINTS, worst);
    return worst < 1e-12;
}

int main(void)
{
    const eom_model *m = &nlink_planar_20_model;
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
    if (!mass_matrix_matches_energy(m)) {
        fprintf(stderr, "%s: mass_forcing's M differs from the kinetic energy's\n", m->name);
        failed = 1;
    }
    if (!energy_is_conserved(m)) {
        fprintf(stderr, "%s: the rhs does not conserve T + U\n", m->name);
        failed = 1;
    }
    return failed;
}
