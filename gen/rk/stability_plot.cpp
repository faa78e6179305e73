// stability_plot.cpp - see stability_plot.h.
#include "rk/stability_plot.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <fstream>
#include <iostream>

namespace {

double abs_r(const std::vector<double> &P, const std::vector<double> &Q, std::complex<double> z)
{
    auto horner = [&](const std::vector<double> &p) {
        std::complex<double> acc = 0.0;
        for (size_t k = p.size(); k-- > 0;)
            acc = acc * z + p[k];
        return acc;
    };
    const double q = std::abs(horner(Q));
    const double r = q > 0.0 ? std::abs(horner(P)) / q : HUGE_VAL;
    return std::min(r, 1e3); // poles: a finite value keeps the grid file and the contour clean
}

struct Frame {
    double re0, re1, im0, im1;
};

Frame frame(const std::vector<double> &P, const std::vector<double> &Q)
{
    if (Q.size() > 1)
        return {-12.0, 18.0, -15.0, 15.0};
    double xmin = -1.0, xmax = 0.5, ymax = 1.0;
    for (int ray = 0; ray < 360; ++ray) {
        const double phi = 2.0 * M_PI * ray / 360.0;
        for (int step = 2000; step > 0; --step) { // outermost stable radius
            const double r = 0.01 * step;
            const std::complex<double> z(r * std::cos(phi), r * std::sin(phi));
            if (abs_r(P, Q, z) <= 1.0) {
                xmin = std::min(xmin, z.real());
                xmax = std::max(xmax, z.real());
                ymax = std::max(ymax, std::fabs(z.imag()));
                break;
            }
        }
    }
    const double pad = 0.15 * std::max(xmax - xmin, 2.0 * ymax);
    return {xmin - pad, xmax + pad, -ymax - pad, ymax + pad};
}

} // namespace

int stability_plot(const std::string &name, const std::vector<double> &P,
                   const std::vector<double> &Q, const StabilityPlot &opt)
{
    const Frame f = frame(P, Q);
    const std::string data = opt.png + ".grid.tmp";
    const std::string contour = opt.contour.empty() ? opt.png + ".contour.tmp" : opt.contour;
    {
        std::ofstream out(data);
        out.precision(9);
        const int n = opt.grid;
        for (int i = 0; i < n && out; ++i) { // gnuplot's grid format: a blank line after each row
            const double zr = f.re0 + (f.re1 - f.re0) * i / (n - 1);
            for (int j = 0; j < n; ++j) {
                const double zi = f.im0 + (f.im1 - f.im0) * j / (n - 1);
                out << zr << ' ' << zi << ' ' << abs_r(P, Q, {zr, zi}) << '\n';
            }
            out << '\n';
        }
        if (!out) {
            std::cerr << "eomgen stability: cannot write " << data << "\n";
            return 1;
        }
    }
    FILE *gp = popen("gnuplot", "w");
    if (gp == nullptr) {
        std::cerr << "eomgen stability: cannot run gnuplot\n";
        std::remove(data.c_str());
        return 1;
    }
    std::fprintf(gp,
                 "set terminal pngcairo size 640,600 font ',11'\n"
                 "set output '%s'\n"
                 "set title '%s: stable region |R(z)| <= 1 (shaded)' noenhanced\n"
                 "set xlabel 'Re(h lambda)'\nset ylabel 'Im(h lambda)'\n"
                 "set xrange [%.17g:%.17g]\nset yrange [%.17g:%.17g]\n"
                 "set size ratio -1\nset grid front\n"
                 "set xzeroaxis lt -1 lw 1\nset yzeroaxis lt -1 lw 1\nunset key\n"
                 "set view map\nset contour base\nset cntrparam levels discrete 1.0\nunset surface\n"
                 "set table '%s'\nsplot '%s' using 1:2:3 with lines\nunset table\n"
                 "unset contour\nset surface\n"
                 "set palette defined (0 '#9ecae1', 1 '#9ecae1', 1.0001 'white', 2 'white')\n"
                 "set cbrange [0:2]\nunset colorbox\n"
                 "plot '%s' using 1:2:($3 <= 1.0 ? 0.5 : 1.5) with image, \\\n"
                 "     '%s' using 1:2 with lines lw 2 lc rgb '#08306b'\n",
                 opt.png.c_str(), name.c_str(), f.re0, f.re1, f.im0, f.im1, contour.c_str(),
                 data.c_str(), data.c_str(), contour.c_str());
    const int status = pclose(gp);
    std::remove(data.c_str());
    if (opt.contour.empty())
        std::remove(contour.c_str());
    if (status != 0) {
        std::cerr << "eomgen stability: gnuplot failed writing " << opt.png << "\n";
        return 1;
    }
    return 0;
}
