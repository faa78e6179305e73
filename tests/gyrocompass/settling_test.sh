#!/usr/bin/env bash
# settling_test.sh SCRIPT EOMSIM EQUILIBRIUM - scripts/gyrocompass-settling.sh with the model's
# defaults (damped, moving vehicle) from the default heading error for 2e5 s, twenty time
# constants of the slowest mode (1/1.0e-4 s): the last row's theta, gamma, alpha, phi must be the
# reference's nonlinear equilibrium (printed by EQUILIBRIUM, Newton on the hand-written
# equations) to 1e-7 rad, and the heading must have started at the heading error.
set -eu
script=$1 eomsim=$2 equilibrium=$3
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
OUT=$tmp EOMSIM=$eomsim PLOT=0 T_END=200000 DT=10000 bash "$script" > "$tmp/summary" 2> "$tmp/err" ||
    { cat "$tmp/err" >&2; exit 1; }
cat "$tmp/summary"
read -r th ga al ph < <("$equilibrium")
awk -F, -v th="$th" -v ga="$ga" -v al="$al" -v ph="$ph" '
    NR == 1 { for (i = 1; i <= NF; ++i) col[$i] = i; next }
    NR == 2 { h0 = $col["heading"] }
    { last = $0 }
    END {
      n = split(last, v, ",")
      d[1] = v[col["theta"]] - th; d[2] = v[col["gamma"]] - ga; d[3] = v[col["alpha"]] - al; d[4] = v[col["phi"]] - ph
      worst = 0; for (i = 1; i <= 4; ++i) { a = d[i] < 0 ? -d[i] : d[i]; if (a > worst) worst = a }
      printf "final state - reference equilibrium: %.3g rad (tolerance 1e-7)\n", worst
      e0 = h0 - 0.05 * 180 / 3.14159265358979323846
      if (e0 < 0) e0 = -e0
      if (e0 > 1e-12) { print "FAIL: the run did not start at the heading error"; exit 1 }
      if (!(worst <= 1e-7)) { print "FAIL"; exit 1 } }' "$tmp/gyrocompass_settling.csv"
