/* eom_model's joints (joint_origins, joint_parents, point_joints) against hand-written kinematics:
 * - hinge (tests/web/joints.def: A = trans(0, 0, h) rotx(q), bob = A [0, 0, -l]): one joint at
 *   (0, 0, h), fixed, the bob at (0, l sin q, h - l cos q) hanging from it;
 * - gimbal (outer = trans(c, 0, h) rotz(a), inner = outer rotx(b)): the two frames' joints are
 *   one, the centre (c, 0, h), fixed; the rotor's centre Rz(a) Rx(b) [0, 0, -l] from it;
 * - offset_gimbal (inner = outer trans(0, d, 0) rotx(b)): the centre, fixed, and the inner axis
 *   at (c - d sin a, d cos a, h) hanging from it, the rotor from the inner axis;
 * - cart_pendulum (cart = trans(x, 0, 0), arm = cart roty(q)): the joint at (x, 0, 0), free;
 * - models.def: the double pendulum's joints at the origin (fixed) and at bob1 (l1 sin q1,
 *   -l1 cos q1, 0), bob1 on the first and bob2 on bob1 (point_parents); the helicopter's at the
 *   origin and at its pitch axis Rz(lambda) Rx(epsilon) [0, La, 0] = (-La sin(lambda) cos(eps),
 *   La cos(lambda) cos(eps), La sin(eps)), the rotors on the pitch axis, the counterweight on the
 *   origin; the gyrocompass's gimbal centre at the origin, fixed;
 * - every model of models.def with joints, at random states and times: a fixed joint stays put,
 *   a joint keeps its distance to its parent joint and a point to its joint (rigid links), and
 *   parents come before their children. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cart_pendulum.h"
#include "gimbal.h"
#include "hinge.h"
#include "offset_gimbal.h"
#include "test_util.h"
#include "web_param.h"

#define NEAR(a, b) (fabs((a) - (b)) <= 1e-12 * (1 + fabs(b)))

static const double states[3][2] = {{0.3, -0.2}, {-1.2, 0.9}, {2.5, 1.7}};

static void check_vec(const char *what, int s, const double *got, const double *want)
{
    int c;
    for (c = 0; c < 3; ++c)
        CHECK(NEAR(got[c], want[c]), "%s at state %d, coordinate %d: %.17g, expected %.17g", what, s, c, got[c], want[c]);
}

static void check_structure(const eom_model *m, int njoints, const int *parents, const int *point_joints)
{
    int j;
    CHECK(m->njoints == njoints && m->joint_origins != NULL && m->joint_parents != NULL && m->point_joints != NULL &&
              m->joint_names != NULL,
          "%s: %d joints, with origins, parents, names (got %d)", m->name, njoints, m->njoints);
    if (m->njoints != njoints || m->joint_parents == NULL || m->point_joints == NULL)
        return;
    for (j = 0; j < njoints; ++j)
        CHECK(m->joint_parents[j] == parents[j], "%s: joint %s hangs from %d, expected %d", m->name, m->joint_names[j],
              m->joint_parents[j], parents[j]);
    for (j = 0; j < m->npoints; ++j)
        CHECK(m->point_joints[j] == point_joints[j], "%s: point %s on joint %d, expected %d", m->name, m->point_names[j],
              m->point_joints[j], point_joints[j]);
}

static void test_hinge(void)
{
    hinge_params p;
    double x[2] = {0}, r[3], pos[3];
    const int parents[] = {-1}, points[] = {0};
    int s;
    hinge_default_params(&p);
    check_structure(&hinge_model, 1, parents, points);
    CHECK(strcmp(hinge_joint_names[0], "A") == 0, "hinge: the joint is named after frame A: %s", hinge_joint_names[0]);
    for (s = 0; s < 3; ++s) {
        const double q = states[s][0];
        const double hand_joint[3] = {0, 0, p.h}, hand_bob[3] = {0, p.l * sin(q), p.h - p.l * cos(q)};
        x[0] = q;
        CHECK(hinge_joint_origins(0.0, x, NULL, &p, r) == EOM_OK, "hinge: joint_origins");
        check_vec("hinge: the hinge", s, r, hand_joint);
        CHECK(hinge_model.joint_origins(0.0, x, NULL, &p, r) == EOM_OK, "hinge: the descriptor's joint_origins");
        check_vec("hinge: the hinge through the descriptor", s, r, hand_joint);
        CHECK(hinge_positions(0.0, x, NULL, &p, pos) == EOM_OK, "hinge: positions");
        check_vec("hinge: the bob", s, pos, hand_bob);
    }
}

/* Rz(a) Rx(b) v */
static void rzrx(double a, double b, const double *v, double *out)
{
    const double y = cos(b) * v[1] - sin(b) * v[2], z = sin(b) * v[1] + cos(b) * v[2];
    out[0] = cos(a) * v[0] - sin(a) * y;
    out[1] = sin(a) * v[0] + cos(a) * y;
    out[2] = z;
}

