/* test_moving_pairs.c - the moving base frame against inertial models (tests/moving/moving.def).
 * Each pair is one mechanism written twice: in a base that turns with a 3-D, time-varying w_b(t)
 * (and whose origin accelerates with a_b(t)), and in inertial space with the base's motion as a
 * time-dependent frame factor (DCM orientation states put on rotations first; also with masses and an inertia that change with q and t, on a
 * base whose origin is fixed); or with a constant base_acceleration against gravity shifted by it.
 * The two derivations share no transport term (the inertial model differentiates the frame factor
 * of t), so equal results at random states, inputs and times test the Coriolis, centrifugal,
 * Euler and translational terms derived from w_b and a_b:
 *   rhs, jac_x and jac_u entry by entry within 1e-10 of the largest entry (and of 1), jac_x of
 *   DCM states in the three directions that stay on the rotations (tangent_jacobian);
 *   T and U of the energy function where the two mean the same (the base's origin fixed, or
 *   the shifted gravity), within 1e-10.
 * Each comparison must also fail where it should, against the inertial model at t + 0.05 (the
 * base's motion depends on t) or, for the constant acceleration, with gravity g 1e-3 larger. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "eom_model.h"
#include "mech_util.h"

#define MAXX 20
#define MAXU 2
#define POINTS 20

static unsigned long rng = 0x2545f4914f6cdd1dul;

static double uniform(double lo, double hi) { return mech_uniform(&rng, lo, hi); }


/* The largest |a_i - b_i| over n entries, relative to max(1, the largest |a_i|, |b_i|). */
static double rel_diff(int n, const double *a, const double *b)
{
    double scale = 1.0, worst = 0.0;
    int i;
    for (i = 0; i < n; ++i) {
        if (fabs(a[i]) > scale)
            scale = fabs(a[i]);
        if (fabs(b[i]) > scale)
            scale = fabs(b[i]);
    }
    for (i = 0; i < n; ++i)
        if (fabs(a[i] - b[i]) > worst)
            worst = fabs(a[i] - b[i]);
    return worst / scale;
}

typedef struct fns {
    double xdot[MAXX], jx[MAXX * MAXX], ju[MAXX * MAXU], T, U;
} fns;

/* jac_x in the directions of the state space that stay on the rotations: with a DCM C in the
 * states from index dcm on, its nine columns become three, J dC/ds_k for dC = -C [e_k]x (off the
 * rotations the two models are different functions of the nine entries, which their Jacobian
 * columns see); the other columns stay. Returns the number of columns. */
static int tangent_jacobian(int nx, int dcm, const double *x, const double *J, double *out)
{
    int r, c, k, cols = dcm < 0 ? nx : nx - 6;
    for (r = 0; r < nx; ++r) {
        int o = 0;
        for (c = 0; c < nx; ++c)
            if (dcm < 0 || c < dcm || c >= dcm + 9)
                out[r * cols + o++] = J[r * nx + c];
        for (k = 0; dcm >= 0 && k < 3; ++k) {
            /* the direction -C [e_k]x: (-C [e_k]x)_ij = C_i,k+1 [j = k+2] - C_i,k+2 [j = k+1] (mod 3) */
            double s = 0.0;
            int i, a = (k + 1) % 3, b = (k + 2) % 3;
            for (i = 0; i < 3; ++i)
                s += x[dcm + 3 * i + a] * J[r * nx + dcm + 3 * i + b] - x[dcm + 3 * i + b] * J[r * nx + dcm + 3 * i + a];
            out[r * cols + o++] = s;
        }
    }
    return cols;
}

static int eval(const eom_model *m, const double *p, double t, const double *x, const double *u, fns *out)
{
    int rc = m->rhs(t, x, u, p, out->xdot);
    if (rc == EOM_OK)
        rc = m->jac_x(t, x, u, p, out->jx);
    if (rc == EOM_OK)
        rc = m->jac_u(t, x, u, p, out->ju);
    if (rc == EOM_OK)
        rc = m->energy(t, x, u, p, &out->T, &out->U);
    return rc;
}

/* The parameter block's entry of the parameter called name. */
static double *param(const eom_model *m, double *block, const char *name)
{
    int i;
    for (i = 0; i < m->np; ++i)
        if (strcmp(m->param_names[i], name) == 0)
            return (double *)((char *)block + m->param_offsets[i]);
    MECH_CHECK(0, "%s has no parameter %s", m->name, name);
    return block;
}

