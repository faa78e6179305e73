#!/usr/bin/env bash
# Runs every `$ eomsim ...` example in the fenced code blocks of a Markdown page and compares
# what it prints (stdout and stderr together) with the lines the page shows under it, up to the
# next `$ ` line or the end of the block, so that the page cannot drift from the program.
#   doc_examples_test.sh EOMSIM PAGE.md
set -u
eomsim=$1
page=$2
work=$(mktemp -d "${TMPDIR:-/tmp}/eomsim-doc-test.XXXXXX") || exit 1
trap 'rm -rf "$work"' EXIT
# Splits the page into work/N.cmd (the command) and work/N.out (the lines shown under it), with
# the block's indentation removed.
awk -v dir="$work" '
    function finish() { if (n > 0 && open) { close(cmd); close(out) }; open = 0 }
    /^[ \t]*```/ {
        if (!inblock) { inblock = 1; match($0, /^[ \t]*/); indent = RLENGTH }
        else { inblock = 0; finish() }
        next
    }
    !inblock { next }
    { line = substr($0, indent + 1) }
    line ~ /^\$ / {
        finish()
        if (line ~ /^\$ eomsim( |$)/) {
            n++; open = 1; cmd = dir "/" n ".cmd"; out = dir "/" n ".out"
            print substr(line, 3) > cmd; printf "" > out
        }
        next
    }
    open { print line > out }
    END { finish(); print n + 0 > (dir "/count") }' "$page"
count=$(cat "$work/count")
if [ "$count" -eq 0 ]; then
    echo "FAIL: no \$ eomsim examples in $page" >&2
    exit 1
fi
failures=0
for ((i = 1; i <= count; i++)); do
    (cd "$work" && PATH=$(dirname "$eomsim"):$PATH bash -c "$(cat "$i.cmd")" >"$i.got" 2>&1)
    # Wall times differ from run to run: only their form is compared.
    sed -i -E 's/wall_time=[0-9.e+-]+s/wall_time=Ts/' "$work/$i.out" "$work/$i.got"
    if ! cmp -s "$work/$i.out" "$work/$i.got"; then
        echo "FAIL: \$ $(cat "$work/$i.cmd")" >&2
        diff "$work/$i.out" "$work/$i.got" | sed 's/^/  /' >&2
        failures=$((failures + 1))
    fi
done
echo "$count examples, $failures differ"
exit $((failures > 0))
