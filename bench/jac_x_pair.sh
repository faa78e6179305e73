#!/usr/bin/env bash
# jac_x of the n-link pendulum (scripts/nlink.sh, planar or 3d) from this build's eomgen (A) against
# another eomgen (B: EOMGEN_B, EOM_TEMPLATES_B, e.g. main's build), each with its own options, in
# one binary (bench/jac_x_pair.c: agreement checked, then interleaved rounds, paired medians with
# quartiles); also gcc -O2 CPU seconds of each emitted file and jac_x's operations. Not a test.
#   EOMGEN_B=... EOM_TEMPLATES_B=... bench/jac_x_pair.sh N "A OPTIONS" "B OPTIONS" [ROUNDS [planar|3d]]
set -eu
cd "$(dirname "$0")/.."
n=${1:?usage: jac_x_pair.sh N "A options" "B options" [rounds [planar|3d]]} opts_a=${2:-} opts_b=${3:-} rounds=${4:-31} shape=${5:-planar}
eomgen_b=${EOMGEN_B:?EOMGEN_B: the other eomgen} templates_b=${EOM_TEMPLATES_B:?EOM_TEMPLATES_B: its templates}
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
bash scripts/nlink.sh "$n" "$shape" pa > "$dir/a.def"
bash scripts/nlink.sh "$n" "$shape" pb > "$dir/b.def"
# shellcheck disable=SC2086
build/gen/eomgen $opts_a --templates templates -o "$dir/a" "$dir/a.def" >/dev/null
# shellcheck disable=SC2086
"$eomgen_b" $opts_b --templates "$templates_b" -o "$dir/b" "$dir/b.def" >/dev/null
for m in a b; do
  ops=$(grep -h -A1 'J\[i\*NX + j\]' "$dir/$m/p$m.h" | tr '\n' ' ' | grep -o '[0-9]* operations' | head -1)
  cc=$( { /usr/bin/time -f '%U %S' gcc -std=c99 -O2 -c -I runtime -o "$dir/$m.o" "$dir/$m/p$m.c"; } 2>&1 | awk '{print $1 + $2}')
  echo "$m: jac_x $ops, gcc -O2 ${cc} s CPU"
done
gcc -std=c99 -O2 -I runtime -I "$dir/a" -I "$dir/b" -DHA='"pa.h"' -DHB='"pb.h"' -DMA=pa -DMAU=PA -DMB=pb \
  -o "$dir/t" bench/jac_x_pair.c "$dir/a.o" "$dir/b.o" -lm
"$dir/t" "$rounds"
