#!/usr/bin/env bash
# The committed runtime/eom_erk_kernels.{c,h} and runtime/eom_tableau.c must be exactly what
# `eomgen erk-kernels` prints now from runtime/tableaus.txt.
set -u
eomgen=$1 runtime=$2
fresh=$(mktemp -d) || exit 1
trap 'rm -rf "$fresh"' EXIT
"$eomgen" erk-kernels --tableaus "$runtime/tableaus.txt" -o "$fresh" || exit 1
status=0
for name in eom_erk_kernels.c eom_erk_kernels.h eom_tableau.c; do
  if ! cmp -s "$fresh/$name" "$runtime/$name"; then
    echo "runtime/$name is stale: run 'cmake --build build --target update-generated' and commit"
    diff -u "$runtime/$name" "$fresh/$name" | head -n 20; status=1
  fi
done
exit $status
