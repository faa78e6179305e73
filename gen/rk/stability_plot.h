// stability_plot.h - the picture of a stability region for `eomgen stability --plot FILE.png`:
// {z : |R(z)| <= 1} shaded and the boundary |R(z)| = 1 drawn (gnuplot's contour of |R| on a grid),
// for R = P/Q with the coefficients `eomgen stability` derives exactly, rounded to double.
#ifndef EOMGEN_STABILITY_PLOT_H
#define EOMGEN_STABILITY_PLOT_H

#include <string>
#include <vector>

struct StabilityPlot {
    std::string png;     // the PNG to write (gnuplot's pngcairo terminal)
    std::string contour; // where to keep the boundary's points ("Re Im" rows, gnuplot's table); "" to drop them
    int grid = 301;      // grid points per axis
};

// The frame: for a polynomial R (explicit methods; bounded region) the farthest stable point
// along 360 rays from the origin (radius steps of 0.01 up to 20), with a 15 % margin; otherwise
// (implicit methods, unbounded regions) Re z in [-12, 18], Im z in [-15, 15]. P and Q ascending.
// Returns 0, or 1 with a message on stderr when a file cannot be written or gnuplot fails.
int stability_plot(const std::string &name, const std::vector<double> &P,
                   const std::vector<double> &Q, const StabilityPlot &opt);

#endif
