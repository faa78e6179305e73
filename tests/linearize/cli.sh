#!/usr/bin/env bash
# eomgen linearize on the command line: the verdict and the closed-form values it prints, the
# Newton failure as a positioned error (exit 1), and usage errors (exit 2 with a message).
# Usage: cli.sh EOMGEN MODELS.def CASES.def OPERATING_POINTS.def NOT_CYCLIC.def VERDICTS.def
set -u
eomgen=$1 models=$2 cases=$3 ops=$4 not_cyclic=$5 verdicts=$6
fail=0
out=$(mktemp) err=$(mktemp)
trap 'rm -f "$out" "$err"' EXIT

expect_status() {  # expect_status STATUS PATTERN-ON-STDERR ARGS...
  local want=$1 pattern=$2
  shift 2
  "$eomgen" linearize "$@" >"$out" 2>"$err"
  local got=$?
  if [ "$got" -ne "$want" ] || ! grep -qE -- "$pattern" "$err"; then
    echo "FAIL: eomgen linearize $* exited $got (want $want), stderr:"; cat "$err"; fail=1
  fi
}
expect_success() {  # expect_success ARGS...: exit 0
  "$eomgen" linearize "$@" >"$out" 2>"$err" || { echo "FAIL: eomgen linearize $* exited $?, stderr:"; cat "$err"; fail=1; }
}
expect_line() {  # expect_line PATTERN: a line of the last run's stdout
  grep -qE -- "$1" "$out" || { echo "FAIL: no line matching '$1' in:"; cat "$out"; fail=1; }
}

# the double pendulum of equal links hanging down: marginally stable, omega^2 = (2 +- sqrt 2) g/l
"$eomgen" linearize --model double_pendulum --at q1=0 --at q2=0 "$models" >"$out" 2>"$err" || { echo "FAIL: run"; cat "$err"; fail=1; }
hi=$(awk 'BEGIN { printf "%.6f", sqrt((2 + sqrt(2)) * 9.81) }')
lo=$(awk 'BEGIN { printf "%.6f", sqrt((2 - sqrt(2)) * 9.81) }')
expect_line "^stability: marginally stable \(decided in exact rational arithmetic\): "
grep -qF "+ ${hi}" "$out" || { echo "FAIL: no eigenvalue i*$hi"; cat "$out"; fail=1; }
grep -qF "+ ${lo}" "$out" || { echo "FAIL: no eigenvalue i*$lo"; cat "$out"; fail=1; }
expect_line "^  s\^4: l1\^2\*l2\^2\*m1\*m2 = 1$"

# the damped pendulum: asymptotically stable; the equilibrium under a torque
"$eomgen" linearize --model damped_pendulum --at q=0 "$models" >"$out" 2>"$err"
expect_line "^  D\[q,q\] = c = 1/10 \(0.1\)$"
expect_line "^stability: asymptotically stable"
"$eomgen" linearize --model damped_pendulum --u tau=1 --equilibrium "$models" >"$out" 2>"$err"
expect_line "^model damped_pendulum: linearized about an equilibrium \(Newton from the initial state"

# the sleeping top above and below its critical spin (153.44 rad/s for these parameters)
"$eomgen" linearize --model sleeping_top --at c_dot=160 "$cases" >"$out" 2>"$err"
expect_line "^cyclic coordinates .*: c$"
expect_line "^stability: marginally stable"
expect_line "^  G\[a,b\] = 160\*I3 = 4/125 \(0.032\)$"
"$eomgen" linearize --model sleeping_top --at c_dot=147 "$cases" >"$out" 2>"$err"
expect_line "^stability: unstable"

