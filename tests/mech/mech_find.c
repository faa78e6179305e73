/* mech_find: a model of the registry by name, in a file of its own so that the tests that link
 * no registry can link the rest of mech_util. */
#include "mech_util.h"

#include <string.h>

const eom_model *mech_find(const char *name)
{
    int i;
    for (i = 0; i < eom_all_models_count; ++i)
        if (strcmp(eom_all_models[i]->name, name) == 0)
            return eom_all_models[i];
    MECH_CHECK(0, "model %s not in the registry", name);
    return NULL;
}
