/* eom_html.c - the motion page observer (eom_html.h). */
#include "eom_html.h"

#include "eom_ellipsoid.h"

#include <math.h>
#include <string.h>

#define EOM_HTML_DATA_LINE "@EOM_DATA@"

/* A JSON string; '<' is escaped too, so that no name can close the page's <script> element. */
static void put_json_string(FILE *f, const char *s)
{
    fputc('"', f);
    for (; s != NULL && *s != '\0'; ++s) {
        const unsigned char c = (unsigned char)*s;
        if (c == '"' || c == '\\')
            fprintf(f, "\\%c", c);
        else if (c < 0x20 || c == '<')
            fprintf(f, "\\u%04x", c);
        else
            fputc(c, f);
    }
    fputc('"', f);
}

/* Copies the template up to (not including) the data line; 1 when the line was found. A line
 * longer than the buffer is copied in pieces, of which only the first can be the data line. */
static int copy_to_data_line(FILE *from, FILE *to)
{
    char line[4096];
    int at_line_start = 1;
    while (fgets(line, sizeof line, from) != NULL) {
        if (at_line_start && strncmp(line, EOM_HTML_DATA_LINE, strlen(EOM_HTML_DATA_LINE)) == 0)
            return 1;
        fputs(line, to);
        at_line_start = strchr(line, '\n') != NULL;
    }
    return 0;
}

/* ",value" to nine digits (far below a pixel at any zoom; keeps long runs' pages small), or
 * ",null": JSON has no NaN, and the page skips the nulls. */
static void put_number(FILE *f, eom_real v)
{
    if (isfinite(v))
        fprintf(f, ",%.9g", (double)v);
    else
        fputs(",null", f);
}

static int fail(eom_html *h, int rc, const char *what)
{
    snprintf(h->message, sizeof h->message, "--html: %s", what);
    return rc;
}

int eom_html_begin(eom_html *h, const eom_sim *sim, FILE *tmpl, FILE *page, eom_observer_fn next,
                   void *next_ctx)
{
    const eom_model *m = sim->model;
    int k;
    memset(h, 0, sizeof *h);
    h->tmpl = tmpl;
    h->page = page;
    h->next = next;
    h->next_ctx = next_ctx;
    h->model = m;
    if (m->positions == NULL || m->npoints < 1)
        return fail(h, EOM_ERR_BAD_ARGUMENT, "needs a mechanical model (named points)");
    if (m->npoints > EOM_HTML_MAX_POINTS) {
        snprintf(h->message, sizeof h->message, "--html: draws at most %d points",
                 EOM_HTML_MAX_POINTS);
        return EOM_ERR_BAD_ARGUMENT;
    }
    if (m->nbodies > EOM_HTML_MAX_BODIES || (m->nbodies > 0 && m->body_poses == NULL)) {
        snprintf(h->message, sizeof h->message, "--html: draws at most %d bodies, each with its pose",
                 EOM_HTML_MAX_BODIES);
        return EOM_ERR_BAD_ARGUMENT;
    }
    if (m->njoints > EOM_HTML_MAX_JOINTS || (m->njoints > 0 && (m->joint_origins == NULL || m->joint_parents == NULL))) {
        snprintf(h->message, sizeof h->message, "--html: draws at most %d joints, each with its origin and parent",
                 EOM_HTML_MAX_JOINTS);
        return EOM_ERR_BAD_ARGUMENT;
    }
    if (tmpl == NULL || page == NULL)
        return fail(h, EOM_ERR_IO, "the page or its template could not be opened");
    if (!copy_to_data_line(tmpl, page))
        return fail(h, EOM_ERR_BAD_ARGUMENT, "the page template has no " EOM_HTML_DATA_LINE " line");
    fputs("{\"model\": ", page);
    put_json_string(page, m->name);
    fputs(", \"description\": ", page);
    put_json_string(page, m->description);
    fputs(", \"method\": ", page);
    put_json_string(page, sim->method->name);
    fputs(",\n\"points\": [", page);
    for (k = 0; k < m->npoints; ++k) {
        fputs(k > 0 ? ", " : "", page);
        put_json_string(page, m->point_names[k]);
    }
    fputs("],\n\"parents\": [", page);
    for (k = 0; k < m->npoints; ++k)
        fprintf(page, "%s%d", k > 0 ? ", " : "", m->point_parents != NULL ? m->point_parents[k] : -2);
    fputs("],\n\"joints\": [", page);
    for (k = 0; k < m->njoints; ++k) {
        fputs(k > 0 ? ", {\"name\": " : "{\"name\": ", page);
        put_json_string(page, m->joint_names != NULL ? m->joint_names[k] : "?");
        fprintf(page, ", \"parent\": %d}", m->joint_parents[k]);
    }
    fputs("],\n\"point_joints\": [", page);
    for (k = 0; k < m->npoints; ++k)
        fprintf(page, "%s%d", k > 0 ? ", " : "", m->njoints > 0 && m->point_joints != NULL ? m->point_joints[k] : -1);
    fputs("],\n\"samples\": [", page);
    return ferror(page) ? fail(h, EOM_ERR_IO, "writing the page failed") : EOM_OK;
}

