#!/usr/bin/env bash
# eomgen stability --plot: the boundary |R(z)| = 1 that gnuplot draws (--contour keeps its
# points) lies where it is known to be: explicit Euler's circle |1 + z| = 1 and implicit Euler's
# |1 - z| = 1, all the way round; RK4's crossing of the negative real axis at -2.785293563
# (Hairer & Wanner, Solving ODEs II, IV.2), Heun's RK3's crossings of the imaginary axis at
# +-sqrt(3) (the exam's 1.73). The PNG is 640x600. --plot with --all is a usage error.
#   stability_plot_test.sh EOMGEN
set -u
eomgen=$1
. "$(dirname "$0")/test_lib.sh"
# points FILE: the boundary's "Re Im" rows (blank lines between its pieces kept).
points() { awk '/^#/ { next } NF == 0 { print ""; next } { print $1, $2 }' "$1"; }

# circle FILE CENTRE: the largest | |z - CENTRE| - 1 | and the number of 30-degree sectors round
# CENTRE that hold boundary points.
circle() {
    points "$1" | awk -v c="$2" 'NF == 2 {
        d = sqrt(($1 - c)^2 + $2^2) - 1; d = d < 0 ? -d : d; if (d > worst) worst = d
        s = int((atan2($2, $1 - c) + 3.14159265358979) / (3.14159265358979 / 6)) % 12; seen[s] = 1
    } END { n = 0; for (s in seen) n++; printf "%g %d\n", worst, n }'
}
for spec in "euler -1" "implicit-euler 1"; do
    set -- $spec
    "$eomgen" stability --method "$1" --plot "$1.png" --contour "$1.contour" > "$1.txt"
    check $? "eomgen stability --method $1 --plot"
    [ "$(png_size "$1.png")" = 640x600 ]
    check $? "$1.png is $(png_size "$1.png")"
    read -r worst sectors < <(circle "$1.contour" "$2")
    # the grid's step is about 0.01 (euler) and 0.1 (implicit-euler): linear interpolation
    # between grid points puts the contour within a fraction of it.
    awk -v w="$worst" -v s="$sectors" -v tol="$([ "$1" = euler ] && echo 1e-3 || echo 2e-2)" \
        'BEGIN { exit !(w < tol && s == 12) }'
    check $? "$1: boundary off |z - ($2)| = 1 by $worst, in $sectors of 12 sectors"
done

# crossings FILE AXIS: where the boundary's segments cross Im z = 0 (AXIS re: the Re values)
# or Re z = 0 (AXIS im: the Im values), by linear interpolation.
crossings() {
    points "$1" | awk -v axis="$2" '
        NF == 0 { have = 0; next }
        { x = $1; y = $2
          if (have) {
              if (axis == "re" && (py < 0) != (y < 0)) printf "%.9g\n", px + (x - px) * (0 - py) / (y - py)
              if (axis == "im" && (px < 0) != (x < 0)) printf "%.9g\n", py + (y - py) * (0 - px) / (x - px)
          }
          px = x; py = y; have = 1 }'
}
"$eomgen" stability --method rk4 --plot rk4.png --contour rk4.contour > rk4.txt
check $? "eomgen stability --method rk4 --plot"
left=$(crossings rk4.contour re | sort -g | head -n 1)
awk -v x="$left" 'BEGIN { d = x + 2.785293563; d = d < 0 ? -d : d; exit !(x != "" && d < 2e-3) }'
check $? "rk4: the boundary crosses the negative real axis at $left, not -2.78529"
# --grid: on a 21 x 21 grid the interpolated crossing moves off by about a cell's curvature
# error (1e-2 here), where the default grid has it to 2e-3: the option reaches the drawing
"$eomgen" stability --method rk4 --plot rk4c.png --contour rk4c.contour --grid 21 > /dev/null
check $? "eomgen stability --grid 21"
left=$(crossings rk4c.contour re | sort -g | head -n 1)
awk -v x="$left" 'BEGIN { d = x + 2.785293563; d = d < 0 ? -d : d; exit !(x != "" && d > 2e-3 && d < 3e-2) }'
check $? "rk4 on the 21 grid: the crossing $left is not the coarse one (2e-3 to 3e-2 off -2.78529)"
"$eomgen" stability --method heun3 --plot heun3.png --contour heun3.contour > heun3.txt
check $? "eomgen stability --method heun3 --plot"
read -r lo hi < <(crossings heun3.contour im | sort -g | sed -n '1p;$p' | paste -sd' ')
awk -v a="$lo" -v b="$hi" 'BEGIN { r = sqrt(3); exit !(a + r < 2e-3 && a + r > -2e-3 && b - r < 2e-3 && b - r > -2e-3) }'
check $? "heun3: imaginary-axis crossings $lo, $hi, not -+sqrt(3)"

"$eomgen" stability --all --plot all.png > /dev/null 2> err.txt
rc=$?
[ $rc -eq 2 ] && [ ! -e all.png ]
check $? "--plot with --all: exit $rc, $(cat err.txt)"

finish "stability --plot"
