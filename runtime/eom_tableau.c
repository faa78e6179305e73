/* eom_tableau.c - the Butcher tableaus. Entries are written as exact fractions where the compiler
 * rounds them once; the nodes c are stored, not derived, so that a typo shows in
 * eom_rk_tableau_check instead of silently changing the method. */
#include "eom_tableau.h"
#include "eom_model.h"

#include <math.h>
#include <stddef.h>

/* clang-format off: the tables are laid out as matrices */
static const double euler_a[1] = {0.0};
static const double euler_b[1] = {1.0};
static const double euler_c[1] = {0.0};
const eom_rk_tableau eom_rk_euler = {"euler", 1, 1, euler_a, euler_b, euler_c, NULL, 0};

/* Modified Euler: an Euler half step to the midpoint, then the full step with its slope. */
static const double midpoint_a[4] = {0.0, 0.0, 0.5, 0.0};
static const double midpoint_b[2] = {0.0, 1.0};
static const double midpoint_c[2] = {0.0, 0.5};
const eom_rk_tableau eom_rk_midpoint = {"midpoint", 2,          2,    midpoint_a,
                                        midpoint_b, midpoint_c, NULL, 0};

/* Heun's third-order method as in the exam: c = (0, 1/3, 2/3), a21 = 1/3, a32 = 2/3,
 * b = (1/4, 0, 3/4). Its stability function is 1 + s + s^2/2 + s^3/6. */
static const double heun3_a[9] = {0.0, 0.0, 0.0, 1.0 / 3.0, 0.0, 0.0, 0.0, 2.0 / 3.0, 0.0};
static const double heun3_b[3] = {0.25, 0.0, 0.75};
static const double heun3_c[3] = {0.0, 1.0 / 3.0, 2.0 / 3.0};
const eom_rk_tableau eom_rk_heun3 = {"heun3", 3, 3, heun3_a, heun3_b, heun3_c, NULL, 0};

static const double rk4_a[16] = {0.0, 0.0, 0.0, 0.0, 0.5, 0.0, 0.0, 0.0,
                                 0.0, 0.5, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0};
static const double rk4_b[4] = {1.0 / 6.0, 1.0 / 3.0, 1.0 / 3.0, 1.0 / 6.0};
static const double rk4_c[4] = {0.0, 0.5, 0.5, 1.0};
const eom_rk_tableau eom_rk_rk4 = {"rk4", 4, 4, rk4_a, rk4_b, rk4_c, NULL, 0};
/* Dormand-Prince 5(4): the seventh row is b (first same as last). */
static const double dopri5_a[49] = {
    0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
    1.0 / 5.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
    3.0 / 40.0, 9.0 / 40.0, 0.0, 0.0, 0.0, 0.0, 0.0,
    44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0, 0.0, 0.0, 0.0, 0.0,
    19372.0 / 6561.0, -25360.0 / 2187.0, 64448.0 / 6561.0, -212.0 / 729.0, 0.0, 0.0, 0.0,
    9017.0 / 3168.0, -355.0 / 33.0, 46732.0 / 5247.0, 49.0 / 176.0, -5103.0 / 18656.0, 0.0, 0.0,
    35.0 / 384.0, 0.0, 500.0 / 1113.0, 125.0 / 192.0, -2187.0 / 6784.0, 11.0 / 84.0, 0.0};
static const double dopri5_b[7] = {35.0 / 384.0, 0.0, 500.0 / 1113.0, 125.0 / 192.0,
                                   -2187.0 / 6784.0, 11.0 / 84.0, 0.0};
static const double dopri5_bhat[7] = {5179.0 / 57600.0, 0.0, 7571.0 / 16695.0, 393.0 / 640.0,
                                      -92097.0 / 339200.0, 187.0 / 2100.0, 1.0 / 40.0};
static const double dopri5_c[7] = {0.0, 1.0 / 5.0, 3.0 / 10.0, 4.0 / 5.0, 8.0 / 9.0, 1.0, 1.0};
const eom_rk_tableau eom_rk_dopri5 = {"dopri5", 7, 5, dopri5_a, dopri5_b, dopri5_c, dopri5_bhat, 4};
const double eom_rk_dopri5_dense[7] = {
    -12715105075.0 / 11282082432.0, 0.0, 87487479700.0 / 32700410799.0,
    -10690763975.0 / 1880347072.0, 701980252875.0 / 199316789632.0,
    -1453857185.0 / 822651844.0, 69997945.0 / 29380423.0};

static const double ie_a[1] = {1.0};
static const double ie_b[1] = {1.0};
static const double ie_c[1] = {1.0};
const eom_rk_tableau eom_rk_implicit_euler = {"implicit-euler", 1, 1, ie_a, ie_b, ie_c, NULL, 0};

static const double trap_a[4] = {0.0, 0.0, 0.5, 0.5};
static const double trap_b[2] = {0.5, 0.5};
static const double trap_c[2] = {0.0, 1.0};
const eom_rk_tableau eom_rk_trapezoid = {"trapezoid", 2, 2, trap_a, trap_b, trap_c, NULL, 0};

