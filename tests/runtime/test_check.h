/* test_check.h - CHECK(cond, ...): a failed check counts in test_failures and reports
 * file:line. Shared by the runtime tests of either real type (test_util.h includes it). */
#ifndef EOM_TEST_CHECK_H
#define EOM_TEST_CHECK_H

#include <stdio.h>

/* Counts failed checks in this test program (tests are single-threaded programs). */
extern int test_failures;

#define CHECK(cond, ...)                                                                           \
    do {                                                                                           \
        if (!(cond)) {                                                                             \
            fprintf(stderr, "%s:%d: check failed: %s: ", __FILE__, __LINE__, #cond);               \
            fprintf(stderr, __VA_ARGS__);                                                          \
            fputc('\n', stderr);                                                                   \
            ++test_failures;                                                                       \
        }                                                                                          \
    } while (0)

#endif
