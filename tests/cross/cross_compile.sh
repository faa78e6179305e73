#!/bin/sh
# cross_compile.sh REAL WORK_DIR INCLUDE_DIRS [--guard] FILE... - compiles each FILE for a
# Cortex-M4F with the flags of cortex_m4f.sh and -Werror, for eom_real = REAL (float adds
# -DEOM_REAL_IS_FLOAT and the float warnings). INCLUDE_DIRS is a colon-separated list. With
# --guard every FILE (an emitted model) is compiled a second time with -DEOM_NO_DESCRIPTOR.
# FILE... may be "--fixed-step RUNTIME_DIR": the runtime's fixed-step files (cortex_m4f.sh).
# Exits 77 (skip) where the cross compiler is missing (cortex_m4f.sh).
set -eu
here=$(cd "$(dirname "$0")" && pwd)
. "$here/cortex_m4f.sh"
real=$1 work=$2 dirs=$3
shift 3
guard=0
if [ "${1:-}" = --guard ]; then
    guard=1
    shift
fi
eom_m4f_require "$EOM_M4F_CC"
if [ "${1:-}" = --fixed-step ]; then
    runtime=$2
    set --
    for f in $EOM_FIXED_STEP_SOURCES; do set -- "$@" "$runtime/$f"; done
fi
case $real in
double) defs="" ;;
float) defs="-DEOM_REAL_IS_FLOAT $EOM_M4F_FLOAT_WARNINGS" ;;
*) echo "cross_compile.sh: unknown real type $real" >&2; exit 2 ;;
esac
inc=""
old_ifs=$IFS
IFS=:
for d in $dirs; do inc="$inc -I$d"; done
IFS=$old_ifs
mkdir -p "$work"
for f in "$@"; do
    base=$(basename "$f" .c)
    # shellcheck disable=SC2086
    "$EOM_M4F_CC" $EOM_M4F_FLAGS $EOM_M4F_WARNINGS $defs $inc -c "$f" -o "$work/$base.o"
    if [ $guard = 1 ]; then
        # shellcheck disable=SC2086
        "$EOM_M4F_CC" $EOM_M4F_FLAGS $EOM_M4F_WARNINGS $defs -DEOM_NO_DESCRIPTOR $inc -c "$f" -o "$work/$base.nodesc.o"
    fi
    echo "$real: $f"
done
