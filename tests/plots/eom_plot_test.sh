#!/usr/bin/env bash
# scripts/eom-plot on eomsim's CSV and sidecar, checked as a user would look at it: the PNG's
# size and panels, and what gnuplot draws (its `set table` output) against a hand transcription
# of the double pendulum (l1 = l2 = m1 = m2 = 1, g = 9.81, relative joint angles q1, q2):
#   bob1 = l1 (sin q1, -cos q1),  bob2 = bob1 + l2 (sin(q1 + q2), -cos(q1 + q2)),
#   T = m1 |v1|^2 / 2 + m2 |v2|^2 / 2,  U = g (m1 y1 + m2 y2).
# The energy panel of a symplectic Euler run stays within 1e-3 of E0 with no growth; an explicit
# Euler run's grows steadily (its step multiplies the energy of an oscillation by 1 + (h w)^2).
#   eom_plot_test.sh EOMSIM EOM_PLOT
set -u
eomsim=$1
plot=$2
. "$(dirname "$0")/test_lib.sh"
# curve FILE K: the "x y" rows of curve K (from 0) of a gnuplot table.
curve() {
    awk -v k="$2" '/^# Curve [0-9]/ { c = $3 } /^#/ || NF < 2 { next } c == k { print $1, $2 }' "$1"
}

# 1. The double pendulum by symplectic Euler: six panels, what each draws.
"$eomsim" double_pendulum --method symplectic-euler --h 0.001 --t-end 10 --every 10 --extra \
    --columns dp.columns > dp.csv
check $? "eomsim double_pendulum --extra --columns"
msg=$("$plot" dp.csv --table tab)
check $? "eom-plot dp.csv: exit status"
[ "$msg" = "eom-plot: wrote dp.png (6 panels: coordinates speeds inputs energy drift paths_xy; 1280x1200)" ]
check $? "eom-plot dp.csv said: $msg"
[ "$(png_size dp.png)" = 1280x1200 ]
check $? "dp.png is $(png_size dp.png), not 1280x1200 (3 rows of 2 panels of 640x400)"

# The hand transcription at every CSV row: t x1 y1 x2 y2 T U.
awk -F, 'NR > 1 {
    q1 = $2; q2 = $3; w1 = $4; w2 = $5; g = 9.81
    x1 = sin(q1); y1 = -cos(q1); x2 = x1 + sin(q1 + q2); y2 = y1 - cos(q1 + q2)
    vx1 = cos(q1) * w1; vy1 = sin(q1) * w1
    vx2 = vx1 + cos(q1 + q2) * (w1 + w2); vy2 = vy1 + sin(q1 + q2) * (w1 + w2)
    printf "%.17g %.17g %.17g %.17g %.17g %.17g %.17g\n", $1, x1, y1, x2, y2,
        (vx1^2 + vy1^2 + vx2^2 + vy2^2) / 2, g * (y1 + y2)
}' dp.csv > hand.txt
# compare NAME EXPECTED(t v) GOT(t v) TOL: same first column, values within TOL (the table holds
# 15 significant digits), as many rows as the CSV.
compare() {
    paste -d' ' "$2" "$3" | awk -v tol="$4" -v rows="$(($(wc -l < dp.csv) - 1))" '
        { n++; d = $2 - $4; d = d < 0 ? -d : d; dt = $1 - $3; dt = dt < 0 ? -dt : dt
          if (d > tol || dt > 1e-12) bad++; if (d > worst) worst = d }
        END { if (n != rows || bad > 0) { printf "%d rows of %d, %d off, worst %g\n", n, rows, bad, worst; exit 1 } }'
}
for spec in "energy 0 6 T" "energy 1 7 U" "energy 2 6+7 T+U"; do
    set -- $spec
    awk -v c="$3" '{ split(c, p, "+"); v = 0; for (i in p) v += $(p[i]); printf "%.17g %.17g\n", $1, v }' hand.txt > want
    curve tab/$1.txt "$2" > got
    out=$(compare "$4" want got 1e-12)
    check $? "energy panel, curve $4 against the hand transcription: $out"
