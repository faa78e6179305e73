/* A model emitted in piece functions (eomgen --piece-operations, emit/function_splitter.h) against
 * the same model printed whole (each function one body, as eomgen prints it with no limit): every
 * function of the descriptor at random states, relative to the largest magnitude of its outputs.
 * The two are the same expressions evaluated in the same order, one of them through the
 * workspace, so they must agree to rounding (exactly, in practice); a workspace value stored or
 * read wrong shows as a difference. Built with -DSPLIT_MODEL=<name of the split copy's
 * descriptor> -DWHOLE_MODEL=<the whole copy's>. Exit 0 when every function agrees. */
#include <math.h>
#include <stdio.h>

#include "eom_model.h"

extern const eom_model SPLIT_MODEL, WHOLE_MODEL;

enum { CAP = 20000 };
static double a[CAP], b[CAP];

/* the largest |a_i - b_i| over the largest |b_i| (0 when both are 0) */
static double disagreement(int n)
{
    double worst = 0.0, largest = 0.0;
    int i;
    for (i = 0; i < n; ++i) {
        worst = fmax(worst, fabs(a[i] - b[i]));
        largest = fmax(largest, fabs(b[i]));
        if (isnan(a[i]) != isnan(b[i])) return INFINITY;
    }
    return largest > 0.0 ? worst / largest : worst;
}

/* the split and whole functions' return codes (EOM_OK or an error) must be the same */
static int same_status(const char *what, int split, int whole)
{
    if (split != whole) printf("%-16s returns %d where the whole copy returns %d DIFFERS\n", what, split, whole);
    return split == whole;
}

static void report(const char *what, double d, int *failed)
{
    const int bad = !(d <= 1e-13);
    printf("%-16s worst relative difference %.2e%s\n", what, d, bad ? " DIFFERS" : "");
    if (bad) *failed = 1;
}

int main(void)
{
    const eom_model *s = &SPLIT_MODEL, *w = &WHOLE_MODEL;
    static unsigned char ps[4096], pw[4096];
    double x[512], worst[9] = {0};
    const char *names[9] = {"rhs", "jac_x", "jac_u", "mass_forcing", "energy", "positions", "body_poses", "joint_origins", "outputs"};
    unsigned seed = 2027u;
    int k, i, failed = 0;
    const int nn = s->nspeeds * s->nspeeds;
    if (s->nx != w->nx || s->nx > 512 || s->params_size > sizeof ps || s->nx * s->nx > CAP || nn + s->nspeeds > CAP) return 2;
    s->default_params(ps);
    w->default_params(pw);
    for (k = 0; k < 20; ++k) {
        for (i = 0; i < s->nx; ++i) {
            seed = seed * 1103515245u + 12345u;
            x[i] = s->x0[i] + 1.4 * ((double)(seed >> 8 & 0xffffu) / 65535.0 - 0.5);
        }
        if (!same_status("rhs", s->rhs(0.0, x, s->u0, ps, a), w->rhs(0.0, x, w->u0, pw, b))) return 1;
        worst[0] = fmax(worst[0], disagreement(s->nx));
        if (!same_status("jac_x", s->jac_x(0.0, x, s->u0, ps, a), w->jac_x(0.0, x, w->u0, pw, b))) return 1;
        worst[1] = fmax(worst[1], disagreement(s->nx * s->nx));
        if (s->nu > 0) {
            if (!same_status("jac_u", s->jac_u(0.0, x, s->u0, ps, a), w->jac_u(0.0, x, w->u0, pw, b))) return 1;
            worst[2] = fmax(worst[2], disagreement(s->nx * s->nu));
        }
        if (!same_status("mass_forcing", s->mass_forcing(0.0, x, s->u0, ps, a, a + nn), w->mass_forcing(0.0, x, w->u0, pw, b, b + nn))) return 1;
        worst[3] = fmax(worst[3], disagreement(nn + s->nspeeds));
        if (!same_status("energy", s->energy(0.0, x, s->u0, ps, &a[0], &a[1]), w->energy(0.0, x, w->u0, pw, &b[0], &b[1]))) return 1;
        worst[4] = fmax(worst[4], disagreement(2));
        if (s->npoints > 0) {
            if (!same_status("positions", s->positions(0.0, x, s->u0, ps, a), w->positions(0.0, x, w->u0, pw, b))) return 1;
            worst[5] = fmax(worst[5], disagreement(3 * s->npoints));
        }
        if (s->nbodies > 0) {
            if (!same_status("body_poses", s->body_poses(0.0, x, s->u0, ps, a), w->body_poses(0.0, x, w->u0, pw, b))) return 1;
            worst[6] = fmax(worst[6], disagreement(EOM_BODY_POSE_ENTRIES * s->nbodies));
        }
        if (s->njoints > 0) {
            if (!same_status("joint_origins", s->joint_origins(0.0, x, s->u0, ps, a), w->joint_origins(0.0, x, w->u0, pw, b))) return 1;
            worst[7] = fmax(worst[7], disagreement(3 * s->njoints));
        }
        if (s->ny > 0) {
            if (!same_status("outputs", s->outputs(0.0, x, s->u0, ps, a), w->outputs(0.0, x, w->u0, pw, b))) return 1;
            worst[8] = fmax(worst[8], disagreement(s->ny));
        }
    }
    for (i = 0; i < 9; ++i) report(names[i], worst[i], &failed);
    return failed;
}
