# test_lib.sh - sourced by the tests of tests/plots: a private working directory, the failure
# count, and the size of a PNG.

# Makes a temporary directory (removed on exit) and changes into it.
work=$(mktemp -d "${TMPDIR:-/tmp}/plots-test.XXXXXX") || exit 1
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 1
failures=0

# check STATUS WHAT: counts and reports a failure when STATUS is not 0.
check() {
    if [ "$1" -ne 0 ]; then
        echo "FAIL: $2" >&2
        failures=$((failures + 1))
    fi
}

# png_size FILE: "WIDTHxHEIGHT" from the IHDR chunk (big-endian at bytes 16..23), "none" when
# FILE is not a PNG.
png_size() {
    [ "$(od -An -c -j1 -N3 "$1" 2>/dev/null | tr -d ' ')" = PNG ] || { echo none; return; }
    od -An -tu1 -j16 -N8 "$1" |
        awk '{ printf "%dx%d\n", (($1 * 256 + $2) * 256 + $3) * 256 + $4, (($5 * 256 + $6) * 256 + $7) * 256 + $8 }'
}

# finish NAME: the verdict line and the exit status.
finish() {
    [ $failures -eq 0 ] && echo "$1: all checks passed"
    exit $((failures > 0))
}
