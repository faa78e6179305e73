/* eom_tableau_check.c - what eom_tableau.h says about a tableau's shape and consistency (the
 * tables themselves are eom_tableau.c, printed from tableaus.txt). */
#include "eom_tableau.h"
#include "eom_math.h"
#include "eom_model.h"

#include <stddef.h>

int eom_rk_tableau_is_diagonal(const eom_rk_tableau *tab)
{
    int i, j, s;
    if (tab == NULL || tab->a == NULL || tab->stages < 1)
        return 0;
    s = tab->stages;
    for (i = 0; i < s; ++i)
        for (j = i + 1; j < s; ++j)
            if (tab->a[i * s + j] != EOM_LIT(0.0))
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
            if (tab->a[i * s + j] != EOM_LIT(0.0))
                return 0;
    return 1;
}

static int weights_sum_to_one(const eom_real *w, int s, eom_real tol)
{
    eom_real sum = EOM_LIT(0.0);
    int i;
    for (i = 0; i < s; ++i)
        sum += w[i];
    return eom_mathop(fabs)(sum - EOM_LIT(1.0)) <= tol;
}

int eom_rk_tableau_check(const eom_rk_tableau *tab, eom_real tol)
{
    int i, j, s;
    if (tab == NULL || tab->stages < 1 || tab->order < 1 || tab->a == NULL || tab->b == NULL ||
        tab->c == NULL)
        return EOM_ERR_BAD_ARGUMENT;
    s = tab->stages;
    for (i = 0; i < s; ++i) {
        eom_real row = EOM_LIT(0.0);
        for (j = 0; j < s; ++j)
            row += tab->a[i * s + j];
        if (eom_mathop(fabs)(row - tab->c[i]) > tol)
            return EOM_ERR_BAD_ARGUMENT;
    }
    if (!weights_sum_to_one(tab->b, s, tol))
        return EOM_ERR_BAD_ARGUMENT;
    if (tab->bhat != NULL && (tab->order_hat < 1 || !weights_sum_to_one(tab->bhat, s, tol)))
        return EOM_ERR_BAD_ARGUMENT;
    return EOM_OK;
}
