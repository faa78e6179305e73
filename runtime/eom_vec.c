/* eom_vec.c - see eom_vec.h. */
#include "eom_vec.h"

#include "eom_math.h"

int eom_vec_all_finite(int n, const eom_real *v)
{
    int i;
    for (i = 0; i < n; ++i)
        if (!isfinite(v[i]))
            return 0;
    return 1;
}

void eom_vec_copy(int n, const eom_real *src, eom_real *dst)
{
    int i;
    for (i = 0; i < n; ++i)
        dst[i] = src[i];
}
