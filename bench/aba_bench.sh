#!/usr/bin/env bash
# The articulated-body benchmark of issue 18 (not a test; bench/aba.md describes it and holds the
# figures). For the n-link pendulums of scripts/nlink.sh (planar and 3-D), each n: generation time
# and peak memory, operation counts, gcc -O2 compile time of the emitted file, gcc's stack bytes
# (-fstack-usage) of the emitted rhs and jac_x and of the hand-written functions, and the emitted
# rhs and jac_x against the hand-written ABA and CRBA + Cholesky (bench/aba_handwritten.h) in one
# binary (bench/aba_timing.c: each checked first against a long double ABA, within the forward
# error bound 4 nq u kappa(M), then interleaved rounds, paired ratios).
# Then the scale models: a 100-link planar chain (scripts/nlink.sh 100 planar) and a 40-body tree
# (scripts/tree.sh 9): generation time, peak memory, operation counts, compile time.
#   bench/aba_bench.sh [--planar-n 2,5,10,20,30] [--3d-n 1,2,5,10] [--rounds R] [--repeat K]
#                      [--no-scale | --scale-only] [--scale-timeout S] [--compile-timeout S]
#                      [--pair "EOMGEN OPTIONS"]
# --rounds R (default 31): rounds of aba_timing; --repeat K (default 3): generations of each
# pendulum, the least --timings total kept (a generation of milliseconds spreads by 1.5x on this
# machine); --scale-timeout S (default 900): limit of each scale generation and compile;
# --compile-timeout S (default 300): limit of each pendulum's compile (the row then shows >S and
# no timing). --pair OPTS: each pendulum also generated as model m2 with the eomgen options OPTS
# (e.g. "--spelling articulated": another jac_x route), compiled right after m (the pair's compile
# seconds under the same load), its rhs checked like m's and its jac_x against m's, both timed in
# the same binary (aba_timing.c -DABH_PAIR): seven more columns, jac2_ops, cc2_s, jac2_ns,
# jac2/jac, rhs2_ops, rhs2/rhs and rhs2/aba (paired ratios). m2 comes from EOMGEN_PAIR with
# EOM_TEMPLATES_PAIR where they are set (another build: a before/after pair in one binary, e.g.
# --pair "--spelling auto"), else from the same eomgen. Peak memory is GNU time's maximum resident set size (Debian package `time`,
# bench/setup.sh). eomgen from build/ (cmake --build build --target eomgen first), or EOMGEN=path with
# EOM_TEMPLATES=dir (another build's eomgen and templates, for a before/after pair of runs).
set -eu
cd "$(dirname "$0")/.."
planar_ns=2,5,10,20,30 d3_ns=1,2,5,10 rounds=31 repeat=3 scale=yes pendulums=yes scale_timeout=900 compile_timeout=300 pair=
while [ $# -gt 0 ]; do
  case "$1" in
    --planar-n) planar_ns=$2; shift 2 ;;
    --3d-n) d3_ns=$2; shift 2 ;;
    --rounds) rounds=$2; shift 2 ;;
    --repeat) repeat=$2; shift 2 ;;
    --no-scale) scale=no; shift ;;
    --scale-only) pendulums=no; shift ;;
    --scale-timeout) scale_timeout=$2; shift 2 ;;
    --compile-timeout) compile_timeout=$2; shift 2 ;;
    --pair) pair=$2; shift 2 ;;
    *) echo "usage: $0 [--planar-n LIST] [--3d-n LIST] [--rounds R] [--repeat K] [--no-scale | --scale-only] [--scale-timeout S] [--compile-timeout S] [--pair OPTS]" >&2; exit 2 ;;
  esac
done
eomgen=${EOMGEN:-build/gen/eomgen} templates=${EOM_TEMPLATES:-templates}
[ -x "$eomgen" ] || { echo "build eomgen first: cmake -S . -B build -DCMAKE_BUILD_TYPE=Release && cmake --build build --target eomgen" >&2; exit 1; }
[ -x /usr/bin/time ] || { echo "GNU time (/usr/bin/time) is missing: sh bench/setup.sh" >&2; exit 1; }
cc=${CC:-gcc}
# on a tmpfs where there is one, so that the shared disk's latency (eomgen fsyncs what it writes)
# stays out of the generation times
work=$(mktemp -d -p /dev/shm 2> /dev/null || mktemp -d)
trap 'rm -rf "$work"' EXIT