/* dt: the time shift of the spoiled comparison (0: gravity 1e-3 larger instead). */
/* dcm: the index of the first DCM state, or -1. */
static void check_pair(const char *moving, const char *inertial, int energy, double dt, int dcm)
{
    const eom_model *A = mech_find(moving), *B = mech_find(inertial);
    double pa[32], pb[32], ps[32], x[MAXX], u[MAXU], worst[4] = {0, 0, 0, 0}, shifted = 0.0;
    int k, i;
    if (!A || !B)
        return;
    MECH_CHECK(A->nx == B->nx && A->nu == B->nu && A->nx <= MAXX && A->nu <= MAXU, "%s, %s: shapes", moving, inertial);
    MECH_CHECK(A->params_size <= sizeof pa && B->params_size <= sizeof pb, "%s, %s: parameters", moving, inertial);
    A->default_params(pa);
    B->default_params(pb);
    B->default_params(ps);
    if (dt == 0.0)
        *param(B, ps, "g") += 1e-3;
    for (k = 0; k < POINTS; ++k) {
        fns fa, fb, fs;
        double t = uniform(0.0, 10.0);
        int rc;
        do { /* orientation states drawn again until normalize puts them on a rotation (det > 0) */
            for (i = 0; i < A->nx; ++i)
                x[i] = uniform(-1.0, 1.0);
        } while (A->normalize && A->normalize(x) != EOM_OK);
        for (i = 0; i < A->nu; ++i)
            u[i] = uniform(-1.0, 1.0);
        rc = eval(A, pa, t, x, u, &fa);
        MECH_CHECK(rc == EOM_OK, "%s rc %d", moving, rc);
        rc = eval(B, pb, t, x, u, &fb);
        MECH_CHECK(rc == EOM_OK, "%s rc %d", inertial, rc);
        rc = eval(B, ps, t + dt, x, u, &fs);
        MECH_CHECK(rc == EOM_OK, "%s rc %d", inertial, rc);
        worst[0] = fmax(worst[0], rel_diff(A->nx, fa.xdot, fb.xdot));
        {
            double ja[MAXX * MAXX], jb[MAXX * MAXX];
            int cols = tangent_jacobian(A->nx, dcm, x, fa.jx, ja);
            tangent_jacobian(A->nx, dcm, x, fb.jx, jb);
            worst[1] = fmax(worst[1], rel_diff(A->nx * cols, ja, jb));
        }
        worst[2] = fmax(worst[2], rel_diff(A->nx * A->nu, fa.ju, fb.ju));
        if (energy) {
            double ta[2] = {fa.T, fa.U}, tb[2] = {fb.T, fb.U};
            worst[3] = fmax(worst[3], rel_diff(2, ta, tb));
        }
        shifted = fmax(shifted, rel_diff(A->nx, fa.xdot, fs.xdot));
    }
    printf("%s against %s: rhs %.2g, jac_x %.2g, jac_u %.2g, energy %s%.2g; spoiled (%s): %.2g\n", moving,
           inertial, worst[0], worst[1], worst[2], energy ? "" : "(not compared) ", worst[3], dt != 0.0 ? "t + 0.05" : "g + 1e-3",
           shifted);
    MECH_CHECK(worst[0] < 1e-10, "%s, %s: rhs differ by %.3g", moving, inertial, worst[0]);
    MECH_CHECK(worst[1] < 1e-10, "%s, %s: jac_x differ by %.3g", moving, inertial, worst[1]);
    MECH_CHECK(worst[2] < 1e-10, "%s, %s: jac_u differ by %.3g", moving, inertial, worst[2]);
    MECH_CHECK(worst[3] < 1e-10, "%s, %s: energy differs by %.3g", moving, inertial, worst[3]);
    MECH_CHECK(shifted > 1e-6, "%s, %s: the spoiled comparison does not fail (%.3g)", moving, inertial, shifted);
}

int main(void)
{
    check_pair("rot_mv_l", "rot_in_l", 1, 0.05, -1);
    check_pair("full_mv_l", "full_in_l", 0, 0.05, -1);
    check_pair("full_mv_kr", "full_in_l", 0, 0.05, -1);
    check_pair("full_mv_k", "full_in_k", 0, 0.05, -1);
    check_pair("free_mv_k", "free_in_k", 0, 0.05, -1);
    check_pair("orient_mv_k", "orient_in_k", 0, 0.05, 3);
    check_pair("acc_mv_l", "acc_sh_l", 1, 0.0, -1);
    check_pair("vm_mv_l", "vm_in_l", 1, 0.05, -1);
    return mech_exit("moving_pairs");
}
