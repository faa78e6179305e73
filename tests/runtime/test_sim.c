/* test_sim.c - the simulation driver and the CSV writer.
 *   - the CSV header and rows: what is sampled (every N steps, t0 and t_end always), values that
 *     round-trip exactly (%.17g) and equal a run of the bare stepper, outputs equal to the
 *     exam's formulas evaluated on the row's own state;
 *   - a last partial step lands exactly on t_end;
 *   - overrides by name change the run as the analytic solution says;
 *   - a run restarts from x0, and a caller-provided block works like eom_sim_create. */
#include "eom_csv.h"
#include "eom_sim.h"
#include "eom_stepper.h"
#include "oscillator.h"
#include "tank.h"
#include "test_util.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

enum { MAX_ROWS = 64, MAX_COLS = 8 };

typedef struct table {
    char header[256];
    int rows, cols;
    double v[MAX_ROWS][MAX_COLS];
} table;

/* The driver's time grid, t_k = t0 + k h with t0 = 0. The volatile keeps the compiler from
 * rewriting k * h across loop iterations (clang -O2 turned 0.1 * (k + 1) - 0.1 * k into steps
 * that differ from the driver's in the last bit), so that the comparisons below can be exact. */
static double grid(int k, double h)
{
    volatile double hv = h;
    return (double)k * hv;
}

/* Runs sim into a temporary file and parses it back. */
static int run_to_table(eom_sim *sim, const eom_sim_span *span, table *tab)
{
    FILE *f = tmpfile();
    eom_csv csv;
    char line[1024];
    int rc;
    if (f == NULL)
        return -1;
    eom_csv_init(&csv, f);
    rc = eom_sim_run(sim, span, eom_csv_observer, &csv);
    rewind(f);
    tab->rows = tab->cols = 0;
    tab->header[0] = '\0';
    if (fgets(tab->header, sizeof tab->header, f) != NULL)
        tab->header[strcspn(tab->header, "\n")] = '\0';
    while (tab->rows < MAX_ROWS && fgets(line, sizeof line, f) != NULL) {
        char *p = line, *end;
        int c = 0;
        while (c < MAX_COLS) {
            tab->v[tab->rows][c++] = strtod(p, &end);
            if (*end != ',')
                break;
            p = end + 1;
        }
        tab->cols = c;
        tab->rows++;
    }
    fclose(f);
    return rc;
}

static void test_csv_oscillator(void)
{
    const eom_model *osc = test_model("oscillator");
    eom_sim sim;
    eom_sim_span span = {0.0, 1.0, 0.1, 3};
    table tab;
    oscillator_params p;
    eom_stepper s;
    eom_system sys;
    double work[16], x[2] = {1.0, 0.0};
    int k, row = 1;
    if (osc == NULL || eom_sim_create(&sim, osc, &eom_method_rk4) != EOM_OK)
        return;
    CHECK(run_to_table(&sim, &span, &tab) == EOM_OK, "%s", sim.message);
    CHECK(strcmp(tab.header, "t,y,v,energy") == 0, "header '%s'", tab.header);
    /* 10 steps, every 3rd: t = 0, 0.3, 0.6, 0.9 and the end 1.0. */
    CHECK(tab.rows == 5 && tab.cols == 4, "%d rows of %d columns", tab.rows, tab.cols);
    CHECK(tab.v[0][0] == 0.0 && tab.v[0][1] == 1.0 && tab.v[0][2] == 0.0 && tab.v[0][3] == 0.5,
          "first row");
    CHECK(tab.v[4][0] == 1.0, "last row at t = %.17g", tab.v[4][0]);

    /* Same numbers as the bare stepper, bit for bit, and close to cos/sin. */
    oscillator_default_params(&p);
    sys.model = osc;
    sys.params = &p;
    sys.u = NULL;
    eom_stepper_init(&s, &eom_method_rk4, &sys, work, 16);
    for (k = 1; k <= 10 && row < tab.rows; ++k) {
        eom_stepper_step(&s, grid(k - 1, 0.1), (k == 10 ? 1.0 : grid(k, 0.1)) - grid(k - 1, 0.1),
                         x);
        if (k % 3 == 0 || k == 10) {
            CHECK(tab.v[row][1] == x[0] && tab.v[row][2] == x[1],
                  "row %d: (%.17g, %.17g) vs stepper (%.17g, %.17g)", row, tab.v[row][1],
                  tab.v[row][2], x[0], x[1]);
            CHECK(fabs(tab.v[row][1] - cos(tab.v[row][0])) < 1e-6 &&
                      fabs(tab.v[row][2] + sin(tab.v[row][0])) < 1e-6,
                  "row %d far from the analytic solution", row);
            CHECK(tab.v[row][3] == 0.5 * (x[0] * x[0] + x[1] * x[1]), "energy column, row %d", row);
            ++row;
        }
    }
    eom_sim_destroy(&sim);
}

