/* eom_columns.c - see eom_columns.h. */
#include "eom_columns.h"
#include "eom_names.h"

int eom_columns_mechanical(const eom_model *m)
{
    return m->energy != NULL && m->positions != NULL && m->npoints > 0;
}

int eom_columns_count(const eom_model *m, int extra)
{
    int n = 1 + m->nx + m->ny;
    if (extra)
        n += m->nu + (eom_columns_mechanical(m) ? 2 + 3 * m->npoints : 0);
    return n;
}

/* The state split: coordinates first, then speeds; ODE models without nq have plain states. */
static eom_column_kind state_kind(const eom_model *m, int i)
{
    int nq = m->ncoords > 0 ? m->ncoords : m->nq;
    if (nq <= 0)
        return EOM_COLUMN_STATE;
    return i < nq ? EOM_COLUMN_COORDINATE : EOM_COLUMN_SPEED;
}

int eom_column_at(const eom_model *m, int extra, int i, eom_column *c)
{
    if (c == NULL)
        return EOM_ERR_BAD_ARGUMENT;
    c->kind = EOM_COLUMN_TIME;
    c->name = "?";
    c->index = 0;
    c->axis = 0;
    if (m == NULL || i < 0 || i >= eom_columns_count(m, extra))
        return EOM_ERR_BAD_ARGUMENT;
    if (i == 0) {
        c->kind = EOM_COLUMN_TIME;
        c->name = "t";
        return EOM_OK;
    }
    i -= 1;
    if (i < m->nx) {
        c->kind = state_kind(m, i);
        c->name = eom_name_at(m->state_names, m->nx, i);
        c->index = i;
        return EOM_OK;
    }
    i -= m->nx;
    if (i < m->ny) {
        c->kind = EOM_COLUMN_OUTPUT;
        c->name = eom_name_at(m->output_names, m->ny, i);
        c->index = i;
        return EOM_OK;
    }
    i -= m->ny;
    if (i < m->nu) {
        c->kind = EOM_COLUMN_INPUT;
        c->name = eom_name_at(m->input_names, m->nu, i);
        c->index = i;
        return EOM_OK;
    }
    i -= m->nu;
    if (i < 2) {
        c->kind = i == 0 ? EOM_COLUMN_KINETIC : EOM_COLUMN_POTENTIAL;
        c->name = i == 0 ? "T" : "U";
        return EOM_OK;
    }
    i -= 2;
    c->kind = EOM_COLUMN_POSITION;
    c->index = i / 3;
    c->axis = i % 3;
    c->name = eom_name_at(m->point_names, m->npoints, c->index);
    return EOM_OK;
}

const char *eom_column_kind_name(eom_column_kind kind)
{
    static const char *const names[] = {"time",   "coordinate", "speed",
                                        "state",  "output",     "input",
                                        "kinetic_energy", "potential_energy", "position"};
    return (unsigned)kind < sizeof names / sizeof names[0] ? names[kind] : "?";
}

static char axis_letter(int axis)
{
    return "xyz"[axis];
}

int eom_column_print_name(FILE *f, const eom_column *c)
{
    int rc = c->kind == EOM_COLUMN_POSITION ? fprintf(f, "%s.%c", c->name, axis_letter(c->axis))
                                            : fprintf(f, "%s", c->name);
    return rc < 0 ? EOM_ERR_IO : EOM_OK;
}

int eom_columns_write(FILE *f, const eom_model *m, int extra)
{
    int i, n;
    if (f == NULL || m == NULL)
        return EOM_ERR_BAD_ARGUMENT;
    if (fprintf(f, "model %s\ndescription %s\n", m->name,
                m->description != NULL ? m->description : "") < 0)
        return EOM_ERR_IO;
    n = eom_columns_count(m, extra);
    for (i = 0; i < n; ++i) {
        eom_column c;
        eom_column_at(m, extra, i, &c);
        if (fprintf(f, "column %d ", i + 1) < 0 || eom_column_print_name(f, &c) != EOM_OK ||
            fprintf(f, " %s", eom_column_kind_name(c.kind)) < 0)
            return EOM_ERR_IO;
        if (c.kind == EOM_COLUMN_POSITION && fprintf(f, " %s %c", c.name, axis_letter(c.axis)) < 0)
            return EOM_ERR_IO;
        if (fputc('\n', f) == EOF)
            return EOM_ERR_IO;
    }
    return ferror(f) ? EOM_ERR_IO : EOM_OK;
}
