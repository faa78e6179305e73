#!/usr/bin/env bash
# Functions emitted in pieces against the same functions printed whole (tests/gen/split_pieces.c):
#   split_pieces.sh EOMGEN TEMPLATES NLINK_SH TREE_SH RUNTIME_DIR DRIVER_C
# Each model is generated twice, with --piece-operations 40 (every function beyond 40 operations
# in pieces) and with no limit that it reaches; the split copy must hold the pieces of
# mass_forcing_lower, energy, positions and joint_origins (and body_poses where the model has
# bodies, rhs where it is the articulated-body recursion), compile under the strict flags and agree with the whole copy. Then one workspace store
# of the split copy is made to store 0 instead of its value: the comparison must then fail.
set -eu
eomgen=$1 templates=$2 nlink=$3 tree=$4 runtime=$5 driver=$6
d=$(mktemp -d)
trap 'rm -rf "$d"' EXIT
cc=${CC:-cc}
strict="-O1 -std=c99 -Wall -Wextra -Wpedantic -Werror"

# run_pair DIR [SPLIT_FLAGS]: the split copy (DIR/split/split_m.c, compiled with SPLIT_FLAGS, by
# default the strict ones) against the whole one; the driver's exit status
run_pair() {
  $cc ${2:-$strict} -I"$runtime" -c "$1/split/split_m.c" -o "$1/split.o"
  $cc $strict -I"$runtime" -c "$1/whole/whole_m.c" -o "$1/whole.o"
  $cc $strict -I"$runtime" -DSPLIT_MODEL=split_m_model -DWHOLE_MODEL=whole_m_model "$driver" "$1/split.o" "$1/whole.o" -lm -o "$1/compare"
  "$1/compare"
}

check() {
  local name=$1 def=$2 extra=${3:-} dir=$d/$1
  mkdir -p "$dir/split" "$dir/whole"
  sed 's/^model [A-Za-z0-9_]*/model split_m/' "$def" > "$dir/split/split_m.def"
  sed 's/^model [A-Za-z0-9_]*/model whole_m/' "$def" > "$dir/whole/whole_m.def"
  "$eomgen" --templates "$templates" --piece-operations 40 -o "$dir/split" "$dir/split/split_m.def" > /dev/null
  "$eomgen" --templates "$templates" --piece-operations 999999999 -o "$dir/whole" "$dir/whole/whole_m.def" > /dev/null
  local fns="mass_forcing_lower energy positions joint_origins $extra"
  grep -q 'split_m_body_poses(' "$dir/split/split_m.c" && fns="$fns body_poses"
  for f in $fns; do
    grep -q "split_m_${f}_piece1(" "$dir/split/split_m.c" || { echo "$name: $f is not in pieces"; exit 1; }
  done
  # (jac_x's bracket columns are pieces of their own beyond kMaxOperationsPerFunction, emit.cpp)
  if grep '_piece[0-9]*(' "$dir/whole/whole_m.c" | grep -qv '_jac_x_piece'; then echo "$name: the whole copy has pieces"; exit 1; fi
  echo "== $name: split ($fns) against whole"
  run_pair "$dir" || { echo "$name: the split copy differs from the whole one"; exit 1; }
  # the first workspace store that fits one line stores 0 instead
  sed -E -i '0,/^(    w\[[0-9]+\]) = [^;]*;$/s//\1 = 0.0;/' "$dir/split/split_m.c"
  echo "== $name: with one workspace store broken"
  # (without -Werror: the temporary it stored may now be unused)
  local rc=0
  run_pair "$dir" "-O1 -std=c99 -w" > "$dir/broken.out" || rc=$?
  cat "$dir/broken.out"
  [ "$rc" = 1 ] && grep -q DIFFERS "$dir/broken.out" || { echo "$name: a broken workspace store went unnoticed (exit $rc)"; exit 1; }
}

bash "$nlink" 4 3d > "$d/chain.def"
check chain_3d "$d/chain.def"
bash "$tree" 1 > "$d/tree.def"
check tree "$d/tree.def" rhs  # the tree's rhs is the articulated-body recursion, in sections
echo "split pieces agree with the whole functions, and a broken store is caught"
