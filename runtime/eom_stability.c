/* eom_stability.c - see eom_stability.h. */
#include "eom_stability.h"
#include "eom_linalg.h"
#include "eom_model.h"

#include <math.h>
#include <stddef.h>

int eom_stability_eval(const eom_rk_tableau *tab, double zr, double zi, double *rr, double *ri)
{
    double mr[EOM_STABILITY_MAX_STAGES * EOM_STABILITY_MAX_STAGES];
    double mi[EOM_STABILITY_MAX_STAGES * EOM_STABILITY_MAX_STAGES];
    double vr[EOM_STABILITY_MAX_STAGES], vi[EOM_STABILITY_MAX_STAGES];
    double piv[EOM_STABILITY_MAX_STAGES], sr = 0.0, si = 0.0;
    int i, j, s;
    if (tab == NULL || rr == NULL || ri == NULL || tab->stages < 1 ||
        tab->stages > EOM_STABILITY_MAX_STAGES)
        return EOM_ERR_BAD_ARGUMENT;
    s = tab->stages;
    /* (I - z A) v = 1, then R = 1 + z b^T v. */
    for (i = 0; i < s; ++i) {
        for (j = 0; j < s; ++j) {
            const double a = tab->a[i * s + j];
            mr[i * s + j] = (i == j ? 1.0 : 0.0) - zr * a;
            mi[i * s + j] = -zi * a;
        }
        vr[i] = 1.0;
        vi[i] = 0.0;
    }
    if (eom_lu_factor_complex(s, mr, mi, piv) != EOM_OK)
        return EOM_ERR_NONFINITE;
    eom_lu_solve_complex(s, mr, mi, piv, vr, vi);
    for (i = 0; i < s; ++i) {
        sr += tab->b[i] * vr[i];
        si += tab->b[i] * vi[i];
    }
    *rr = 1.0 + zr * sr - zi * si;
    *ri = zr * si + zi * sr;
    return isfinite(*rr) && isfinite(*ri) ? EOM_OK : EOM_ERR_NONFINITE;
}

double eom_stability_abs(const eom_rk_tableau *tab, double zr, double zi)
{
    double rr, ri;
    if (eom_stability_eval(tab, zr, zi, &rr, &ri) != EOM_OK)
        return INFINITY;
    return hypot(rr, ri);
}

double eom_stability_imag_interval(const eom_rk_tableau *tab, double y_max)
{
    const double tol = 1e-12;
    double y = 0.0, dy = 1e-3, lo, hi;
    int k;
    /* Scan with a growing step, then bisect the first violation. */
    while (y < y_max) {
        double yn = fmin(y + dy, y_max);
        if (eom_stability_abs(tab, 0.0, yn) > 1.0 + tol)
            break;
        y = yn;
        dy = fmin(fmax(dy, 1e-3 * y), 1e-2);
    }
    if (y >= y_max)
        return y_max;
    lo = y, hi = fmin(y + dy, y_max);
    for (k = 0; k < 200 && hi - lo > 1e-13 * hi; ++k) {
        double mid = 0.5 * (lo + hi);
        if (eom_stability_abs(tab, 0.0, mid) > 1.0 + tol)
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
        const double r = pow(10.0, (double)i / 10.0);
        if (eom_stability_abs(tab, 0.0, r) > 1.0 + 1e-10)
            a = 0;
        for (j = 1; j < 16 && a; ++j) { /* angles in the open left half-plane */
            const double phi = 3.14159265358979323846 * (0.5 + (double)j / 32.0);
            if (eom_stability_abs(tab, r * cos(phi), r * sin(phi)) > 1.0 + 1e-10)
                a = 0;
        }
    }
    *a_stable = a;
    *l_stable = a && eom_stability_abs(tab, -1e8, 0.0) < 1e-6 &&
                eom_stability_abs(tab, 0.0, 1e8) < 1e-6;
}
