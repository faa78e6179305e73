#!/usr/bin/env bash
# The n-link pendulum benchmark of eomgen (not a test): for each n, generation wall time by stage,
# peak memory, operation counts of rhs and jac_x, gcc -O2 compile time, and ns per call of the
# emitted rhs and jac_x; then, where Debian's python3-sympy is installed (bench/setup.sh), SymPy's
# KanesMethod and LagrangesMethod on the same models in the same run, and the ratios.
# bench/README.md describes the tables.
#   bench/nlink_bench.sh [--n 1,2,5,10,20,30] [--kind planar|3d] [--compile-max-ops N] [--sympy-n 1,2,5,10]
#                        [--sympy-lagrange-n 1,2,3,5] [--repeat K]
# --repeat K (default 5): both sides run each case K times in fresh processes and keep their least
# time (SymPy: only cases under 5 s); single runs of a millisecond-long generation spread by 1.5x.
# In the side-by-side table, each SymPy run is followed by one eomgen run on the same model, and
# both figures are the least of those K runs.
# Models come from scripts/nlink.sh; eomgen from build/ (cmake --build build first).
set -eu
cd "$(dirname "$0")/.."
ns="1,2,3,5,10,15,20,30" kind=planar compile_max=200000 sympy_ns="1,2,3,5,10" sympy_lagrange_ns="1,2,3,5" repeat=5
while [ $# -gt 0 ]; do
  case "$1" in
    --n) ns=$2; shift 2 ;;
    --kind) kind=$2; shift 2 ;;
    --compile-max-ops) compile_max=$2; shift 2 ;;
    --sympy-n) sympy_ns=$2; shift 2 ;;
    --sympy-lagrange-n) sympy_lagrange_ns=$2; shift 2 ;;
    --repeat) repeat=$2; shift 2 ;;
    *) echo "usage: $0 [--n LIST] [--kind planar|3d] [--compile-max-ops N] [--sympy-n LIST] [--sympy-lagrange-n LIST] [--repeat K]" >&2; exit 2 ;;
  esac
