/* eom_tableau.c - the Butcher tableaus. Entries are written as exact fractions where the compiler
 * rounds them once; the nodes c are stored, not derived, so that a typo shows in
 * eom_rk_tableau_check instead of silently changing the method. */
#include "eom_tableau.h"
#include "eom_model.h"

#include <math.h>
#include <stddef.h>

static const double euler_a[1] = {0.0};
static const double euler_b[1] = {1.0};
static const double euler_c[1] = {0.0};
const eom_rk_tableau eom_rk_euler = {"euler", 1, 1, euler_a, euler_b, euler_c, NULL, 0};

/* Modified Euler: an Euler half step to the midpoint, then the full step with the midpoint slope. */
static const double midpoint_a[4] = {0.0, 0.0,
                                     0.5, 0.0};
static const double midpoint_b[2] = {0.0, 1.0};
static const double midpoint_c[2] = {0.0, 0.5};
const eom_rk_tableau eom_rk_midpoint = {"midpoint", 2, 2, midpoint_a, midpoint_b, midpoint_c, NULL, 0};

/* Heun's third-order method as in the exam: c = (0, 1/3, 2/3), a21 = 1/3, a32 = 2/3,
 * b = (1/4, 0, 3/4). Its stability function is 1 + s + s^2/2 + s^3/6. */
static const double heun3_a[9] = {0.0, 0.0, 0.0,
                                  1.0 / 3.0, 0.0, 0.0,
                                  0.0, 2.0 / 3.0, 0.0};
static const double heun3_b[3] = {0.25, 0.0, 0.75};
static const double heun3_c[3] = {0.0, 1.0 / 3.0, 2.0 / 3.0};
const eom_rk_tableau eom_rk_heun3 = {"heun3", 3, 3, heun3_a, heun3_b, heun3_c, NULL, 0};

static const double rk4_a[16] = {0.0, 0.0, 0.0, 0.0,
                                 0.5, 0.0, 0.0, 0.0,
                                 0.0, 0.5, 0.0, 0.0,
                                 0.0, 0.0, 1.0, 0.0};
static const double rk4_b[4] = {1.0 / 6.0, 1.0 / 3.0, 1.0 / 3.0, 1.0 / 6.0};
static const double rk4_c[4] = {0.0, 0.5, 0.5, 1.0};
const eom_rk_tableau eom_rk_rk4 = {"rk4", 4, 4, rk4_a, rk4_b, rk4_c, NULL, 0};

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
