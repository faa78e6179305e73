/* eomsim - simulate any generated model from the command line and write CSV to stdout.
 *
 *   eomsim NAME [--method rk4] [--h 0.01] [--t0 0] [--t-end 10] [--every 1]
 *               [--rtol 1e-6] [--atol 1e-9] [--atol state=value]... [--stats]
 *               [--set p=value]... [--x0 name=value]... [--u name=value]...
 *               [--stop-below name=value]... [--stop-above name=value]...
 *               [--extra] [--columns FILE] [--quiet] [--html page.html] > run.csv
 * Adaptive methods (EOM_METHOD_ADAPTIVE) choose their own steps within --rtol/--atol and write
 * the samples t0 + k h (every --every-th) from dense output. --stop-below/--stop-above end the
 * run where a state or output falls/rises through the value (adaptive methods only: the driver
 * locates the crossing on its dense output); the last CSV row is at that time, and --stats adds
 * the line "eomsim: stats: stop NAME below|above VALUE at t=T".
 * --extra adds the columns of eom_columns.h (inputs, T, U, point positions), --columns FILE writes
 * the sidecar that says what each column is. A run longer than about a second shows a progress
 * line on stderr when stderr is a terminal (eomsim_progress.h), unless --quiet.
 *   eomsim --list | --help
 *
 * Exit status: 0 on success, 2 for bad usage (unknown option, model, name or method, a number
 * that is not a plain finite decimal), 1 when the integration or writing fails (stdout included:
 * a full disk fails --list and --help too). Every failure prints one plain line on stderr, last,
 * after the lines "eomsim: warning: ..." (eom_sim's growth check) and "eomsim: stats: ..."
 * (--stats), which a successful run prints too.
 */
#include "eom_columns.h"
#include "eom_csv.h"
#include "eom_errors.h"
#include "eom_html.h"
#include "eom_model.h"
#include "eom_sim.h"
#include "eom_stepper.h"
#include "eomsim_progress.h"

#include <errno.h>
#include <float.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { EXIT_RUN_FAILED = 1, EXIT_USAGE = 2 };

/* The smallest --rtol: the error estimate of a step is itself computed with a relative rounding
 * error of a few eps, so a tolerance near eps can never be met and the step size collapses. */
#define EOMSIM_RTOL_MIN (100.0 * DBL_EPSILON)

