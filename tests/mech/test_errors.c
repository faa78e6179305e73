/* test_errors.c - error codes of the generated mechanical models (docs/c_api.md, "Return codes"):
 *  - the helicopter at epsilon = +-pi/2 (pitch axis along the travel axis, det M = 0 up to the
 *    rounding of cos(pi/2)): rhs, jac_x and jac_u return EOM_ERR_SINGULAR_MASS and leave their
 *    output untouched, at many states, inputs and parameters; the reference agrees that M is
 *    singular there; mass_forcing still returns EOM_OK with that (numerically singular) M; an RK4
 *    step from there passes the code through and leaves x unchanged; 1e-3 rad away everything is
 *    EOM_OK and finite (so the check is not a blanket refusal);
 *  - non-finite states, inputs and parameters (NaN, +Inf, -Inf in each component in turn):
 *    every function returns a documented code and never crashes (this program also runs under
 *    -fsanitize=address,undefined). A non-finite speed or input leaves M finite, so rhs and jac_x
 *    return EOM_ERR_NONFINITE with the non-finite entries written; jac_u, which depends on q
 *    only (B = M^-1 df/du), returns EOM_OK and the same B as at finite speeds. A non-finite
 *    elevation or pitch makes M itself NaN, which the factorization reports as
 *    EOM_ERR_SINGULAR_MASS (c_api.md: "a diagonal entry that is not positive (or is NaN)").
 *  - the top at theta = 0 (z-x-z Euler angles) and the double pendulum with NaN speeds. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "double_pendulum.h"
#include "eom_difftest.h"
#include "eom_stepper.h"
#include "helicopter.h"
#include "heli_ref_binding.h"
#include "mech_util.h"
#include "top.h"

#define SENTINEL (-12345.0)
enum { NOUT = HELICOPTER_NX * HELICOPTER_NX };

static void fill(double *v, int n)
{
    int i;
    for (i = 0; i < n; ++i)
        v[i] = SENTINEL;
}

static int untouched(const double *v, int n)
{
    int i;
    for (i = 0; i < n; ++i)
        if (!(v[i] == SENTINEL))
            return 0;
    return 1;
}

static int all_finite(const double *v, int n)
{
    int i;
    for (i = 0; i < n; ++i)
        if (!isfinite(v[i]))
            return 0;
    return 1;
}

/* The contract of each code: EOM_OK with every entry finite; EOM_ERR_NONFINITE with some entry
 * non-finite (the results are written); EOM_ERR_SINGULAR_MASS with the output untouched. */
static int honours_contract(int rc, const double *out, int n)
{
    switch (rc) {
    case EOM_OK:
        return all_finite(out, n);
    case EOM_ERR_NONFINITE:
        return !all_finite(out, n) && !untouched(out, n);
    case EOM_ERR_SINGULAR_MASS:
        return untouched(out, n);
    default:
        return 0;
    }
}

/* rhs, jac_x, jac_u at one point; returns the three codes, checks each honours its contract. */
static void eval3(const double *x, const double *u, const helicopter_params *p, int rc[3],
                  double out[3][NOUT], const char *what)
{
    fill(out[0], NOUT);
    fill(out[1], NOUT);
    fill(out[2], NOUT);
    rc[0] = helicopter_rhs(0.0, x, u, p, out[0]);
    rc[1] = helicopter_jac_x(0.0, x, u, p, out[1]);
    rc[2] = helicopter_jac_u(0.0, x, u, p, out[2]);
    MECH_CHECK(honours_contract(rc[0], out[0], HELICOPTER_NX), "%s: rhs rc %d", what, rc[0]);
    MECH_CHECK(honours_contract(rc[1], out[1], HELICOPTER_NX * HELICOPTER_NX), "%s: jac_x rc %d",
               what, rc[1]);
    MECH_CHECK(honours_contract(rc[2], out[2], HELICOPTER_NX * HELICOPTER_NU), "%s: jac_u rc %d",
               what, rc[2]);
    /* the 2nd half of each output array is never written (sizes are NX, NX*NX, NX*NU) */
    MECH_CHECK(untouched(out[0] + HELICOPTER_NX, NOUT - HELICOPTER_NX), "%s: rhs wrote past NX",
               what);
    MECH_CHECK(untouched(out[2] + HELICOPTER_NX * HELICOPTER_NU,
                         NOUT - HELICOPTER_NX * HELICOPTER_NU),
               "%s: jac_u wrote past NX*NU", what);
}

