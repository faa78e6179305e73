/* float_dump.c - the float side of float_compare: built with -DEOM_REAL_IS_FLOAT against the
 * models emitted with eomgen --real float. For every model of the registry and a few states (the
 * initial state and perturbed ones) it prints the state, the inputs and rhs, jac_x and jac_u
 * with every float in %.9g (which reads back exactly), then a fixed-step RK4 run of the double
 * pendulum. float_compare.c reads it and evaluates the double models at the same floats. */
#include <stdio.h>
#include <string.h>

#include "eom_model.h"
#include "float_cases.h"

/* State entry i of case s: the initial state, then two perturbations of a tenth of (1 + |x_i|)
 * with signs that differ between entries, so that no coordinate stays at a symmetric value. */
static double float_case_state(double x0, int i, int s)
{
    static const double sign[3] = {0.0, 1.0, -1.0};
    const double a = x0 < 0 ? -x0 : x0;
    return x0 + 0.1 * sign[s] * ((i + s) % 2 ? 1.0 : -0.7) * (1.0 + a);
}

static void print_array(const char *tag, int status, const float *v, int n)
{
    int i;
    printf("%s %d %d", tag, status, n);
    for (i = 0; i < n; ++i) printf(" %.9g", (double)v[i]);
    printf("\n");
}

int main(void)
{
    static union { double align; unsigned char bytes[FLOAT_CASES_MAX_PARAMS]; } p;
    float x[FLOAT_CASES_MAX_NX], J[FLOAT_CASES_MAX_NX * FLOAT_CASES_MAX_NX], B[FLOAT_CASES_MAX_NX * FLOAT_CASES_MAX_NX];
    float xdot[FLOAT_CASES_MAX_NX];
    int k, s, i;
    for (k = 0; k < eom_all_models_count; ++k) {
        const eom_model *m = eom_all_models[k];
        if (m->nx > FLOAT_CASES_MAX_NX || m->params_size > sizeof p.bytes || m->nu > FLOAT_CASES_MAX_NX) {
            printf("model %s too-large\n", m->name);
            return 1;
        }
        m->default_params(p.bytes);
        for (s = 0; s < FLOAT_CASES_STATES; ++s) {
            for (i = 0; i < m->nx; ++i) x[i] = (float)float_case_state((double)m->x0[i], i, s);
            printf("model %s %d\n", m->name, s);
            print_array("x", 0, x, m->nx);
            print_array("u", 0, m->u0 ? m->u0 : x, m->u0 ? m->nu : 0);
            print_array("rhs", m->rhs(0.0f, x, m->u0, p.bytes, xdot), xdot, m->nx);
            print_array("jac_x", m->jac_x(0.0f, x, m->u0, p.bytes, J), J, m->nx * m->nx);
            print_array("jac_u", m->jac_u ? m->jac_u(0.0f, x, m->u0, p.bytes, B) : 0, B, m->jac_u ? m->nx * m->nu : 0);
        }
        if (strcmp(m->name, "double_pendulum") == 0) {
            int status = EOM_OK;
            for (i = 0; i < m->nx; ++i) x[i] = m->x0[i];
            for (s = 0; s < FLOAT_CASES_STEPS && status == EOM_OK; ++s)
                status = rk4_step(m, p.bytes, m->u0, (float)FLOAT_CASES_STEP, x);
            print_array("simulation", status, x, m->nx);
        }
    }
    return 0;
}
