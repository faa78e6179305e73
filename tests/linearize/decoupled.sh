#!/usr/bin/env bash
# eomgen linearize of models beyond 12 coordinates within an address space limit (ulimit -v
# 2000000 KiB; not under the sanitizers, whose shadow memory needs more):
# - decoupled.def, a hanging double pendulum and eleven sliders on springs: every eigenvalue is
#   +-i omega with omega = sqrt(k/m) for a slider and omega^2 the roots of det(K - omega^2 M) = 0 of
#   the 2-coordinate pendulum (M = [(m1+m2) l1^2, m2 l1 l2; m2 l1 l2, m2 l2^2], K = diag((m1+m2) g l1,
#   m2 g l2)), and the verdict is decided exactly; away from equilibrium the sliders' eigenvalues;
# - a planar 20-link chain hanging down (scripts/nlink.sh; beyond the coupled speeds the symbolic
#   matrices are derived for): the eigenvalues +-i omega_k with prod omega_k^2 = det K / det M =
#   g^20 20! (in absolute angles M_ij = 21 - max(i, j) has determinant 1, K = g diag(20, ..., 1)).
# Usage: decoupled.sh EOMGEN DECOUPLED.def NLINK.sh SANITIZED(0|1)
set -u
eomgen=$1 model=$2 nlink=$3 sanitized=$4
fail=0
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
limited() { if [ "$sanitized" = 1 ]; then "$@"; else (ulimit -v 2000000; "$@"); fi; }

limited timeout 120 "$eomgen" linearize --format csv "$model" >"$work/dp.csv" 2>"$work/err" || { echo "FAIL: decoupled.def exited $?:"; cat "$work/err"; fail=1; }
grep -qx "stability,verdict,,marginally stable" "$work/dp.csv" || { echo "FAIL: decoupled.def verdict"; fail=1; }
limited timeout 120 "$eomgen" linearize "$model" >"$work/dp.txt" 2>"$work/err"
grep -q "^stability: marginally stable (decided in exact rational arithmetic)" "$work/dp.txt" || { echo "FAIL: no exact verdict"; cat "$work/dp.txt"; fail=1; }
# expected omegas, one a line
awk 'BEGIN { m1 = 1.2; m2 = 0.7; l1 = 0.9; l2 = 0.6; g = 9.81; k = 2
  a = m1 * m2 * l1^2 * l2^2; b = -((m1 + m2) * g * l1 * m2 * l2^2 + m2 * g * l2 * (m1 + m2) * l1^2); c = (m1 + m2) * m2 * g^2 * l1 * l2
  d = sqrt(b^2 - 4 * a * c); printf "%.17g\n%.17g\n", sqrt((-b + d) / (2 * a)), sqrt((-b - d) / (2 * a))
  for (i = 1; i <= 11; i++) printf "%.17g\n", sqrt(k / (1 + i / 10)) }' >"$work/want"
# each expected +-i omega (file $1) matches one eigenvalue of the CSV $2 (relative 1e-9), which has
# $3 eigenvalues; with $4 = all, every real part is ~ 0 too
match() {
  awk -F, -v total="$3" -v all="$4" 'NR == FNR { want[++n] = $1; next }
    $1 == "eigenvalue" && $3 == "re" { re[++r] = $4 }
    $1 == "eigenvalue" && $3 == "im" { im[++m] = $4 }
    END { if (m != total) { print "FAIL: " m " eigenvalues, want " total; bad = 1 }
      for (i = 1; i <= n; i++) for (s = -1; s <= 1; s += 2) { hit = 0
        for (j = 1; j <= m; j++) { e = im[j] - s * want[i]; if (e < 0) e = -e; if (e <= 1e-9 * want[i] && re[j] <= 1e-9 && re[j] >= -1e-9) hit++ }
        if (hit != 1) { print "FAIL: " hit " eigenvalues at " s * want[i] "i"; bad = 1 } }
      if (all == "all") for (j = 1; j <= r; j++) if (re[j] > 1e-9 || re[j] < -1e-9) { print "FAIL: real part " re[j]; bad = 1 }
      exit bad }' "$1" "$2" || fail=1
}
match "$work/want" "$work/dp.csv" 26 all
# Away from equilibrium (the pendulum swinging, where the symbolic determinant once exhausted
# memory): the sliders' eigenvalues stay +-i sqrt(k/m), slider 1 moving or not.
limited timeout 120 "$eomgen" linearize --at q1=0.3 --at q2=-0.2 --at q1_dot=0.1 --at q2_dot=0.4 --at s1=0.1 --at s1_dot=0.1 \
  --format csv "$model" >"$work/moving.csv" 2>"$work/err" || { echo "FAIL: decoupled.def away from equilibrium exited $?:"; cat "$work/err"; fail=1; }
tail -n +3 "$work/want" >"$work/want_sliders"
match "$work/want_sliders" "$work/moving.csv" 26 some

bash "$nlink" 20 planar >"$work/n20.def"
at=()
for i in $(seq 1 20); do at+=(--at "q$i=0"); done  # hanging straight down (the speeds start at 0)
limited timeout 120 "$eomgen" linearize "${at[@]}" --format csv "$work/n20.def" >"$work/n20.csv" 2>"$work/err" || { echo "FAIL: 20-link chain exited $?:"; cat "$work/err"; fail=1; }
awk -F, '$1 == "eigenvalue" && $3 == "re" { if ($4 > 1e-6 || $4 < -1e-6) { print "FAIL: 20 links: real part " $4; bad = 1 } }
  $1 == "eigenvalue" && $3 == "im" { n++; if ($4 != 0) s += log($4 < 0 ? -$4 : $4) }
  END { want = 10 * log(9.81); for (i = 2; i <= 20; i++) want += log(i) / 2
    # sum over the 40 eigenvalues of log|lambda| = log prod omega_k^2 = log(g^20 20!); halved: each omega twice
    got = s / 2; if (n != 40 || (got - want > 1e-9 * want || want - got > 1e-9 * want)) { print "FAIL: 20 links: " n " eigenvalues, sum log|omega| " got ", want " want; bad = 1 }
    exit bad }' "$work/n20.csv" || fail=1
limited timeout 120 "$eomgen" linearize "${at[@]}" "$work/n20.def" >"$work/n20.txt" 2>&1
grep -q "^symbolic matrices and characteristic polynomial: not available (model nlink_planar_20 couples 20 speeds in A" "$work/n20.txt" || { echo "FAIL: 20 links: no refusal of the symbolic part"; cat "$work/n20.txt"; fail=1; }
limited timeout 120 "$eomgen" linearize "${at[@]}" --format latex "$work/n20.def" >"$work/n20.tex" 2>"$work/err"
st=$?
if [ "$st" -ne 1 ] || ! grep -qE "n20.def:[0-9]+:[0-9]+: .*no symbolic linearization to print" "$work/err" || [ -s "$work/n20.tex" ]; then
  echo "FAIL: 20 links --format latex: exit $st"; cat "$work/err"; fail=1
fi
exit $fail
