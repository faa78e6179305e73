/* eom_model.body_poses against hand-written kinematics, and runtime/eom_ellipsoid.c against the
 * ellipsoid the spindle model was written from:
 * - damped_pendulum (body rod = rotz(q), centre [0, -l, 0], inertia(J, J, J)): centre
 *   l (sin q, -cos q, 0), R = Rz(q), mass m, inertia diag(J, J, J);
 * - spindle (rod = rotz(q), centre [r, 0, 0], inertia(I1, I2, I3) in axes turned by beta): centre
 *   r (cos q, sin q, 0), R = Rz(q), inertia Rz(beta) diag(I1, I2, I3) Rz(beta)^T; its ellipsoid
 *   has the semi-axes 1, 0.1, 0.05 its moments were computed from, the long one along
 *   (cos beta, sin beta, 0);
 * - every model with bodies: R is a rotation and the centre is the body's named point
 *   (m->positions);
 * - eom_ellipsoid_axes on a flat body (I3 = I1 + I2: c drawn at EOM_ELLIPSOID_MIN_AXIS of the
 *   largest), a massless one and one with a moment beyond the sum of the other two. */
#include <math.h>
#include <string.h>

#include "eom_ellipsoid.h"
#include "test_util.h"
#include "web_param.h"

#define NEAR(a, b, tol) (fabs((a) - (b)) <= (tol))

static void check_rotation(const char *name, const double *R)
{
    int i, j, k;
    double det = R[0] * (R[4] * R[8] - R[5] * R[7]) - R[1] * (R[3] * R[8] - R[5] * R[6]) +
                 R[2] * (R[3] * R[7] - R[4] * R[6]);
    for (i = 0; i < 3; ++i)
        for (j = 0; j < 3; ++j) {
            double d = 0;
            for (k = 0; k < 3; ++k)
                d += R[3 * k + i] * R[3 * k + j];
            CHECK(NEAR(d, i == j, 1e-12), "%s: R^T R (%d, %d) = %.17g", name, i, j, d);
        }
    CHECK(NEAR(det, 1, 1e-12), "%s: det R = %.17g", name, det);
}

/* The pose of body 0 of model at q (the first state), against centre c, R = Rz(q), mass, I. */
static void check_planar(const char *model, double q, const double *c, double mass, const double *I)
{
    const eom_model *m = test_model(model);
    double blk[64], x[16] = {0}, r[EOM_BODY_POSE_ENTRIES], R[9];
    int k;
    if (m == NULL)
        return;
    CHECK(m->nbodies == 1 && m->body_poses != NULL, "%s: one body with its pose", model);
    if (m->nbodies != 1 || m->body_poses == NULL)
        return;
    m->default_params(blk);
    x[0] = q;
    CHECK(m->body_poses(0.0, x, m->u0, blk, r) == EOM_OK, "%s: body_poses", model);
    R[0] = cos(q), R[1] = -sin(q), R[2] = 0, R[3] = sin(q), R[4] = cos(q), R[5] = 0, R[6] = 0, R[7] = 0, R[8] = 1;
    for (k = 0; k < 3; ++k)
        CHECK(NEAR(r[k], c[k], 1e-14), "%s: centre %d = %.17g, by hand %.17g", model, k, r[k], c[k]);
    for (k = 0; k < 9; ++k)
        CHECK(NEAR(r[3 + k], R[k], 1e-14), "%s: R[%d] = %.17g, Rz(q) %.17g", model, k, r[3 + k], R[k]);
    CHECK(NEAR(r[12], mass, 1e-15), "%s: mass %.17g", model, r[12]);
    for (k = 0; k < 6; ++k)
        CHECK(NEAR(r[13 + k], I[k], 1e-15), "%s: inertia entry %d = %.17g, by hand %.17g", model, k, r[13 + k], I[k]);
}

