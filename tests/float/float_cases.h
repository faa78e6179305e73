/* float_cases.h - what float_dump.c and float_compare.c share: sizes and the RK4 run. */
#ifndef FLOAT_CASES_H
#define FLOAT_CASES_H

#include "eom_model.h"

enum { FLOAT_CASES_MAX_NX = 64, FLOAT_CASES_MAX_PARAMS = 4096, FLOAT_CASES_STATES = 3, FLOAT_CASES_STEPS = 1000 };
#define FLOAT_CASES_STEP 1e-3 /* 1000 steps of 1 ms: one second of the double pendulum */

/* One classical RK4 step of h on m at t = 0, in the build's eom_real: the same loop in both. */
static int rk4_step(const eom_model *m, const void *p, const eom_real *u, eom_real h, eom_real *x)
{
    eom_real k[4][FLOAT_CASES_MAX_NX], y[FLOAT_CASES_MAX_NX];
    const eom_real c[4] = {EOM_LIT(0.0), EOM_LIT(0.5), EOM_LIT(0.5), EOM_LIT(1.0)};
    int s, i, status;
    for (s = 0; s < 4; ++s) {
        for (i = 0; i < m->nx; ++i) y[i] = s == 0 ? x[i] : x[i] + c[s] * h * k[s - 1][i];
        if ((status = m->rhs(EOM_LIT(0.0), y, u, p, k[s])) != EOM_OK) return status;
    }
    for (i = 0; i < m->nx; ++i)
        x[i] += h / EOM_LIT(6.0) * (k[0][i] + EOM_LIT(2.0) * k[1][i] + EOM_LIT(2.0) * k[2][i] + k[3][i]);
    return EOM_OK;
}

#endif
