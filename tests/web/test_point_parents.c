/* eom_model.point_parents of the generated models against the stick figures read off their
 * declarations in models.def by hand, and for every mechanical model: each entry is a point
 * index, -1 or -2, and following parents from any point ends (no cycle). */
#include "test_util.h"

typedef struct expected {
    const char *model;
    int npoints;
    int parents[3];
} expected;

/* double_pendulum: bob1 on the joint at the origin, bob2 on the joint at bob1.
 * helicopter: the rotors hang from the pitch axis, no named point, whose chain starts with the
 * travel and elevation joints at the origin; so does the counterweight.
 * rolling_disk (wheel, contact, centre): the wheel and centre on the contact point, which itself
 * is carried by the translation in x, y (a free point). free_body: nothing. top, damped_pendulum:
 * on the fixed pivot at the origin. kapitza: the pivot moves and is no named point: nothing. */
static const expected table[] = {
    {"double_pendulum", 2, {-1, 0}},
    {"double_pendulum_kane", 2, {-1, 0}},
    {"helicopter", 3, {-1, -1, -1}},
    {"rolling_disk", 3, {1, -2, 1}},
    {"free_body", 1, {-2}},
    {"top", 1, {-1}},
    {"damped_pendulum", 1, {-1}},
    {"kapitza", 1, {-2}},
};

int main(void)
{
    int i, k;
    for (i = 0; i < (int)(sizeof table / sizeof table[0]); ++i) {
        const eom_model *m = test_model(table[i].model);
        if (m == NULL)
            continue;
        CHECK(m->npoints == table[i].npoints && m->point_parents != NULL, "%s: %d points with parents",
              m->name, table[i].npoints);
        for (k = 0; k < m->npoints && m->point_parents != NULL; ++k)
            CHECK(m->point_parents[k] == table[i].parents[k], "%s: %s hangs from %d, expected %d",
                  m->name, m->point_names[k], m->point_parents[k], table[i].parents[k]);
    }
    for (i = 0; i < eom_all_models_count; ++i) {
        const eom_model *m = eom_all_models[i];
        for (k = 0; k < m->npoints; ++k) {
            int at = m->point_parents[k], steps = 0;
            while (at >= 0 && at < m->npoints && steps <= m->npoints) {
                at = m->point_parents[at];
                ++steps;
            }
            CHECK(at >= -2 && at < m->npoints && steps <= m->npoints,
                  "%s: the parents of %s stay among the points and end", m->name, m->point_names[k]);
        }
    }
    return test_exit_status("anim_point_parents");
}