load1() { cut -d' ' -f1 /proc/loadavg; }
lesser() { awk -v a="$1" -v b="$2" 'BEGIN {print (a == "" || b + 0 < a + 0) ? b : a}'; }
# the whole in-process generation of a --timings file (every stage; emit:* lines are parts of one)
total_seconds() { awk '$NF == "s" && $2 !~ /:/ {s += $3} END {printf "%.4f", s}' "$1"; }
# stack bytes of FUNCTION in a .su file; for a name ending in *, the largest of the functions so named
stack_of() { awk -v f="$2" '{split($1, a, ":"); n = a[length(a)]; if (n == f || (f ~ /\*$/ && index(n, substr(f, 1, length(f) - 1)) == 1)) if ($2 + 0 > s) s = $2 + 0} END {print s + 0}' "$1"; }
# the "min median max" of a line "<label> min a median b max c" of aba_timing's output
spread_of() { awk -v l="$2" 'index($0, l " min ") == 1 {print $(NF - 4), $(NF - 2), $NF}' "$1"; }
# "<wall>/<cpu>" seconds of a command (CPU: user + sys of it and its children), ">LIMIT/<cpu>"
# when it is stopped at LIMIT seconds wall, "failed" when it fails. Its output goes to
# $work/cmd.log, its peak resident set (KiB) to $work/cmd.peak.
timed() {
  local limit=$1 t0 rc=0 cpu
  shift
  t0=$(date +%s.%N)
  /usr/bin/time -f '%U %S %M' -o "$work/cmd.cpu" timeout "$limit" "$@" > "$work/cmd.log" 2>&1 || rc=$?
  cpu=$(awk 'END {printf "%.2f", $1 + $2}' "$work/cmd.cpu")
  awk 'END {print $3}' "$work/cmd.cpu" > "$work/cmd.peak"
  if [ "$rc" = 124 ]; then echo ">$limit/$cpu"; return 0; fi
  [ "$rc" = 0 ] || { echo "failed: $*" >&2; cat "$work/cmd.log" >&2; echo failed; return 0; }
  printf '%.2f/%s\n' "$(echo "$(date +%s.%N) - $t0" | bc -l)" "$cpu"
}

