/* ldlt_cases.h - the emitted LDL^T factor and solve bodies (gen/emit/ldlt.h) for n = 1..12 in both
 * forms, as C functions written by ldlt_print.cpp; tested by ldlt_test.c. */
#ifndef LDLT_CASES_H
#define LDLT_CASES_H

typedef struct ldlt_case {
    int n;
    const char *form;
    int (*factor)(double *M);
    void (*solve)(const double *L, double *b);
} ldlt_case;

extern const ldlt_case ldlt_cases[];
extern const int ldlt_case_count;

#endif
