#!/usr/bin/env bash
# One parser/model error case: eomgen must exit 1, its first line of output must be exactly the
# case's "# expect: LINE:COL: message" header as "file:LINE:COL: message", every "# expect-also: TEXT"
# line must appear in the rest of the message, and no output file may be touched. A line
# "# eomgen-args: ARGS" gives eomgen the words ARGS before the file (such as --real float).
set -u
eomgen=$1 templates=$2 case_file=$3
expected="$case_file:$(sed -n '1s/^# expect: //p' "$case_file")"
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
# Pre-existing outputs that a failed run must leave exactly as they are.
for name in m good bad n eom_models; do
  printf 'previous %s\n' "$name" > "$out/$name.c"
  printf 'previous %s\n' "$name" > "$out/$name.h"
done
touch -d '2020-01-01 00:00:00' "$out"/*
before=$(cd "$out" && ls -lA --time-style=full-iso && md5sum ./*)

read -r -a args <<< "$(sed -n 's/^# eomgen-args: //p' "$case_file")"
stderr=$("$eomgen" "${args[@]}" --templates "$templates" -o "$out" "$case_file" 2>&1 >/dev/null)
status=$?
after=$(cd "$out" && ls -lA --time-style=full-iso && md5sum ./*)

fail=0
if [ "$status" -ne 1 ]; then echo "exit status $status, expected 1"; fail=1; fi
first_line=$(printf '%s\n' "$stderr" | head -n 1)
if [ "$first_line" != "$expected" ]; then
  printf 'message differs\n  expected: %s\n  got:      %s\n' "$expected" "$stderr"; fail=1
fi
while IFS= read -r also; do
  case "$stderr" in
    *"$also"*) ;;
    *) printf 'message lacks: %s\n  got: %s\n' "$also" "$stderr"; fail=1 ;;
  esac
done < <(sed -n 's/^# expect-also: //p' "$case_file")
if [ "$before" != "$after" ]; then echo "the output directory changed:"; diff <(echo "$before") <(echo "$after"); fail=1; fi
exit $fail
