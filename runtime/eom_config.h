/* eom_config.h - the real type of the runtime and of the model descriptor, in one place (as Lua's
 * luaconf.h).
 *
 * eom_real is double, or float where EOM_REAL_IS_FLOAT is defined (-DEOM_REAL_IS_FLOAT) for every
 * file of a build. eom_mathop(sin) names the math function of that type (sin or sinf), EOM_LIT(0.5)
 * a literal of that type (0.5 or 0.5f). A generated model is emitted for one real type (eomgen
 * --real double|float) and refuses to compile in a build of the other.
 */
#ifndef EOM_CONFIG_H
#define EOM_CONFIG_H

#include <float.h>

#ifdef EOM_REAL_IS_FLOAT
typedef float eom_real;
#define EOM_REAL_EPSILON FLT_EPSILON
#define EOM_REAL_MAX FLT_MAX
#define EOM_REAL_NAME "float"
#define eom_mathop(op) op##f
#define EOM_LIT(x) x##f
#else
typedef double eom_real;
#define EOM_REAL_EPSILON DBL_EPSILON
#define EOM_REAL_MAX DBL_MAX
#define EOM_REAL_NAME "double"
#define eom_mathop(f) f
#define EOM_LIT(x) x
#endif

#endif
