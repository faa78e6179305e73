/* The emitted <model>_linearization of operating_points.def against two references: the emitted
 * jac_x and jac_u evaluated at the point (the same derivatives, to 1e-12), and central
 * differences of the emitted rhs at the point (to 1e-6). The point is transcribed here from the
 * operating_point lines; op_double's is moved through its parameter q1_0 to check that the
 * function follows the parameters. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "eom_model.h"
#include "op_absolute.h"
#include "op_double.h"
#include "op_explicit.h"
#include "op_hanging.h"
#include "op_kane_rates.h"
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

/* op_hanging at rest: A = [[0, I], [-M^-1 K, -M^-1 C]], B = [0; M^-1 [1; 0]] from the hand-derived
 * M, C, K of operating_points.def (the expect lines there prove the linear_* queries equal them). */
static void check_second_order_form(void)
{
    op_hanging_params p;
    double A[16], B[4], want_A[16] = {0}, want_B[4] = {0}, Mi[4], K[2], C[2], det;
    int i, j;
    op_hanging_default_params(&p);
    {
        const double M11 = (p.m1 + p.m2) * p.l1 * p.l1, M12 = p.m2 * p.l1 * p.l2, M22 = p.m2 * p.l2 * p.l2;
        det = M11 * M22 - M12 * M12;
        Mi[0] = M22 / det, Mi[1] = -M12 / det, Mi[2] = -M12 / det, Mi[3] = M11 / det;
    }
    K[0] = (p.m1 + p.m2) * p.g * p.l1, K[1] = p.m2 * p.g * p.l2;
    C[0] = p.c1, C[1] = p.c2;
    want_A[0 * 4 + 2] = 1, want_A[1 * 4 + 3] = 1;
    for (i = 0; i < 2; ++i)
        for (j = 0; j < 2; ++j) {
            want_A[(2 + i) * 4 + j] = -Mi[i * 2 + j] * K[j];      /* K and C are diagonal */
            want_A[(2 + i) * 4 + 2 + j] = -Mi[i * 2 + j] * C[j];
        }
    want_B[2] = Mi[0], want_B[3] = Mi[2];
    if (op_hanging_linearization(0.0, &p, A, B) != EOM_OK) {
        printf("FAIL op_hanging: linearization failed\n");
        ++failures;
        return;
    }
    compare("op_hanging", "A vs [[0, I], [-M^-1 K, -M^-1 C]]", A, want_A, 16, 1e-12);
    compare("op_hanging", "B vs [0; M^-1 Bu]", B, want_B, 4, 1e-12);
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
    {
        op_absolute_params p;
        double x[4] = {0.6, -pi / 6, 0.5, -1.25}, u[1] = {0.75};
        op_absolute_default_params(&p);
        check_model(&op_absolute_model, &p, x, u);
    }
    {
        op_hanging_params p;
        double x[4] = {0, 0, 0, 0}, u[1] = {0};
        op_hanging_default_params(&p);
        check_model(&op_hanging_model, &p, x, u);
    }
    {
        op_explicit_params p;
        double x[2] = {pi / 2, 1}, u[1] = {0.5};
        op_explicit_default_params(&p);
        check_model(&op_explicit_model, &p, x, u);
    }
    {
        op_kane_rates_params p;
        double x[2] = {pi / 3, 2};
        op_kane_rates_default_params(&p);
        check_model(&op_kane_rates_model, &p, x, NULL);
    }
    check_second_order_form();
    if (failures) printf("%d failures\n", failures);
    else printf("operating point linearizations: all agree\n");
    return failures != 0;
}
