#!/usr/bin/env bash
# The n-link pendulum benchmark of eomgen (not a test): for each n, generation wall time by stage,
# peak memory, operation counts of rhs and jac_x, gcc -O2 compile time, and ns per call of the
# emitted rhs and jac_x; then, where Debian's python3-sympy is installed (bench/setup.sh), SymPy's
# KanesMethod and LagrangesMethod on the same models in the same run, and the ratios.
# bench/README.md describes the tables.
#   bench/nlink_bench.sh [--n 1,2,5,10,20,30] [--kind planar|3d] [--method lagrange|kane] [--compile-max-ops N]
#                        [--sympy-n 1,2,5,10] [--sympy-lagrange-n 1,2,3,5] [--sympy-timeout S] [--repeat K]
# --method (default lagrange) is eomgen's method (scripts/nlink.sh). With kane, the defaults become
# --n 3,...,10, --sympy-n the same and no SymPy Lagrange; the side-by-side table pairs eomgen's
# whole Kane run with SymPy's KanesMethod --jacobian run (derivation, M, f, both Jacobians, C),
# and one more table times eomgen's Kane rhs against eomgen's Lagrange rhs of the same model in
# one binary (bench/kane_timing.c), with their spread over rounds.
# --sympy-timeout S (default 300): SymPy's budget for each symbolic step (sympy_nlink.py
# --timeout); a case over it shows as a lower bound, and larger n are not run.
# --repeat K (default 5): both sides run each case K times in fresh processes and keep their least
# time (SymPy: only cases under 5 s); single runs of a millisecond-long generation spread by 1.5x.
# In the side-by-side table, each SymPy run is followed by one eomgen run on the same model, and
# both figures are the least of those K runs.
# Models come from scripts/nlink.sh; eomgen from build/ (cmake --build build first).
set -eu
cd "$(dirname "$0")/.."
ns= kind=planar method=lagrange compile_max=200000 sympy_ns= sympy_lagrange_ns=- sympy_timeout=300 repeat=5
while [ $# -gt 0 ]; do
  case "$1" in
    --n) ns=$2; shift 2 ;;
    --kind) kind=$2; shift 2 ;;
    --method) method=$2; shift 2 ;;
    --sympy-timeout) sympy_timeout=$2; shift 2 ;;
    --compile-max-ops) compile_max=$2; shift 2 ;;
    --sympy-n) sympy_ns=$2; shift 2 ;;
    --sympy-lagrange-n) sympy_lagrange_ns=$2; shift 2 ;;
    --repeat) repeat=$2; shift 2 ;;
    *) echo "usage: $0 [--n LIST] [--kind planar|3d] [--method lagrange|kane] [--compile-max-ops N] [--sympy-n LIST] [--sympy-lagrange-n LIST] [--sympy-timeout S] [--repeat K]" >&2; exit 2 ;;
  esac
done
case "$repeat" in ''|*[!0-9]*|0) echo "--repeat takes a whole number >= 1, not '$repeat'" >&2; exit 2 ;; esac
case "$method" in
  lagrange) ns=${ns:-1,2,3,5,10,15,20,30} sympy_ns=${sympy_ns:-1,2,3,5,10}; [ "$sympy_lagrange_ns" = - ] && sympy_lagrange_ns=1,2,3,5 ;;
  kane) ns=${ns:-3,4,5,6,7,8,9,10} sympy_ns=${sympy_ns:-$ns}; [ "$sympy_lagrange_ns" = - ] && sympy_lagrange_ns= ;;
  *) echo "--method takes lagrange or kane, not '$method'" >&2; exit 2 ;;