static void check_gimbal_lock(void)
{
    const double half_pi = 2.0 * atan(1.0);
    eom_difftest_options o;
    int k, s, n = 0;
    eom_difftest_defaults(&o);
    o.seed = 81ul;
    o.points = 100;
    o.scale_x = 3.0;
    o.scale_u = 4.0;
    o.scale_p = 0.3;
    for (k = 0; k < o.points; ++k)
        for (s = -1; s <= 1; s += 2) {
            double t, x[HELICOPTER_NX], u[HELICOPTER_NU], out[3][NOUT], M[9], f[3], xr[6];
            helicopter_params p;
            heli_ref_params q;
            int rc[3], rr, i;
            char what[64];
            eom_difftest_point(&helicopter_model, &o, k, &t, x, u, &p);
            q = heli_ref_params_of(&p);
            x[1] = s * half_pi;
            snprintf(what, sizeof what, "point %d at epsilon = %+g", k, x[1]);
            eval3(x, u, &p, rc, out, what);
            MECH_CHECK(rc[0] == EOM_ERR_SINGULAR_MASS && rc[1] == EOM_ERR_SINGULAR_MASS &&
                           rc[2] == EOM_ERR_SINGULAR_MASS,
                       "%s: rhs %d, jac_x %d, jac_u %d (expected %d)", what, rc[0], rc[1], rc[2],
                       EOM_ERR_SINGULAR_MASS);
            rr = heli_ref_rhs(0.0, x, u, &q, xr);
            MECH_CHECK(rr == HELI_REF_ERR_SINGULAR_MASS, "%s: the reference says %d", what, rr);
            /* the descriptor's adapter passes the code through */
            fill(out[0], NOUT);
            rr = helicopter_model.rhs(0.0, x, u, &p, out[0]);
            MECH_CHECK(rr == EOM_ERR_SINGULAR_MASS && untouched(out[0], NOUT),
                       "%s: descriptor rhs %d", what, rr);
            /* mass_forcing does not factorize: EOM_OK, M finite and numerically singular */
            rr = helicopter_mass_forcing(0.0, x, u, &p, M, f);
            MECH_CHECK(rr == EOM_OK && all_finite(M, 9) && all_finite(f, 3),
                       "%s: mass_forcing rc %d", what, rr);
            {
                double det = M[0] * (M[4] * M[8] - M[5] * M[7]) -
                             M[1] * (M[3] * M[8] - M[5] * M[6]) +
                             M[2] * (M[3] * M[7] - M[4] * M[6]);
                double scale = fabs(M[0] * M[4] * M[8]);
                MECH_CHECK(fabs(det) < 1e-12 * scale, "%s: det M = %g (scale %g)", what, det,
                           scale);
            }
            /* ... and 1e-3 rad away all is well */
            x[1] = s * (half_pi - 1e-3);
            snprintf(what, sizeof what, "point %d at epsilon = %+g", k, x[1]);
            eval3(x, u, &p, rc, out, what);
            for (i = 0; i < 3; ++i)
                MECH_CHECK(rc[i] == EOM_OK, "%s: function %d rc %d", what, i, rc[i]);
            ++n;
        }
    printf("helicopter at epsilon = +-pi/2: rhs, jac_x, jac_u EOM_ERR_SINGULAR_MASS (output "
           "untouched) at %d points; EOM_OK at 1e-3 rad from it\n",
           n);
}

/* One RK4 step from the gimbal lock: the stepper passes SINGULAR_MASS through, x unchanged. */
static void check_stepper(void)
{
    helicopter_params p;
    const double u[2] = {0.3, 0.2};
    double x[6] = {0.3, 0.0, -0.5, 0.8, 0.0, 2.0}, x_before[6], *w;
    double work[64];
    eom_system sys;
    eom_stepper s;
    size_t len = eom_stepper_work_size(&eom_method_rk4, &helicopter_model);
    int rc;
    helicopter_default_params(&p);
    x[1] = 2.0 * atan(1.0);
    memcpy(x_before, x, sizeof x);
    sys.model = &helicopter_model;
    sys.params = &p;
    sys.u = u;
    MECH_CHECK(len > 0 && len <= 64, "rk4 workspace of %lu doubles", (unsigned long)len);
    if (!(len > 0 && len <= 64))
        return;
    w = work;
    rc = eom_stepper_init(&s, &eom_method_rk4, &sys, w, len);
    MECH_CHECK(rc == EOM_OK, "stepper init rc %d", rc);
    rc = eom_stepper_step(&s, 0.0, 0.01, x);
    MECH_CHECK(rc == EOM_ERR_SINGULAR_MASS, "rk4 step at the gimbal lock: rc %d", rc);
    MECH_CHECK(memcmp(x, x_before, sizeof x) == 0, "x changed by a failed step");
    printf("rk4 step from epsilon = pi/2: rc %d (EOM_ERR_SINGULAR_MASS), x unchanged\n", rc);
}

