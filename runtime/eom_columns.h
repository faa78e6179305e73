/* eom_columns.h - what each column of eomsim's CSV holds: the one list the CSV header, the rows
 * and the sidecar file that plotting tools read are all written from.
 *
 * The columns are t, the states, the outputs and, with `extra`, the inputs (held constant), the
 * kinetic and potential energies T and U and the inertial x, y, z of every named point
 * (mechanical models: m->energy, m->positions). States are split into coordinates and speeds for
 * mechanical models (x = [q; u]) and for second-order ODE models (nq > 0: x = [q; qdot]); the
 * states of other ODE models are plain states. Each column carries the unit the model declares
 * for it ([m/s] on its line, docs/language.md): t is in s when the model declares any unit (the
 * rates of coordinates are per s), T and U in the model's energy_unit and the positions in its
 * length_unit (J and m for a model in coherent SI units); "" where the model says nothing.
 */
#ifndef EOM_COLUMNS_H
#define EOM_COLUMNS_H

#include <stdio.h>

#include "eom_model.h"

typedef enum eom_column_kind {
    EOM_COLUMN_TIME,
    EOM_COLUMN_COORDINATE,
    EOM_COLUMN_SPEED,
    EOM_COLUMN_STATE,
    EOM_COLUMN_OUTPUT,
    EOM_COLUMN_INPUT,
    EOM_COLUMN_KINETIC,   /* T */
    EOM_COLUMN_POTENTIAL, /* U */
    EOM_COLUMN_POSITION   /* coordinate `axis` (0, 1, 2: x, y, z) of point `index` */
} eom_column_kind;

typedef struct eom_column {
    eom_column_kind kind;
    const char *name; /* the model's name of the state, output, input or point; "t", "T", "U" */
    int index;        /* into x, y, u or the points; 0 for t, T, U */
    int axis;         /* positions only */
    const char *unit; /* never NULL; "" when the model declares none */
} eom_column;

/* The number of columns: 1 + nx + ny, plus nu + 2 + 3 npoints with extra on a model that has
 * energy and positions (nu alone for the others). */
int eom_columns_count(const eom_model *m, int extra);

/* 1 when the model has energy and positions (mechanical models), which the extra columns hold. */
int eom_columns_mechanical(const eom_model *m);

/* Column i (0-based, < eom_columns_count) into *c. EOM_OK or EOM_ERR_BAD_ARGUMENT. */
int eom_column_at(const eom_model *m, int extra, int i, eom_column *c);

/* The kind's word in the sidecar: time, coordinate, speed, state, output, input,
 * kinetic_energy, potential_energy, position. */
const char *eom_column_kind_name(eom_column_kind kind);

/* Writes the column's CSV header text (a position is "NAME.x", "NAME.y" or "NAME.z"). */
int eom_column_print_name(FILE *f, const eom_column *c);

/* The sidecar: "model NAME", "description TEXT", then one line per column,
 * "column N NAME KIND" (N from 1, as gnuplot and awk count) with " POINT AXIS" after a position,
 * each followed by "unit N UNIT" (the rest of the line, which may hold spaces) when it has one.
 * EOM_OK or EOM_ERR_IO. */
int eom_columns_write(FILE *f, const eom_model *m, int extra);

#endif