done
for spec in "0 2 3 bob1" "2 4 5 bob2"; do
    set -- $spec
    awk -v a="$2" -v b="$3" '{ printf "%.17g %.17g\n", $a, $b }' hand.txt > want
    curve tab/paths_xy.txt "$1" > got
    out=$(compare "$4" want got 1e-13)
    check $? "path of $4 against l (sin, -cos): $out"
done
# The drift panel: (E - E0)/|E0| from the hand energies, then its size and growth.
awk 'NR == 1 { e0 = $6 + $7 } { printf "%.17g %.17g\n", $1, ($6 + $7 - e0) / (e0 < 0 ? -e0 : e0) }' hand.txt > want
curve tab/drift.txt 0 > got
out=$(compare drift want got 1e-13)
check $? "drift panel against (E - E0)/|E0| of the hand energies: $out"
# drift_shape FILE: the largest |drift| over t <= 5 and over t > 5.
drift_shape() {
    awk '{ d = $2 < 0 ? -$2 : $2; if ($1 <= 5) { if (d > a) a = d } else if (d > b) b = d }
         END { printf "%g %g\n", a, b }' "$1"
}
read -r first second < <(drift_shape got)
awk -v a="$first" -v b="$second" 'BEGIN { exit !(b < 1e-3 && b < 2 * a) }'
check $? "symplectic Euler: |drift| $first (t <= 5), $second (t > 5): not bounded below 1e-3"

"$eomsim" double_pendulum --method euler --h 0.001 --t-end 10 --every 10 --extra \
    --columns eu.columns > eu.csv && "$plot" eu.csv --table tab_eu > /dev/null
check $? "eom-plot of the explicit Euler run"
curve tab_eu/drift.txt 0 > got_eu
read -r first second < <(drift_shape got_eu)
awk -v a="$first" -v b="$second" 'BEGIN { exit !(b > 5e-3 && b > 1.5 * a) }'
check $? "explicit Euler: |drift| $first (t <= 5), $second (t > 5): not large and growing"

# 2. An ODE model (the tank: 3 states, 5 inputs, 2 outputs): no energy, no paths.
"$eomsim" tank --t-end 100 --every 100 --extra --columns tank.columns > tank.csv &&
    msg=$("$plot" tank.csv -o tank_plot.png)
check $? "eom-plot tank.csv"
[ "$msg" = "eom-plot: wrote tank_plot.png (3 panels: states inputs outputs; 1280x800)" ] &&
    [ "$(png_size tank_plot.png)" = 1280x800 ]
check $? "tank: $msg, $(png_size tank_plot.png)"

# 3. A 3-D model on all three planes: the helicopter, nine panels.
"$eomsim" helicopter --t-end 5 --u F_f=0.4 --extra --columns heli.columns > heli.csv &&
    msg=$("$plot" heli.csv --planes)
check $? "eom-plot heli.csv --planes"
[ "$msg" = "eom-plot: wrote heli.png (9 panels: coordinates speeds inputs outputs energy drift paths_xy paths_xz paths_yz; 1280x2000)" ] &&
    [ "$(png_size heli.png)" = 1280x2000 ]
check $? "helicopter --planes: $msg, $(png_size heli.png)"

# 4. A sidecar that does not belong to the CSV, and a missing one: exit 2, one message.
err=$("$plot" tank.csv --columns dp.columns 2>&1 >/dev/null)
rc=$?
[ $rc -eq 2 ] && [ "$err" = "eom-plot: the CSV has 11 columns, its sidecar 15" ]
check $? "wrong sidecar: exit $rc, '$err'"
cp dp.csv lone.csv
err=$("$plot" lone.csv 2>&1 >/dev/null)
rc=$?
[ $rc -eq 2 ] && [[ $err == "eom-plot: no sidecar lone.columns"* ]]
check $? "missing sidecar: exit $rc, '$err'"

finish "eom-plot"