pendulum_row() {
  local kind=$1 n=$2 d=$work/$1_$2 nq=$2 src=bench/aba_planar.c flag= r best= cpu= t peak rhs_ops jac_ops compile
  [ "$kind" = 3d ] && nq=$((2 * n)) src=bench/aba_3d.c flag=-DABH_3D
  mkdir -p "$d"
  bash scripts/nlink.sh "$n" "$kind" m > "$d/m.def"
  for r in $(seq "$repeat"); do
    /usr/bin/time -f '%M %U %S' -o "$d/peak" "$eomgen" --templates "$templates" --timings --stats -o "$d" "$d/m.def" > "$d/stats" 2> "$d/timings"
    t=$(total_seconds "$d/timings")
    best=$(lesser "$best" "$t")
    cpu=$(lesser "$cpu" "$(awk '{printf "%.2f", $2 + $3}' "$d/peak")")
  done
  peak=$(awk '{printf "%.1f", $1 / 1024}' "$d/peak")
  rhs_ops=$(awk '$2 == "rhs" {print $3}' "$d/stats")
  jac_ops=$(awk '$2 == "jac_x" {print $3}' "$d/stats")
  compile=$(timed "$compile_timeout" $cc -O2 -std=c99 -fstack-usage -Iruntime -I"$d" -c "$d/m.c" -o "$d/m.o")
  local pair_cols="" pair_flags="" pair_obj="" compile2=-
  if [ -n "$pair" ]; then
    mkdir -p "$d/pair"
    sed 's/^model m /model m2 /' "$d/m.def" > "$d/pair/m2.def"
    # shellcheck disable=SC2086
    "${EOMGEN_PAIR:-$eomgen}" --templates "${EOM_TEMPLATES_PAIR:-$templates}" --stats $pair -o "$d/pair" "$d/pair/m2.def" > "$d/pair/stats"
    compile2=$(timed "$compile_timeout" $cc -O2 -std=c99 -Iruntime -I"$d/pair" -c "$d/pair/m2.c" -o "$d/pair/m2.o")
    pair_cols="$(awk '$2 == "jac_x" {print $3}' "$d/pair/stats") $compile2 - -"
    if [ -f "$d/pair/m2.o" ] && [ "${compile2#>}" = "$compile2" ] && [ "$compile2" != failed ]; then
      pair_flags="-DABH_PAIR -I$d/pair" pair_obj=$d/pair/m2.o
    fi
  fi
  $cc -O2 -std=c99 -fstack-usage -DABH_N="$n" $flag -Ibench -c "$src" -o "$d/hand.o"
  $cc -O2 -std=c99 -DABH_N="$n" $flag -DABH_LONG_DOUBLE -Ibench -c "$src" -o "$d/hand_ld.o"
  local su_hand=$d/hand.su out=$d/timing.out
  local s_rhs=- s_jac=- s_aba s_crba
  if [ -f "$d/m.su" ]; then s_rhs=$(stack_of "$d/m.su" m_rhs) s_jac=$(stack_of "$d/m.su" "m_jac_x*"); fi
  if [ "$kind" = 3d ]; then s_aba=$(stack_of "$su_hand" abh_3d_aba) s_crba=$(stack_of "$su_hand" abh_3d_crba)
  else s_aba=$(stack_of "$su_hand" abh_planar_aba) s_crba=$(stack_of "$su_hand" abh_planar_crba); fi
  local rhs="- - -" aba="- - -" crba="- - -" jac="- - -" ra="- - -" rc="- - -" rj="- - -" agree=- bound=-
  if [ -f "$d/m.o" ] && [ "${compile#>}" = "$compile" ] && [ "$compile" != failed ]; then
    # shellcheck disable=SC2086
    $cc -O2 -std=c99 -DABH_N="$n" $flag $pair_flags -Ibench -Iruntime -I"$d" bench/aba_timing.c "$d/hand.o" "$d/hand_ld.o" "$d/m.o" $pair_obj -lm -o "$d/timing"
    if ! "$d/timing" "$rounds" > "$out"; then
      echo "$kind n = $n: a code disagrees with the long double reference (or the timing failed):" >&2
      cat "$out" >&2
      exit 1
    fi
    agree=$(awk '$1 == "agree" && $2 == "rhs" {m = $3; if ($5 > m) m = $5; if ($7 > m) m = $7; print m}' "$out")
    bound=$(awk '$1 == "agree" && $2 == "rhs" {print $11}' "$out")
    rhs=$(spread_of "$out" "rhs ns") jac=$(spread_of "$out" "jac_x ns") aba=$(spread_of "$out" "aba ns") crba=$(spread_of "$out" "crba ns")
    ra=$(spread_of "$out" "ratio rhs/aba") rc=$(spread_of "$out" "ratio rhs/crba") rj=$(spread_of "$out" "ratio jac_x/rhs")
    if [ -n "$pair_obj" ]; then
      pair_cols="$(echo "$pair_cols" | cut -d' ' -f1-2) $(spread_of "$out" "jac_x2 ns" | cut -d' ' -f2) $(spread_of "$out" "ratio jac_x2/jac_x" | awk '{print $2 "(" $1 "-" $3 ")"}')"
      pair_cols="$pair_cols $(awk '$2 == "rhs" {print $3}' "$d/pair/stats") $(spread_of "$out" "ratio rhs2/rhs" | awk '{print $2 "(" $1 "-" $3 ")"}') $(spread_of "$out" "ratio rhs2/aba" | awk '{print $2 "(" $1 "-" $3 ")"}')"
    fi
  fi
  # the medians, and the ratios as median (min-max)
  printf '%-6s %3s %3s %8s %6s %7s %7s %8s %11s %8s %8s %-19s %8s %-19s %9s %-19s %6s %6s %5s %5s %8s %8s %4s\n' \
    "$kind" "$n" "$nq" "$best" "$cpu" "$peak" "$rhs_ops" "$jac_ops" "$compile" \
    "$(echo "$rhs" | cut -d' ' -f2)" "$(echo "$aba" | cut -d' ' -f2)" "$(echo "$ra" | awk '{print $2 " (" $1 "-" $3 ")"}')" \
    "$(echo "$crba" | cut -d' ' -f2)" "$(echo "$rc" | awk '{print $2 " (" $1 "-" $3 ")"}')" \
    "$(echo "$jac" | cut -d' ' -f2)" "$(echo "$rj" | awk '{print $2 " (" $1 "-" $3 ")"}')" \
    "$s_rhs" "$s_jac" "$s_aba" "$s_crba" "$agree" "$bound" "$(load1)" | tr -d '\n'
  echo "${pair_cols:+ $pair_cols}"
}

