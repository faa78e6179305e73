/* eom_vec.h - the few dense vector helpers the integrators share (no allocation, no state). */
#ifndef EOM_VEC_H
#define EOM_VEC_H

#include "eom_config.h"

/* 1 when every one of the n entries is finite (neither NaN nor infinite). */
int eom_vec_all_finite(int n, const eom_real *v);

/* dst = src (n entries; the two may not overlap). */
void eom_vec_copy(int n, const eom_real *src, eom_real *dst);

#endif