esac
eomgen=build/gen/eomgen
[ -x "$eomgen" ] || { echo "build eomgen first: cmake -S . -B build -DCMAKE_BUILD_TYPE=Release && cmake --build build" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cc=${CC:-gcc}

# Method kane: eomgen's Lagrange run of the same model (named mlag, so that both link into
# bench/kane_timing.c), K times, and the paired ns-per-call comparison of the two rhs; one line of
# $work/kane_lagrange per n.
kane_against_lagrange() {
  local n=$1 d=$2 l=$2/lag r
  mkdir -p "$l"
  bash scripts/nlink.sh "$n" "$kind" mlag lagrange > "$l/mlag.def"
  : > "$l/totals"
  for r in $(seq "$repeat"); do
    "$eomgen" --templates templates --timings -o "$l" "$l/mlag.def" > /dev/null 2> "$l/timings"
    total_seconds "$l/timings" >> "$l/totals"
  done
  # 2K + 1 processes of 11 rounds each; the spread is over the processes' medians: one process
  # once gave 0.72 for byte-identical code in all its rounds, a dozen others 0.93 to 0.99
  # (bench/kane.md)
  : > "$d/kane_timing.out"
  if $cc -O2 -std=c99 -Iruntime -I"$d" -I"$l" bench/kane_timing.c "$d/m.o" "$l/mlag.c" -lm -o "$d/kane_timing" 2> "$d/kane_timing.log"; then
    for r in $(seq $((2 * repeat + 1))); do
      "$d/kane_timing" 11 >> "$d/kane_timing.out" || { echo "n = $n: eomgen's Kane and Lagrange rhs disagree:" >&2; cat "$d/kane_timing.out" >&2; return; }
    done
    for r in kane lagrange ratio; do awk -v w="$r" '$1 == w {print $(NF - 2)}' "$d/kane_timing.out" > "$d/kt.$r"; done
    echo "$n $(spread "$d/totals") $(spread "$l/totals") $(awk '/^agree/ && $2 + 0 >= a + 0 {a = $2} END {printf "%.2e", a}' "$d/kane_timing.out") $(spread "$d/kt.kane") $(spread "$d/kt.lagrange") $(spread "$d/kt.ratio")" >> "$work/kane_lagrange"
  else
    echo "n = $n: eomgen's Kane and Lagrange rhs did not build:" >&2; cat "$d/kane_timing.log" >&2
  fi
}

printf '%-4s %9s %9s %9s %9s %9s %8s %8s %9s %9s %9s\n' n derive_s emit_s total_s mf_only_s peak_MiB rhs_ops jac_ops compile_s rhs_ns jac_ns
lesser() { awk -v a="$1" -v b="$2" 'BEGIN {print (b != "" && (a == "" || b + 0 < a + 0)) ? b : a}'; }
# From a --timings file: the whole generation (every stage; the emit:* lines are parts of
# jacobians+cse+emit), and M and f only (what SymPy's M, f figure covers: every stage but the
# expects and the emission, plus the emission of rhs). The Newton-Euler residual counts where it
# is a candidate spelling of M and f (more than 4 coordinates, gen/spelling.cpp); below, only
# jac_x uses it.
total_seconds() { awk '$NF == "s" && $2 !~ /:/ {s += $3} END {print s}' "$1"; }
mf_seconds() { awk -v nq="$2" '$NF == "s" && (($2 !~ /:/ && $2 != "expects" && $2 != "jacobians+cse+emit" && ($2 != "residual" || nq > 4)) || $2 == "emit:rhs") {s += $3} END {print s}' "$1"; }
# min, median and max of the numbers in a file, one a line
spread() { sort -g "$1" | awk '{v[NR] = $1} END {printf "%.6g %.6g %.6g\n", v[1], v[int((NR + 1) / 2)], v[NR]}'; }
: > "$work/kane_lagrange"
for n in ${ns//,/ }; do
  d="$work/$n"; mkdir -p "$d"
  bash scripts/nlink.sh "$n" "$kind" m "$method" > "$d/m.def"
  # in-process stage times (no process start-up, as for SymPy's figures); of K runs, each figure's least
  derive= emit= total= mf= nq=$n
  [ "$kind" = 3d ] && nq=$((2 * n))
  for r in $(seq "$repeat"); do
    "$eomgen" --templates templates --timings --stats -o "$d" "$d/m.def" > "$d/stats" 2> "$d/timings.$r"
    t=$d/timings.$r
    dr=$(awk '$2 == "model" || $2 == "derive" || $2 == "residual" {s += $3} END {print s}' "$t")
    em=$(awk '$2 == "jacobians+cse+emit" {print $3}' "$t")
    to=$(total_seconds "$t")
    m_f=$(mf_seconds "$t" "$nq")
    derive=$(lesser "$derive" "$dr") emit=$(lesser "$emit" "$em") total=$(lesser "$total" "$to") mf=$(lesser "$mf" "$m_f")
    echo "$to" >> "$d/totals"
  done
  cp "$d/timings.1" "$d/timings"
  peak=$(awk '/peak memory/ {print $3}' "$d/timings")
  rhs_ops=$(awk '$2 == "rhs" {print $3}' "$d/stats")
  jac_ops=$(awk '$2 == "jac_x" {print $3}' "$d/stats")
  compile="-" rhs_ns="-" jac_ns="-"
  if [ "$jac_ops" -le "$compile_max" ]; then
    c0=$(date +%s.%N)
    $cc -O2 -std=c99 -Iruntime -I"$d" -c "$d/m.c" -o "$d/m.o"
    compile=$(printf '%.2f' "$(echo "$(date +%s.%N) - $c0" | bc -l)")
    $cc -O2 -std=c99 -Iruntime -I"$d" bench/eom_timing.c "$d/m.o" "$d/eom_models.c" -lm -o "$d/timing"
    read -r rhs_ns jac_ns < <("$d/timing" $((2000000 / (rhs_ops + 10) + 100)))
    if [ "$method" = kane ]; then kane_against_lagrange "$n" "$d"; fi
  fi
  printf '%-4s %9.5f %9.5f %9.5f %9.5f %9.1f %8s %8s %9s %9s %9s\n' "$n" "$derive" "$emit" "$total" "$mf" "$peak" "$rhs_ops" "$jac_ops" "$compile" "$rhs_ns" "$jac_ns"
done
echo "(derive_s: parse, model, $method and the Newton-Euler residual; emit_s: Jacobians, CSE and printing of every function; mf_only_s: what"
echo " SymPy's figure covers, derivation plus M, f and rhs; rhs_ns: M, f and the LDL^T solve; jac_x is not"
echo " compiled above --compile-max-ops $compile_max operations: gcc -O2 time grows faster than linearly with function size)"

if [ "$method" = kane ]; then
  echo
  echo "eomgen Kane against eomgen Lagrange on the same $kind models, same run: generation (whole run, $repeat runs each)"
  echo "and rhs ns per call in one binary (bench/kane_timing.c, $((2 * repeat + 1)) processes of 11 rounds), min / median / max:"
  printf '%-4s %-26s %-26s %-26s %-26s %-20s %9s\n' n kane_all_s lagrange_all_s kane_rhs_ns lagrange_rhs_ns rhs_ratio agree
  while read -r n k1 k2 k3 l1 l2 l3 agree a1 a2 a3 b1 b2 b3 r1 r2 r3; do
    printf '%-4s %-26s %-26s %-26s %-26s %-20s %9s\n' "$n" "$k1 $k2 $k3" "$l1 $l2 $l3" "$a1 $a2 $a3" "$b1 $b2 $b3" \
      "$(printf '%.3f %.3f %.3f' "$r1" "$r2" "$r3")" "$agree"
  done < "$work/kane_lagrange"
  echo "(the rhs columns: over the processes, of each process's median over its rounds; rhs_ratio = Lagrange ns over Kane ns,"
  echo " > 1: Kane faster; each round pairs the least of 7 alternating blocks of each code; agree: largest relative"
  echo " difference of the two xdot at the test state, at most 1e-9)"
fi

if [ -x /usr/bin/python3 ] && /usr/bin/python3 -c 'import sympy' 2>/dev/null; then
  echo
  jac_flag= fields="4 5" eomgen_per_sympy=1
  if [ "$method" = kane ]; then
    # SymPy's peer of eomgen's whole run: derive_s + jac_s + all_cse_c_s (sympy_nlink.py columns
    # 4, 13, 14); such a case takes seconds to minutes and runs once, so eomgen runs K times
    # after each SymPy run
    jac_flag=--jacobian fields="4 13 14" eomgen_per_sympy=$repeat
  fi
  echo "SymPy KanesMethod (n = $sympy_ns) and LagrangesMethod (n = ${sympy_lagrange_ns:-none}) on the same $kind models (bench/sympy_nlink.py${jac_flag:+ $jac_flag}), same run:"
  # Each SymPy run (a fresh process) is followed by eomgen runs on the same model, and each side
  # keeps its least of these runs: the two figures come from the same stretch of time. Taken
  # apart, a burst of load on this shared machine during eomgen's tenth of a second moved the
  # small-n ratios by 20 % or more.
  # figure(): SymPy's generation seconds of a CSV row, the sum of the columns in `fields`; `lower`
  # is set when a step went over the timeout (">S", counted as S) or was not reached, and the
  # sum is then a lower bound.
  figure_awk='function figure(   k, idx, i, f, v) {
      k = split(fields, idx, " "); v = 0; lower = 0
      for (i = 1; i <= k; i++) {
        f = $(idx[i])
        if (f ~ /^>/) { v += substr(f, 2); lower = 1; break }
        if (f !~ /^[0-9.eE+-]+$/) { lower = 1; break }
        v += f
      }
      return v
    }'
  : > "$work/sympy.csv"
  sympy_side() {  # method, list of n (sorted and de-duplicated here, as sympy_nlink.py does)
    local method=$1 n r e nq case_mf case_total case_max runs stopped=
    for n in $(echo "${2//,/ }" | tr ' ' '\n' | sort -n | uniq); do
      if [ ! -f "$work/$n/m.def" ]; then
        echo "SymPy $method n = $n skipped: not among eomgen's --n" >&2
        continue
      fi
      if [ -n "$stopped" ]; then
        # a row without SymPy figures, with eomgen's least and largest whole run of the first table
        echo "nlink_$kind,$n,$method,,,,,,,not run,,0,,,,0,0,not_run,-,$(spread "$work/$n/totals" | awk '{print $1 "," $3}'),$repeat" >> "$work/sympy.csv"
        continue
      fi
      nq=$n; [ "$kind" = 3d ] && nq=$((2 * n))
      : > "$work/runs.csv"
      case_mf= case_total= case_max=0 runs=0
      for r in $(seq "$repeat"); do
        rm -f "$work/one.csv"
        /usr/bin/python3 bench/sympy_nlink.py --model "$kind" --method "$method" --n "$n" --timeout "$sympy_timeout" \
          $jac_flag --csv "$work/one.csv" --emit-dir "$work/sympy_c" >> "$work/sympy.log" 2>&1 || true
        # (Python's csv module ends rows with CR LF)
        tail -n +2 "$work/one.csv" 2>/dev/null | tr -d '\r' >> "$work/runs.csv" || true
        for e in $(seq "$eomgen_per_sympy"); do
          "$eomgen" --templates templates --timings -o "$work/$n/again" "$work/$n/m.def" > /dev/null 2> "$work/$n/again.t"
          case_mf=$(lesser "$case_mf" "$(mf_seconds "$work/$n/again.t" "$nq")")
          case_total=$(lesser "$case_total" "$(total_seconds "$work/$n/again.t")")
          case_max=$(awk -v a="$case_max" -v b="$(total_seconds "$work/$n/again.t")" 'BEGIN {print (b + 0 > a + 0) ? b : a}')
          runs=$((runs + 1))
        done
        # as sympy_nlink.py --repeat does: a case whose generation took over 5 s, or one that did
        # not finish, runs once
        if ! awk -F, -v fields="$fields" "$figure_awk"' END {v = figure(); exit !($10 == "ok" && !lower && v <= 5)}' "$work/runs.csv"; then break; fi
      done
      # the finished run with the least figure (and the largest, for the spread), or else the
      # largest lower bound; then eomgen's figures
      awk -F, -v fields="$fields" -v tail="$case_mf,$case_total,$case_max,$runs" "$figure_awk"'
        {v = figure()
         if ($10 == "ok" && !lower) {if (best == "" || v < best) {best = v; row = $0}; if (v > worst) worst = v}
         else if (v > bound) {bound = v; brow = $0}}
        END {if (row != "") print row "," best "," worst ",exact," tail
             else if (brow != "") print brow "," bound "," bound ",lower," tail}' "$work/runs.csv" > "$work/case.csv"
      cat "$work/case.csv" >> "$work/sympy.csv"
      # a case whose derivation went over the timeout stops the larger n (their derivations are
      # larger); one whose Jacobian or C went over it does not
      if ! awk -F, 'END {exit !(NR == 1 && $10 == "ok")}' "$work/case.csv"; then
        echo "SymPy $method n = $n: the derivation did not finish within --sympy-timeout $sympy_timeout s (see the log); larger n not run" >&2
        stopped=1
      fi
    done
  }
  sympy_side kane "$sympy_ns"
  sympy_side lagrange "$sympy_lagrange_ns"
  # ns per call of both emitted codes in one binary (bench/peer_timing.c), which also checks that
  # the two derivations give the same accelerations and, where SymPy's joint function of M, f and
  # the Jacobians exists (--jacobian) and has at most --compile-max-ops operations, the same
  # d qdd/dx as eomgen's jac_x; prints "sympy_ns eomgen_ns ratio jacobian_check"
  peer_ns() {  # n method all_ops
    local n=$1 method=$2 all_ops=$3 nq stem peer_c peer sns our_ns ns_ratio all jac_check=-
    nq=$n; [ "$kind" = 3d ] && nq=$((2 * n))
    stem="nlink_${kind}_n${n}_${method}"
    peer_c="$work/sympy_c/$stem.c" peer="$work/peer_$stem" all=()
    if [ -f "$work/sympy_c/${stem}_all.c" ] && [ -n "$all_ops" ] && [ "$all_ops" -le "$compile_max" ]; then
      all=(-DPEER_ALL="${stem}_all" "$work/sympy_c/${stem}_all.c")
    fi
    if [ -f "$peer_c" ] && [ -f "$work/$n/m.c" ] &&
       $cc -O2 -std=c99 -DNQ="$nq" -DNLINKS="$n" -DPEER_MF="${stem}_mf" -Iruntime -I"$work/$n" \
         bench/peer_timing.c "$peer_c" "${all[@]}" "$work/$n/m.c" -lm -o "$peer" 2> "$peer.log"; then
      if "$peer" > "$peer.out"; then
        read -r _ _ our_ns _ sns _ ns_ratio < <(grep '^ns ' "$peer.out")
        if [ ${#all[@]} -gt 0 ]; then jac_check=$(awk '/^jacobian agree/ {print $3}' "$peer.out"); fi
        echo "$sns $our_ns $(printf '%.2f' "$ns_ratio") $jac_check"
        return
      fi
      echo "n = $n ($method): eomgen and SymPy disagree:" >&2; cat "$peer.out" >&2
    fi
    echo "- - - -"
  }
  seconds() { case "$1" in '') echo - ;; *[!0-9.e-]*) echo "$1" ;; *) printf '%.3f' "$1" ;; esac; }
  if [ "$method" = kane ]; then
    printf '%-4s %-9s %10s %10s %11s %12s %12s %12s %12s %10s %10s %10s %8s %9s\n' n method sympy_der_s sympy_jac_s sympy_cse_c_s sympy_gen_s \
      eomgen_all_s eomgen_max_s ratio ratio_min sympy_ns eomgen_ns ns_ratio jac_agree
    while IFS=, read -r model n meth derive cse ops sns jac_f compile status load sruns jac all_c all_ops gen gen_max exact mf ours ours_max runs; do
      read -r sns our_ns ns_ratio jac_check < <(peer_ns "$n" "$meth" "$all_ops")
      if [ "$exact" = not_run ]; then
        printf '%-4s %-9s %10s %10s %11s %12s %12.6f %12.6f %12s %10s\n' "$n" "$meth" - - - "not run" "$ours" "$ours_max" - -
        continue
      fi
      lb=; [ "$exact" = lower ] && lb=">"
      # ratio: the least SymPy figure over eomgen's least; ratio_min: the least over eomgen's largest
      printf '%-4s %-9s %10s %10s %11s %12s %12.6f %12.6f %12s %10s %10s %10s %8s %9s\n' "$n" "$meth" "$(seconds "$derive")" "$(seconds "$jac")" \
        "$(seconds "$all_c")" "$lb$(printf '%.3f' "$gen")" "$ours" "$ours_max" "$lb$(printf '%.0fx' "$(echo "$gen / $ours" | bc -l)")" \
        "$lb$(printf '%.0fx' "$(echo "$gen / $ours_max" | bc -l)")" "$sns" "$our_ns" "$ns_ratio" "$jac_check"
    done < "$work/sympy.csv"
    echo "(sympy_gen_s = sympy_der_s + sympy_jac_s + sympy_cse_c_s: SymPy's derivation, M and f, G = d(f - M a)/d[q; u] and"
    echo " d f/d inputs (none), one joint cse and C99 printing of M, f, G; '>': a step went over --sympy-timeout $sympy_timeout s and"
    echo " the sum is a lower bound; eomgen_all_s, eomgen_max_s: the least and largest of eomgen's whole runs ($eomgen_per_sympy after"
    echo " each SymPy run); sympy_ns, eomgen_ns: SymPy's M, f + Cholesky and eomgen's Kane rhs in one binary"
    echo " (bench/peer_timing.c, accelerations checked to agree to 1e-9), ns_ratio = SymPy over eomgen, > 1: eomgen faster;"
    echo " not run: the derivation of a smaller n went over the timeout, eomgen's figures are those of the first table;"
    echo " jac_agree: largest relative difference of eomgen's jac_x rows d qdd/dx and SymPy's M^-1 G there, at most 1e-9)"
  else
    printf '%-4s %-9s %12s %12s %10s %12s %10s %12s %12s %10s\n' n method sympy_gen_s eomgen_mf_s mf_ratio eomgen_all_s all_ratio sympy_ns eomgen_ns ns_ratio
    while IFS=, read -r model n meth derive cse ops sns jac_f compile status load sruns jac all_c all_ops gen gen_max exact mf ours ours_max runs; do
      [ "$exact" = exact ] || continue
      read -r sns our_ns ns_ratio _ < <(peer_ns "$n" "$meth" "")
      printf '%-4s %-9s %12.4f %12.6f %9.0fx %12.6f %9.0fx %12s %12s %10s\n' "$n" "$meth" "$gen" "$mf" "$(echo "$gen / $mf" | bc -l)" \
        "$ours" "$(echo "$gen / $ours" | bc -l)" "$sns" "$our_ns" "$ns_ratio"
    done < "$work/sympy.csv"
    echo "(sympy_gen_s: SymPy derive + cse/C of M and f; mf_ratio compares it with eomgen's derivation and rhs,"
    echo " all_ratio with eomgen's whole run including both Jacobians; sympy_ns, eomgen_ns: both emitted codes timed in one"
    echo " binary at one state (bench/peer_timing.c, which first checks that their accelerations agree to 1e-9);"
    echo " ns_ratio = SymPy ns per call over eomgen's, > 1: eomgen faster)"
  fi
else
  echo
  echo "SymPy not installed (bash bench/setup.sh installs python3-sympy): no side-by-side figures"
fi