scale_row() {
  local label=$1 d=$work/scale_$2 gen peak rhs_ops=- jac_ops=- compile=- c
  shift 2
  mkdir -p "$d"
  bash "$@" > "$d/model.def"
  gen=$(timed "$scale_timeout" "$eomgen" --templates "$templates" --stats -o "$d" "$d/model.def")
  peak=$(awk '{printf "%.0f", $1 / 1024}' "$work/cmd.peak")
  if [ "${gen#>}" = "$gen" ] && [ "$gen" != failed ]; then
    cp "$work/cmd.log" "$d/stats"
    rhs_ops=$(awk '$2 == "rhs" {print $3}' "$d/stats")
    jac_ops=$(awk '$2 == "jac_x" {print $3}' "$d/stats")
    c=$(ls "$d"/*.c | grep -v eom_models.c)
    compile=$(timed "$scale_timeout" $cc -O2 -std=c99 -Iruntime -I"$d" -c "$c" -o "$d/model.o")
    compile="$compile ($(awk '{printf "%.0f", $1 / 1024}' "$work/cmd.peak") MiB)"
  fi
  printf '%-22s %14s %9s %9s %9s %-26s %5s\n' "$label" "$gen" "$peak" "$rhs_ops" "$jac_ops" "$compile" "$(load1)"
}

echo "aba_bench: $(date -u '+%Y-%m-%d %H:%M UTC'), $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg), $(cc --version | head -1)"
if [ "$pendulums" = yes ]; then
  printf '%-6s %3s %3s %8s %6s %7s %7s %8s %11s %8s %8s %-19s %8s %-19s %9s %-19s %6s %6s %5s %5s %8s %8s %4s\n' \
    kind n nq gen_s gen_cpu peakMiB rhs_ops jac_ops cc_s rhs_ns aba_ns rhs/aba crba_ns rhs/crba jac_ns jac/rhs st_rhs st_jac st_ab st_cr agree bound load | tr -d '\n'
  echo "${pair:+ jac2_ops cc2_s jac2_ns jac2/jac rhs2_ops rhs2/rhs rhs2/aba}"
  for n in ${planar_ns//,/ }; do pendulum_row planar "$n"; done
  for n in ${d3_ns//,/ }; do pendulum_row 3d "$n"; done
  echo "(gen_s: eomgen's --timings total (wall), gen_cpu: its process's user + sys seconds, each the least of $repeat;"
  echo " peakMiB: GNU time's maximum resident set; cc_s: wall/CPU seconds of gcc -O2 -c of the emitted file; *_ns: medians over $rounds rounds; ratios: median (min-max) over the rounds of paired figures;"
  echo " st_*: gcc -fstack-usage bytes of m_rhs, the largest m_jac_x* function, the hand-written ABA and CRBA;"
  echo " agree: the largest relative difference of the emitted rhs's, the ABA's and the CRBA's qdd from the long double ABA at 20 random states;"
  echo " bound: the least over those states of the check's bound 4 nq u kappa(M), which every difference is within)"
fi
if [ "$scale" = yes ]; then
  echo
  printf '%-22s %14s %9s %9s %9s %-26s %5s\n' model gen_s peakMiB rhs_ops jac_ops "cc_s (cc peak)" load
  scale_row "planar chain, 100" chain100 scripts/nlink.sh 100 planar m
  scale_row "tree, 40 bodies" tree40 scripts/tree.sh 9
  echo "(gen_s, cc_s: wall/CPU (user + sys) seconds of the whole eomgen process and of gcc -O2 -c of the emitted file;"
  echo " >S: stopped at S seconds wall; peakMiB, cc peak: GNU time's maximum resident set)"
fi
