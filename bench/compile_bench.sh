#!/usr/bin/env bash
# gcc -O2 compile time of whole emitted files, two generators interleaved (not a test; the figures
# are in bench/compile.md). For each model, each generator's file is generated, then the files are
# compiled one after the other, before then after, ROUNDS times; the CPU seconds (user + sys of
# gcc) of each compile and the 1-minute load beside them are printed, and the least of each.
#   bench/compile_bench.sh [--models "planar10 planar30 planar100 tree9"] [--rounds R] [--timeout S]
# before: BEFORE_EOMGEN with BEFORE_TEMPLATES (default: this build's, a pair of identical runs);
# after: build/gen/eomgen with templates/. Flags: the strict ones the project's users compile with.
set -eu
cd "$(dirname "$0")/.."
models="planar10 planar30 planar100 tree9" rounds=1 limit=900
while [ $# -gt 0 ]; do
  case "$1" in
    --models) models=$2; shift 2 ;;
    --rounds) rounds=$2; shift 2 ;;
    --timeout) limit=$2; shift 2 ;;
    *) echo "usage: $0 [--models LIST] [--rounds R] [--timeout S]" >&2; exit 2 ;;
  esac
done
before=${BEFORE_EOMGEN:-build/gen/eomgen} before_tpl=${BEFORE_TEMPLATES:-templates}
after=build/gen/eomgen after_tpl=templates
[ -x /usr/bin/time ] || { echo "GNU time (/usr/bin/time) is missing: sh bench/setup.sh" >&2; exit 1; }
work=$(mktemp -d -p /dev/shm 2> /dev/null || mktemp -d)
trap 'rm -rf "$work"' EXIT
flags="-O2 -std=c99 -Wall -Wextra -Wpedantic -Werror"

model_def() {
  case "$1" in
    planar*) bash scripts/nlink.sh "${1#planar}" planar m ;;
    3d*) bash scripts/nlink.sh "${1#3d}" 3d m ;;
    tree*) bash scripts/tree.sh "${1#tree}" ;;
  esac
}

# cpu seconds of one compile, ">S" when stopped at the timeout
compile_cpu() {
  local rc=0
  /usr/bin/time -f '%U %S' -o "$work/cpu" timeout "$limit" gcc $flags -Iruntime -I"$1" -c "$1"/*.c -o /dev/null 2> "$work/cc.log" || rc=$?
  if [ "$rc" = 124 ]; then echo ">$limit"; return; fi
  [ "$rc" = 0 ] || { cat "$work/cc.log" >&2; echo failed; return; }
  awk 'END {printf "%.2f", $1 + $2}' "$work/cpu"
}

printf '%-11s %-6s %-10s %-10s %s\n' model round before_s after_s load
for m in $models; do
  mkdir -p "$work/$m/before" "$work/$m/after"
  model_def "$m" > "$work/$m/m.def"
  "$before" --templates "$before_tpl" -o "$work/$m/before" "$work/$m/m.def" > /dev/null
  "$after" --templates "$after_tpl" -o "$work/$m/after" "$work/$m/m.def" > /dev/null
  rm -f "$work/$m"/*/eom_models.c
  for r in $(seq "$rounds"); do
    b=$(compile_cpu "$work/$m/before")
    a=$(compile_cpu "$work/$m/after")
    printf '%-11s %-6s %-10s %-10s %s\n' "$m" "$r" "$b" "$a" "$(cut -d' ' -f1 /proc/loadavg)"
  done
done