static void check_nonfinite_helicopter(void)
{
    const double bad[3] = {(double)NAN, (double)INFINITY, -(double)INFINITY};
    const char *bad_name[3] = {"NaN", "+Inf", "-Inf"};
    const double x0[6] = {0.3, 0.4, -0.5, 0.8, -1.2, 2.0};
    const double u0[2] = {0.3, 0.2};
    helicopter_params p;
    double B0[HELICOPTER_NX * HELICOPTER_NU], out[3][NOUT];
    int rc[3], b, i, counts[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}}; /* lambda: [fn][code] */
    char what[96];
    helicopter_default_params(&p);
    rc[0] = helicopter_jac_u(0.0, x0, u0, &p, B0);
    MECH_CHECK(rc[0] == EOM_OK, "jac_u at a regular point: rc %d", rc[0]);

    for (b = 0; b < 3; ++b) {
        /* states */
        for (i = 0; i < HELICOPTER_NX; ++i) {
            double x[6], T, U, r[9], M[9], f[3];
            int e, pr, mr;
            memcpy(x, x0, sizeof x);
            x[i] = bad[b];
            snprintf(what, sizeof what, "%s = %s", helicopter_state_names[i], bad_name[b]);
            eval3(x, u0, &p, rc, out, what);
            if (i >= HELICOPTER_NQ) {
                /* a speed: M finite, f non-finite */
                MECH_CHECK(rc[0] == EOM_ERR_NONFINITE, "%s: rhs rc %d", what, rc[0]);
                MECH_CHECK(rc[1] == EOM_ERR_NONFINITE, "%s: jac_x rc %d", what, rc[1]);
                MECH_CHECK(rc[2] == EOM_OK &&
                               memcmp(out[2], B0, sizeof B0) == 0,
                           "%s: jac_u rc %d, or B differs from B at finite speeds", what, rc[2]);
            } else if (i > 0) {
                /* elevation or pitch: M itself is NaN */
                MECH_CHECK(rc[0] == EOM_ERR_SINGULAR_MASS && rc[1] == EOM_ERR_SINGULAR_MASS &&
                               rc[2] == EOM_ERR_SINGULAR_MASS,
                           "%s: rhs %d, jac_x %d, jac_u %d", what, rc[0], rc[1], rc[2]);
            } else {
                /* travel is cyclic: a generator may drop it from M and f altogether, so only the
                 * contract (checked in eval3) and "not OK with NaN in xdot" are required */
                MECH_CHECK(rc[0] != EOM_OK || all_finite(out[0], HELICOPTER_NX), "%s", what);
            }
            if (i == 0) {
                counts[0][rc[0] < 3 ? rc[0] : 0] += 1;
                counts[1][rc[1] < 3 ? rc[1] : 0] += 1;
                counts[2][rc[2] < 3 ? rc[2] : 0] += 1;
            }
            /* the unfactorized functions: NONFINITE whenever their result is non-finite */
            e = helicopter_energy(0.0, x, u0, &p, &T, &U);
            MECH_CHECK(e == EOM_ERR_NONFINITE || (e == EOM_OK && isfinite(T) && isfinite(U)),
                       "%s: energy rc %d (T %g, U %g)", what, e, T, U);
            if (i >= HELICOPTER_NQ)
                MECH_CHECK(e == EOM_ERR_NONFINITE, "%s: energy rc %d (T depends on it)", what, e);
            pr = helicopter_positions(0.0, x, u0, &p, r);
            MECH_CHECK(i >= HELICOPTER_NQ ? pr == EOM_OK && all_finite(r, 9)
                                          : pr == EOM_ERR_NONFINITE,
                       "%s: positions rc %d", what, pr);
            mr = helicopter_mass_forcing(0.0, x, u0, &p, M, f);
            MECH_CHECK(mr == EOM_ERR_NONFINITE || (i == 0 && mr == EOM_OK),
                       "%s: mass_forcing rc %d", what, mr);
        }
        /* inputs: f non-finite, df/dq too; B = M^-1 df/du does not depend on u */
        for (i = 0; i < HELICOPTER_NU; ++i) {
            double u[2];
            memcpy(u, u0, sizeof u);
            u[i] = bad[b];
            snprintf(what, sizeof what, "%s = %s", helicopter_input_names[i], bad_name[b]);
            eval3(x0, u, &p, rc, out, what);
            MECH_CHECK(rc[0] == EOM_ERR_NONFINITE && rc[1] == EOM_ERR_NONFINITE,
                       "%s: rhs %d, jac_x %d", what, rc[0], rc[1]);
            MECH_CHECK(rc[2] == EOM_OK && memcmp(out[2], B0, sizeof B0) == 0,
                       "%s: jac_u rc %d, or B differs", what, rc[2]);
        }
        /* parameters: g enters f only; La enters M */
        {
            helicopter_params q = p;
            q.g = bad[b];
            snprintf(what, sizeof what, "g = %s", bad_name[b]);
            eval3(x0, u0, &q, rc, out, what);
            MECH_CHECK(rc[0] == EOM_ERR_NONFINITE && rc[1] == EOM_ERR_NONFINITE &&
                           rc[2] == EOM_OK,
                       "%s: rhs %d, jac_x %d, jac_u %d", what, rc[0], rc[1], rc[2]);
            q = p;
            q.La = bad[b];
            snprintf(what, sizeof what, "La = %s", bad_name[b]);
            eval3(x0, u0, &q, rc, out, what);
            MECH_CHECK(rc[0] != EOM_OK && rc[1] != EOM_OK && rc[2] != EOM_OK,
                       "%s: rhs %d, jac_x %d, jac_u %d", what, rc[0], rc[1], rc[2]);
        }
    }
    printf("helicopter, non-finite travel: rhs returned OK/NONFINITE/SINGULAR %d/%d/%d times, "
           "jac_x %d/%d/%d, jac_u %d/%d/%d (NaN, +Inf, -Inf)\n",
           counts[0][0], counts[0][1], counts[0][2], counts[1][0], counts[1][1], counts[1][2],
           counts[2][0], counts[2][1], counts[2][2]);
    printf("helicopter: NaN/Inf in every state, input, g and La: documented codes, no crash\n");
}