static const double sdirk4_a[25] = {
    1.0 / 4.0, 0.0, 0.0, 0.0, 0.0,
    1.0 / 2.0, 1.0 / 4.0, 0.0, 0.0, 0.0,
    17.0 / 50.0, -1.0 / 25.0, 1.0 / 4.0, 0.0, 0.0,
    371.0 / 1360.0, -137.0 / 2720.0, 15.0 / 544.0, 1.0 / 4.0, 0.0,
    25.0 / 24.0, -49.0 / 48.0, 125.0 / 16.0, -85.0 / 12.0, 1.0 / 4.0};
static const double sdirk4_b[5] = {25.0 / 24.0, -49.0 / 48.0, 125.0 / 16.0, -85.0 / 12.0,
                                   1.0 / 4.0};
static const double sdirk4_bhat[5] = {59.0 / 48.0, -17.0 / 96.0, 225.0 / 32.0, -85.0 / 12.0, 0.0};
static const double sdirk4_c[5] = {1.0 / 4.0, 3.0 / 4.0, 11.0 / 20.0, 1.0 / 2.0, 1.0};
const eom_rk_tableau eom_rk_sdirk4 = {"sdirk4", 5, 4, sdirk4_a, sdirk4_b, sdirk4_c, sdirk4_bhat, 3};

/* sqrt(6) to 17 significant digits; the entries are the expressions of tableaus.txt. */
#define EOM_SQRT6 2.4494897427831780982
static const double radau5_a[9] = {
    (88.0 - 7.0 * EOM_SQRT6) / 360.0, (296.0 - 169.0 * EOM_SQRT6) / 1800.0,
    (-2.0 + 3.0 * EOM_SQRT6) / 225.0,
    (296.0 + 169.0 * EOM_SQRT6) / 1800.0, (88.0 + 7.0 * EOM_SQRT6) / 360.0,
    (-2.0 - 3.0 * EOM_SQRT6) / 225.0,
    (16.0 - EOM_SQRT6) / 36.0, (16.0 + EOM_SQRT6) / 36.0, 1.0 / 9.0};
static const double radau5_b[3] = {(16.0 - EOM_SQRT6) / 36.0, (16.0 + EOM_SQRT6) / 36.0,
                                   1.0 / 9.0};
static const double radau5_c[3] = {(4.0 - EOM_SQRT6) / 10.0, (4.0 + EOM_SQRT6) / 10.0, 1.0};
const eom_rk_tableau eom_rk_radau5 = {"radau5", 3, 5, radau5_a, radau5_b, radau5_c, NULL, 0};
/* clang-format on */

const eom_rk_tableau *const eom_rk_tableaus[] = {
    &eom_rk_euler,          &eom_rk_midpoint, &eom_rk_heun3,  &eom_rk_rk4,  &eom_rk_dopri5,
    &eom_rk_implicit_euler, &eom_rk_trapezoid, &eom_rk_sdirk4, &eom_rk_radau5};
const int eom_rk_tableaus_count = (int)(sizeof eom_rk_tableaus / sizeof eom_rk_tableaus[0]);

int eom_rk_tableau_is_diagonal(const eom_rk_tableau *tab)
{
    int i, j, s;
    if (tab == NULL || tab->a == NULL || tab->stages < 1)
        return 0;
    s = tab->stages;
    for (i = 0; i < s; ++i)
        for (j = i + 1; j < s; ++j)
            if (tab->a[i * s + j] != 0.0)
                return 0;
    return 1;
}

int eom_rk_tableau_is_explicit(const eom_rk_tableau *tab)
{
    int i, j, s;
    if (tab == NULL || tab->a == NULL || tab->stages < 1)
        return 0;
    s = tab->stages;
    for (i = 0; i < s; ++i)
        for (j = i; j < s; ++j)
            if (tab->a[i * s + j] != 0.0)
                return 0;
    return 1;
}

static int weights_sum_to_one(const double *w, int s, double tol)
{
    double sum = 0.0;
    int i;
    for (i = 0; i < s; ++i)
        sum += w[i];
    return fabs(sum - 1.0) <= tol;
}

int eom_rk_tableau_check(const eom_rk_tableau *tab, double tol)
{
    int i, j, s;
    if (tab == NULL || tab->stages < 1 || tab->order < 1 || tab->a == NULL || tab->b == NULL ||
        tab->c == NULL)
        return EOM_ERR_BAD_ARGUMENT;
    s = tab->stages;
    for (i = 0; i < s; ++i) {
        double row = 0.0;
        for (j = 0; j < s; ++j)
            row += tab->a[i * s + j];
        if (fabs(row - tab->c[i]) > tol)
            return EOM_ERR_BAD_ARGUMENT;
    }
    if (!weights_sum_to_one(tab->b, s, tol))
        return EOM_ERR_BAD_ARGUMENT;
    if (tab->bhat != NULL && (tab->order_hat < 1 || !weights_sum_to_one(tab->bhat, s, tol)))
        return EOM_ERR_BAD_ARGUMENT;
    return EOM_OK;
}
