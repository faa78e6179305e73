/* eom_reference.h - hand-written C transcriptions of models whose equations are printed in the
 * source documents, for diff tests of the generated code (tests/runtime/test_difftest_models.c).
 *
 * Each function has the signature of eom_rhs_fn (p points at the model's generated params
 * struct, the only generated thing the references use). They are written from the exam text and
 * models.def, with the Jacobians differentiated by hand, never from generated code.
 */
#ifndef EOM_REFERENCE_H
#define EOM_REFERENCE_H

/* Harmonic oscillator y'' = -w0^2 y, x = [y, v] (exam 2015, problem 2). */
int oscillator_ref_rhs(double t, const double *x, const double *u, const void *p, double *xdot);
int oscillator_ref_jac_x(double t, const double *x, const double *u, const void *p, double *J);
int oscillator_ref_outputs(double t, const double *x, const double *u, const void *p, double *y);

/* Stirred tank with cooling jacket, x = [h, T, Tc], u = [u, w1, T1, w3, T3] (exam 2015,
 * problem 4). */
int tank_ref_rhs(double t, const double *x, const double *u, const void *p, double *xdot);
int tank_ref_jac_x(double t, const double *x, const double *u, const void *p, double *J);
int tank_ref_jac_u(double t, const double *x, const double *u, const void *p, double *B);
int tank_ref_outputs(double t, const double *x, const double *u, const void *p, double *y);

#endif
