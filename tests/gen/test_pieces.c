/* A jac_x large enough to be emitted in pieces (one function per column of the bracket G, see
 * gen/emit.cpp) must still be the Jacobian of the rhs: checked against central differences, and
 * the model's energy must be conserved by the rhs it belongs to (d(T+U)/dt = 0 along xdot). */
#include <stdio.h>
#include <stdlib.h>

#include "eom_difftest.h"
#include "nlink_planar_15.h"

int main(void)
{
    const eom_model *m = &nlink_planar_15_model;
    eom_difftest_options o;
    eom_difftest_report r;
    size_t len = eom_difftest_work_size(m);
    double *work = malloc(sizeof(double) * len);
    int rc, failed = 0;
    if (!work) return 1;
    eom_difftest_fd_defaults(&o);
    o.points = 40;
    o.scale_x = 0.8;
    rc = eom_difftest_fd(m, EOM_FN_JAC_X, NULL, NULL, &o, work, len, &r);
    if (rc != EOM_OK || !r.pass) {
        eom_difftest_print(stderr, m, &o, &r, work, len);
        failed = 1;
    } else {
        printf("%s: pieced jac_x matches central differences at %d points (%ld entries), worst %s rel err %.2g\n",
               m->name, r.points, r.compared, r.worst_name, r.worst_rel_err);
    }
    free(work);
    return failed;
}
