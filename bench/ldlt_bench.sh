#!/usr/bin/env bash
# The two forms of the emitted LDL^T factorization and solve (straight-line and loops,
# gen/emit/ldlt.h) on the same models: each model is emitted once per form (the factor and solve
# bodies replaced by bench_ldlt_forms), both are compiled with gcc -O2 (wall seconds, interleaved,
# least of 3 when a compile takes under 10 s; text bytes of the object) and linked into
# bench/ldlt_bench.c, which checks that they agree and times rhs and jac_x (bench/ldlt.md).
#   bench/ldlt_bench.sh [BUILD_DIR [ROUNDS]]      (default build/, 21 rounds in each of 7 processes)
# EOM_LDLT_MODELS: the models (default below), EOM_LDLT_PROCS: the processes.
# Needs BUILD_DIR's eomgen and bench_ldlt_forms targets. Not a test: figures only.
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
build=$(cd "${1:-$root/build}" && pwd)
rounds=${2:-21} procs=${EOM_LDLT_PROCS:-7}
eomgen=$build/gen/eomgen forms=$build/bench/bench_ldlt_forms cc=${CC:-gcc}
flags=(-O2 -std=c99 -Wall -Wextra -Wpedantic -Werror -Wconversion -Wdouble-promotion -I"$root/runtime")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# the .def text of one model: a model of models.def, or an n-link pendulum of scripts/nlink.sh
model_def() {
  case "$1" in
    planar:*|3d:*) bash "$root/scripts/nlink.sh" "${1#*:}" "${1%%:*}" bench ;;
    *) awk -v m="$1" '$1 == "model" && $2 == m { on = 1 } on { print } on && $1 == "end" { exit }' "$root/models.def" |
         awk '$1 == "model" { $2 = "bench" } { print }' ;;
  esac
}

# replaces the bodies of <name>_factor and <name>_solve in $1 by the bodies in file $2
splice() {
  awk -v name="$3" -v bodies="$2" '
    BEGIN { k = 0; while ((getline l < bodies) > 0) { if (l == "@@") { k = 1; continue } b[k] = b[k] l "\n" } }
    skip && $0 == "}" { skip = 0; print; next }
    skip { next }
    $0 == "static int " name "_factor(double *M)" { k = 0 }
    $0 == "static void " name "_solve(const double *L, double *b)" { k = 1 }
    $0 == "static int " name "_factor(double *M)" || $0 == "static void " name "_solve(const double *L, double *b)" {
      print; getline; print; printf "%s", b[k]; skip = 1; done++; next }
    { print }
    END { if (done != 2) { print "splice: factor or solve not found" > "/dev/stderr"; exit 1 } }' "$1"
}

compile_seconds() {  # wall seconds of one gcc -O2 -c
  local t0 t1
  t0=$(date +%s.%N); "$cc" "${flags[@]}" -c "$1" -o "$2"; t1=$(date +%s.%N)
  awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.2f", b - a }'
}

echo "# model n | rhs: ns straight-line, ns loops, ratio loops / straight-line (medians over the processes), range of the ratio | jac_x: the same | gcc -O2 s: straight-line loops | text bytes: straight-line loops"
for m in ${EOM_LDLT_MODELS:-double_pendulum top helicopter planar:2 planar:5 planar:8 planar:10 planar:15 3d:3 3d:5}; do
  dir=$work/${m/:/_}
  mkdir -p "$dir"
  for form in straight loops; do
    model_def "$m" | sed "s/^model bench /model bench_$form /" > "$dir/$form.def"
    "$eomgen" --templates "$root/templates" -o "$dir" "$dir/$form.def" > /dev/null
    upper=BENCH_${form^^}
    n=$(sed -n "s/.*${upper}_NSPEEDS = \([0-9]*\).*/\1/p" "$dir/bench_$form.h")
    "$forms" "$n" "$form" "${upper}_NSPEEDS" > "$dir/$form.bodies"
    splice "$dir/bench_$form.c" "$dir/$form.bodies" "bench_$form" > "$dir/$form.c"
  done
  best_s=1e9 best_l=1e9 reps=3
  for r in 1 2 3; do
    [ "$r" -le "$reps" ] || break
    if [ $((r % 2)) = 1 ]; then order="straight loops"; else order="loops straight"; fi
    for form in $order; do
      s=$(compile_seconds "$dir/$form.c" "$dir/$form.o")
      if [ "$form" = straight ]; then best_s=$(awk -v a="$best_s" -v b="$s" 'BEGIN { print (b < a) ? b : a }')
      else best_l=$(awk -v a="$best_l" -v b="$s" 'BEGIN { print (b < a) ? b : a }'); fi
      if [ "$r" = 1 ] && awk -v s="$s" 'BEGIN { exit !(s >= 10) }'; then reps=1; fi
    done
  done
  text_s=$(size "$dir/straight.o" | awk 'NR == 2 { print $1 }')
  text_l=$(size "$dir/loops.o" | awk 'NR == 2 { print $1 }')
  "$cc" -O2 -std=c99 -Wall -Wextra -I"$root/runtime" -I"$root/bench" -DEOM_BENCH_STRAIGHT=bench_straight_model \
    -DEOM_BENCH_LOOPS=bench_loops_model "$root/bench/ldlt_bench.c" "$dir/straight.o" "$dir/loops.o" -lm -o "$dir/bench"
  # the same binary in several processes: each places stack and heap anew, which moves the
  # figures of one form by up to 50 % from one process to the next
  for p in $(seq "$procs"); do "$dir/bench" "$rounds"; done > "$dir/out"
  sed -n 1p "$dir/out" | sed "s/bench_straight/$m/"
  summary() {  # medians over the processes of each figure, and the range of the ratio's medians
    awk -v f="$1" '$1 == f { s[++k] = $2; l[k] = $3; r[k] = $4 }
      function med(v, n,   i, j, t) { for (i = 2; i <= n; ++i) for (j = i; j > 1 && v[j - 1] > v[j]; --j) { t = v[j]; v[j] = v[j - 1]; v[j - 1] = t }
                                       return n % 2 ? v[(n + 1) / 2] : (v[n / 2] + v[n / 2 + 1]) / 2 }
      END { printf "%.1f %.1f %.2f", med(s, k), med(l, k), med(r, k); printf " %.2f-%.2f", r[1], r[k] }' "$dir/out"
  }
  echo "$m $n | $(summary rhs) | $(summary jac_x) | $best_s $best_l | $text_s $text_l"
done
