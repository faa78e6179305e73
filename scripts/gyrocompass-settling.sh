#!/usr/bin/env bash
# gyrocompass-settling.sh - the nonlinear two-gyro Anschuetz compass (model gyrocompass,
# docs/gyrocompass.md) settling from a heading error: eomsim with radau5 (the nutations at
# 2300-2500 rad/s against an hour-long compass oscillation make it stiff), a summary on stdout
# and a plot of heading and tilt.
#   scripts/gyrocompass-settling.sh [eomsim options] (e.g. --set c11=0 --set c22=0 --set c33=0
#   --set c44=0 for the undamped compass, --set v=0 for the compass at rest, --set K=0.785398)
# Environment (defaults): EOMSIM (build/runtime/eomsim), OUT (out), ALPHA0 (0.05 rad: the
# initial heading error), T_END (40000 s: four time constants of the slowest damped mode,
# 1/1.0e-4 s), DT (20 s, the output spacing), METHOD (radau5; any adaptive method), RTOL (1e-8),
# ATOL (1e-10), PLOT (1; 0: no PNG).
# Writes OUT/gyrocompass_settling.csv (t, the states, the outputs heading and tilt in degrees)
# and OUT/gyrocompass_settling.png (heading, the tilts theta and gamma, and the rotors' splay phi against t in
# hours), and prints the initial and final heading and tilt, the largest heading error in the
# last quarter of the run, and the final phi.
# Exit status: eomsim's when it fails, else 0.
set -eu
cd "$(dirname "$0")/.."
eomsim=${EOMSIM:-build/runtime/eomsim}
out=${OUT:-out}
alpha0=${ALPHA0:-0.05}
t_end=${T_END:-40000}
dt=${DT:-20}
method=${METHOD:-radau5}
rtol=${RTOL:-1e-8}
atol=${ATOL:-1e-10}
plot=${PLOT:-1}

mkdir -p "$out"
csv="$out/gyrocompass_settling.csv"
"$eomsim" gyrocompass --method "$method" --rtol "$rtol" --atol "$atol" --h "$dt" --t-end "$t_end" \
    --x0 alpha="$alpha0" --stats "$@" > "$csv"

# The summary: columns by name from the header.
awk -F, -v t_end="$t_end" '
    NR == 1 { for (i = 1; i <= NF; ++i) col[$i] = i; next }
    { t = $1; h = $col["heading"]; th = $col["tilt"]
      if (NR == 2) printf "start: t = %.6g s, heading %.6g deg, tilt %.6g deg\n", t, h, th
      if (t >= 0.75 * t_end) { a = h < 0 ? -h : h; if (a > late) late = a }
      last_t = t; last_h = h; last_th = th; last_phi = $col["phi"] }
    END {
      printf "end: t = %.6g s, heading %.6g deg, tilt %.6g deg, phi %.6g rad\n", last_t, last_h, last_th, last_phi
      printf "largest |heading| in the last quarter: %.6g deg\n", late }' "$csv"

if [ "$plot" = 1 ]; then
    gnuplot <<GNUPLOT
set datafile separator ','
set datafile columnheaders
set terminal pngcairo size 1000,900
set output '$out/gyrocompass_settling.png'
set key noenhanced
set multiplot layout 3,1 title "Two-gyro Anschuetz compass from a heading error of ${alpha0} rad (${method}, rtol ${rtol})" noenhanced
set xlabel 't [h]'
set ylabel 'heading alpha [deg]'
plot '$csv' using (\$1/3600):(column("heading")) with lines title 'heading'
set ylabel 'tilts [deg]'
plot '$csv' using (\$1/3600):(column("tilt")) with lines title 'theta (north-south)', \
     '$csv' using (\$1/3600):(column("gamma")*180/pi) with lines title 'gamma (east-west)'
set ylabel 'splay phi [deg]'
plot '$csv' using (\$1/3600):(column("phi")*180/pi) with lines title 'phi'
unset multiplot
GNUPLOT
    echo "wrote $csv and $out/gyrocompass_settling.png"
else
    echo "wrote $csv"
fi
