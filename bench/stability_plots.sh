#!/bin/sh
# stability_plots.sh - one PNG per shipped Runge-Kutta tableau: the stability region
# {z : |R(z)| <= 1} shaded, the contour |R(z)| = 1 drawn, from bench_integrators_regions
# (runtime/eom_stability.h).
#
# usage: bench/stability_plots.sh [OUTDIR]        (default out/stability)
# Environment: BUILD (default build) is the build directory holding bench/bench_integrators_regions;
# N (default 301) the grid size per axis. Needs gnuplot with the pngcairo terminal.
set -eu
out=${1:-out/stability}
build=${BUILD:-build}
n=${N:-301}
exe="$build/bench/bench_integrators_regions"
if [ ! -x "$exe" ]; then
    echo "stability_plots.sh: $exe not found; build it first:" >&2
    echo "  cmake --build $build --target bench_integrators_regions" >&2
    exit 2
fi
command -v gnuplot >/dev/null 2>&1 || { echo "stability_plots.sh: gnuplot not found" >&2; exit 2; }
mkdir -p "$out"
"$exe" "$out" "$n" > "$out/index.txt"
while read -r name dat re0 re1 im0 im1 expl; do
    png="$out/$name.png"
    gnuplot <<GP
set terminal pngcairo size 640,600 font ",11"
set output "$png"
set title "$name: stable region |R(z)| <= 1 (shaded)"
set xlabel "Re(h lambda)"
set ylabel "Im(h lambda)"
set xrange [$re0:$re1]
set yrange [$im0:$im1]
set size ratio -1
set grid front
set xzeroaxis lt -1 lw 1
set yzeroaxis lt -1 lw 1
unset key
set view map
set contour base
set cntrparam levels discrete 1.0
unset surface
set table "$out/$name.contour"
splot "$dat" using 1:2:3 with lines
unset table
unset contour
set surface
set palette defined (0 "#9ecae1", 1 "#9ecae1", 1.0001 "white", 2 "white")
set cbrange [0:2]
unset colorbox
plot "$dat" using 1:2:(\$3 <= 1.0 ? 0.5 : 1.5) with image, \
     "$out/$name.contour" using 1:2 with lines lw 2 lc rgb "#08306b"
GP
    rm -f "$out/$name.contour"
    echo "$png"
done < "$out/index.txt"
