#!/usr/bin/env bash
# Broken templates: an unknown placeholder, an unclosed {{, an unbalanced {{#if}} / {{/if}} each
# stop the generator with "template FILE:LINE: message" and exit code 2, before any file is written;
# the intact templates fill as before (checked by gen_generated_is_current).
set -eu
eomgen=$1 templates=$2 models=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# break_case NAME SED-SCRIPT EXPECTED-MESSAGE-REGEX
break_case() {
  local name=$1 script=$2 expected=$3
  rm -rf "$work/t" "$work/out"
  cp -r "$templates" "$work/t"
  sed -i "$script" "$work/t/model.c.in"
  cmp -s "$templates/model.c.in" "$work/t/model.c.in" && { echo "$name: test set-up: the edit did not apply"; exit 1; }
  set +e
  "$eomgen" --templates "$work/t" -o "$work/out" "$models" > "$work/stdout" 2> "$work/stderr"
  local rc=$?
  set -e
  [ "$rc" -eq 2 ] || { echo "$name: exit code $rc, expected 2"; cat "$work/stderr"; exit 1; }
  grep -Eq "$expected" "$work/stderr" || { echo "$name: message does not match /$expected/:"; cat "$work/stderr"; exit 1; }
  [ ! -e "$work/out" ] || [ -z "$(ls -A "$work/out")" ] || { echo "$name: files were written:"; ls "$work/out"; exit 1; }
  echo "$name: $(head -1 "$work/stderr")"
}

break_case unknown_placeholder '3s/$/ {{NO_SUCH_KEY}}/' "^eomgen: template model\.c\.in:3: unknown placeholder 'NO_SUCH_KEY'$"
break_case unclosed_braces '3s/$/ {{MODEL/' "^eomgen: template model\.c\.in:3: '\{\{' without '\}\}'$"
break_case stray_endif '3s/$/\n{{\/if}}/' "^eomgen: template model\.c\.in:4: \{\{/if\}\} without \{\{#if\}\}$"
# reported at the last line: the template's own lines plus the inserted one
last=$(( $(wc -l < "$templates/model.c.in") + 1 ))
break_case unclosed_if '3s/$/\n{{#if MECHANICAL}}/' "^eomgen: template model\.c\.in:$last: \{\{#if\}\} without \{\{/if\}\}$"
break_case unknown_if_key '3s/$/\n{{#if NO_SUCH_FLAG}}\n{{\/if}}/' "^eomgen: template model\.c\.in:4: unknown placeholder 'NO_SUCH_FLAG'$"
echo "template errors reported"