static void test_csv_tank_outputs(void)
{
    const eom_model *tank = test_model("tank");
    eom_sim sim;
    eom_sim_span span = {0.0, 5.0, 0.5, 1};
    table tab;
    tank_params p;
    int r;
    if (tank == NULL || eom_sim_create(&sim, tank, &eom_method_heun3) != EOM_OK)
        return;
    CHECK(eom_sim_set_input(&sim, "u", 0.7) == EOM_OK, "%s", sim.message);
    CHECK(run_to_table(&sim, &span, &tab) == EOM_OK, "%s", sim.message);
    CHECK(strcmp(tab.header, "t,h,T,Tc,outflow,heat") == 0, "header '%s'", tab.header);
    CHECK(tab.rows == 11 && tab.cols == 6, "%d rows of %d columns", tab.rows, tab.cols);
    tank_default_params(&p);
    for (r = 0; r < tab.rows; ++r) {
        const double *v = tab.v[r];
        /* outflow = C u sqrt(h), heat = G h (T - Tc), from the exam */
        CHECK(test_close(v[4], p.C * 0.7 * sqrt(v[1]), 1e-14) &&
                  test_close(v[5], p.G * v[1] * (v[2] - v[3]), 1e-12),
              "row %d outputs %.17g %.17g", r, v[4], v[5]);
    }
    /* With the valve opened the level falls: outflow 2.8 > inflow 2 at h = 1. */
    CHECK(tab.v[10][1] < 1.0, "level %.17g did not fall", tab.v[10][1]);
    eom_sim_destroy(&sim);
}

static void test_partial_last_step_and_edges(void)
{
    const eom_model *osc = test_model("oscillator");
    eom_sim sim;
    eom_sim_span span = {0.0, 1.05, 0.1, 1};
    table tab;
    oscillator_params p;
    eom_stepper s;
    eom_system sys;
    double work[16], x[2] = {1.0, 0.0};
    int k;
    if (osc == NULL || eom_sim_create(&sim, osc, &eom_method_midpoint) != EOM_OK)
        return;
    CHECK(run_to_table(&sim, &span, &tab) == EOM_OK, "%s", sim.message);
    CHECK(tab.rows == 12 && tab.v[11][0] == 1.05 && sim.t == 1.05, "%d rows, last at %.17g",
          tab.rows, tab.v[tab.rows - 1][0]);
    CHECK(sim.stepper.stats.steps == 11 && sim.stepper.stats.rhs_calls == 22,
          "%lu steps, %lu rhs calls", sim.stepper.stats.steps, sim.stepper.stats.rhs_calls);
    oscillator_default_params(&p);
    sys.model = osc;
    sys.params = &p;
    sys.u = NULL;
    eom_stepper_init(&s, &eom_method_midpoint, &sys, work, 16);
    for (k = 0; k < 10; ++k)
        eom_stepper_step(&s, grid(k, 0.1), grid(k + 1, 0.1) - grid(k, 0.1), x);
    eom_stepper_step(&s, grid(10, 0.1), 1.05 - grid(10, 0.1), x);
    CHECK(sim.x[0] == x[0] && sim.x[1] == x[1], "partial step: %.17g vs %.17g", sim.x[0], x[0]);

    /* t_end = t0: one row. A span that is a multiple of h up to rounding (0.3 / 0.1 =
     * 2.9999999999999996) takes 3 steps, not 4. */
    span.t_end = 0.0;
    CHECK(run_to_table(&sim, &span, &tab) == EOM_OK && tab.rows == 1, "%d rows", tab.rows);
    span.t_end = 0.3;
    CHECK(run_to_table(&sim, &span, &tab) == EOM_OK && tab.rows == 4 && tab.v[3][0] == 0.3,
          "%d rows for 0.3 / 0.1", tab.rows);
    eom_sim_destroy(&sim);
}