static void test_gimbals(void)
{
    gimbal_params g;
    offset_gimbal_params o;
    const int g_parents[] = {-1}, g_points[] = {0}, o_parents[] = {-1, 0}, o_points[] = {1};
    double x[4] = {0}, r[6], pos[3], down[3], want[3];
    const double below[3] = {0, 0, -0.25};
    int s;
    gimbal_default_params(&g);
    offset_gimbal_default_params(&o);
    check_structure(&gimbal_model, 1, g_parents, g_points);
    check_structure(&offset_gimbal_model, 2, o_parents, o_points);
    for (s = 0; s < 3; ++s) {
        const double a = states[s][0], b = states[s][1];
        const double centre[3] = {g.c, 0, g.h};
        x[0] = a, x[1] = b;
        rzrx(a, b, below, down);
        CHECK(gimbal_joint_origins(0.0, x, NULL, &g, r) == EOM_OK, "gimbal: joint_origins");
        check_vec("gimbal: the centre", s, r, centre);
        CHECK(gimbal_positions(0.0, x, NULL, &g, pos) == EOM_OK, "gimbal: positions");
        want[0] = g.c + down[0], want[1] = down[1], want[2] = g.h + down[2];
        check_vec("gimbal: the rotor", s, pos, want);
        CHECK(offset_gimbal_joint_origins(0.0, x, NULL, &o, r) == EOM_OK, "offset_gimbal: joint_origins");
        check_vec("offset_gimbal: the centre", s, r, centre);
        want[0] = o.c - o.d * sin(a), want[1] = o.d * cos(a), want[2] = o.h;
        check_vec("offset_gimbal: the inner axis", s, r + 3, want);
        CHECK(offset_gimbal_positions(0.0, x, NULL, &o, pos) == EOM_OK, "offset_gimbal: positions");
        want[0] += down[0], want[1] += down[1], want[2] += down[2];
        check_vec("offset_gimbal: the rotor", s, pos, want);
    }
}

static void test_cart(void)
{
    cart_pendulum_params p;
    const int parents[] = {-2}, points[] = {0};
    double x[4] = {0}, r[3];
    int s;
    cart_pendulum_default_params(&p);
    check_structure(&cart_pendulum_model, 1, parents, points);
    for (s = 0; s < 3; ++s) {
        const double want[3] = {states[s][0], 0, 0};
        x[0] = states[s][0], x[1] = states[s][1];
        CHECK(cart_pendulum_joint_origins(0.0, x, NULL, &p, r) == EOM_OK, "cart_pendulum: joint_origins");
        check_vec("cart_pendulum: the cart's joint", s, r, want);
    }
}

static int state_index(const eom_model *m, const char *name)
{
    int i;
    for (i = 0; i < m->nx; ++i)
        if (strcmp(m->state_names[i], name) == 0)
            return i;
    CHECK(0, "%s: no state %s", m->name, name);
    return 0;
}

static void test_registry_models(void)
{
    double blk[512], x[64], r[12];
    const int dp_parents[] = {-1, 0}, dp_points[] = {0, -1};
    const int heli_parents[] = {-1, 0}, heli_points[] = {1, 1, 0};
    const int gyro_parents[] = {-1};
    const eom_model *m;
    int s;
    if ((m = test_model("double_pendulum")) != NULL) {
        check_structure(m, 2, dp_parents, dp_points);
        m->default_params(blk);
        for (s = 0; s < 3 && m->njoints == 2; ++s) {
            const double l1 = web_param(m, blk, "l1"), q1 = states[s][0];
            const double origin[3] = {0, 0, 0}, bob1[3] = {l1 * sin(q1), -l1 * cos(q1), 0};
            memcpy(x, m->x0, sizeof(double) * (size_t)m->nx);
            x[0] = q1, x[1] = states[s][1];
            CHECK(m->joint_origins(0.0, x, m->u0, blk, r) == EOM_OK, "double_pendulum: joint_origins");
            check_vec("double_pendulum: the first joint", s, r, origin);
            check_vec("double_pendulum: the second joint", s, r + 3, bob1);
        }
    }
    if ((m = test_model("helicopter")) != NULL) {
        check_structure(m, 2, heli_parents, heli_points);
        m->default_params(blk);
        for (s = 0; s < 3 && m->njoints == 2; ++s) {
            const double La = web_param(m, blk, "La"), l = states[s][0], e = states[s][1];
            const double origin[3] = {0, 0, 0}, pitch[3] = {-La * sin(l) * cos(e), La * cos(l) * cos(e), La * sin(e)};
            memcpy(x, m->x0, sizeof(double) * (size_t)m->nx);
            x[state_index(m, "lambda")] = l, x[state_index(m, "epsilon")] = e, x[state_index(m, "p")] = 0.7 * s;
            CHECK(m->joint_origins(0.0, x, m->u0, blk, r) == EOM_OK, "helicopter: joint_origins");
            check_vec("helicopter: the travel and elevation joint", s, r, origin);
            check_vec("helicopter: the pitch axis", s, r + 3, pitch);
        }
    }
    if ((m = test_model("gyrocompass")) != NULL) {
        CHECK(m->njoints == 1 && m->joint_parents != NULL && m->joint_parents[0] == gyro_parents[0],
              "gyrocompass: one joint, fixed (%d)", m->njoints);
        m->default_params(blk);
        memcpy(x, m->x0, sizeof(double) * (size_t)m->nx);
        x[0] += 0.3, x[1] -= 0.2;
        if (m->njoints == 1) {
            const double origin[3] = {0, 0, 0};
            CHECK(m->joint_origins(0.0, x, m->u0, blk, r) == EOM_OK, "gyrocompass: joint_origins");
            check_vec("gyrocompass: the gimbal centre", 0, r, origin);
        }
    }
}

