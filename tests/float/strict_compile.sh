#!/bin/sh
# strict_compile.sh FLOAT_DIR DOUBLE_DIR RUNTIME_DIR - the float C of every model:
#  1. compiles under gcc and clang with -Wdouble-promotion -Wconversion -Wfloat-conversion -Werror;
#  2. holds, outside comments and string literals (the parameters' unit strings, "kg/(s*m^0.5)"),
#     no double literal (a decimal without the f suffix) and no call of a double libm function
#     (sin, not sinf): the same search finds both in the double C, so it can fail;
#  3. each float header refuses a double build and each double header a float build (#error).
set -u
float_dir=$1 double_dir=$2 runtime=$3
flags="-std=c99 -Wall -Wextra -Wpedantic -Wdouble-promotion -Wconversion -Wfloat-conversion -Werror"
status=0
fail() { echo "FAIL: $*"; status=1; }
literal='(^|[^A-Za-z0-9_.])([0-9]+\.[0-9]*|\.[0-9]+|[0-9]+[eE][-+]?[0-9]+)([eE][-+]?[0-9]+)?($|[^A-Za-z0-9_.])'
function='(^|[^A-Za-z0-9_])(sin|cos|tan|asin|acos|atan|atan2|sinh|cosh|tanh|exp|log|sqrt|fabs|fmin|fmax|pow)[ ]*\('
code() { gcc -fpreprocessed -dD -E -P "$1" 2>/dev/null | sed 's/"[^"]*"/""/g'; }  # the text without comments or strings
n=0
for c in "$float_dir"/*.c; do
    n=$((n + 1))
    for cc in gcc clang; do
        command -v $cc >/dev/null || { fail "$cc not found"; continue; }
        $cc $flags -DEOM_REAL_IS_FLOAT -I"$runtime" -I"$float_dir" -fsyntax-only "$c" || fail "$cc: $c"
    done
done
[ "$n" -gt 1 ] || fail "no float files in $float_dir"
for f in "$float_dir"/*.c "$float_dir"/*.h; do
    hits=$(code "$f" | grep -E "$literal|$function" | head -3)
    [ -z "$hits" ] || fail "double literal or function in $f: $hits"
done
d=$(ls "$double_dir"/*.c | grep -v eom_models | head -1)
code "$d" | grep -qE "$literal" || fail "the literal search finds nothing in the double $d"
code "$d" | grep -qE "$function" || fail "the function search finds nothing in the double $d"
for h in "$float_dir"/*.h; do
    base=$(basename "$h")
    printf '#include "%s"\n' "$base" | gcc -std=c99 -I"$runtime" -I"$float_dir" -fsyntax-only -x c - 2>/dev/null &&
        fail "float $base compiles in a double build"
    printf '#include "%s"\n' "$base" | gcc -std=c99 -DEOM_REAL_IS_FLOAT -I"$runtime" -I"$double_dir" -fsyntax-only -x c - 2>/dev/null &&
        fail "double $base compiles in a float build"
done
[ $status = 0 ] && echo "$n float files: clean under gcc and clang, no double literal or function, types refused across builds"
exit $status
