/* eomsim - simulate any generated model from the command line and write CSV to stdout.
 *
 *   eomsim NAME [--method rk4] [--h 0.01] [--t0 0] [--t-end 10] [--every 1]
 *               [--rtol 1e-6] [--atol 1e-9]
 *               [--set p=value]... [--x0 name=value]... [--u name=value]... > run.csv
 * Adaptive methods (dopri5, dop853, vern8, vern9, sdirk4, radau5) choose their own steps within
 * --rtol/--atol and write the samples t0 + k h (every --every-th) from dense output.
 *   eomsim --list | --help
 *
 * Exit status: 0 on success, 2 for bad usage (unknown option, model, name or method), 1 when the
 * integration or writing fails. Every failure prints one plain line on stderr.
 */
#include "eom_csv.h"
#include "eom_errors.h"
#include "eom_model.h"
#include "eom_sim.h"
#include "eom_stepper.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { EXIT_RUN_FAILED = 1, EXIT_USAGE = 2 };

static void print_help(FILE *f)
{
    int i;
    fputs("usage: eomsim NAME [options] > run.csv\n"
          "       eomsim --list | --help\n"
          "Integrates model NAME from its default initial state, parameters and\n"
          "nominal inputs, and writes t, the states and the outputs as CSV to stdout.\n"
          "options:\n"
          "  --method M        integration method (default rk4), one of:\n",
          f);
    for (i = 0; i < eom_methods_count; ++i)
        fprintf(f, "                      %-17s %s\n", eom_methods[i]->name,
                eom_methods[i]->description);
    fputs("  --h H             step size (default 0.01); for the adaptive methods (dopri5,\n"
          "                    dop853, vern8, vern9, sdirk4, radau5) the output spacing, the steps being\n"
          "                    chosen by the error control and the samples taken from dense\n"
          "                    output\n"
          "  --rtol R          relative tolerance of adaptive methods (default 1e-6)\n"
          "  --atol A          absolute tolerance of adaptive methods (default 1e-9)\n"
          "  --t0 T            start time (default 0)\n"
          "  --t-end T         end time (default 10)\n"
          "  --every N         write every N-th step (default 1); the end time is always written\n"
          "  --set p=value     override parameter p (repeatable)\n"
          "  --x0 name=value   override the initial value of a state (repeatable)\n"
          "  --u name=value    override a (constant) input (repeatable)\n"
          "  --list            list the models and exit\n"
          "  --help            show this help and exit\n",
          f);
}

static void list_models(void)
{
    int i;
    for (i = 0; i < eom_all_models_count; ++i) {
        const eom_model *m = eom_all_models[i];
        printf("%-16s nx=%d nu=%d np=%d ny=%d  %s\n", m->name, m->nx, m->nu, m->np, m->ny,
               m->description != NULL ? m->description : "");
    }
}

static const eom_model *find_model(const char *name)
{
    int i;
    for (i = 0; i < eom_all_models_count; ++i)
        if (strcmp(eom_all_models[i]->name, name) == 0)
            return eom_all_models[i];
    return NULL;
}

static int usage_error(const char *what, const char *arg)
{
    fprintf(stderr, "eomsim: %s%s%s (see eomsim --help)\n", what, arg != NULL ? " " : "",
            arg != NULL ? arg : "");
    return EXIT_USAGE;
}

static int parse_double(const char *s, double *out)
{
    char *end;
    errno = 0;
    *out = strtod(s, &end);
    return end != s && *end == '\0' && errno != ERANGE && isfinite(*out);
}

static int parse_long(const char *s, long *out)
{
    char *end;
    errno = 0;
    *out = strtol(s, &end, 10);
    return end != s && *end == '\0' && errno != ERANGE;
}

/* Options that take a value; the value is argv[i + 1]. */
static int takes_value(const char *opt)
{
    static const char *const with_value[] = {"--method", "--h",   "--t0", "--t-end", "--every",
                                             "--set",    "--x0",  "--u",  "--rtol",  "--atol"};
    size_t i;
    for (i = 0; i < sizeof with_value / sizeof with_value[0]; ++i)
        if (strcmp(opt, with_value[i]) == 0)
            return 1;
    return 0;
}

