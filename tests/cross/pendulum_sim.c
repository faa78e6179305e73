/* pendulum_sim.c - a fixed-step simulation of the generated double pendulum with the runtime's RK4
 * (eom_erk_step on eom_rk_rk4) and symplectic Euler, from the model's default state, in eom_real.
 * The same source is compiled for the host and for a Cortex-M4F, run under QEMU; cross_run.sh
 * compares the two outputs with compare_runs.c.
 *
 * Output: a header line "# real NAME steps N every E h H", then for each method one line per
 * E steps, "METHOD k x[0] ... x[3]", at 9 significant digits for float and 17 for double (enough
 * to give the value back exactly), then "end".
 */
#include "double_pendulum.h"
#include "eom_erk.h"
#include "eom_symplectic.h"

#include <stdio.h>

enum { SIM_STEPS = 2000, SIM_EVERY = 100 };
#define SIM_H EOM_LIT(0.005)

static void print_state(const char *method, int k, const eom_real *x)
{
    const int digits = sizeof(eom_real) == sizeof(float) ? 9 : 17;
    int i;
    printf("%s %d", method, k);
    for (i = 0; i < DOUBLE_PENDULUM_NX; ++i) printf(" %.*g", digits, (double)x[i]);
    printf("\n");
}

/* SIM_STEPS steps of method ("rk4" or "symplectic") from the default state; EOM_OK or the step's
 * code. */
static int simulate(const char *method, const eom_system *sys, eom_real *work)
{
    eom_real x[DOUBLE_PENDULUM_NX];
    int i, k;
    for (i = 0; i < DOUBLE_PENDULUM_NX; ++i) x[i] = double_pendulum_x0[i];
    print_state(method, 0, x);
    for (k = 1; k <= SIM_STEPS; ++k) {
        const eom_real t = (eom_real)(k - 1) * SIM_H;
        int rc = method[0] == 'r' ? eom_erk_step(&eom_rk_rk4, sys, t, SIM_H, x, NULL, work, NULL)
                                  : eom_symplectic_euler_step(sys, t, SIM_H, x, work, NULL);
        if (rc != EOM_OK) {
            printf("%s failed at step %d: code %d\n", method, k, rc);
            return rc;
        }
        if (k % SIM_EVERY == 0) print_state(method, k, x);
    }
    return EOM_OK;
}

int main(void)
{
    static eom_real work[5 * DOUBLE_PENDULUM_NX]; /* RK4: (4 stages + 1) nx; symplectic Euler: 2 nx */
    static const eom_real u[DOUBLE_PENDULUM_NU] = {0};
    double_pendulum_params p;
    eom_system sys;
    double_pendulum_default_params(&p);
    sys.model = &double_pendulum_model;
    sys.params = &p;
    sys.u = u;
    if (eom_erk_work_size(&eom_rk_rk4, DOUBLE_PENDULUM_NX) > sizeof work / sizeof work[0] ||
        eom_symplectic_euler_work_size(&double_pendulum_model) > sizeof work / sizeof work[0]) {
        printf("workspace too small\n");
        return 1;
    }
    printf("# real %s steps %d every %d h %.9g\n", EOM_REAL_NAME, SIM_STEPS, SIM_EVERY, (double)SIM_H);
    if (simulate("rk4", &sys, work) != EOM_OK || simulate("symplectic", &sys, work) != EOM_OK)
        return 1;
    printf("end\n");
    return 0;
}
