/* eom_tableau.h - Runge-Kutta methods as Butcher tableaus (const data).
 *
 * A tableau is plain data so that one engine can drive every method of a family: the fixed-step
 * explicit engine (eom_erk.h) reads the strictly lower triangle of a; the same struct carries the
 * diagonally implicit and fully implicit tableaus (SDIRK, Radau IIA) of the implicit engine, and
 * the embedded weights of adaptive pairs (Dormand-Prince), so adding a method means adding a table.
 */
#ifndef EOM_TABLEAU_H
#define EOM_TABLEAU_H

#include "eom_config.h"

typedef struct eom_rk_tableau {
    const char *name;
    int stages; /* s */
    int order;  /* classical order of the weights b */
    const eom_real
        *a; /* s*s row-major, a[i*s + j]; explicit methods: zero on and above the diagonal */
    const eom_real *b; /* s weights */
    const eom_real *c; /* s nodes; c[i] = sum_j a[i*s + j] */
    const eom_real
        *bhat;     /* s embedded weights for an error estimate, NULL when the method has none */
    int order_hat; /* order of bhat (0 when bhat is NULL) */
} eom_rk_tableau;

/* The explicit methods of the 2015 exam plus classical RK4. */
extern const eom_rk_tableau eom_rk_euler;    /* explicit Euler, order 1 */
extern const eom_rk_tableau eom_rk_midpoint; /* modified Euler (explicit midpoint), order 2 */
extern const eom_rk_tableau eom_rk_heun3;    /* Heun's third-order method (the exam's ERK3) */
extern const eom_rk_tableau eom_rk_rk4;      /* classical fourth-order Runge-Kutta */

/* Adaptive explicit pair. */
extern const eom_rk_tableau eom_rk_dopri5; /* Dormand-Prince 5(4), FSAL, 7 stages */
/* Dense output of Dormand-Prince (Hairer's DOPRI5): the weights d_i of the fifth interpolation
 * coefficient h sum_i d_i k_i (7 entries). */
extern const eom_real eom_rk_dopri5_dense[7];
/* Dormand-Prince 8(5,3), Hairer's DOP853: 12 stages, order 8, bhat the 5th-order estimator. */
extern const eom_rk_tableau eom_rk_dop853;
/* Its 3rd-order estimator weights (12, tableaus.txt's bhat2): the error norm combines both
 * estimates as DOP853 does. */
extern const eom_real eom_rk_dop853_bhat2[12];
/* Dense output (7th order): three extra stages 14..16 (rows of 16 entries over stages 1..16,
 * stage 13 being f at the new point), their nodes, and the 4 x 16 weights of the interpolation
 * coefficients 5..8. */
extern const eom_real eom_rk_dop853_extra_a[48];
extern const eom_real eom_rk_dop853_extra_c[3];
extern const eom_real eom_rk_dop853_dense[64];
/* Verner's most efficient 8(7) pair: 13 stages, order 8, bhat of order 7, not first same as
 * last. */
extern const eom_rk_tableau eom_rk_vern8;
/* Dense output (8th order): eight extra stages 14..21 (rows of 21 entries over stages 1..21; stage
 * 14 is f at the new point), their nodes, and the weights of slots i = 0..20,
 * b_i(theta) = theta (b_i + (theta - 1) sum_{j=0..6} dense[7 i + j] (2 theta - 1)^j), with
 * b_i = 0 beyond stage 13 (zero rows for stages 2..5 and 13). */
extern const eom_real eom_rk_vern8_extra_a[168];
extern const eom_real eom_rk_vern8_extra_c[8];
extern const eom_real eom_rk_vern8_dense[147];
/* Verner's most efficient 9(8) pair: 16 stages, order 9, bhat of order 8, not first same as
 * last. */
extern const eom_rk_tableau eom_rk_vern9;
/* Dense output (9th order): ten extra stages 17..26 (rows of 26 entries over stages 1..26; stage
 * 17 is f at the new point), their nodes, and the weights of slots i = 0..25,
 * b_i(theta) = theta (b_i + (theta - 1) sum_{j=0..7} dense[8 i + j] (2 theta - 1)^j), with
 * b_i = 0 beyond stage 16 (zero rows for stages 2..7 and 16). This form ends at b exactly and
 * keeps the coefficients under 23; in powers of theta they reach 1e4. */
extern const eom_real eom_rk_vern9_extra_a[260];
extern const eom_real eom_rk_vern9_extra_c[10];
extern const eom_real eom_rk_vern9_dense[208];

/* Implicit methods. */
extern const eom_rk_tableau eom_rk_implicit_euler; /* backward Euler, order 1, L-stable */
extern const eom_rk_tableau eom_rk_trapezoid;      /* trapezoidal rule as ESDIRK, order 2, A-stable */
extern const eom_rk_tableau eom_rk_sdirk4;         /* SDIRK 4(3), gamma = 1/4, L-stable */
/* Kennedy & Carpenter's ESDIRK4(3)6L[2]SA: explicit first stage, gamma = 1/4, stage order 2,
 * L-stable, stiffly accurate. */
extern const eom_rk_tableau eom_rk_esdirk4;
extern const eom_rk_tableau eom_rk_radau5;         /* Radau IIA, 3 stages, order 5, L-stable */

/* Every shipped tableau (the ones runtime/tableaus.txt defines), for tests and the stability
 * tools. */
extern const eom_rk_tableau *const eom_rk_tableaus[];
extern const int eom_rk_tableaus_count;

/* 1 when the tableau is diagonally implicit: a is zero above the diagonal. */
int eom_rk_tableau_is_diagonal(const eom_rk_tableau *tab);

/* 1 when the tableau is explicit: a is zero on and above the diagonal. */
int eom_rk_tableau_is_explicit(const eom_rk_tableau *tab);

/* Consistency of the data itself: sizes positive, c_i = sum_j a_ij and sum_i b_i = 1 (and the same
 * for bhat) to within tol. Returns EOM_OK or EOM_ERR_BAD_ARGUMENT. Catches typos in new tables. */
int eom_rk_tableau_check(const eom_rk_tableau *tab, eom_real tol);

#endif
