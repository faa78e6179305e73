/* web_param.h - parameter `name` of model m in its parameter block p, for the tests of
 * tests/web/ (a missing one is a failed check and NaN). */
#ifndef EOM_WEB_PARAM_H
#define EOM_WEB_PARAM_H

#include <math.h>
#include <string.h>

#include "test_util.h"

static inline double web_param(const eom_model *m, const void *p, const char *name)
{
    int i;
    for (i = 0; i < m->np; ++i)
        if (strcmp(m->param_names[i], name) == 0)
            return *(const double *)((const char *)p + m->param_offsets[i]);
    CHECK(0, "%s: no parameter %s", m->name, name);
    return NAN;
}

#endif
