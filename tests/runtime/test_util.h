/* test_util.h - the few helpers the runtime tests share: checks that count failures and report
 * file:line, and model look-up in the generated registry. Each test program returns
 * test_exit_status() from main. */
#ifndef EOM_TEST_UTIL_H
#define EOM_TEST_UTIL_H

#include <stdio.h>

#include "eom_model.h"

#include "test_check.h"

/* The registered model called name; a missing model is a failed check and returns NULL. */
const eom_model *test_model(const char *name);

/* |a - b| <= tol * max(1, |b|) */
int test_close(double a, double b, double tol);

/* Least-squares slope of log(err) against log(h) over n points. */
double test_loglog_slope(int n, const double *h, const double *err);

/* 0 when no check failed, 1 otherwise (prints a summary line). */
int test_exit_status(const char *name);

#endif