static double distance(const double *a, const double *b)
{
    return sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

#define MAXJ 16
#define MAXP 16

/* Rigid links: the same distances at every state. */
static void test_rigid(const eom_model *m)
{
    double blk[512], x[64], j[3][3 * MAXJ], p[3][3 * MAXP], t[3] = {0.0, 0.37, 1.9};
    int s, k, i;
    if (m->njoints > MAXJ || m->npoints > MAXP || m->nx > 64) {
        CHECK(0, "%s: sizes for the test", m->name);
        return;
    }
    m->default_params(blk);
    srand(7);
    for (s = 0; s < 3; ++s) {
        memcpy(x, m->x0, sizeof(double) * (size_t)m->nx);
        if (s > 0)
            for (i = 0; i < m->nx; ++i)
                x[i] += 0.6 * ((double)rand() / RAND_MAX - 0.5);
        if (m->normalize != NULL)
            CHECK(m->normalize(x) == EOM_OK, "%s: normalize", m->name);
        CHECK(m->joint_origins(t[s], x, m->u0, blk, j[s]) == EOM_OK, "%s: joint_origins", m->name);
        CHECK(m->positions(t[s], x, m->u0, blk, p[s]) == EOM_OK, "%s: positions", m->name);
    }
    for (k = 0; k < m->njoints; ++k) {
        const int parent = m->joint_parents[k];
        CHECK(parent >= -2 && parent < k, "%s: joint %d's parent %d comes before it", m->name, k, parent);
        for (s = 1; s < 3 && parent == -1; ++s)
            CHECK(distance(j[s] + 3 * k, j[0] + 3 * k) <= 1e-9 * (1 + distance(j[0] + 3 * k, (double[3]){0, 0, 0})),
                  "%s: fixed joint %s moved by %g", m->name, m->joint_names[k], distance(j[s] + 3 * k, j[0] + 3 * k));
        for (s = 1; s < 3 && parent >= 0 && parent < k; ++s) {
            const double d0 = distance(j[0] + 3 * k, j[0] + 3 * parent), d = distance(j[s] + 3 * k, j[s] + 3 * parent);
            CHECK(fabs(d - d0) <= 1e-9 * (1 + d0), "%s: joint %s to its parent: %.17g, then %.17g", m->name,
                  m->joint_names[k], d0, d);
        }
    }
    for (k = 0; k < m->npoints; ++k) {
        const int at = m->point_joints[k];
        CHECK(at >= -1 && at < m->njoints, "%s: point %s's joint %d", m->name, m->point_names[k], at);
        for (s = 1; s < 3 && at >= 0 && at < m->njoints; ++s) {
            const double d0 = distance(p[0] + 3 * k, j[0] + 3 * at), d = distance(p[s] + 3 * k, j[s] + 3 * at);
            CHECK(fabs(d - d0) <= 1e-9 * (1 + d0), "%s: point %s to its joint: %.17g, then %.17g", m->name,
                  m->point_names[k], d0, d);
        }
    }
}

int main(void)
{
    int i, with_joints = 0;
    test_hinge();
    test_gimbals();
    test_cart();
    test_registry_models();
    for (i = 0; i < eom_all_models_count; ++i) {
        const eom_model *m = eom_all_models[i];
        if (m->njoints == 0)
            continue;
        ++with_joints;
        test_rigid(m);
    }
    CHECK(with_joints >= 10, "%d models with joints", with_joints);
    return test_exit_status("anim_joints");
}