# --format csv: the sleeping top's two tilt frequencies against w = (C W +- sqrt(C^2 W^2 - 4 A m g l)) / (2 A),
# A = I1 + m l^2, C = I3, from the parameters of cases.def
"$eomgen" linearize --model sleeping_top --at c_dot=160 --format csv "$cases" >"$out" 2>"$err"
awk -F, '
  $1 == "parameter" { p[$2] = $4 }
  $1 == "eigenvalue" && $3 == "im" && ($2 == 1 || $2 == 2) { w[$2] = $4 }
  $1 == "stability" && $2 == "verdict" { verdict = $4 }
  $1 == "A" { a++ }
  END {
    A = p["I1"] + p["m"] * p["l"]^2; C = p["I3"]; W = 160
    d = sqrt(C^2 * W^2 - 4 * A * p["m"] * p["g"] * p["l"])
    hi = (C * W + d) / (2 * A); lo = (C * W - d) / (2 * A)
    bad = (w[1] - hi)^2 > (1e-9 * hi)^2 || (w[2] - lo)^2 > (1e-9 * hi)^2 || verdict != "marginally stable" || a != 36
    if (bad) printf "FAIL: csv: frequencies %s %s (want %.15g %.15g), verdict %s, %d entries of A\n", w[1], w[2], hi, lo, verdict, a
    exit bad
  }' "$out" || fail=1

# no equilibrium: a torque larger than m g l (= 9.81 N m) holds no pendulum
line=$(grep -n '^model pendulum ' "$cases" | cut -d: -f1)
expect_status 1 "cases.def:${line}:1: no equilibrium of model pendulum found by Newton" --model pendulum --u tau=20 --equilibrium "$cases"
# a model with a numerically solved kinematic block: the numeric part (its A against central
# differences in linearize_test.cpp) and a note instead of the symbolic part; no LaTeX document
pline=$(grep -n '^model polaris ' "$models" | cut -d: -f1)
expect_success --model polaris "$models"
expect_line "^symbolic matrices and characteristic polynomial: not available \(model polaris has numerically solved kinematic blocks"
expect_line "^stability: "
expect_line "^eigenvalues of A"
expect_status 1 "models.def:${pline}:1: no symbolic linearization to print: model polaris has numerically solved kinematic blocks" --model polaris --format latex "$models"
# a model's operating_point line is the point without --at
expect_success --model op_upright "$ops"
expect_line "^model op_upright: linearized about the operating point \(line [0-9]+\)"
expect_line "^  q = 3.141592654 "
expect_line "^  S\[q,q\] = -g\*l\*m = -981/100 \(-9.81\)"
# a function at its pole at the operating point (log(x) at x = 0): a positioned error
pole="$(dirname "$0")/../gen/errors/operating_point_pole.def"
expect_status 1 "operating_point_pole.def:6:3: cannot linearize model m at the operating point \(line 6\): a function of its equations has a pole there \(log_eval\(\): log\(0\)\)" "$pole"

# coordinates a proof over the sample box alone would call cyclic (not_cyclic.def): A's column is
# not zero at the point, so they stay in the eigenvalues, +-sqrt(k/m) and +-sqrt(g/l)
for spec in "lpw 2" "npu $(awk 'BEGIN { printf "%.5f", sqrt(9.81 / 1e-9) }')"; do
  set -- $spec
  "$eomgen" linearize --model "$1" "$not_cyclic" >"$out" 2>"$err" || { echo "FAIL: linearize $1"; cat "$err"; fail=1; }
  if grep -q "^cyclic coordinates" "$out"; then echo "FAIL: $1: q called cyclic"; cat "$out"; fail=1; fi
  expect_line "^stability: unstable"
  grep -qE "^  $2[0-9]* \+ 0i " "$out" || { echo "FAIL: $1: no eigenvalue $2"; cat "$out"; fail=1; }
  grep -qE "^  -$2[0-9]* \+ 0i " "$out" || { echo "FAIL: $1: no eigenvalue -$2"; cat "$out"; fail=1; }
done

