#!/usr/bin/env bash
# Byte-identical output: from separate processes (different address layouts, so GiNaC orders its
# terms differently), with and without address randomisation, with the models requested in a
# different order, from a copy of the file with its model blocks in reverse order, and with
# --symbol-offset (GiNaC orders terms by hashes of its symbols' serial numbers, which depend on
# the symbols made before: the models generated earlier in the same run). Also compares against
# the build's own generated directory.
set -eu
eomgen=$1 templates=$2 models=$3 reference_dir=$4
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
names=$(sed -n 's/^[ \t]*model[ \t]\+\([A-Za-z_][A-Za-z0-9_]*\).*/\1/p' "$models")
reversed=$(echo "$names" | tac)

mkdir "$work/a" "$work/b" "$work/c"
"$eomgen" --templates "$templates" -o "$work/a" "$models"
args=()
for n in $reversed; do args+=(--model "$n"); done
"$eomgen" --templates "$templates" -o "$work/b" "${args[@]}" "$models"
if command -v setarch >/dev/null 2>&1 && setarch "$(uname -m)" -R true 2>/dev/null; then
  setarch "$(uname -m)" -R "$eomgen" --templates "$templates" -o "$work/c" "$models"
else
  "$eomgen" --templates "$templates" -o "$work/c" "$models"
fi
# and one model at a time, each in its own process
mkdir "$work/d"
for n in $names; do "$eomgen" --templates "$templates" -o "$work/d" --model "$n" "$models"; done

# the model blocks reversed, under the same file name (the generated comments name it)
mkdir "$work/e" "$work/e_src"
awk '/^[ \t]*model[ \t]/ {n++} {block[n] = block[n] $0 "\n"} END {for (i = n; i >= 1; i--) printf "%s", block[i]}' "$models" \
  > "$work/e_src/$(basename "$models")"
"$eomgen" --templates "$templates" -o "$work/e" "$work/e_src/$(basename "$models")"
# serial numbers shifted by a few amounts
for k in 1 7 50; do
  mkdir "$work/s$k"
  "$eomgen" --templates "$templates" --symbol-offset $k -o "$work/s$k" "$models"
done

status=0
for f in "$work/a"/*; do
  b=$(basename "$f")
  [ "$b" = eom_models.c ] && continue  # the registry lists the models in file order
  if ! cmp -s "$f" "$work/e/$b"; then echo "$b differs when the model blocks are reversed"; status=1; fi
done
for d in b c d s1 s7 s50; do
  if ! diff -r "$work/a" "$work/$d"; then echo "run $d differs from run a"; status=1; fi
done
for f in "$work/a"/*; do
  if ! cmp -s "$f" "$reference_dir/$(basename "$f")"; then echo "$(basename "$f") differs from the build's copy"; status=1; fi
done
[ "$(ls "$work/a" | wc -l)" -gt 1 ] || { echo "nothing was generated"; status=1; }
exit $status
