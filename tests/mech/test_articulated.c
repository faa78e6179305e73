/* test_articulated.c - the articulated-body spelling of rhs, jac_x and jac_u (gen/emit/
 * articulated.h) against the mass-matrix spelling of the same model (M, f and the LDL^T solve;
 * jac_x by the Newton-Euler residual), against the explicit form (qdd = M^-1 f solved by GiNaC)
 * where the model has three speeds, and its Jacobians against central differences of its own
 * rhs. tests/mech/articulated.def holds each mechanism under several names: _ab emitted with
 * --spelling articulated, _mm with --spelling mass_matrix, _ex with option explicit, _kab by
 * Kane's method with the rates as speeds (articulated). The mechanisms are a branched tree with
 * full inertias, a prismatic joint, a prescribed time-dependent rotation, a force, a torque, a
 * genforce, a potential and a dissipation function, a three-link spatial arm, and a rig with a
 * translation joint along a slanted axis with a prescribed t-part, a rotation about an
 * unnormalized axis with a prescribed rate, forces and a torque in inertial axes and in another
 * link's axes that depend on coordinates and rates, and a potential and a dissipation that couple
 * two branches (jac_x of the _ab and _kab copies by route (3), gen/emit/articulated_jacobian.h). The copies
 * share the parameter list, so one parameter block serves all of them. At an exactly singular M
 * (zero masses) the articulated spelling returns EOM_ERR_SINGULAR_MASS like the mass-matrix one
 * (a mass matrix singular only in rounding: test_articulated_pivot.c). tests/mech/articulated_chain.def adds
 * a 12-link planar chain and a 10-coordinate tree of full bodies (scripts/nlink.sh, tree.sh),
 * whose _ab jac_x is the one in pieces solved by the recursion's factors: against the _mm copy
 * (relative 1e-11 or absolute 1e-10: their rhs already differ by 6e-12 absolute there) and
 * against central differences of its own rhs (step cbrt(eps) times the variable's scale,
 * eom_difftest.c; 1e-9 and 1e-8). The _abl and _kabl copies (the same models, generated with
 * --jac-x-form loops: jac_x's columns as loops over the state columns, gen/emit/articulated_loops.h)
 * against the straight-line route (3) of the _ab copies, the mass-matrix _mm copies and central
 * differences, with the same tolerances; and a 3-D chain of 5 links (scripts/nlink.sh 5 3d) the
 * three ways: loops, straight-line, mass matrix. */
#include <stdio.h>
#include <string.h>

#include "arm_ab.h"
#include "arm_ex.h"
#include "arm_abl.h"
#include "arm_mm.h"
#include "chain12_abl.h"
#include "chain5d_l.h"
#include "chain5d_m.h"
#include "chain5d_s.h"
#include "chain12_ab.h"
#include "chain12_mm.h"
#include "eom_difftest.h"
#include "mech_util.h"
#include "rig_ab.h"
#include "rig_abl.h"
#include "rig_kab.h"
#include "rig_kabl.h"
#include "rig_mm.h"
#include "tree_ab.h"
#include "tree_abl.h"
#include "tree_kab.h"
#include "tree_kabl.h"
#include "tree_mm.h"
#include "tree8_ab.h"
#include "tree8_abl.h"
#include "tree8_mm.h"

static void compare(const eom_model *tested, const eom_model *reference, unsigned long seed, double scale_x, double abs_tol)
{
    eom_difftest_options o;
    char label[128];
    double e[3] = {0, 0, 0};
    MECH_CHECK(tested->nx == reference->nx && tested->nu == reference->nu && tested->np == reference->np &&
                   tested->params_size == reference->params_size,
               "%s and %s differ in size", tested->name, reference->name);
    eom_difftest_defaults(&o);
    o.seed = seed;
    o.points = 200;
    o.scale_x = scale_x;
    o.scale_u = 2.0;
    o.scale_p = 0.3;
    o.t_max = 3.0;
    o.rel_tol = 1e-11;
    if (abs_tol > 0.0)
        o.abs_tol = abs_tol;
    snprintf(label, sizeof label, "%s rhs vs %s", tested->name, reference->name);
    e[0] = mech_difftest(label, tested, EOM_FN_RHS, 0, NULL, reference->rhs, &o);
    snprintf(label, sizeof label, "%s jac_x vs %s", tested->name, reference->name);
    e[1] = mech_difftest(label, tested, EOM_FN_JAC_X, 0, NULL, reference->jac_x, &o);
    if (tested->nu > 0) {
        snprintf(label, sizeof label, "%s jac_u vs %s", tested->name, reference->name);
        e[2] = mech_difftest(label, tested, EOM_FN_JAC_U, 0, NULL, reference->jac_u, &o);
    }
    printf("%s vs %s: worst rel err rhs %.3g, jac_x %.3g, jac_u %.3g\n", tested->name, reference->name, e[0], e[1],
           e[2]);
}

static void finite_differences(const eom_model *m, unsigned long seed, double rel_tol)
{
    eom_difftest_options o;
    char label[128];
    eom_difftest_fd_defaults(&o);
    if (rel_tol > 0.0)
        o.rel_tol = rel_tol;
    o.seed = seed;
    o.scale_x = 1.0;
    o.scale_u = 2.0;
    o.t_max = 3.0;
    snprintf(label, sizeof label, "%s jac_x vs central differences", m->name);
    mech_difftest(label, m, EOM_FN_JAC_X, 1, NULL, NULL, &o);
    if (m->nu == 0)
        return;
    snprintf(label, sizeof label, "%s jac_u vs central differences", m->name);
    mech_difftest(label, m, EOM_FN_JAC_U, 1, NULL, NULL, &o);
}