static void print_help(FILE *f)
{
    int i;
    fputs("usage: eomsim NAME [options] > run.csv\n"
          "       eomsim --list | --help\n"
          "Integrates model NAME from its default initial state, parameters and\n"
          "nominal inputs, and writes t, the states and the outputs as CSV to stdout.\n"
          "NAME may be left out when there is only one model.\n"
          "options:\n"
          "  --method M        integration method (default rk4), one of:\n",
          f);
    for (i = 0; i < eom_methods_count; ++i)
        fprintf(f, "                      %-17s %s\n", eom_methods[i]->name,
                eom_methods[i]->description);
    fputs("  --h H             step size (default 0.01); for the adaptive methods the output\n"
          "                    spacing, the steps being chosen by the error control and the\n"
          "                    samples taken from dense output\n"
          "  --rtol R          relative tolerance of adaptive methods (default 1e-6; at least\n"
          "                    2.2e-14, 100 times the double precision epsilon)\n"
          "  --atol A          absolute tolerance of adaptive methods, every state (default 1e-9)\n"
          "  --atol x=A        absolute tolerance of state x alone (repeatable; wins over --atol A\n"
          "                    for x, whatever the order)\n"
          "  --t0 T            start time (default 0)\n"
          "  --t-end T         end time (default 10)\n"
          "  --every N         write every N-th step (default 1); the end time is always written\n"
          "  --set p=value     override parameter p (repeatable)\n"
          "  --x0 name=value   override the initial value of a state (repeatable)\n"
          "  --u name=value    override a (constant) input (repeatable)\n"
          "  --stop-below name=value, --stop-above name=value\n"
          "                    end the run where state or output `name` falls (rises)\n"
          "                    through value; the last row is at the crossing, located on\n"
          "                    the dense output (adaptive methods only; repeatable, up to 8)\n"
          "  --stats           after the run, print its counts on stderr: steps, rejected\n"
          "                    steps, rhs calls, Jacobians, LU factorizations, Newton iterations,\n"
          "                    the wall time, and the stop event that ended the run, if one did\n"
          "  --extra           also write the inputs and, for mechanical models, the energies\n"
          "                    T and U and the x, y, z of every named point\n"
          "  --columns FILE    write what each CSV column is to FILE (for scripts/eom-plot)\n"
          "  --quiet           no progress line (shown on a terminal when a run takes > 1 s)\n"
          "  --html FILE       also write FILE, a self-contained web page that plays the\n"
          "                    motion of the model's named points (mechanical models)\n"
          "  --list            list the models and exit\n"
          "  --help            show this help and exit\n"
          "Numbers are plain decimals (1, -0.5, 2e-3): no hexadecimal, inf or nan.\n",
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
    return eom_sim_parse_number(s, out) == EOM_OK;
}

/* Decimal digits only, at most LONG_MAX. */
static int parse_count(const char *s, long *out)
{
    long v = 0;
    if (*s == '\0')
        return 0;
    for (; *s != '\0'; ++s) {
        if (*s < '0' || *s > '9' || v > (LONG_MAX - (*s - '0')) / 10)
            return 0;
        v = 10 * v + (*s - '0');
    }
    *out = v;
    return 1;
}

/* Flushes and closes stdout; a write error anywhere (a full disk, a closed pipe) fails the
 * command, --list and --help included. */
static int close_stdout(void)
{
    int failed;
    errno = 0;
    failed = fflush(stdout) != 0 || ferror(stdout);
    failed = fclose(stdout) != 0 || failed;
    if (!failed)
        return 0;
    fprintf(stderr, "eomsim: writing to stdout failed%s%s\n", errno != 0 ? ": " : "",
            errno != 0 ? strerror(errno) : "");
    return EXIT_RUN_FAILED;
}

static void print_stats(const eom_sim *sim, double wall)
{
    const eom_step_stats *s = &sim->stepper.stats;
    if (sim->stop_index >= 0)
        fprintf(stderr, "eomsim: stats: stop %s %s %.17g at t=%.17g\n",
                eom_sim_stop_name(sim, sim->stop_index),
                sim->stop_events[sim->stop_index].direction < 0 ? "below" : "above",
                sim->stops[sim->stop_index].value, sim->stop_t);
    fprintf(stderr,
            "eomsim: stats: steps=%lu rejected=%lu rhs_calls=%lu jac_calls=%lu lu_count=%lu "
            "newton_iters=%lu newton_failures=%lu wall_time=%.3gs\n",
            s->steps, s->rejected, s->rhs_calls, s->jac_calls, s->lu_count, s->newton_iters,
            s->newton_failures, wall);
}

/* Options that take a value; the value is argv[i + 1]. */
static int takes_value(const char *opt)
{
    static const char *const with_value[] = {"--method", "--h",    "--t0",         "--t-end",
                                             "--every",  "--set",  "--x0",         "--u",
                                             "--rtol",   "--atol", "--stop-below", "--stop-above",
                                             "--columns", "--html"};
    size_t i;
    for (i = 0; i < sizeof with_value / sizeof with_value[0]; ++i)
        if (strcmp(opt, with_value[i]) == 0)
            return 1;
    return 0;
}

/* Options without a value. */
static int is_flag(const char *opt)
{
    return strcmp(opt, "--stats") == 0 || strcmp(opt, "--extra") == 0 ||
           strcmp(opt, "--quiet") == 0;
}

/* The per-state form of --atol: "name=value". */
static int is_assignment(const char *v)
{
    return strchr(v, '=') != NULL;
}

static int run_failed(eom_sim *sim, int rc, int stats, double wall)
{
    if (sim->warning[0] != '\0')
        fprintf(stderr, "eomsim: warning: %s\n", sim->warning);
    if (stats)
        print_stats(sim, wall);
    fprintf(stderr, "eomsim: %s\n", sim->message[0] != '\0' ? sim->message : eom_strerror(rc));
    eom_sim_destroy(sim);
    return rc == EOM_ERR_BAD_ARGUMENT ? EXIT_USAGE : EXIT_RUN_FAILED;
}

/* The sidecar of --columns FILE (eom_columns_write). */
static int write_columns(const char *path, const eom_model *model, int extra)
{
    FILE *f = fopen(path, "w");
    int rc = f != NULL ? eom_columns_write(f, model, extra) : EOM_ERR_IO;
    if (f != NULL && fclose(f) != 0)
        rc = EOM_ERR_IO;
    if (rc != EOM_OK)
        fprintf(stderr, "eomsim: cannot write %s%s%s\n", path, errno != 0 ? ": " : "",
                errno != 0 ? strerror(errno) : "");
    return rc;
}

/* The page template built with three.js inlined (web/CMakeLists.txt), unless the environment
 * names another. */
static const char *html_template(void)
{
    const char *env = getenv("EOMSIM_HTML_TEMPLATE");
#ifdef EOMSIM_HTML_TEMPLATE
    return env != NULL ? env : EOMSIM_HTML_TEMPLATE;
#else
    return env;
#endif
}

/* The run with the CSV observer behind the page's (eom_html.h), and the progress line in front. A failure of the page leaves its
 * reason in sim->message; a failed page without samples is removed, one whose run failed later
 * is finished up to the failure. */
static int run_with_page(eom_sim *sim, const eom_sim_span *span, eom_csv *csv, const char *path,
                         eomsim_progress *progress, FILE *progress_out)
{
    const char *tmpl_path = html_template();
    FILE *tmpl = tmpl_path != NULL ? fopen(tmpl_path, "r") : NULL;
    FILE *out = tmpl != NULL ? fopen(path, "w") : NULL;
    eom_html page;
    int rc = eom_html_begin(&page, sim, tmpl, out, eom_csv_observer, csv);
    if (rc == EOM_OK) {
        int end;
        eomsim_progress_init(progress, eom_html_observer, &page, progress_out, span);
        rc = eom_sim_run(sim, span, eomsim_progress_observer, progress);
        eomsim_progress_finish(progress);
        end = eom_html_end(&page);
        rc = rc != EOM_OK ? rc : end;
    } else if (rc == EOM_ERR_IO && out == NULL) {
        snprintf(page.message, sizeof page.message, "--html: cannot %s %s",
                 tmpl == NULL ? "read the page template" : "write",
                 tmpl == NULL ? (tmpl_path != NULL ? tmpl_path : "(none built: see docs/runtime.md)")
                              : path);
    }
    if (out != NULL && fclose(out) != 0 && rc == EOM_OK) {
        snprintf(page.message, sizeof page.message, "--html: writing %s failed", path);
        rc = EOM_ERR_IO;
    }
    if (out != NULL && page.samples == 0 && rc != EOM_OK)
        remove(path);
    if (tmpl != NULL)
        fclose(tmpl);
    if (page.message[0] != '\0')
        snprintf(sim->message, sizeof sim->message, "%s", page.message);
    return rc;
}

int main(int argc, char **argv)
{
    const char *model_name = NULL;
    const eom_method *method = &eom_method_rk4;
    const eom_model *model;
    eom_sim_span span = {0.0, 10.0, 0.01, 1};
    double rtol = 1e-6, atol = 1e-9;
    int stats = 0, extra = 0, quiet = 0;
    const char *columns_path = NULL, *html_path = NULL;
    double *points = NULL, wall;
    eom_sim sim;
    eom_csv csv;
    eomsim_progress progress;
    FILE *progress_out;
    int i, rc;

    /* First pass: everything except the overrides by name, which need the model set up. */
    for (i = 1; i < argc; ++i) {
        const char *a = argv[i];
        if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) {
            print_help(stdout);
            return close_stdout();
        }
        if (strcmp(a, "--list") == 0) {
            list_models();
            return close_stdout();
        }
        if (is_flag(a)) {
            stats |= strcmp(a, "--stats") == 0;
            extra |= strcmp(a, "--extra") == 0;
            quiet |= strcmp(a, "--quiet") == 0;
            continue;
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
                if (rtol < EOMSIM_RTOL_MIN) {
                    fprintf(stderr,
                            "eomsim: --rtol %s is below %.2g (100 times the double precision "
                            "epsilon): no step can meet it\n",
                            v, EOMSIM_RTOL_MIN);
                    return EXIT_USAGE;
                }
            } else if (strcmp(a, "--atol") == 0) {
                if (!is_assignment(v) && (!parse_double(v, &atol) || atol <= 0.0))
                    return usage_error("--atol needs a positive number or state=number, got", v);
            } else if (strcmp(a, "--columns") == 0) {
                columns_path = v;
            } else if (strcmp(a, "--html") == 0) {
                html_path = v;
            } else if (strcmp(a, "--every") == 0) {
                if (!parse_count(v, &span.every) || span.every < 1)
                    return usage_error("--every needs a positive integer, got", v);
            }
            continue;
        }
        if (model_name != NULL)
            return usage_error("more than one model name:", a);
        model_name = a;
    }
    if (model_name == NULL && eom_all_models_count == 1)
        model_name = eom_all_models[0]->name;
    if (model_name == NULL) {
        fputs("eomsim: no model name given; name one of", stderr);
        for (i = 0; i < eom_all_models_count; ++i)
            fprintf(stderr, "%s %s", i > 0 ? "," : "", eom_all_models[i]->name);
        fputs(" (see eomsim --help)\n", stderr);
        return EXIT_USAGE;
    }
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
    sim.ode_opt.rtol = rtol;
    sim.ode_opt.atol = atol; /* before the per-state values, which start from it */

    /* Second pass: the overrides, in command-line order (a later one wins). */
    for (i = 1; i < argc && rc == EOM_OK; ++i) {
        const char *a = argv[i];
        if (a[0] != '-' || a[1] != '-' || is_flag(a))
            continue;
        if (strcmp(a, "--set") == 0)
            rc = eom_sim_assign(&sim, EOM_SIM_PARAM, argv[i + 1]);
        else if (strcmp(a, "--x0") == 0)
            rc = eom_sim_assign(&sim, EOM_SIM_X0, argv[i + 1]);
        else if (strcmp(a, "--u") == 0)
            rc = eom_sim_assign(&sim, EOM_SIM_INPUT, argv[i + 1]);
        else if (strcmp(a, "--atol") == 0 && is_assignment(argv[i + 1]))
            rc = eom_sim_assign(&sim, EOM_SIM_ATOL, argv[i + 1]);
        else if (strcmp(a, "--stop-below") == 0)
            rc = eom_sim_assign(&sim, EOM_SIM_STOP_BELOW, argv[i + 1]);
        else if (strcmp(a, "--stop-above") == 0)
            rc = eom_sim_assign(&sim, EOM_SIM_STOP_ABOVE, argv[i + 1]);
        ++i; /* every option left at this point takes a value */
    }
    if (rc != EOM_OK) {
        fprintf(stderr, "eomsim: %s\n", sim.message);
        eom_sim_destroy(&sim);
        return EXIT_USAGE;
    }

    if (columns_path != NULL && write_columns(columns_path, model, extra) != 0) {
        eom_sim_destroy(&sim);
        return EXIT_RUN_FAILED;
    }
    eom_csv_init(&csv, stdout);
    if (extra) {
        points = malloc(sizeof *points * (size_t)(3 * model->npoints + 1));
        if (points == NULL) {
            fputs("eomsim: out of memory\n", stderr);
            eom_sim_destroy(&sim);
            return EXIT_RUN_FAILED;
        }
        eom_csv_set_extra(&csv, points, (size_t)(3 * model->npoints + 1));
    }
    progress_out = quiet || !eomsim_stderr_is_terminal() ? NULL : stderr;
    wall = eomsim_wall_seconds();
    if (html_path != NULL) {
        rc = run_with_page(&sim, &span, &csv, html_path, &progress, progress_out);
    } else {
        eomsim_progress_init(&progress, eom_csv_observer, &csv, progress_out, &span);
        rc = eom_sim_run(&sim, &span, eomsim_progress_observer, &progress);
        eomsim_progress_finish(&progress);
    }
    wall = eomsim_wall_seconds() - wall;
    free(points);
    if (rc != EOM_OK)
        return run_failed(&sim, rc, stats, wall);
    if (sim.warning[0] != '\0')
        fprintf(stderr, "eomsim: warning: %s\n", sim.warning);
    if (stats)
        print_stats(&sim, wall);
    eom_sim_destroy(&sim);
    return close_stdout();
}
