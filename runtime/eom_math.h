/* eom_math.h - libm and the real-type constants the runtime's numerics share.
 *
 * The real type itself, its literals and its math functions are eom_config.h's (eom_real,
 * EOM_LIT, eom_mathop). The constants here depend on that type where a double value would be
 * meaningless in float.
 */
#ifndef EOM_MATH_H
#define EOM_MATH_H

#include <math.h>

#include "eom_config.h"

/* The smallest normal number and infinity of eom_real. */
#ifdef EOM_REAL_IS_FLOAT
#define EOM_REAL_MIN FLT_MIN
#define EOM_REAL_INF HUGE_VALF
#else
#define EOM_REAL_MIN DBL_MIN
#define EOM_REAL_INF HUGE_VAL
#endif

/* Default tolerances of a stepper (eom_stepper_init: rtol = atol): about EOM_REAL_EPSILON^(2/3),
 * rounded to a decade, which leaves a third of the digits for rounding errors: 1e-10 in double
 * (eps^(2/3) = 3.7e-11), 1e-5 in float (eps^(2/3) = 2.4e-5). */
#ifdef EOM_REAL_IS_FLOAT
#define EOM_TOL_DEFAULT EOM_LIT(1e-5)
#else
#define EOM_TOL_DEFAULT EOM_LIT(1e-10)
#endif

#endif
