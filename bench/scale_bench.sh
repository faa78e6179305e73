#!/usr/bin/env bash
# Generation of the large models of issue 18 by two eomgen builds, interleaved (not a test;
# bench/aba.md's "Generation of the large models" holds the figures): the 30- and 100-link planar
# chains (scripts/nlink.sh) and the 40-body tree (scripts/tree.sh 9). Per model and build, K
# generations in turn (old, new, old, new, ...): CPU seconds (user + sys), wall seconds and peak
# resident MiB (GNU time), the 1-minute load average beside each; the --timings stages of the
# last new run; whether old and new emit the same file. Then, with --compile, gcc -O2 -c of each
# emitted function outside jac_x alone (the file with that function made external, so that gcc
# keeps it): CPU seconds, stopped at the limit.
#   OLD=path/eomgen NEW=path/eomgen bench/scale_bench.sh [--repeat K] [--compile] [--limit S] [MODEL...]
# MODEL: p30, p100, tree (default all three). Templates from templates/ (both builds must read
# the same ones).
set -eu
cd "$(dirname "$0")/.."
old=${OLD:?OLD=path of the old eomgen} new=${NEW:-build/gen/eomgen} repeat=2 compile=no limit=300 models=()
while [ $# -gt 0 ]; do
  case "$1" in
    --repeat) repeat=$2; shift 2 ;;
    --compile) compile=yes; shift ;;
    --limit) limit=$2; shift 2 ;;
    p30|p100|tree) models+=("$1"); shift ;;
    *) echo "usage: OLD=eomgen NEW=eomgen $0 [--repeat K] [--compile] [--limit S] [p30|p100|tree ...]" >&2; exit 2 ;;
  esac
done
[ ${#models[@]} -gt 0 ] || models=(p30 p100 tree)
[ -x /usr/bin/time ] || { echo "GNU time (/usr/bin/time) is missing: sh bench/setup.sh" >&2; exit 1; }
work=$(mktemp -d -p /dev/shm 2> /dev/null || mktemp -d)
trap 'rm -rf "$work"' EXIT
load1() { cut -d' ' -f1 /proc/loadavg; }

for model in "${models[@]}"; do
  case "$model" in
    p30) bash scripts/nlink.sh 30 planar > "$work/$model.def" ;;
    p100) bash scripts/nlink.sh 100 planar > "$work/$model.def" ;;
    tree) bash scripts/tree.sh 9 > "$work/$model.def" ;;
  esac
  echo "## $model"
  echo "| run | build | CPU s | wall s | peak MiB | load |"
  echo "|---|---|---|---|---|---|"
  for r in $(seq "$repeat"); do
    for build in old new; do
      exe=$old
      [ "$build" = new ] && exe=$new
      l=$(load1)
      /usr/bin/time -f '%U %S %e %M' -o "$work/time" "$exe" --templates templates --timings -o "$work/$model.$build" "$work/$model.def" 2> "$work/$build.timings" > /dev/null
      awk -v r="$r" -v b="$build" -v l="$l" '{printf "| %s | %s | %.2f | %.1f | %.0f | %s |\n", r, b, $1 + $2, $3, $4 / 1024, l}' "$work/time"
    done
  done
  echo
  echo "stages of the last new run (wall seconds):"
  grep -v "^peak" "$work/new.timings" | sed 's/^/    /'
  c=$(ls "$work/$model.new"/*.c | grep -v eom_models.c)
  if cmp -s "$c" "$work/$model.old/$(basename "$c")"; then echo "old and new emit the same $(basename "$c")"; else echo "old and new emit different $(basename "$c")"; fi
  if [ "$compile" = yes ]; then
    echo
    echo "| function | build | operations | gcc -O2 CPU s | load |"
    echo "|---|---|---|---|---|"
    name=$(basename "$c" .c)
    for fn in mass_forcing_lower energy positions body_poses linearization; do
      for build in old new; do
        src=$work/$model.$build/$name.c
        grep -q "^static void ${name}_$fn(\|^int ${name}_$fn(\|^static int ${name}_$fn(" "$src" || continue
        # the preamble up to the first function, then that function alone, made external
        awk -v f="${name}_$fn" '
          function head(line) { return line ~ /^(static )?(void|int) [a-z_0-9]+\(/ }
          head($0) { seen = 1; keep = index($0, f "(") > 0; if (keep) sub(/^static /, "") }
          !seen || keep { print }
          keep && /^}/ { keep = 0 }' "$src" > "$work/one.c"
        ops=$(grep -B1 -m1 "${name}_$fn(" "$src" | grep -o '[0-9]* operations' | head -1 | cut -d' ' -f1)
        l=$(load1)
        if /usr/bin/time -f '%U %S' -o "$work/ctime" timeout "$limit" gcc -O2 -std=c99 -Iruntime -I"$work/$model.$build" -c "$work/one.c" -o "$work/one.o" 2> /dev/null; then
          cpu=$(awk '{printf "%.2f", $1 + $2}' "$work/ctime")
        else
          cpu=">$limit s wall"
        fi
        echo "| $fn | $build | ${ops:--} | $cpu | $l |"
      done
    done
  fi
  echo
done
