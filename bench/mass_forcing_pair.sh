#!/usr/bin/env bash
# mass_forcing of one model from this build's eomgen (A) against another eomgen (B: EOMGEN_B,
# EOM_TEMPLATES_B, e.g. main's build): per side the generation's CPU seconds and peak memory,
# mass_forcing's operations, the bytes of <model>_mass_forcing_lower with its pieces, the whole
# file's bytes and gcc -O2 CPU seconds (one compile at a time, niced); then both in one binary
# (bench/mass_forcing_pair.c: agreement checked, interleaved rounds, paired median with
# quartiles). Not a test.
#   EOMGEN_B=... EOM_TEMPLATES_B=... bench/mass_forcing_pair.sh planar|3d N | tree S [ROUNDS]
set -eu
cd "$(dirname "$0")/.."
kind=${1:?usage: mass_forcing_pair.sh planar|3d N | tree S [rounds]} size=${2:?size} rounds=${3:-31}
eomgen_b=${EOMGEN_B:?EOMGEN_B: the other eomgen} templates_b=${EOM_TEMPLATES_B:?EOM_TEMPLATES_B: its templates}
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
for m in a b; do
  case "$kind" in
    tree) bash scripts/tree.sh "$size" "p$m" > "$dir/$m.def" ;;
    *) bash scripts/nlink.sh "$size" "$kind" "p$m" > "$dir/$m.def" ;;
  esac
done
gen() {  # side, eomgen, templates
  { /usr/bin/time -f '%U %M' nice "$2" --templates "$3" -o "$dir/$1" "$dir/$1.def" >/dev/null; } 2>&1 | tail -1
}
for m in a b; do
  if [ $m = a ]; then g=$(gen a build/gen/eomgen templates); else g=$(gen b "$eomgen_b" "$templates_b"); fi
  c=$dir/$m/p$m.c
  ops=$(grep -h -A1 'M (lower triangle' "$c" | tr '\n' ' ' | sed 's/ \* / /g' | grep -o '[0-9]* operations' | head -1)
  bytes=$(awk '/^(static )?(void|int) p[ab]_mass_forcing_lower(_piece[0-9]+)?\(/ { on = 1 } /^(static )?(void|int) / && !/mass_forcing_lower/ { on = 0 } on { s += length($0) + 1 } END { print s }' "$c")
  cc=$( { /usr/bin/time -f '%U %S' nice gcc -std=c99 -O2 -c -I runtime -o "$dir/$m.o" "$c"; } 2>&1 | awk '{print $1 + $2}')
  echo "$m: generation ${g% *} s CPU, ${g#* } KiB; mass_forcing $ops, mass_forcing_lower $bytes bytes; file $(wc -c < "$c") bytes, gcc -O2 $cc s CPU"
done
gcc -std=c99 -O2 -I runtime -I bench -I "$dir/a" -I "$dir/b" -DHA='"pa.h"' -DHB='"pb.h"' -DMA=pa -DMAU=PA -DMB=pb \
  -o "$dir/t" bench/mass_forcing_pair.c "$dir/a.o" "$dir/b.o" -lm
"$dir/t" "$rounds"