int main(int argc, char **argv)
{
    const char *model_name = NULL;
    const eom_method *method = &eom_method_rk4;
    const eom_model *model;
    eom_sim_span span = {0.0, 10.0, 0.01, 1};
    double rtol = 1e-6, atol = 1e-9;
    eom_sim sim;
    eom_csv csv;
    int i, rc;

    /* First pass: everything except the overrides, which need the model set up. */
    for (i = 1; i < argc; ++i) {
        const char *a = argv[i];
        if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) {
            print_help(stdout);
            return 0;
        }
        if (strcmp(a, "--list") == 0) {
            list_models();
            return 0;
        }
        if (a[0] == '-' && a[1] == '-') {
            const char *v;
            if (!takes_value(a))
                return usage_error("unknown option", a);
            if (i + 1 >= argc)
                return usage_error("missing value after", a);
            v = argv[++i];
            if (strcmp(a, "--method") == 0) {
                method = eom_method_find(v);
                if (method == NULL)
                    return usage_error("unknown method", v);
            } else if (strcmp(a, "--h") == 0) {
                if (!parse_double(v, &span.h) || span.h <= 0.0)
                    return usage_error("--h needs a positive number, got", v);
            } else if (strcmp(a, "--t0") == 0) {
                if (!parse_double(v, &span.t0))
                    return usage_error("--t0 needs a number, got", v);
            } else if (strcmp(a, "--t-end") == 0) {
                if (!parse_double(v, &span.t_end))
                    return usage_error("--t-end needs a number, got", v);
            } else if (strcmp(a, "--rtol") == 0) {
                if (!parse_double(v, &rtol) || rtol <= 0.0)
                    return usage_error("--rtol needs a positive number, got", v);
            } else if (strcmp(a, "--atol") == 0) {
                if (!parse_double(v, &atol) || atol <= 0.0)
                    return usage_error("--atol needs a positive number, got", v);
            } else if (strcmp(a, "--every") == 0) {
                if (!parse_long(v, &span.every) || span.every < 1)
                    return usage_error("--every needs a positive integer, got", v);
            }
            continue;
        }
        if (model_name != NULL)
            return usage_error("more than one model name:", a);
        model_name = a;
    }
    if (model_name == NULL)
        return usage_error("no model name given", NULL);
    if (span.t_end < span.t0)
        return usage_error("--t-end is before --t0", NULL);
    model = find_model(model_name);
    if (model == NULL) {
        fprintf(stderr, "eomsim: unknown model %s (eomsim --list shows the models)\n", model_name);
        return EXIT_USAGE;
    }

    rc = eom_sim_create(&sim, model, method);
    if (rc != EOM_OK) {
        fprintf(stderr, "eomsim: %s\n", sim.message[0] != '\0' ? sim.message : eom_strerror(rc));
        return rc == EOM_ERR_BAD_ARGUMENT ? EXIT_USAGE : EXIT_RUN_FAILED;
    }

    /* Second pass: the overrides, in command-line order (a later one wins). */
    for (i = 1; i < argc && rc == EOM_OK; ++i) {
        const char *a = argv[i];
        if (a[0] != '-' || a[1] != '-')
            continue;
        if (strcmp(a, "--set") == 0)
            rc = eom_sim_assign(&sim, EOM_SIM_PARAM, argv[i + 1]);
        else if (strcmp(a, "--x0") == 0)
            rc = eom_sim_assign(&sim, EOM_SIM_X0, argv[i + 1]);
        else if (strcmp(a, "--u") == 0)
            rc = eom_sim_assign(&sim, EOM_SIM_INPUT, argv[i + 1]);
        ++i; /* every option left at this point takes a value */
    }
    if (rc != EOM_OK) {
        fprintf(stderr, "eomsim: %s\n", sim.message);
        eom_sim_destroy(&sim);
        return EXIT_USAGE;
    }

    sim.ode_opt.rtol = rtol;
    sim.ode_opt.atol = atol;
    eom_csv_init(&csv, stdout);
    rc = eom_sim_run(&sim, &span, eom_csv_observer, &csv);
    if (rc == EOM_OK && fflush(stdout) != 0) {
        rc = EOM_ERR_IO;
        eom_format_message(sim.message, sizeof sim.message, "writing the CSV failed");
    }
    if (rc != EOM_OK) {
        fprintf(stderr, "eomsim: %s\n", sim.message[0] != '\0' ? sim.message : eom_strerror(rc));
        eom_sim_destroy(&sim);
        return rc == EOM_ERR_BAD_ARGUMENT ? EXIT_USAGE : EXIT_RUN_FAILED;
    }
    eom_sim_destroy(&sim);
    return 0;
}