done
case "$repeat" in ''|*[!0-9]*|0) echo "--repeat takes a whole number >= 1, not '$repeat'" >&2; exit 2 ;; esac
eomgen=build/gen/eomgen
[ -x "$eomgen" ] || { echo "build eomgen first: cmake -S . -B build -DCMAKE_BUILD_TYPE=Release && cmake --build build" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cc=${CC:-gcc}

printf '%-4s %9s %9s %9s %9s %9s %8s %8s %9s %9s %9s\n' n derive_s emit_s total_s mf_only_s peak_MiB rhs_ops jac_ops compile_s rhs_ns jac_ns
lesser() { awk -v a="$1" -v b="$2" 'BEGIN {print (b != "" && (a == "" || b + 0 < a + 0)) ? b : a}'; }
# From a --timings file: the whole generation, and M and f only (what SymPy's figure covers). The
# Newton-Euler residual counts where it is a candidate spelling of M and f (more than 4
# coordinates, gen/emit/spelling.cpp); below, only jac_x uses it.
total_seconds() { awk '$2 == "model" || $2 == "derive" || $2 == "residual" || $2 == "expects" || $2 == "jacobians+cse+emit" {s += $3} END {print s}' "$1"; }
mf_seconds() { awk -v nq="$2" '$2 == "model" || $2 == "derive" || $2 == "emit:rhs" || ($2 == "residual" && nq > 4) {s += $3} END {print s}' "$1"; }
for n in ${ns//,/ }; do
  d="$work/$n"; mkdir -p "$d"
  bash scripts/nlink.sh "$n" "$kind" m > "$d/m.def"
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
  fi
  printf '%-4s %9.5f %9.5f %9.5f %9.5f %9.1f %8s %8s %9s %9s %9s\n' "$n" "$derive" "$emit" "$total" "$mf" "$peak" "$rhs_ops" "$jac_ops" "$compile" "$rhs_ns" "$jac_ns"
done
echo "(derive_s: parse, model, Lagrange and the Newton-Euler residual; emit_s: Jacobians, CSE and printing of every function; mf_only_s: what"
echo " SymPy's figure covers, derivation plus M, f and rhs; rhs_ns: M, f and the LDL^T solve; jac_x is not"
echo " compiled above --compile-max-ops $compile_max operations: gcc -O2 time grows faster than linearly with function size)"

if [ -x /usr/bin/python3 ] && /usr/bin/python3 -c 'import sympy' 2>/dev/null; then
  echo
  echo "SymPy KanesMethod (n = $sympy_ns) and LagrangesMethod (n = $sympy_lagrange_ns) on the same $kind models (bench/sympy_nlink.py), same run:"
  # Each SymPy run (a fresh process) is followed by one eomgen run on the same model, and each
  # side keeps its least of these K runs: the two figures come from the same stretch of time and
  # from as many runs. Taken apart, a burst of load on this shared machine during eomgen's tenth
  # of a second moved the small-n ratios by 20 % or more.
  : > "$work/sympy.csv"
  sympy_side() {  # method, list of n (sorted and de-duplicated here, as sympy_nlink.py does)
    local method=$1 n r nq case_mf case_total
    for n in $(echo "${2//,/ }" | tr ' ' '\n' | sort -n | uniq); do
      if [ ! -f "$work/$n/m.def" ]; then
        echo "SymPy $method n = $n skipped: not among eomgen's --n" >&2
        continue
      fi
      nq=$n; [ "$kind" = 3d ] && nq=$((2 * n))
      : > "$work/runs.csv"
      case_mf= case_total=
      for r in $(seq "$repeat"); do
        rm -f "$work/one.csv"
        /usr/bin/python3 bench/sympy_nlink.py --model "$kind" --method "$method" --n "$n" --timeout 300 \
          --csv "$work/one.csv" --emit-dir "$work/sympy_c" >> "$work/sympy.log" 2>&1 || true
        # (Python's csv module ends rows with CR LF)
        tail -n +2 "$work/one.csv" 2>/dev/null | tr -d '\r' >> "$work/runs.csv" || true
        "$eomgen" --templates templates --timings -o "$work/$n/again" "$work/$n/m.def" > /dev/null 2> "$work/$n/again.t"
        case_mf=$(lesser "$case_mf" "$(mf_seconds "$work/$n/again.t" "$nq")")
        case_total=$(lesser "$case_total" "$(total_seconds "$work/$n/again.t")")
        # as sympy_nlink.py --repeat does: a case whose derivation and C took over 5 s, or one
        # that did not finish, runs once
        if ! awk -F, 'END {exit !($10 == "ok" && $4 + $5 <= 5)}' "$work/runs.csv"; then break; fi
      done
      # the run with the least derive_s + cse_c_s (columns 4 and 5), then eomgen's two figures
      awk -F, -v mf="$case_mf" -v total="$case_total" '$10 == "ok" {t = $4 + $5; if (best == "" || t < best) {best = t; row = $0}}
        END {if (row != "") print row "," mf "," total}' "$work/runs.csv" >> "$work/sympy.csv"
      grep -q ',ok,' "$work/runs.csv" || { echo "SymPy $method n = $n did not finish (see the log); larger n not run" >&2; break; }
    done
  }
  sympy_side kane "$sympy_ns"
  sympy_side lagrange "$sympy_lagrange_ns"
  printf '%-4s %-9s %12s %12s %10s %12s %10s %12s %12s %10s\n' n method sympy_gen_s eomgen_mf_s mf_ratio eomgen_all_s all_ratio sympy_ns eomgen_ns ns_ratio
  while IFS=, read -r model n method derive cse ops sns jac compile status load runs mf ours; do
    case "$derive" in ''|*[!0-9.e-]*) continue ;; esac
    sympy_total=$(echo "$derive + ${cse:-0}" | bc -l)
    ratio=$(echo "$sympy_total / $ours" | bc -l)
    mf_ratio=$(echo "$sympy_total / $mf" | bc -l)
    # ns per call of both emitted codes in one binary (bench/peer_timing.c), which also checks
    # that the two derivations give the same accelerations
    sns="-" our_ns="-" ns_ratio="-"
    nq=$n; [ "$kind" = 3d ] && nq=$((2 * n))
    stem="nlink_${kind}_n${n}_${method}"
    peer_c="$work/sympy_c/$stem.c" peer="$work/peer_$stem"
    if [ -f "$peer_c" ] && [ -f "$work/$n/m.c" ] &&
       $cc -O2 -std=c99 -DNQ="$nq" -DNLINKS="$n" -DPEER_MF="${stem}_mf" -Iruntime -I"$work/$n" \
         bench/peer_timing.c "$peer_c" "$work/$n/m.c" -lm -o "$peer" 2> "$peer.log"; then
      if "$peer" > "$peer.out"; then
        read -r _ _ our_ns _ sns _ ns_ratio < <(grep '^ns ' "$peer.out")
        ns_ratio=$(printf '%.2f' "$ns_ratio")
      else
        echo "n = $n ($method): eomgen and SymPy disagree:" >&2; cat "$peer.out" >&2
      fi
    fi
    printf '%-4s %-9s %12.4f %12.6f %9.0fx %12.6f %9.0fx %12s %12s %10s\n' "$n" "$method" "$sympy_total" "$mf" "$mf_ratio" "$ours" "$ratio" "$sns" "$our_ns" "$ns_ratio"
  done < "$work/sympy.csv"
  echo "(sympy_gen_s: SymPy derive + cse/C of M and f; mf_ratio compares it with eomgen's derivation and rhs,"
  echo " all_ratio with eomgen's whole run including both Jacobians; sympy_ns, eomgen_ns: both emitted codes timed in one"
  echo " binary at one state (bench/peer_timing.c, which first checks that their accelerations agree to 1e-9);"
  echo " ns_ratio = SymPy ns per call over eomgen's, > 1: eomgen faster)"
else
  echo
  echo "SymPy not installed (bash bench/setup.sh installs python3-sympy): no side-by-side figures"
fi