# a point where the equations are not real (sqrt(h) at h < 0): an error at the der line of the
# first such state, no report; at a pole (1/h at h = 0 in der(T)) an error at the model line
tline=$(grep -n '^  der(h) = ' "$models" | cut -d: -f1)
expect_status 1 "models.def:${tline}:3: cannot linearize model tank at the given state \(h = -1, T = 340, Tc = 300\): the equation of h is not real and finite there \(its rate dh = nan\)" --model tank --at h=-1 "$models"
[ -s "$out" ] && { echo "FAIL: tank at h = -1 printed a report:"; cat "$out"; fail=1; }
mline=$(grep -n '^model tank ' "$models" | cut -d: -f1)
expect_status 1 "models.def:${mline}:1: cannot linearize model tank at the given state: a function of its equations has a pole there" --model tank --at h=0 "$models"
expect_status 1 "cannot linearize model tank .* the equation of h is not real and finite there" --model tank --at h=-1 --format csv "$models"

# usage errors
expect_status 2 "--at h: '1e999' is outside the range of a double" --model tank --at h=1e999 "$models"
expect_status 2 "--at h: '-1e999' is outside the range of a double" --model tank --at h=-1e999 "$models"
expect_status 2 "--set A: '1e-999' is outside the range of a double" --model tank --set A=1e-999 "$models"
expect_status 2 "model pendulum has no state 'z' \(its states: q, q_dot\)" --model pendulum --at z=1 "$cases"
expect_status 2 "--at q: 'abc' is not a number" --model pendulum --at q=abc "$cases"
expect_status 2 "--at takes NAME=VALUE" --model pendulum --at q "$cases"
expect_status 2 "has no input 'f'" --model pendulum --u f=1 "$cases"
expect_status 2 "has no parameter 'k'" --model pendulum --set k=1 "$cases"
expect_status 2 "holds [0-9]+ models: choose one with --model" "$cases"
expect_status 2 "no model named 'nosuch'" --model nosuch "$cases"
expect_status 2 "unknown option '--bogus'" --bogus "$cases"
expect_status 2 "--format takes text, csv or latex, not 'json'" --model pendulum --format json "$cases"
expect_status 2 "no model file given"
# verdicts on and next to the imaginary axis (verdicts.def, each derived there by hand)
expect_verdict() {  # expect_verdict STATUS VERDICT ARGS...: the exit status and the stability line
  local want=$1 verdict=$2
  shift 2
  "$eomgen" linearize "$@" "$verdicts" >"$out" 2>"$err"
  local got=$?
  if [ "$got" -ne "$want" ] || ! grep -qE -- "^stability: $verdict" "$out"; then
    echo "FAIL: eomgen linearize $* exited $got (want $want, verdict $verdict):"; grep "^stability" "$out"; cat "$err"; fail=1
  fi
}
for d in 1e-8 1e-10 1e-14 1; do
  expect_verdict 0 "marginally stable \(decided in exact" --model two_modes --set d=$d
done
expect_verdict 0 "unstable \(decided in exact.*not semisimple \(4 eigenvalues there, 2 independent" --model two_modes --set d=0
expect_verdict 0 "unstable \(decided in exact.*positive real part" --model spring --set k=-1e-17
expect_verdict 0 "marginally stable \(decided in exact" --model spring --set k=1e-40
expect_verdict 0 "unstable \(decided in exact.*not semisimple \(2 eigenvalues there, 1 independent" --model double_integrator
# no exact polynomial (sqrt(2) makes the entries floats): the doubles cannot tell, exit 3
expect_verdict 3 "undecided \(\|Re\| <= " --model two_modes_irrational --set e=1e-12
# far apart, the numeric verdict stands
expect_verdict 0 "marginally stable \(\|Re\| <= " --model two_modes_irrational --set e=1
# an equilibrium found by Newton: its error may decide the sign of an eigenvalue (undecided) or not
expect_verdict 3 "undecided \(\|Re\| <= .*equilibrium" --model double_root --equilibrium
expect_verdict 0 "asymptotically stable \(\|Re\| <= " --model simple_root --equilibrium

[ "$fail" -eq 0 ] && echo "eomgen linearize command line: all checks pass"
exit "$fail"