int eom_html_observer(void *ctx, const eom_sim *sim, eom_real t, const eom_real *x, const eom_real *y)
{
    eom_html *h = (eom_html *)ctx;
    eom_real r[3 * EOM_HTML_MAX_POINTS], b[EOM_BODY_POSE_ENTRIES * EOM_HTML_MAX_BODIES];
    eom_real j[3 * EOM_HTML_MAX_JOINTS];
    const int nb = sim->model->nbodies > 0 ? sim->model->nbodies : 0;
    const int nj = sim->model->njoints > 0 ? sim->model->njoints : 0;
    int k, rc;
    if (h->next != NULL && (rc = h->next(h->next_ctx, sim, t, x, y)) != EOM_OK)
        return rc;
    rc = sim->model->positions(t, x, sim->u, sim->params, r);
    if (rc != EOM_OK) {
        snprintf(h->message, sizeof h->message, "--html: the positions failed at t = %.17g", (double)t);
        return rc;
    }
    /* the time keeps twelve digits, for long runs sampled finely */
    if (nb > 0 && (rc = sim->model->body_poses(t, x, sim->u, sim->params, b)) != EOM_OK) {
        snprintf(h->message, sizeof h->message, "--html: the body poses failed at t = %.17g", (double)t);
        return rc;
    }
    if (nj > 0 && (rc = sim->model->joint_origins(t, x, sim->u, sim->params, j)) != EOM_OK) {
        snprintf(h->message, sizeof h->message, "--html: the joint origins failed at t = %.17g", (double)t);
        return rc;
    }
    if (h->samples == 0)
        for (k = 0; k < nb; ++k) {
            const eom_real *pose = b + EOM_BODY_POSE_ENTRIES * k;
            double inertia[6];
            int j;
            for (j = 0; j < 6; ++j)
                inertia[j] = (double)pose[13 + j];
            h->has_shape[k] = eom_ellipsoid_axes((double)pose[12], inertia, h->shape[k], h->shape[k] + 3) == EOM_OK;
        }
    fprintf(h->page, "%s\n[%.12g", h->samples > 0 ? "," : "", (double)t);
    for (k = 0; k < 3 * sim->model->npoints; ++k)
        put_number(h->page, r[k]);
    for (k = 0; k < EOM_BODY_POSE_ENTRIES * nb; ++k)
        if (k % EOM_BODY_POSE_ENTRIES < 12)
            put_number(h->page, b[k]);
    for (k = 0; k < 3 * nj; ++k)
        put_number(h->page, j[k]);
    fputc(']', h->page);
    ++h->samples;
    return ferror(h->page) ? EOM_ERR_IO : EOM_OK;
}

/* "bodies": name, semi-axes and principal axes of each body's ellipsoid (null: none). */
static void put_bodies(eom_html *h, const eom_model *m)
{
    int k, j;
    fputs("],\n\"bodies\": [", h->page);
    for (k = 0; k < m->nbodies && k < EOM_HTML_MAX_BODIES; ++k) {
        fputs(k > 0 ? ", {\"name\": " : "{\"name\": ", h->page);
        put_json_string(h->page, m->body_names != NULL ? m->body_names[k] : "?");
        if (!h->has_shape[k]) {
            fputs(", \"axes\": null}", h->page);
            continue;
        }
        fputs(", \"axes\": [", h->page);
        for (j = 0; j < 12; ++j) {
            fprintf(h->page, j == 0 || j == 3 ? "%.9g" : ",%.9g", h->shape[k][j]);
            if (j == 2)
                fputs("], \"principal\": [", h->page);
        }
        fputs("]}", h->page);
    }
}

int eom_html_end(eom_html *h)
{
    char buf[8192];
    size_t n;
    put_bodies(h, h->model);
    fputs("]}\n", h->page);
    while ((n = fread(buf, 1, sizeof buf, h->tmpl)) > 0)
        fwrite(buf, 1, n, h->page);
    if (ferror(h->tmpl) || ferror(h->page))
        return fail(h, EOM_ERR_IO, "writing the page failed");
    return EOM_OK;
}
