/* eom_symplectic.c - see eom_symplectic.h. */
#include "eom_symplectic.h"
#include "eom_vec.h"
#include "eom_math.h"

static int is_second_order(const eom_model *m)
{
    return m->nq >= 1 && m->nx == 2 * m->nq;
}

size_t eom_symplectic_euler_work_size(const eom_model *model)
{
    if (model == NULL || !is_second_order(model))
        return 0;
    return 2u * (size_t)model->nx;
}

int eom_symplectic_euler_step(const eom_system *sys, eom_real t, eom_real h, eom_real *x, eom_real *work,
                              eom_step_stats *stats)
{
    const eom_model *m = sys->model;
    const int nq = m->nq, nx = m->nx;
    eom_real *xdot = work;
    eom_real *xnew = work + nx;
    int i, rc;

    if (!is_second_order(m))
        return EOM_ERR_BAD_ARGUMENT;
    rc = m->rhs(t, x, sys->u, sys->params, xdot);
    if (stats != NULL)
        stats->rhs_calls++;
    if (rc != EOM_OK)
        return rc;
    /* Velocities first (explicit in q_n, v_n), then positions with the new velocities. The upper
     * half of xdot (qdot = v) is not used: by the second-order contract it equals v_n. */
    for (i = 0; i < nq; ++i)
        xnew[nq + i] = x[nq + i] + h * xdot[nq + i];
    for (i = 0; i < nq; ++i)
        xnew[i] = x[i] + h * xnew[nq + i];
    if (!eom_vec_all_finite(nx, xnew))
        return EOM_ERR_NONFINITE;
    eom_vec_copy(nx, xnew, x);
    if (stats != NULL)
        stats->steps++;
    return EOM_OK;
}

static size_t symplectic_work_size(const eom_method *method, const eom_model *model)
{
    (void)method;
    return eom_symplectic_euler_work_size(model);
}

static int symplectic_step(eom_stepper *s, eom_real t, eom_real h, eom_real *x, eom_real *err)
{
    (void)err;
    return eom_symplectic_euler_step(&s->sys, t, h, x, s->work, &s->stats);
}

const eom_method eom_method_symplectic_euler = {
    .name = "symplectic-euler",
    .description = "semi-implicit (symplectic) Euler, second-order models only (order 1)",
    .order = 1,
    .flags = EOM_METHOD_SECOND_ORDER,
    .work_size = symplectic_work_size,
    .step = symplectic_step};
