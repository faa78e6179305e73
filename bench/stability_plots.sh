#!/bin/sh
# stability_plots.sh - one PNG per shipped Runge-Kutta tableau (every `method` of
# runtime/tableaus.txt): `eomgen stability --method NAME --plot OUTDIR/NAME.png`, the stability
# region {z : |R(z)| <= 1} shaded and its boundary |R(z)| = 1 drawn.
#
# usage: bench/stability_plots.sh [OUTDIR]        (default out/stability)
# Environment: BUILD (default build) is the build directory holding gen/eomgen; N (default 301)
# the grid size per axis. Needs gnuplot with the pngcairo terminal.
set -eu
out=${1:-out/stability}
build=${BUILD:-build}
n=${N:-301}
here=$(dirname "$0")/..
exe="$build/gen/eomgen"
if [ ! -x "$exe" ]; then
    echo "stability_plots.sh: $exe not found; build it first: cmake --build $build --target eomgen" >&2
    exit 2
fi
mkdir -p "$out"
for name in $(sed -n 's/^method \([^ ]*\) .*/\1/p' "$here/runtime/tableaus.txt"); do
    "$exe" stability --method "$name" --plot "$out/$name.png" --grid "$n" > "$out/$name.txt"
    echo "$out/$name.png"
done
