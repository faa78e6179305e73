#!/bin/sh
# embedded-sizes.sh [BUILD_DIR] - regenerates the size table of docs/embedded.md (between its
# "embedded-sizes" markers): for every model of models.def, emitted afresh by BUILD_DIR's eomgen
# (default build) in double and in float, compiled for the Cortex-M4F of tests/cross/cortex_m4f.sh:
#   flash      text + rodata of the object compiled with -DEOM_NO_DESCRIPTOR, and without it;
#   RAM        data + bss (arm-none-eabi-size);
#   stack      bytes of the deepest call chain through the model's own functions from rhs, jac_x
#              and jac_u, and the largest of any function, from -fstack-usage frames and the call
#              graph of -fcallgraph-info=su (libm and libgcc frames not included).
# A real type the generator does not emit cleanly (eomgen --real fails, or the emitted C does not
# compile with the warnings of tests/cross and -Werror) is left out of the table, with a message.
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
eomgen=$build/gen/eomgen
. "$root/tests/cross/cortex_m4f.sh"
eom_m4f_require "$EOM_M4F_CC" arm-none-eabi-size
[ -x "$eomgen" ] || { echo "embedded-sizes.sh: no $eomgen (build the eomgen target)" >&2; exit 1; }
doc=$root/docs/embedded.md
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# chain FILE.ci FUNCTION: the largest sum of frames along a call chain from FUNCTION through the
# functions the file defines (nodes with a frame size); external callees count 0.
chain()
{
    awk -v root="$2" '
        /^node:/ && / bytes \(/ {
            t = $0; sub(/.*title: "/, "", t); sub(/".*/, "", t); sub(/.*:/, "", t)
            b = $0; sub(/ bytes \(.*/, "", b); sub(/.*\\n/, "", b)
            frame[t] = b + 0
        }
        /^edge:/ {
            s = $0; sub(/.*sourcename: "/, "", s); sub(/".*/, "", s); sub(/.*:/, "", s)
            d = $0; sub(/.*targetname: "/, "", d); sub(/".*/, "", d); sub(/.*:/, "", d)
            n[s]++; callee[s, n[s]] = d
        }
        function depth(f,    i, best, c) {
            if (!(f in frame)) return 0
            if (f in memo) return memo[f]
            memo[f] = frame[f] # the generated code does not recurse; this stops a cycle anyway
            best = 0
            for (i = 1; i <= n[f]; ++i) { c = depth(callee[f, i]); if (c > best) best = c }
            memo[f] = frame[f] + best
            return memo[f]
        }
        END { print depth(root) }
    ' "$1"
}

# largest FILE.su: "BYTES FUNCTION" of the largest frame.
largest()
{
    awk -F'\t' 'BEGIN { best = -1 } { f = $1; sub(/.*:/, "", f); sub(/\.constprop.*|\.isra.*|\.part.*/, "", f); if ($2 + 0 > best) { best = $2 + 0; name = f } }
                END { print best, name }' "$1"
}

models=$(sed -n 's/^[ \t]*model[ \t]\{1,\}\([A-Za-z_][A-Za-z0-9_]*\).*/\1/p' "$root/models.def")
rows=$work/rows
: > "$rows"
reals=""
for real in double float; do
    out=$work/$real
    mkdir -p "$out"
    log=$work/$real.log
    if ! "$eomgen" --real "$real" --templates "$root/templates" --cache-dir "$build/embedded-sizes-cache-$real" \
        -o "$out" "$root/models.def" > "$log" 2>&1; then
        echo "embedded-sizes.sh: eomgen --real $real failed, leaving $real out:" >&2
        tail -3 "$log" >&2
        continue
    fi
    defs=$EOM_M4F_WARNINGS
    [ "$real" = float ] && defs="$defs -DEOM_REAL_IS_FLOAT $EOM_M4F_FLOAT_WARNINGS"
    clean=1
    for m in $models; do
        # shellcheck disable=SC2086
        (cd "$out" && "$EOM_M4F_CC" $EOM_M4F_FLAGS $defs -DEOM_NO_DESCRIPTOR -fstack-usage -fcallgraph-info=su \
            -I. -I"$root/runtime" -c "$m.c" -o "$m.o") >> "$log" 2>&1 &&
        # shellcheck disable=SC2086
        "$EOM_M4F_CC" $EOM_M4F_FLAGS $defs -I"$out" -I"$root/runtime" -c "$out/$m.c" -o "$out/$m.desc.o" >> "$log" 2>&1 ||
            { clean=0; break; }
    done
    if [ $clean = 0 ]; then
        echo "embedded-sizes.sh: the $real code of $m does not compile cleanly, leaving $real out:" >&2
        grep -m3 'error' "$log" >&2 || true
        continue
    fi
    reals="$reals $real"
    for m in $models; do
        set -- $(arm-none-eabi-size "$out/$m.o" | awk 'NR == 2 { print $1, $2 + $3 }')
        flash=$1 ram=$2
        flash_desc=$(arm-none-eabi-size "$out/$m.desc.o" | awk 'NR == 2 { print $1 }')
        ci=$out/$m.ci
        set -- $(largest "$out/$m.su")
        printf '| %s | %s | %s | %s | %s | %s | %s | %s | %s (%s) |\n' "$m" "$real" "$flash" "$flash_desc" "$ram" \
            "$(chain "$ci" "${m}_rhs")" "$(chain "$ci" "${m}_jac_x")" "$(chain "$ci" "${m}_jac_u")" "$1" "${2#"${m}"_}" >> "$rows"
    done
done

version=$("$EOM_M4F_CC" -dumpversion)
table=$work/table
{
    echo "<!-- embedded-sizes:begin (scripts/embedded-sizes.sh writes this part) -->"
    echo "Measured on $(date -u +%Y-%m-%d) by \`scripts/embedded-sizes.sh\` with arm-none-eabi-gcc $version,"
    echo "\`$EOM_M4F_FLAGS\`,"
    echo "real types:$reals. Bytes."
    echo
    echo "| model | real | flash | flash with descriptor | RAM | stack rhs | stack jac_x | stack jac_u | largest frame (function) |"
    echo "|---|---|---:|---:|---:|---:|---:|---:|---|"
    sort -t'|' -k2,2 -s "$rows"
    echo "<!-- embedded-sizes:end -->"
} > "$table"
awk -v table="$table" '
    /<!-- embedded-sizes:begin/ { while ((getline line < table) > 0) print line; skip = 1; next }
    /<!-- embedded-sizes:end/ { skip = 0; next }
    !skip { print }
' "$doc" > "$work/doc"
grep -q '<!-- embedded-sizes:begin' "$doc" || { echo "embedded-sizes.sh: no markers in $doc" >&2; exit 1; }
cp "$work/doc" "$doc"
echo "embedded-sizes.sh: wrote the table of $doc ($(wc -l < "$rows") rows)"
