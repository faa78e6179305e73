/* eom_linalg.c - see eom_linalg.h. */
#include "eom_linalg.h"
#include "eom_model.h"

#include "eom_math.h"
#include <stddef.h>

#define AT(a, n, i, j) (a)[(size_t)(i) * (size_t)(n) + (size_t)(j)]

int eom_lu_factor(int n, eom_real *a, eom_real *piv)
{
    int i, j, k;
    for (k = 0; k < n; ++k) {
        int p = k;
        eom_real best = eom_mathop(fabs)(AT(a, n, k, k)), d;
        for (i = k + 1; i < n; ++i)
            if (eom_mathop(fabs)(AT(a, n, i, k)) > best)
                best = eom_mathop(fabs)(AT(a, n, i, k)), p = i;
        piv[k] = (eom_real)p;
        if (!(best > EOM_LIT(0.0)) || !isfinite(best))
            return EOM_ERR_NEWTON;
        if (p != k)
            for (j = 0; j < n; ++j) {
                eom_real tmp = AT(a, n, k, j);
                AT(a, n, k, j) = AT(a, n, p, j);
                AT(a, n, p, j) = tmp;
            }
        d = EOM_LIT(1.0) / AT(a, n, k, k);
        for (i = k + 1; i < n; ++i) {
            eom_real l = AT(a, n, i, k) * d;
            AT(a, n, i, k) = l;
            if (l != EOM_LIT(0.0))
                for (j = k + 1; j < n; ++j)
                    AT(a, n, i, j) -= l * AT(a, n, k, j);
        }
    }
    return EOM_OK;
}

void eom_lu_solve(int n, const eom_real *lu, const eom_real *piv, eom_real *b)
{
    int i, j;
    for (i = 0; i < n; ++i) {
        int p = (int)piv[i];
        if (p != i) {
            eom_real tmp = b[i];
            b[i] = b[p];
            b[p] = tmp;
        }
    }
    for (i = 1; i < n; ++i) {
        eom_real s = b[i];
        for (j = 0; j < i; ++j)
            s -= AT(lu, n, i, j) * b[j];
        b[i] = s;
    }
    for (i = n - 1; i >= 0; --i) {
        eom_real s = b[i];
        for (j = i + 1; j < n; ++j)
            s -= AT(lu, n, i, j) * b[j];
        b[i] = s / AT(lu, n, i, i);
    }
}

int eom_lu_factor_complex(int n, eom_real *ar, eom_real *ai, eom_real *piv)
{
    int i, j, k;
    for (k = 0; k < n; ++k) {
        int p = k;
        eom_real best = eom_mathop(fabs)(AT(ar, n, k, k)) + eom_mathop(fabs)(AT(ai, n, k, k)), dr, di, den;
        for (i = k + 1; i < n; ++i) {
            eom_real m = eom_mathop(fabs)(AT(ar, n, i, k)) + eom_mathop(fabs)(AT(ai, n, i, k));
            if (m > best)
                best = m, p = i;
        }
        piv[k] = (eom_real)p;
        if (!(best > EOM_LIT(0.0)) || !isfinite(best))
            return EOM_ERR_NEWTON;
        if (p != k)
            for (j = 0; j < n; ++j) {
                eom_real tr = AT(ar, n, k, j), ti = AT(ai, n, k, j);
                AT(ar, n, k, j) = AT(ar, n, p, j);
                AT(ai, n, k, j) = AT(ai, n, p, j);
                AT(ar, n, p, j) = tr;
                AT(ai, n, p, j) = ti;
            }
        /* 1 / (xr + i xi) = (xr - i xi) / (xr^2 + xi^2) */
        den = AT(ar, n, k, k) * AT(ar, n, k, k) + AT(ai, n, k, k) * AT(ai, n, k, k);
        dr = AT(ar, n, k, k) / den;
        di = -AT(ai, n, k, k) / den;
        for (i = k + 1; i < n; ++i) {
            eom_real xr = AT(ar, n, i, k), xi = AT(ai, n, i, k);
            eom_real lr = xr * dr - xi * di, li = xr * di + xi * dr;
            AT(ar, n, i, k) = lr;
            AT(ai, n, i, k) = li;
            for (j = k + 1; j < n; ++j) {
                eom_real ur = AT(ar, n, k, j), ui = AT(ai, n, k, j);
                AT(ar, n, i, j) -= lr * ur - li * ui;
                AT(ai, n, i, j) -= lr * ui + li * ur;
            }
        }
    }
    return EOM_OK;
}

void eom_lu_solve_complex(int n, const eom_real *ar, const eom_real *ai, const eom_real *piv,
                          eom_real *br, eom_real *bi)
{
    int i, j;
    for (i = 0; i < n; ++i) {
        int p = (int)piv[i];
        if (p != i) {
            eom_real tr = br[i], ti = bi[i];
            br[i] = br[p], bi[i] = bi[p];
            br[p] = tr, bi[p] = ti;
        }
    }
    for (i = 1; i < n; ++i) {
        eom_real sr = br[i], si = bi[i];
        for (j = 0; j < i; ++j) {
            eom_real lr = AT(ar, n, i, j), li = AT(ai, n, i, j);
            sr -= lr * br[j] - li * bi[j];
            si -= lr * bi[j] + li * br[j];
        }
        br[i] = sr, bi[i] = si;
    }
    for (i = n - 1; i >= 0; --i) {
        eom_real sr = br[i], si = bi[i], ur, ui, den;
        for (j = i + 1; j < n; ++j) {
            eom_real xr = AT(ar, n, i, j), xi = AT(ai, n, i, j);
            sr -= xr * br[j] - xi * bi[j];
            si -= xr * bi[j] + xi * br[j];
        }
        ur = AT(ar, n, i, i), ui = AT(ai, n, i, i);
        den = ur * ur + ui * ui;
        br[i] = (sr * ur + si * ui) / den;
        bi[i] = (si * ur - sr * ui) / den;
    }
}
