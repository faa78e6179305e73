/* mech_util.h - helpers shared by the mechanical-model tests (tests/mech/): counted checks with
 * file:line, a summary line per diff test, "view" descriptors that expose a model's mass matrix,
 * energy or positions as outputs so the diff-test harness can compare them, and a small dense
 * solve for test-side references. Each test program returns mech_exit() from main. */
#ifndef MECH_UTIL_H
#define MECH_UTIL_H

#include <stddef.h>
#include <stdio.h>

#include "eom_difftest.h"
#include "eom_model.h"
#include "mech_solve.h"

/* Failed checks in this program (the tests are single-threaded). */
extern int mech_failures;

#define MECH_CHECK(cond, ...)                                                                      \
    do {                                                                                           \
        if (!(cond)) {                                                                             \
            fprintf(stderr, "%s:%d: check failed: %s: ", __FILE__, __LINE__, #cond);               \
            fprintf(stderr, __VA_ARGS__);                                                          \
            fputc('\n', stderr);                                                                   \
            ++mech_failures;                                                                       \
        }                                                                                          \
    } while (0)

/* 0 when no check failed, 1 otherwise; prints one summary line either way. */
int mech_exit(const char *program);

/* A copy of base whose outputs are replaced by fn (ny values named names): the harness then
 * compares "y[name]" of fn against a reference of the same shape at base's random points. */
eom_model mech_view(const eom_model *base, int ny, const char *const *names, eom_out_fn fn);

/* Views of a mechanical model's own mass_forcing, energy and positions for the harness: M (row-
 * major) and f as one output vector named "M[qi,qj]" and "f[qi]", T + U as "T+U", and the
 * positions as "<point>.x" etc. One model at a time (the adapters have no context pointer): a new
 * call replaces the previous views' model. nq <= 8, npoints <= 16. */
typedef struct mech_views {
    eom_model mass_forcing, energy, positions;
} mech_views;
mech_views mech_model_views(const eom_model *m);

/* Runs a diff test (kind and functions as for eom_difftest_compare, or eom_difftest_fd with
 * reference as the rhs and tested as the Jacobian when fd is nonzero; NULL tested is the model's
 * own function), checks that it ran over every point and component and passed, and prints
 * "label: ... worst <component>: rel err ..., abs err ... (... x tolerance)" on stdout. On a
 * failure it prints the harness's report with the failing point on stderr. Returns the report's
 * worst_rel_err (at the component worst relative to its tolerance), or -1 when it did not run. */
double mech_difftest(const char *label, const eom_model *m, eom_fn_kind kind, int fd,
                     eom_rhs_fn tested, eom_rhs_fn reference, const eom_difftest_options *o);

/* The same with a deliberately wrong reference: checks that the comparison runs and FAILS, and,
 * when worst is not NULL, that the worst component is the one called worst ("xdot[p_dot]"). */
void mech_difftest_must_fail(const char *label, const eom_model *m, eom_fn_kind kind, int fd,
                             eom_rhs_fn tested, eom_rhs_fn reference,
                             const eom_difftest_options *o, const char *worst);


/* |a - b| <= tol * max(1, |a|, |b|) */
int mech_close(double a, double b, double tol);

/* A uniform number in [lo, hi) from the 64-bit LCG whose state the caller keeps, so that each
 * test draws its own reproducible sequence. */
double mech_uniform(unsigned long *state, double lo, double hi);

/* The model of that name in the registry; a failed check (exit) if there is none. */
const eom_model *mech_find(const char *name);

#endif
