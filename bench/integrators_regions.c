/* integrators_regions.c - |R(z)| on a grid of the complex plane for every shipped tableau
 * (eom_rk_tableaus, runtime/eom_stability.h), for bench/stability_plots.sh.
 *
 * usage: bench_integrators_regions OUTDIR [N]
 * Writes OUTDIR/<method>.dat: "Re(z) Im(z) |R(z)|" on an N x N grid (default 301), one blank line
 * after each row of constant Re(z) (gnuplot's grid format), |R| clamped to 1e3 (poles). Prints one
 * line per method on stdout: "name file re_min re_max im_min im_max explicit". Exit 0, or 1 when
 * a file cannot be written, 2 for bad arguments.
 */
#include "eom_stability.h"
#include "eom_tableau.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

int main(int argc, char **argv)
{
    int n = 301, t;
    if (argc < 2 || argc > 3) {
        fprintf(stderr, "usage: bench_integrators_regions OUTDIR [N]\n");
        return 2;
    }
    if (argc == 3) {
        n = atoi(argv[2]);
        if (n < 11 || n > 4001) {
            fprintf(stderr, "N must be in [11, 4001]\n");
            return 2;
        }
    }
    for (t = 0; t < eom_rk_tableaus_count; ++t) {
        const eom_rk_tableau *tab = eom_rk_tableaus[t];
        const int expl = eom_rk_tableau_is_explicit(tab);
        /* Explicit regions are bounded: frame the farthest stable point along 360 rays from the
         * origin (radius steps of 0.01 up to 20), with a margin. Implicit regions are unbounded
         * and their instability regions lie in the right half-plane: a fixed frame. */
        double re0 = -12.0, re1 = 18.0, im0 = -15.0, im1 = 15.0;
        char path[4096];
        FILE *f;
        int i, j;
        if (expl) {
            double xmin = -1.0, xmax = 0.5, ymax = 1.0, pad;
            int ray, step;
            for (ray = 0; ray < 360; ++ray) {
                const double phi = 2.0 * 3.14159265358979323846 * (double)ray / 360.0;
                for (step = 2000; step > 0; --step) { /* outermost stable radius */
                    const double r = 0.01 * (double)step;
                    if (eom_stability_abs(tab, r * cos(phi), r * sin(phi)) <= 1.0) {
                        xmin = fmin(xmin, r * cos(phi));
                        xmax = fmax(xmax, r * cos(phi));
                        ymax = fmax(ymax, fabs(r * sin(phi)));
                        break;
                    }
                }
            }
            pad = 0.15 * fmax(xmax - xmin, 2.0 * ymax);
            re0 = xmin - pad, re1 = xmax + pad, im0 = -ymax - pad, im1 = ymax + pad;
        }
        snprintf(path, sizeof path, "%s/%s.dat", argv[1], tab->name);
        f = fopen(path, "w");
        if (f == NULL) {
            fprintf(stderr, "cannot write %s\n", path);
            return 1;
        }
        fprintf(f, "# %s: |R(z)|, R(z) = 1 + z b^T (I - zA)^-1 1\n", tab->name);
        for (i = 0; i < n; ++i) {
            const double zr = re0 + (re1 - re0) * (double)i / (double)(n - 1);
            for (j = 0; j < n; ++j) {
                const double zi = im0 + (im1 - im0) * (double)j / (double)(n - 1);
                double r = eom_stability_abs(tab, zr, zi);
                if (!(r < 1e3))
                    r = 1e3;
                fprintf(f, "%.6g %.6g %.8g\n", zr, zi, r);
            }
            fputc('\n', f);
        }
        if (fclose(f) != 0) {
            fprintf(stderr, "cannot write %s\n", path);
            return 1;
        }
        printf("%s %s %g %g %g %g %d\n", tab->name, path, re0, re1, im0, im1, expl);
    }
    return 0;
}
