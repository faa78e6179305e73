/* The emitted <model>_linearization of operating_points.def against two references: the emitted
 * jac_x and jac_u evaluated at the point (the same derivatives, to 1e-12), and central
 * differences of the emitted rhs at the point (to 1e-6). The point is transcribed here from the
 * operating_point lines; op_double's is moved through its parameter q1_0 to check that the
 * function follows the parameters. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "eom_model.h"
#include "op_double.h"
#include "op_top.h"
#include "op_upright.h"
#include "op_vdp.h"

static int failures = 0;

static double scale_of(double a, double b) { return fabs(a) > fabs(b) ? (fabs(a) > 1 ? fabs(a) : 1) : (fabs(b) > 1 ? fabs(b) : 1); }

static void compare(const char *model, const char *what, const double *got, const double *want, int n, double rel)
{
    int i;
    for (i = 0; i < n; ++i)
        if (!(fabs(got[i] - want[i]) <= rel * scale_of(got[i], want[i]))) {
            printf("FAIL %s %s[%d]: linearization %.17g, reference %.17g\n", model, what, i, got[i], want[i]);
            ++failures;
        }
}

/* A and B of m at (x, u) by central differences of the rhs */
static void differences(const eom_model *m, const double *x, const double *u, const void *p, double *A, double *B)
{
    double xp[32], up[8], fp[32], fm[32];
    int i, j;
    for (j = 0; j < m->nx + m->nu; ++j) {
        const int is_x = j < m->nx;
        const double v = is_x ? x[j] : u[j - m->nx];
        const double h = 1e-6 * (fabs(v) > 1 ? fabs(v) : 1);
        memcpy(xp, x, sizeof(double) * (size_t)m->nx);
        if (m->nu) memcpy(up, u, sizeof(double) * (size_t)m->nu);
        if (is_x) xp[j] = v + h; else up[j - m->nx] = v + h;
        m->rhs(0.0, xp, up, p, fp);
        if (is_x) xp[j] = v - h; else up[j - m->nx] = v - h;
        m->rhs(0.0, xp, up, p, fm);
        for (i = 0; i < m->nx; ++i) {
            const double d = (fp[i] - fm[i]) / (2 * h);
            if (is_x) A[i * m->nx + j] = d; else B[i * m->nu + (j - m->nx)] = d;
        }
    }
}

static void check_model(const eom_model *m, const void *p, const double *x, const double *u)
{
    double A[1024], B[256], J[1024], Ju[256], Ad[1024], Bd[256];
    const int nx = m->nx, nu = m->nu;
    if (!m->linearization) {
        printf("FAIL %s: no linearization in the descriptor\n", m->name);
        ++failures;
        return;
    }
    if (m->linearization(0.0, p, A, B) != EOM_OK || m->jac_x(0.0, x, u, p, J) != EOM_OK || m->jac_u(0.0, x, u, p, Ju) != EOM_OK) {
        printf("FAIL %s: an emitted function failed\n", m->name);
        ++failures;
        return;
    }
    compare(m->name, "A vs jac_x", A, J, nx * nx, 1e-12);
    compare(m->name, "B vs jac_u", B, Ju, nx * nu, 1e-12);
    differences(m, x, u, p, Ad, Bd);
    compare(m->name, "A vs differences", A, Ad, nx * nx, 1e-6);
    compare(m->name, "B vs differences", B, Bd, nx * nu, 1e-6);
}

int main(void)
{
    const double pi = 3.14159265358979323846;
    {
        op_double_params p;
        double x[4] = {0.6, -pi / 6, 0.5, -1.25}, u[1] = {0.75};
        op_double_default_params(&p);
        check_model(&op_double_model, &p, x, u);
        p.q1_0 = 0.9;
        p.m2 = 1.1;
        x[0] = 0.9;
        check_model(&op_double_model, &p, x, u);
    }
    {
        op_upright_params p;
        double x[2] = {pi, 0}, u[1] = {0};
        op_upright_default_params(&p);
        check_model(&op_upright_model, &p, x, u);
    }
    {
        op_vdp_params p;
        double x[2] = {0.8, -1.6}, u[1] = {0.25};
        op_vdp_default_params(&p);
        check_model(&op_vdp_model, &p, x, u);
    }
    {
        op_top_params p;
        /* psi, theta, phi, w1, w2, w3: unlisted states at their initial values */
        double x[6] = {0, 0.7, 0.2, 0.1, 0.28, 25};
        op_top_default_params(&p);
        check_model(&op_top_model, &p, x, NULL);
    }
    if (failures) printf("%d failures\n", failures);
    else printf("operating point linearizations: all agree\n");
    return failures != 0;
}