static void check_top_and_pendulum(void)
{
    {
        top_params p;
        double x[6], out[TOP_NX * TOP_NX];
        int rc;
        top_default_params(&p);
        memcpy(x, top_x0, sizeof x);
        x[1] = 0.0; /* theta = 0: psi and phi turn about the same axis */
        fill(out, TOP_NX * TOP_NX);
        rc = top_rhs(0.0, x, NULL, &p, out);
        MECH_CHECK(rc == EOM_ERR_SINGULAR_MASS && untouched(out, TOP_NX), "top rhs rc %d", rc);
        rc = top_jac_x(0.0, x, NULL, &p, out);
        MECH_CHECK(rc == EOM_ERR_SINGULAR_MASS && untouched(out, TOP_NX * TOP_NX),
                   "top jac_x rc %d", rc);
        x[1] = 1e-3;
        rc = top_rhs(0.0, x, NULL, &p, out);
        MECH_CHECK(rc == EOM_OK && all_finite(out, TOP_NX), "top rhs at theta 1e-3: rc %d", rc);
    }
    {
        double_pendulum_params p;
        double x[4] = {0.5, -0.3, 0.0, 1.0}, out[16];
        const double u[2] = {0.0, 0.0};
        int rc;
        double_pendulum_default_params(&p);
        x[2] = (double)NAN;
        fill(out, 16);
        rc = double_pendulum_rhs(0.0, x, u, &p, out);
        MECH_CHECK(rc == EOM_ERR_NONFINITE && honours_contract(rc, out, 4),
                   "double pendulum rhs with NaN speed: rc %d", rc);
        rc = double_pendulum_jac_x(0.0, x, u, &p, out);
        MECH_CHECK(rc == EOM_ERR_NONFINITE && honours_contract(rc, out, 16),
                   "double pendulum jac_x with NaN speed: rc %d", rc);
    }
    printf("top at theta = 0: EOM_ERR_SINGULAR_MASS; double pendulum with a NaN speed: "
           "EOM_ERR_NONFINITE\n");
}

int main(void)
{
    check_gimbal_lock();
    check_stepper();
    check_nonfinite_helicopter();
    check_top_and_pendulum();
    return mech_exit("mech_errors");
}
