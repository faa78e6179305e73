#!/usr/bin/env bash
# The committed generated/ must be exactly what the generator produces now from models.def.
set -u
committed=$1 fresh=$2
status=0
for f in "$fresh"/*.c "$fresh"/*.h; do
  name=$(basename "$f")
  if [ ! -f "$committed/$name" ]; then
    echo "generated/$name is missing: run 'cmake --build build --target update-generated' and commit"; status=1
  elif ! cmp -s "$f" "$committed/$name"; then
    echo "generated/$name is stale: run 'cmake --build build --target update-generated' and commit"
    diff -u "$committed/$name" "$f" | head -n 20; status=1
  fi
done
for f in "$committed"/*.c "$committed"/*.h; do
  [ -e "$f" ] || continue
  name=$(basename "$f")
  [ -f "$fresh/$name" ] || { echo "generated/$name belongs to no model in models.def: remove it"; status=1; }
done
exit $status
