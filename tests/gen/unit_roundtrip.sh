#!/usr/bin/env bash
# Every unit the generator writes reads back as a unit: the units tables and the energy and
# length units of the descriptors in GENERATED (models.def) and of EXTRA.def (dimensionless
# coordinates, whose rates the generator writes as 1/s), each given again as a parameter's unit
# of one model, must parse and come out of that model's descriptor as the same text.
set -eu
eomgen=$1 templates=$2 generated=$3 extra=$4
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail=0

mkdir "$work/extra" "$work/back"
"$eomgen" --templates "$templates" -o "$work/extra" "$extra"

# The rule of docs/language.md: a coordinate in - or 1 has its rate in 1/s.
expected_states='{ "-", "1", "1/s", "1/s" }'
got_states=$(sed -n 's/^const char \*const dimensionless_coordinates_state_units\[[A-Z_]*\] = \(.*\);$/\1/p' \
  "$work/extra/dimensionless_coordinates.c")
if [ "$got_states" != "$expected_states" ]; then
  printf 'state units of %s: %s, expected %s\n' "$extra" "$got_states" "$expected_states"; fail=1
fi

# The units tables, then the descriptor's energy_unit and length_unit: the two lines after the
# four table references that follow <model>_state_units in the descriptor (templates/model.c.in).
units() {
  grep -h '^const char \*const [a-z0-9_]*_units\[' "$@" | grep -o '"[^"]*"'
  awk '/^    [a-z0-9_]*_state_units,$/ { n = FNR } n && (FNR == n + 4 || FNR == n + 5) { print }' "$@" |
    grep -o '"[^"]*"'
}
units "$generated"/*.c "$work/extra"/*.c | sed 's/^"\(.*\)"$/\1/' | grep -v '^$' | sort -u > "$work/units"
count=$(wc -l < "$work/units")
if [ "$count" -lt 20 ]; then echo "only $count units found: the extraction no longer matches the emitted C"; exit 1; fi

{
  echo 'model back "every unit the generator writes, as a parameter unit"'
  i=0
  while IFS= read -r u; do i=$((i + 1)); printf '  parameter p%d = 1 [%s]\n' "$i" "$u"; done < "$work/units"
  echo '  state x = 1'
  echo '  der(x) = -x'
  echo 'end'
} > "$work/back.def"
if ! "$eomgen" --templates "$templates" -o "$work/back" "$work/back.def" 2> "$work/err"; then
  echo "a unit the generator writes does not parse:"; cat "$work/err"
  sed -n "$(sed -n 's/^[^:]*:\([0-9]*\):.*/\1/p' "$work/err" | head -n 1)p" "$work/back.def"
  exit 1
fi
expected=$(sed 's/.*/"&"/' "$work/units" | paste -sd, - | sed 's/,/, /g')
got=$(sed -n 's/^const char \*const back_param_units\[[A-Z_]*\] = { \(.*\) };$/\1/p' "$work/back/back.c")
if [ "$got" != "$expected" ]; then
  printf 'units do not read back as written\n  wrote: %s\n  read:  %s\n' "$expected" "$got"; fail=1
fi
[ "$fail" -eq 0 ] && echo "$count units read back as written"
exit $fail
