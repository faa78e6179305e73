/* eom_stability.c - see eom_stability.h. */
#include "eom_stability.h"
#include "eom_linalg.h"
#include "eom_model.h"

#include "eom_math.h"
#include <stddef.h>

int eom_stability_eval(const eom_rk_tableau *tab, eom_real zr, eom_real zi, eom_real *rr, eom_real *ri)
{
    eom_real mr[EOM_STABILITY_MAX_STAGES * EOM_STABILITY_MAX_STAGES];
    eom_real mi[EOM_STABILITY_MAX_STAGES * EOM_STABILITY_MAX_STAGES];
    eom_real vr[EOM_STABILITY_MAX_STAGES], vi[EOM_STABILITY_MAX_STAGES];
    eom_real piv[EOM_STABILITY_MAX_STAGES], sr = EOM_LIT(0.0), si = EOM_LIT(0.0);
    int i, j, s;
    if (tab == NULL || rr == NULL || ri == NULL || tab->stages < 1 ||
        tab->stages > EOM_STABILITY_MAX_STAGES)
        return EOM_ERR_BAD_ARGUMENT;
    s = tab->stages;
    /* (I - z A) v = 1, then R = 1 + z b^T v. */
    for (i = 0; i < s; ++i) {
        for (j = 0; j < s; ++j) {
            const eom_real a = tab->a[i * s + j];
            mr[i * s + j] = (i == j ? EOM_LIT(1.0) : EOM_LIT(0.0)) - zr * a;
            mi[i * s + j] = -zi * a;
        }
        vr[i] = EOM_LIT(1.0);
        vi[i] = EOM_LIT(0.0);
    }
    if (eom_lu_factor_complex(s, mr, mi, piv) != EOM_OK)
        return EOM_ERR_NONFINITE;
    eom_lu_solve_complex(s, mr, mi, piv, vr, vi);
    for (i = 0; i < s; ++i) {
        sr += tab->b[i] * vr[i];
        si += tab->b[i] * vi[i];
    }
    *rr = EOM_LIT(1.0) + zr * sr - zi * si;
    *ri = zr * si + zi * sr;
    return isfinite(*rr) && isfinite(*ri) ? EOM_OK : EOM_ERR_NONFINITE;
}

eom_real eom_stability_abs(const eom_rk_tableau *tab, eom_real zr, eom_real zi)
{
    eom_real rr, ri;
    if (eom_stability_eval(tab, zr, zi, &rr, &ri) != EOM_OK)
        return INFINITY;
    return eom_mathop(hypot)(rr, ri);
}

eom_real eom_stability_imag_interval(const eom_rk_tableau *tab, eom_real y_max)
{
    const eom_real tol = EOM_LIT(1e-12);
    eom_real y = EOM_LIT(0.0), dy = EOM_LIT(1e-3), lo, hi;
    int k;
    /* Scan with a growing step, then bisect the first violation. */
    while (y < y_max) {
        eom_real yn = eom_mathop(fmin)(y + dy, y_max);
        if (eom_stability_abs(tab, EOM_LIT(0.0), yn) > EOM_LIT(1.0) + tol)
            break;
        y = yn;
        dy = eom_mathop(fmin)(eom_mathop(fmax)(dy, EOM_LIT(1e-3) * y), EOM_LIT(1e-2));
    }
    if (y >= y_max)
        return y_max;
    lo = y, hi = eom_mathop(fmin)(y + dy, y_max);
    for (k = 0; k < 200 && hi - lo > EOM_LIT(1e-13) * hi; ++k) {
        eom_real mid = EOM_LIT(0.5) * (lo + hi);
        if (eom_stability_abs(tab, EOM_LIT(0.0), mid) > EOM_LIT(1.0) + tol)
            hi = mid;
        else
            lo = mid;
    }
    return lo;
}

void eom_stability_verdict(const eom_rk_tableau *tab, int *a_stable, int *l_stable)
{
    int a = 1, i, j;
    for (i = -30; i <= 80 && a; ++i) { /* |z| from 1e-3 to 1e8 */
        const eom_real r = eom_mathop(pow)(EOM_LIT(10.0), (eom_real)i / EOM_LIT(10.0));
        if (eom_stability_abs(tab, EOM_LIT(0.0), r) > EOM_LIT(1.0) + EOM_LIT(1e-10))
            a = 0;
        for (j = 1; j < 16 && a; ++j) { /* angles in the open left half-plane */
            const eom_real phi = EOM_LIT(3.14159265358979323846) * (EOM_LIT(0.5) + (eom_real)j / EOM_LIT(32.0));
            if (eom_stability_abs(tab, r * eom_mathop(cos)(phi), r * eom_mathop(sin)(phi)) > EOM_LIT(1.0) + EOM_LIT(1e-10))
                a = 0;
        }
    }
    *a_stable = a;
    *l_stable = a && eom_stability_abs(tab, -EOM_LIT(1e8), EOM_LIT(0.0)) < EOM_LIT(1e-6) &&
                eom_stability_abs(tab, EOM_LIT(0.0), EOM_LIT(1e8)) < EOM_LIT(1e-6);
}
