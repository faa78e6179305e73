/* eom_newton.c - see eom_newton.h. */
#include "eom_newton.h"
#include "eom_math.h"

/* The state lives in the stepper's opaque block (eom_stepper.h), which must hold it. */
typedef char eom_newton_state_fits[sizeof(eom_newton_state) <= sizeof(eom_method_state) ? 1 : -1];

eom_newton_state *eom_newton_of(eom_stepper *s)
{
    return (eom_newton_state *)(void *)&s->state;
}

void eom_newton_forget(eom_stepper *s, eom_forget what)
{
    eom_newton_state *nw = eom_newton_of(s);
    switch (what) {
    case EOM_FORGET_ALL: /* the other fields start at zero (eom_stepper_reset) */
        nw->err_acc = EOM_LIT(1e-4);
        nw->faccon = EOM_LIT(1.0);
        break;
    case EOM_FORGET_ATTEMPT: /* f at the step start and the factors stay valid */
        break;
    case EOM_FORGET_STEP:
        nw->f0_valid = 0;
        nw->have_prev = 0;
        break;
    }
}

eom_real eom_newton_rms(int n, const eom_real *v, const eom_real *sc)
{
    eom_real acc = EOM_LIT(0.0);
    int i;
    for (i = 0; i < n; ++i) {
        eom_real r = v[i] / sc[i];
        acc += r * r;
    }
    return eom_mathop(sqrt)(acc / (eom_real)n);
}

int eom_newton_rhs(eom_stepper *s, eom_real t, const eom_real *x, eom_real *f)
{
    s->stats.rhs_calls++;
    return s->sys.model->rhs(t, x, s->sys.u, s->sys.params, f);
}

int eom_newton_fresh_jacobian(eom_stepper *s, eom_real t, eom_real h, const eom_real *x, const eom_real *f0,
                          eom_real *J, eom_real *tmp)
{
    int rc = eom_stepper_jacobian(s, t, x, f0, J, tmp);
    if (rc != EOM_OK)
        return rc;
    eom_newton_of(s)->jac_valid = 1;
    eom_newton_of(s)->jac_current = 1;
    eom_newton_of(s)->jac_stale = 0;
    eom_newton_of(s)->jac_age = 0;
    eom_newton_of(s)->h_jac = h;
    eom_newton_of(s)->lu_valid = 0;
    return EOM_OK;
}