/* All masses zero (the inertias stay): the prismatic joint's pivot is zero, M is singular. */
static void check_singular(const eom_model *m)
{
    double p[64], out[256];
    int k, rc;
    MECH_CHECK(m->params_size <= sizeof p, "%s: parameter block too large", m->name);
    m->default_params(p);
    for (k = 0; k < m->np; ++k)
        if (m->param_names[k][0] == 'm')
            p[m->param_offsets[k] / sizeof(double)] = 0.0;
    rc = m->rhs(0.0, m->x0, m->u0, p, out);
    MECH_CHECK(rc == EOM_ERR_SINGULAR_MASS, "%s rhs with zero masses: rc %d", m->name, rc);
    rc = m->jac_x(0.0, m->x0, m->u0, p, out);
    MECH_CHECK(rc == EOM_ERR_SINGULAR_MASS, "%s jac_x with zero masses: rc %d", m->name, rc);
    rc = m->jac_u(0.0, m->x0, m->u0, p, out);
    MECH_CHECK(rc == EOM_ERR_SINGULAR_MASS, "%s jac_u with zero masses: rc %d", m->name, rc);
}

int main(void)
{
    compare(&tree_ab_model, &tree_mm_model, 11ul, 1.0, 0.0);
    compare(&tree_ab_model, &tree_mm_model, 12ul, 3.0, 0.0);
    compare(&tree_kab_model, &tree_mm_model, 13ul, 1.0, 0.0);
    compare(&arm_ab_model, &arm_mm_model, 14ul, 1.0, 0.0);
    compare(&arm_ab_model, &arm_ex_model, 15ul, 2.0, 0.0);
    compare(&rig_ab_model, &rig_mm_model, 23ul, 1.0, 0.0);
    compare(&rig_ab_model, &rig_mm_model, 24ul, 3.0, 0.0);
    compare(&rig_kab_model, &rig_mm_model, 25ul, 1.0, 0.0);
    finite_differences(&rig_ab_model, 26ul, 0.0);
    finite_differences(&rig_kab_model, 27ul, 0.0);
    finite_differences(&tree_ab_model, 16ul, 0.0);
    finite_differences(&tree_kab_model, 17ul, 0.0);
    finite_differences(&arm_ab_model, 18ul, 0.0);
    /* the two spellings' rhs differ by up to 6.4e-12 absolute on the 12-link chain, 4e-10 of a
     * small entry (the recursion and the LDL^T solve round differently where M is
     * ill-conditioned): relative 1e-11 or absolute 1e-10 there */
    compare(&chain12_ab_model, &chain12_mm_model, 19ul, 1.0, 1e-10);
    compare(&tree8_ab_model, &tree8_mm_model, 20ul, 1.0, 1e-10);
    /* central differences: their truncation error (the step squared times the third derivative)
     * reaches 1.4e-9 of a row's scale on the tree */
    finite_differences(&chain12_ab_model, 21ul, 1e-9);
    finite_differences(&tree8_ab_model, 22ul, 1e-8);
    /* the loop form against the straight-line route (3), the mass-matrix spelling and central
     * differences */
    compare(&tree_abl_model, &tree_ab_model, 31ul, 1.0, 0.0);
    compare(&tree_abl_model, &tree_mm_model, 32ul, 3.0, 0.0);
    compare(&tree_kabl_model, &tree_kab_model, 33ul, 1.0, 0.0);
    compare(&arm_abl_model, &arm_ab_model, 34ul, 1.0, 0.0);
    compare(&arm_abl_model, &arm_mm_model, 35ul, 2.0, 0.0);
    compare(&rig_abl_model, &rig_ab_model, 36ul, 1.0, 0.0);
    compare(&rig_abl_model, &rig_mm_model, 37ul, 3.0, 0.0);
    compare(&rig_kabl_model, &rig_mm_model, 38ul, 1.0, 0.0);
    finite_differences(&rig_abl_model, 39ul, 0.0);
    finite_differences(&rig_kabl_model, 40ul, 0.0);
    finite_differences(&tree_abl_model, 41ul, 0.0);
    finite_differences(&arm_abl_model, 42ul, 0.0);
    compare(&chain12_abl_model, &chain12_ab_model, 43ul, 1.0, 1e-10);
    compare(&chain12_abl_model, &chain12_mm_model, 44ul, 1.0, 1e-10);
    compare(&tree8_abl_model, &tree8_ab_model, 45ul, 1.0, 1e-10);
    compare(&tree8_abl_model, &tree8_mm_model, 46ul, 1.0, 1e-10);
    finite_differences(&chain12_abl_model, 47ul, 1e-9);
    finite_differences(&tree8_abl_model, 48ul, 1e-8);
    compare(&chain5d_l_model, &chain5d_s_model, 49ul, 1.0, 1e-10);
    compare(&chain5d_l_model, &chain5d_m_model, 50ul, 1.0, 1e-10);
    finite_differences(&chain5d_l_model, 51ul, 1e-9);
    check_singular(&tree_ab_model);
    check_singular(&tree_abl_model);
    return mech_exit("mech_articulated");
}
