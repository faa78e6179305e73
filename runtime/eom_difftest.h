/* eom_difftest.h - diff-test any emitted function against hand-written C, and Jacobians against
 * finite differences.
 *
 * A modeller who has equations from a paper or a hand derivation writes them as a C function with
 * the signature of eom_rhs_fn (rhs, jac_x, jac_u and outputs all share it) and compares it with the
 * generated one at many random points: states, inputs and parameters drawn uniformly in a box
 * around the model's x0, u0 and default parameters (or a centre of the caller's), time in
 * [t_min, t_max]. The report names the worst component ("xdot[T]", "jac_x[T][h]") with both
 * values, so a wrong term shows as the equation and the variable it sits in.
 *
 * Points come from a seeded PRNG (splitmix64) keyed by the point index: the same seed gives the
 * same points on every machine, and eom_difftest_point regenerates the point of a failure.
 * Nothing allocates; the caller provides eom_difftest_work_size doubles of workspace.
 */
#ifndef EOM_DIFFTEST_H
#define EOM_DIFFTEST_H

#include <stddef.h>
#include <stdio.h>

#include "eom_model.h"

typedef enum eom_fn_kind {
    EOM_FN_RHS,    /* xdot, nx entries */
    EOM_FN_JAC_X,  /* d xdot / dx, nx*nx row-major */
    EOM_FN_JAC_U,  /* d xdot / du, nx*nu row-major */
    EOM_FN_OUTPUTS /* y, ny entries */
} eom_fn_kind;

typedef struct eom_difftest_options {
    unsigned long seed;
    int points; /* random points (>= 1) */
    /* Component i of the state is drawn uniformly in c_i +- scale_x * max(|c_i|, 1), where c is
     * x_center (or the model's x0); inputs likewise (c = u_center or u0). Parameter i is drawn in
     * c_i +- scale_p * |c_i| (scale_p when c_i is 0), relative because physical constants can be
     * tiny and must keep their sign. A scale of 0 pins them. */
    double scale_x, scale_u, scale_p;
    const double *x_center; /* nx values, or NULL for model->x0 */
    const double *u_center; /* nu values, or NULL for model->u0 */
    const void *p_center;   /* a parameter block, or NULL for the model's defaults */
    double t_min, t_max;    /* time drawn uniformly in [t_min, t_max] */
    /* A component passes when |a - b| <= abs_tol + rel_tol * scale, where scale is max(|a|, |b|)
     * for eom_difftest_compare and is described at eom_difftest_fd for finite differences. */
    double abs_tol, rel_tol;
} eom_difftest_options;

/* Defaults for comparing two exact implementations: seed 1, 500 points, scales 0.1, t in [0, 1],
 * abs_tol 1e-12, rel_tol 1e-9 (rounding differences between two orderings of the same formula). */
void eom_difftest_defaults(eom_difftest_options *o);

/* Defaults for eom_difftest_fd: as above but 200 points, abs_tol 1e-12, rel_tol 1e-6 (central
 * differences are good to about eps^(2/3) ~ 4e-11 relative). */
void eom_difftest_fd_defaults(eom_difftest_options *o);

typedef struct eom_difftest_report {
    int pass;      /* 1 when every component at every point is within tolerance */
    int points;    /* points evaluated */
    long compared; /* components compared */
    long failures; /* components outside tolerance */
    /* The worst component: largest |a - b| / tolerance over all points. */
    int worst_point;        /* its point index (-1 when nothing was compared) */
    int worst_row;          /* its row: state (rhs, Jacobians) or output index */
    int worst_col;          /* its column: state (jac_x) or input (jac_u); -1 for vectors */
    char worst_name[96];    /* "xdot[T]", "jac_x[T][h]", "jac_u[T][w1]", "y[heat]" */
    double worst_t;         /* the time of that point */
    double worst_tested;    /* the value of the function under test (the emitted one) */
    double worst_reference; /* the reference value (hand-written, or finite differences) */
    double worst_abs_err;   /* |tested - reference| */
    double worst_rel_err;   /* |tested - reference| / max(|tested|, |reference|) (0 when both 0) */
    double worst_ratio;     /* |tested - reference| / tolerance; > 1 fails */
    char message[320];      /* one-line summary, or why the comparison could not run */
} eom_difftest_report;

/* Doubles of workspace for either comparison on this model (0 for a NULL or empty model). */
size_t eom_difftest_work_size(const eom_model *model);

/* Compare tested against reference (both with the signature of the kind: eom_rhs_fn,
 * eom_jac_fn and eom_out_fn are one type). tested may be NULL for the model's own function of that
 * kind. Returns EOM_OK when the comparison ran (then see report->pass), EOM_ERR_BAD_ARGUMENT,
 * EOM_ERR_NO_FUNCTION (tested is NULL and the model lacks that function, or a kind with nothing to
 * compare such as jac_u of a model without inputs), EOM_ERR_NO_MEMORY (work too small), or the
 * nonzero code one of the functions returned (report->worst_point and message say where). */
int eom_difftest_compare(const eom_model *model, eom_fn_kind kind, eom_rhs_fn tested,
                         eom_rhs_fn reference, const eom_difftest_options *o, double *work,
                         size_t work_len, eom_difftest_report *report);

/* Check a Jacobian (kind EOM_FN_JAC_X or EOM_FN_JAC_U) against central differences of rhs:
 * column j uses the step h_j = cbrt(eps) * s_j, s_j = max(1, |v_j|), on state or input j (the
 * divisor is the distance actually stepped, after rounding). Entry (i, j) passes when
 *   |J_ij - D_ij| <= abs_tol + rel_tol * max(|J_ij|, |D_ij|, T_i / s_j),
 *   T_i = max |f_i| over the evaluations + sum_k |D_ik| s_k,
 * T_i being the size of the terms f_i is made of. The difference's rounding error is about
 * eps T_i / h_j = eps^(2/3) T_i / s_j, and T_i sees terms that cancel in f_i (a cyclic
 * coordinate, whose true derivative 0 still comes out as rounding noise). rhs and jac may be
 * NULL for the model's own. Codes as for eom_difftest_compare. */
int eom_difftest_fd(const eom_model *model, eom_fn_kind kind, eom_rhs_fn rhs, eom_jac_fn jac,
                    const eom_difftest_options *o, double *work, size_t work_len,
                    eom_difftest_report *report);

/* Regenerate point `index` of the options' sequence: *t, x (nx), u (nu; may be NULL when nu is 0)
 * and the parameter block p (model->params_size bytes, double aligned). */
int eom_difftest_point(const eom_model *model, const eom_difftest_options *o, int index, double *t,
                       double *x, double *u, void *p);

/* The component name of (row, col) for a kind, as in the report ("jac_x[T][h]"), into buf. */
void eom_difftest_component_name(const eom_model *model, eom_fn_kind kind, int row, int col,
                                 char *buf, size_t len);

/* Print the report's message and, when a worst point exists, its t, states, inputs and
 * parameters by name, so that the failing case can be reproduced by hand. work is the workspace of
 * the comparison (or any eom_difftest_work_size doubles); with too little, only the message. */
void eom_difftest_print(FILE *f, const eom_model *model, const eom_difftest_options *o,
                        const eom_difftest_report *report, double *work, size_t work_len);

#endif
