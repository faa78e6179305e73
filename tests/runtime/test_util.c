/* test_util.c - see test_util.h. */
#include "test_util.h"

#include <math.h>
#include <string.h>

int test_failures = 0;

const eom_model *test_model(const char *name)
{
    int i;
    for (i = 0; i < eom_all_models_count; ++i)
        if (eom_all_models[i] != NULL && strcmp(eom_all_models[i]->name, name) == 0)
            return eom_all_models[i];
    CHECK(0, "model %s is not in eom_all_models", name);
    return NULL;
}

int test_close(double a, double b, double tol)
{
    return fabs(a - b) <= tol * (fabs(b) > 1.0 ? fabs(b) : 1.0);
}

double test_loglog_slope(int n, const double *h, const double *err)
{
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    int i;
    for (i = 0; i < n; ++i) {
        double lx = log(h[i]), ly = log(err[i]);
        sx += lx;
        sy += ly;
        sxx += lx * lx;
        sxy += lx * ly;
    }
    return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

int test_exit_status(const char *name)
{
    if (test_failures == 0) {
        printf("%s: all checks passed\n", name);
        return 0;
    }
    printf("%s: %d check(s) failed\n", name, test_failures);
    return 1;
}
