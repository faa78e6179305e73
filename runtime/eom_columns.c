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

/* Entry i of a units table, "" when the table is NULL (hand-written descriptors) or the entry is. */
static const char *unit_at(const char *const *units, int n, int i)
{
    return units != NULL && i >= 0 && i < n && units[i] != NULL ? units[i] : "";
}

static int declares_units(const eom_model *m)
{
    int i;
    for (i = 0; i < m->nx; ++i)
        if (*unit_at(m->state_units, m->nx, i) != '\0')
            return 1;
    for (i = 0; i < m->nu; ++i)
        if (*unit_at(m->input_units, m->nu, i) != '\0')
            return 1;
    for (i = 0; i < m->np; ++i)
        if (*unit_at(m->param_units, m->np, i) != '\0')
            return 1;
    for (i = 0; i < m->ny; ++i)
        if (*unit_at(m->output_units, m->ny, i) != '\0')
            return 1;
    return 0;
}

static const char *or_empty(const char *s)
{
    return s != NULL ? s : "";
}

int eom_column_at(const eom_model *m, int extra, int i, eom_column *c)
{
    if (c == NULL)
        return EOM_ERR_BAD_ARGUMENT;
    c->kind = EOM_COLUMN_TIME;
    c->name = "?";
    c->index = 0;
    c->axis = 0;
    c->unit = "";
    if (m == NULL || i < 0 || i >= eom_columns_count(m, extra))
        return EOM_ERR_BAD_ARGUMENT;
    if (i == 0) {
        c->kind = EOM_COLUMN_TIME;
        c->name = "t";
        c->unit = declares_units(m) ? "s" : "";
        return EOM_OK;
    }
    i -= 1;
    if (i < m->nx) {
        c->kind = state_kind(m, i);
        c->name = eom_name_at(m->state_names, m->nx, i);
        c->unit = unit_at(m->state_units, m->nx, i);
        c->index = i;
        return EOM_OK;
    }
    i -= m->nx;
    if (i < m->ny) {
        c->kind = EOM_COLUMN_OUTPUT;
        c->name = eom_name_at(m->output_names, m->ny, i);
        c->unit = unit_at(m->output_units, m->ny, i);
        c->index = i;
        return EOM_OK;
    }
    i -= m->ny;
    if (i < m->nu) {
        c->kind = EOM_COLUMN_INPUT;
        c->name = eom_name_at(m->input_names, m->nu, i);
        c->unit = unit_at(m->input_units, m->nu, i);
        c->index = i;
        return EOM_OK;
    }
    i -= m->nu;
    if (i < 2) {
        c->kind = i == 0 ? EOM_COLUMN_KINETIC : EOM_COLUMN_POTENTIAL;
        c->name = i == 0 ? "T" : "U";
        c->unit = or_empty(m->energy_unit);
        return EOM_OK;
    }
    i -= 2;
    c->kind = EOM_COLUMN_POSITION;
    c->index = i / 3;
    c->axis = i % 3;
    c->name = eom_name_at(m->point_names, m->npoints, c->index);
    c->unit = or_empty(m->length_unit);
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
        if (c.unit[0] != '\0' && fprintf(f, "unit %d %s\n", i + 1, c.unit) < 0)
            return EOM_ERR_IO;
    }
    return ferror(f) ? EOM_ERR_IO : EOM_OK;
}
