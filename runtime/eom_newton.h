/* eom_newton.h - what the implicit methods (eom_dirk.c, eom_radau5.c) share: the state of their
 * simplified Newton iteration, kept in the stepper between steps, and a few helpers. Internal to
 * the runtime. */
#ifndef EOM_NEWTON_H
#define EOM_NEWTON_H

#include "eom_stepper.h"

/* State of the simplified Newton iteration of implicit methods, kept between steps so that the
 * Jacobian and the LU factors are reused: the matrix is refactored only when the step size
 * changed; the Jacobian is re-evaluated when Newton converged slowly or failed, when an error
 * test failed, and (DIRK methods) when it is older than a number of steps or was evaluated for
 * a step size far from the current one (eom_dirk.c). */
typedef struct eom_newton_state {
    int f0_valid;    /* the workspace holds f at the current step's start */
    int have_prev;   /* Radau: the last accepted step's collocation data is valid (extrapolation) */
    eom_real h_prev; /* Radau: the size of that step */
    int jac_valid;   /* the workspace holds a Jacobian */
    int jac_current; /* ... evaluated at the start of the current step */
    int jac_stale;   /* re-evaluate it before the next attempt (slow convergence seen) */
    int jac_age;     /* accepted steps since the Jacobian was evaluated */
    eom_real h_jac;    /* the step size of the attempt it was evaluated for */
    int lu_valid;    /* the workspace holds the factors of the Newton matrix for h_lu */
    eom_real h_lu;
    eom_real theta;    /* last observed contraction rate */
    eom_real faccon;   /* Radau's convergence factor, carried across steps */
    int newt;        /* iterations of the last attempt */
    int rejected;    /* the last attempt was rejected (no step-size increase right after) */
    eom_real err_last; /* error norm of the last attempt */
    eom_real h_acc, err_acc; /* last accepted step and its error (predictive control) */
} eom_newton_state;


eom_newton_state *eom_newton_of(eom_stepper *s);

/* eom_method.forget of the implicit methods. */
void eom_newton_forget(eom_stepper *s, eom_forget what);

/* Scaled RMS norm: sqrt(1/n sum (v_i / sc_i)^2). */
eom_real eom_newton_rms(int n, const eom_real *v, const eom_real *sc);

/* f(t, x) into f, counted. */
int eom_newton_rhs(eom_stepper *s, eom_real t, const eom_real *x, eom_real *f);

/* Jacobian at the step start (t, x) for a step of size h; f0 = f(t, x); marks it current and the
 * LU factors stale. */
int eom_newton_fresh_jacobian(eom_stepper *s, eom_real t, eom_real h, const eom_real *x,
                              const eom_real *f0, eom_real *J, eom_real *tmp);

#endif