static void test_overrides(void)
{
    const eom_model *osc = test_model("oscillator"), *tank = test_model("tank");
    eom_sim sim;
    eom_sim_span span = {0.0, 1.0, 0.001, 1000};
    double w0, *block;
    size_t need;
    int rc;
    if (osc == NULL || tank == NULL || eom_sim_create(&sim, osc, &eom_method_rk4) != EOM_OK)
        return;
    /* y(0) = 0.5, v(0) = 1, w0 = 2: y = 0.5 cos 2t + 0.5 sin 2t. */
    CHECK(eom_sim_assign(&sim, EOM_SIM_PARAM, "w0=2") == EOM_OK, "%s", sim.message);
    CHECK(eom_sim_set_x0(&sim, "y", 0.5) == EOM_OK && eom_sim_set_x0(&sim, "v", 1.0) == EOM_OK,
          "%s", sim.message);
    CHECK(eom_sim_get_param(&sim, "w0", &w0) == EOM_OK && w0 == 2.0, "w0 = %g", w0);
    rc = eom_sim_run(&sim, &span, NULL, NULL);
    CHECK(rc == EOM_OK && fabs(sim.x[0] - (0.5 * cos(2.0) + 0.5 * sin(2.0))) < 1e-11,
          "y(1) = %.17g, exact %.17g", sim.x[0], 0.5 * cos(2.0) + 0.5 * sin(2.0));
    /* A second run starts again from the (overridden) x0. */
    {
        double first = sim.x[0];
        CHECK(eom_sim_run(&sim, &span, NULL, NULL) == EOM_OK && sim.x[0] == first, "rerun");
    }
    eom_sim_destroy(&sim);

    /* Caller-provided block of exactly the queried size. With no inflow and no coolant the tank
     * level follows dh/dt = -C u sqrt(h) / (rho A): sqrt(h) = 1 - C u t / (2 rho A). */
    need = eom_sim_work_size(tank, &eom_method_rk4);
    block = malloc(need * sizeof *block);
    CHECK(block != NULL, "out of memory");
    if (block == NULL)
        return;
    CHECK(eom_sim_init(&sim, tank, &eom_method_rk4, block, need) == EOM_OK, "%s", sim.message);
    CHECK(eom_sim_assign(&sim, EOM_SIM_INPUT, "w1=0") == EOM_OK &&
              eom_sim_assign(&sim, EOM_SIM_INPUT, "w3=0") == EOM_OK &&
              eom_sim_assign(&sim, EOM_SIM_PARAM, "C=40") == EOM_OK,
          "%s", sim.message);
    span.t_end = 10.0;
    span.h = 0.01;
    rc = eom_sim_run(&sim, &span, NULL, NULL);
    {
        double r = 1.0 - 40.0 * 0.5 * 10.0 / (2.0 * 1000.0 * 0.5);
        CHECK(rc == EOM_OK && fabs(sim.x[0] - r * r) < 1e-10, "h(10) = %.17g, exact %.17g",
              sim.x[0], r * r);
    }
    CHECK(sim.owned == NULL, "caller's block marked as owned");
    eom_sim_destroy(&sim); /* harmless on a caller's block */
    free(block);
}

int main(void)
{
    test_csv_oscillator();
    test_csv_tank_outputs();
    test_partial_last_step_and_edges();
    test_overrides();
    return test_exit_status("runtime_sim");
}
