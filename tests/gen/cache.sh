#!/usr/bin/env bash
# Regeneration: a second run with the cache rewrites nothing; changing one model's text
# regenerates that model only; touching nothing of a model keeps its files' timestamps.
set -eu
eomgen=$1 templates=$2 models=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cp "$models" "$work/models.def"
mkdir "$work/out"
"$eomgen" --templates "$templates" --cache-dir "$work/cache" -o "$work/out" "$work/models.def"
touch -d '2020-01-01 00:00:00' "$work/out"/*
stamp() { (cd "$work/out" && stat -c '%n %Y' *); }
before=$(stamp)
"$eomgen" --templates "$templates" --cache-dir "$work/cache" -o "$work/out" "$work/models.def"
[ "$before" = "$(stamp)" ] || { echo "an unchanged run rewrote files"; diff <(echo "$before") <(stamp); exit 1; }

# change the oscillator's default frequency only
sed -i '/^model oscillator/,/^end/s/parameter w0 = 1.0/parameter w0 = 2.0/' "$work/models.def"
grep -q 'parameter w0 = 2.0' "$work/models.def" || { echo "test set-up: edit did not apply"; exit 1; }
"$eomgen" --templates "$templates" --cache-dir "$work/cache" -o "$work/out" "$work/models.def"
changed=$(cd "$work/out" && for f in *; do [ "$(stat -c %Y "$f")" != "$(date -d '2020-01-01 00:00:00' +%s)" ] && echo "$f"; done; true)
[ "$changed" = "oscillator.c" ] || { echo "expected only oscillator.c to change, got: $changed"; exit 1; }
grep -q 'p->w0 = 2.0;' "$work/out/oscillator.c" || { echo "oscillator.c does not carry the new default"; exit 1; }

# a file changed behind the generator's back is regenerated even though its model is unchanged
echo "/* edited */" >> "$work/out/tank.c"
"$eomgen" --templates "$templates" --cache-dir "$work/cache" -o "$work/out" "$work/models.def"
if grep -q 'edited' "$work/out/tank.c"; then echo "a hand-edited output was not regenerated"; exit 1; fi
echo "cache behaves"
