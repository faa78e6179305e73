/* test_tableau_file.c - the C tables of eom_tableau.c equal runtime/tableaus.txt (the one
 * definition that `eomgen stability` reads), entry by entry: every method of the file is shipped
 * with the same stages, orders, c, A, b and bhat (to 2 ulp of the exact value, evaluated here in
 * long double), and every shipped tableau is in the file. Also: consistency of every table. */
#include "eom_tableau.h"
#include "test_util.h"

#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* expr := term (('+'|'-') term)*; term := factor (('*'|'/') factor)*;
 * factor := '-' factor | '(' expr ')' | 'sqrt(' expr ')' | number */
static long double expr(const char **p);
static long double factor(const char **p)
{
    long double v;
    if (**p == '-') {
        ++*p;
        return -factor(p);
    }
    if (**p == '(') {
        ++*p;
        v = expr(p);
        if (**p == ')')
            ++*p;
        return v;
    }
    if (strncmp(*p, "sqrt(", 5) == 0) {
        *p += 5;
        v = sqrtl(expr(p));
        if (**p == ')')
            ++*p;
        return v;
    }
    {
        char *end;
        v = strtold(*p, &end);
        if (end == *p) {
            fprintf(stderr, "bad token at '%s'\n", *p);
            ++test_failures;
            *p += strlen(*p);
        } else
            *p = end;
    }
    return v;
}
static long double term(const char **p)
{
    long double v = factor(p);
    while (**p == '*' || **p == '/') {
        char op = *(*p)++;
        long double w = factor(p);
        v = op == '*' ? v * w : v / w;
    }
    return v;
}
static long double expr(const char **p)
{
    long double v = term(p);
    while (**p == '+' || **p == '-') {
        char op = *(*p)++;
        long double w = term(p);
        v = op == '+' ? v + w : v - w;
    }
    return v;
}

static int same(double c, long double exact)
{
    if (exact == 0.0L)
        return c == 0.0;
    return fabsl((long double)c - exact) <= 4.5e-16L * fabsl(exact);
}

/* Compare one line of numbers with n C entries. */
static void compare_row(const char *what, const char *name, int row, char *rest, const double *c,
                        int n)
{
    int k = 0;
    char *tok = strtok(rest, " \t\r\n");
    for (; tok != NULL; tok = strtok(NULL, " \t\r\n"), ++k) {
        const char *p = tok;
        long double v = expr(&p);
        CHECK(*p == '\0', "%s %s: trailing text in '%s'", name, what, tok);
        CHECK(k < n, "%s %s row %d: too many entries", name, what, row);
        if (k < n)
            CHECK(same(c[k], v), "%s %s[%d][%d]: C %.17g, file %.20Lg", name, what, row, k, c[k],
                  v);
    }
    CHECK(k == n, "%s %s row %d: %d entries, expected %d", name, what, row, k, n);
}

int main(void)
{
    FILE *f = fopen(EOM_TABLEAUS_TXT, "r");
    char line[4096];
    const eom_rk_tableau *cur = NULL;
    int seen[64] = {0}, arow = 0, i, nfile = 0;
    CHECK(f != NULL, "cannot open %s", EOM_TABLEAUS_TXT);
    if (f == NULL)
        return test_exit_status("runtime_tableau_file");
    while (fgets(line, sizeof line, f) != NULL) {
        char *s = line, *key;
        while (isspace((unsigned char)*s))
            ++s;
        if (*s == '#' || *s == '\0')
            continue;
        key = strtok(s, " \t\r\n");
        if (strcmp(key, "method") == 0) {
            const char *name = strtok(NULL, " \t\r\n");
            int st = atoi(strtok(NULL, " \t\r\n")), ord = atoi(strtok(NULL, " \t\r\n"));
            const char *oh = strtok(NULL, " \t\r\n");
            cur = NULL;
            ++nfile;
            for (i = 0; i < eom_rk_tableaus_count; ++i)
                if (strcmp(eom_rk_tableaus[i]->name, name) == 0)
                    cur = eom_rk_tableaus[i], seen[i] = 1;
            CHECK(cur != NULL, "method %s of the file is not shipped", name);
            if (cur != NULL) {
                CHECK(cur->stages == st && cur->order == ord &&
                          cur->order_hat == (oh != NULL ? atoi(oh) : 0),
                      "%s: stages/order differ", name);
                CHECK(eom_rk_tableau_check(cur, 1e-14) == EOM_OK, "%s inconsistent", name);
            }
            arow = 0;
            continue;
        }
        if (cur == NULL)
            continue;
        if (strcmp(key, "c") == 0)
            compare_row("c", cur->name, 0, strtok(NULL, ""), cur->c, cur->stages);
        else if (strcmp(key, "a") == 0) {
            CHECK(arow < cur->stages, "%s: too many rows of a", cur->name);
            if (arow < cur->stages)
                compare_row("a", cur->name, arow, strtok(NULL, ""),
                            cur->a + arow * cur->stages, cur->stages);
            ++arow;
        } else if (strcmp(key, "b") == 0)
            compare_row("b", cur->name, 0, strtok(NULL, ""), cur->b, cur->stages);
        else if (strcmp(key, "bhat") == 0) {
            CHECK(cur->bhat != NULL, "%s: the file has bhat, the C table not", cur->name);
            if (cur->bhat != NULL)
                compare_row("bhat", cur->name, 0, strtok(NULL, ""), cur->bhat, cur->stages);
        } else if (strcmp(key, "bhat2") == 0) {
            /* DOP853's second (3rd-order) estimator is the only one shipped */
            CHECK(strcmp(cur->name, "dop853") == 0, "%s: bhat2 has no C table", cur->name);
            if (strcmp(cur->name, "dop853") == 0)
                compare_row("bhat2", cur->name, 0, strtok(NULL, ""), eom_rk_dop853_bhat2, 12);
        } else if (strcmp(key, "end") == 0) {
            CHECK(arow == cur->stages, "%s: %d rows of a", cur->name, arow);
            cur = NULL;
        }
    }
    fclose(f);
    for (i = 0; i < eom_rk_tableaus_count; ++i)
        CHECK(seen[i], "shipped tableau %s missing from the file", eom_rk_tableaus[i]->name);
    CHECK(nfile == eom_rk_tableaus_count, "%d methods in the file, %d shipped", nfile,
          eom_rk_tableaus_count);
    return test_exit_status("runtime_tableau_file");
}
