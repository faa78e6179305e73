/* compare_runs.c - compare_runs TARGET HOST [HOST_DOUBLE]: compares the output of pendulum_sim
 * run on the target (TARGET) with the same program compiled for the host (HOST).
 *
 * Both execute the same source with the same IEEE operations, each rounded once (no contraction
 * into fused multiply-adds in ISO C mode, cortex_m4f.sh), in the same order: what differs is
 * libm, newlib's sin and cos against glibc's, each within an ulp or two of the exact value but not
 * always the same one. A step that starts from the same state therefore ends within a few
 * epsilons of the state's scale, and for the regular (not chaotic) motion from the model's default
 * state, these differences add up with the steps instead of growing exponentially. The bound
 * after k steps is
 *     |x_target - x_host| <= (k + 1) * EPS * S
 * for every component, EPS the real type's epsilon and S the largest |x| of the host's run of that
 * method. In double, 2000 steps give 4.4e-13 S; the runs differ by about 5e-15, in float by
 * about 1e-5 against a bound of 5e-4 S (docs/embedded.md).
 * With HOST_DOUBLE (the host's run in double, next to a float TARGET and HOST), the program also
 * prints, for comparison, the host's float-versus-double spread: the effect of rounding to float
 * everywhere, where the target-versus-host difference is that of an ulp in sinf and cosf; the
 * dynamics amplify both alike, and the two come out of the same size.
 */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

enum { MAX_ROWS = 64, NX = 4, LINE = 512 };

typedef struct run {
    char real[16];
    int steps, every;
    int nrows;
    char method[MAX_ROWS][16];
    int k[MAX_ROWS];
    double x[MAX_ROWS][NX];
} run;

static int read_run(const char *path, run *r)
{
    char line[LINE];
    int ended = 0;
    FILE *f = fopen(path, "r");
    if (f == NULL) {
        printf("cannot open %s\n", path);
        return 0;
    }
    r->nrows = 0;
    if (fgets(line, sizeof line, f) == NULL ||
        sscanf(line, "# real %15s steps %d every %d", r->real, &r->steps, &r->every) != 3) {
        printf("%s: no header line\n", path);
        fclose(f);
        return 0;
    }
    while (fgets(line, sizeof line, f) != NULL) {
        int i = r->nrows;
        if (strncmp(line, "end", 3) == 0) {
            ended = 1;
            break;
        }
        if (i == MAX_ROWS || sscanf(line, "%15s %d %lf %lf %lf %lf", r->method[i], &r->k[i], &r->x[i][0],
                                    &r->x[i][1], &r->x[i][2], &r->x[i][3]) != 6) {
            printf("%s: unexpected line: %s", path, line);
            fclose(f);
            return 0;
        }
        r->nrows++;
    }
    fclose(f);
    if (!ended) printf("%s: no \"end\" line (the run stopped early)\n", path);
    return ended;
}

/* The largest |x| over the rows of method in r. */
static double scale_of(const run *r, const char *method)
{
    double s = 0.0;
    int i, j;
    for (i = 0; i < r->nrows; ++i)
        if (strcmp(r->method[i], method) == 0)
            for (j = 0; j < NX; ++j) s = fmax(s, fabs(r->x[i][j]));
    return s;
}

static int same_rows(const run *a, const run *b)
{
    int i;
    if (a->nrows != b->nrows || strcmp(a->real, b->real) != 0 || a->steps != b->steps) return 0;
    for (i = 0; i < a->nrows; ++i)
        if (strcmp(a->method[i], b->method[i]) != 0 || a->k[i] != b->k[i]) return 0;
    return 1;
}

static run target, host, host_double;

int main(int argc, char **argv)
{
    double eps, worst_ratio = 0.0, worst_diff = 0.0, spread = 0.0;
    int i, j, failed = 0, equal = 0;
    if (argc != 3 && argc != 4) {
        printf("usage: compare_runs TARGET HOST [HOST_DOUBLE]\n");
        return 2;
    }
    if (!read_run(argv[1], &target) || !read_run(argv[2], &host)) return 1;
    if (!same_rows(&target, &host)) {
        printf("the runs have different headers or rows\n");
        return 1;
    }
    eps = strcmp(host.real, "float") == 0 ? (double)FLT_EPSILON : DBL_EPSILON;
    for (i = 0; i < host.nrows; ++i) {
        const double bound = (host.k[i] + 1) * eps * scale_of(&host, host.method[i]);
        for (j = 0; j < NX; ++j) {
            const double d = fabs(target.x[i][j] - host.x[i][j]);
            equal += d == 0.0;
            worst_diff = fmax(worst_diff, d);
            worst_ratio = fmax(worst_ratio, d / bound);
            if (!(d <= bound)) {
                printf("%s step %d x[%d]: target %.17g, host %.17g, difference %.3g > bound %.3g\n",
                       host.method[i], host.k[i], j, target.x[i][j], host.x[i][j], d, bound);
                failed = 1;
            }
        }
    }
    printf("%s: %d rows, %d of %d values equal, largest difference %.3g, %.3g of the bound "
           "(k + 1) eps S\n",
           host.real, host.nrows, equal, host.nrows * NX, worst_diff, worst_ratio);
    if (argc == 4) {
        if (!read_run(argv[3], &host_double)) return 1;
        for (i = 0; i < host.nrows && i < host_double.nrows; ++i)
            for (j = 0; j < NX; ++j) spread = fmax(spread, fabs(host.x[i][j] - host_double.x[i][j]));
        printf("host float against host double: largest difference %.3g\n", spread);
    }
    return failed;
}
