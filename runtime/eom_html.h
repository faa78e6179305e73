/* eom_html.h - an eom_sim observer that writes a page playing the motion of a mechanical model.
 *
 * The page is a template (web/src/page.html, built with three.js inlined: docs/runtime.md) with
 * one line "@EOM_DATA@", which is replaced by the run as JSON: the model's name and description,
 * its named points and their parents (eom_model.point_parents), its joints ("joints": name and
 * parent, eom_model.joint_parents) and the joint each point hangs from ("point_joints"), and one
 * array per sample [t, x_0, y_0, z_0, x_1, ..., c_0 (3), R_0 (9), c_1, R_1, ..., j_0 (3), j_1,
 * ...] of the points' positions in the base frame from model->positions, each rigid body's
 * centre of mass and rotation (row-major, body axes to the base frame) from model->body_poses,
 * then each joint's origin from model->joint_origins. After the samples, "bodies" gives per body its
 * name and the ellipsoid that draws it (eom_ellipsoid.h) from its mass and inertia at the first
 * sample: "axes" (semi-axes) and "principal" (row-major, its principal axes as columns in body
 * axes), or null axes when it has none. The caller opens and closes both files (eomsim.c);
 * nothing here allocates.
 */
#ifndef EOM_HTML_H
#define EOM_HTML_H

#include <stdio.h>

#include "eom_sim.h"

enum { EOM_HTML_MAX_POINTS = 256, EOM_HTML_MAX_BODIES = 64, EOM_HTML_MAX_JOINTS = 256 };

typedef struct eom_html {
    FILE *page;           /* the page being written */
    FILE *tmpl;           /* the template, read up to the data line by eom_html_begin */
    eom_observer_fn next; /* called first for every sample (e.g. eom_csv_observer); may be NULL */
    void *next_ctx;
    const eom_model *model;
    long samples;
    int has_shape[EOM_HTML_MAX_BODIES];      /* body k has an ellipsoid */
    double shape[EOM_HTML_MAX_BODIES][12];   /* its semi-axes (3) and principal axes (9) */
    char message[256]; /* why eom_html_begin, a sample or eom_html_end failed */
} eom_html;

/* Checks that the model can be drawn, copies the template to the page up to its data line and
 * writes the run's header. EOM_ERR_BAD_ARGUMENT when the model has no positions function, more
 * than EOM_HTML_MAX_POINTS points, EOM_HTML_MAX_BODIES bodies or EOM_HTML_MAX_JOINTS joints
 * (checked first), or the template has no data line;
 * EOM_ERR_IO when tmpl or page is NULL (not opened) or writing fails; message says which. */
int eom_html_begin(eom_html *h, const eom_sim *sim, FILE *tmpl, FILE *page, eom_observer_fn next,
                   void *next_ctx);

/* eom_observer_fn with ctx = eom_html *: calls next, then appends the sample's positions. */
int eom_html_observer(void *ctx, const eom_sim *sim, eom_real t, const eom_real *x, const eom_real *y);

/* Closes the data and copies the rest of the template (also after a failed run, so that the page
 * shows the motion up to the failure). EOM_ERR_IO when reading or writing failed. */
int eom_html_end(eom_html *h);

#endif
