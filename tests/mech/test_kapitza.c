/* test_kapitza.c - the explicitly time-dependent transform of model kapitza, by its physics:
 * with the pivot driven fast enough (A^2 w^2 > 2 g l, Kapitza's condition) the inverted pendulum
 * started 0.34 rad off the top stays within that angle of the top for 2 s; with the drive off
 * (A = 0) it falls through the bottom. A derivation that dropped the d/dt of the transform would
 * see no drive and fail the first check. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "eom_stepper.h"
#include "kapitza.h"
#include "mech_util.h"

/* Largest |q - pi| over [0, 2] s with RK4 at h = 2e-5 (200 steps per drive period). */
static double worst_offset(const kapitza_params *p)
{
    eom_system sys;
    eom_stepper s;
    size_t len = eom_stepper_work_size(&eom_method_rk4, &kapitza_model);
    double *w = malloc(len * sizeof *w), x[KAPITZA_NX] = {2.8, 0.0}, worst = 0.0;
    const double h = 2e-5;
    long k;
    int rc;
    if (w == NULL) return -1.0;
    sys.model = &kapitza_model;
    sys.params = p;
    sys.u = NULL;
    rc = eom_stepper_init(&s, &eom_method_rk4, &sys, w, len);
    for (k = 0; k < 100000 && rc == EOM_OK; ++k) {
        rc = eom_stepper_step(&s, (double)k * h, h, x);
        if (fabs(x[0] - 3.14159265358979323846) > worst) worst = fabs(x[0] - 3.14159265358979323846);
    }
    free(w);
    MECH_CHECK(rc == EOM_OK, "kapitza: step rc %d", rc);
    return worst;
}

int main(void)
{
    kapitza_params p;
    double driven, free_fall;
    kapitza_default_params(&p);
    MECH_CHECK(p.A * p.A * p.w * p.w > 2.0 * p.g * p.l, "default parameters must satisfy Kapitza's condition");
    driven = worst_offset(&p);
    p.A = 0.0;
    free_fall = worst_offset(&p);
    printf("kapitza: largest distance from the top over 2 s: %.3f rad driven, %.3f rad undriven\n", driven, free_fall);
    MECH_CHECK(driven >= 0.0 && driven < 3.14159265358979323846 - 2.8 + 0.05, "driven pendulum left the top: %.3f rad", driven);
    MECH_CHECK(free_fall > 2.0, "undriven pendulum did not fall: %.3f rad", free_fall);
    return mech_failures ? 1 : 0;
}