int main(void)
{
    double blk[64], q = 0.7;
    const eom_model *m;
    int i, k;
    if ((m = test_model("damped_pendulum")) != NULL) {
        double l, J, mass, c[3], I[6];
        m->default_params(blk);
        l = web_param(m, blk, "l"), J = web_param(m, blk, "J"), mass = web_param(m, blk, "m");
        c[0] = l * sin(q), c[1] = -l * cos(q), c[2] = 0;
        I[0] = I[1] = I[2] = J, I[3] = I[4] = I[5] = 0;
        check_planar("damped_pendulum", q, c, mass, I);
    }
    if ((m = test_model("spindle")) != NULL) {
        double r, b, I1, I2, I3, mass, c[3], I[6], pose[EOM_BODY_POSE_ENTRIES], axes[3], E[9], x[2] = {0, 0};
        m->default_params(blk);
        r = web_param(m, blk, "r"), b = web_param(m, blk, "beta"), mass = web_param(m, blk, "m");
        I1 = web_param(m, blk, "I1"), I2 = web_param(m, blk, "I2"), I3 = web_param(m, blk, "I3");
        c[0] = r * cos(q), c[1] = r * sin(q), c[2] = 0;
        I[0] = I1 * cos(b) * cos(b) + I2 * sin(b) * sin(b);
        I[1] = I1 * sin(b) * sin(b) + I2 * cos(b) * cos(b);
        I[2] = I3;
        I[3] = (I1 - I2) * cos(b) * sin(b);
        I[4] = I[5] = 0;
        check_planar("spindle", q, c, mass, I);
        if (m->body_poses(0.0, x, m->u0, blk, pose) == EOM_OK &&
            eom_ellipsoid_axes(pose[12], pose + 13, axes, E) == EOM_OK) {
            const double want[3] = {1, 0.1, 0.05};
            int longest = 0;
            for (k = 0; k < 3; ++k)
                if (axes[k] > axes[longest])
                    longest = k;
            for (k = 0; k < 3; ++k) {
                int found = 0;
                for (i = 0; i < 3; ++i)
                    found |= NEAR(axes[i], want[k], 1e-12);
                CHECK(found, "spindle: a semi-axis of %.17g among %.17g %.17g %.17g", want[k], axes[0], axes[1], axes[2]);
            }
            CHECK(NEAR(fabs(E[longest] * cos(b) + E[3 + longest] * sin(b)), 1, 1e-12),
                  "spindle: the long axis (%.17g, %.17g, %.17g) is along (cos beta, sin beta, 0)", E[longest],
                  E[3 + longest], E[6 + longest]);
            check_rotation("spindle's principal axes", E);
        } else {
            CHECK(0, "spindle: no ellipsoid");
        }
    }
    for (i = 0; i < eom_all_models_count; ++i) {
        double x[64], r[EOM_BODY_POSE_ENTRIES * 4], pos[3 * 16];
        m = eom_all_models[i];
        if (m->nbodies == 0)
            continue;
        CHECK(m->nbodies <= 4 && m->npoints <= 16 && m->nx <= 64, "%s: sizes for the test", m->name);
        m->default_params(blk);
        memcpy(x, m->x0, sizeof(double) * (size_t)m->nx);
        CHECK(m->body_poses(0.3, x, m->u0, blk, r) == EOM_OK && m->positions(0.3, x, m->u0, blk, pos) == EOM_OK,
              "%s: body_poses and positions", m->name);
        for (k = 0; k < m->nbodies; ++k) {
            int at = -1, j;
            for (j = 0; j < m->npoints; ++j)
                if (strcmp(m->point_names[j], m->body_names[k]) == 0)
                    at = j;
            check_rotation(m->name, r + EOM_BODY_POSE_ENTRIES * k + 3);
            CHECK(at >= 0, "%s: body %s is a named point", m->name, m->body_names[k]);
            for (j = 0; j < 3 && at >= 0; ++j)
                CHECK(NEAR(r[EOM_BODY_POSE_ENTRIES * k + j], pos[3 * at + j], 1e-9 * (1 + fabs(pos[3 * at + j]))),
                      "%s: centre of %s, coordinate %d", m->name, m->body_names[k], j);
        }
    }
    {
        /* flat: a disk of radius 1 in x-y, I3 = I1 + I2 = m/2 (with I1 = I2 = m/4) */
        const double flat[6] = {0.25, 0.25, 0.5, 0, 0, 0}, beyond[6] = {0.25, 0.25, 0.7, 0, 0, 0};
        double axes[3], E[9];
        CHECK(eom_ellipsoid_axes(1.0, flat, axes, E) == EOM_OK, "flat body: an ellipsoid");
        CHECK(NEAR(axes[0], sqrt(5.0 / 4.0), 1e-12) && NEAR(axes[1], sqrt(5.0 / 4.0), 1e-12) &&
                  NEAR(axes[2], EOM_ELLIPSOID_MIN_AXIS * sqrt(5.0 / 4.0), 1e-12),
              "flat body: semi-axes %.17g %.17g %.17g", axes[0], axes[1], axes[2]);
        CHECK(eom_ellipsoid_axes(0.0, flat, axes, E) == EOM_ERR_BAD_ARGUMENT, "massless body: no ellipsoid");
        CHECK(eom_ellipsoid_axes(1.0, beyond, axes, E) == EOM_OK &&
                  NEAR(axes[2], EOM_ELLIPSOID_MIN_AXIS * sqrt(5.0 * 0.7 / 2.0), 1e-12),
              "I3 > I1 + I2: c drawn at the minimum, %.17g", axes[2]);
    }
    return test_exit_status("anim_body_poses");
}
