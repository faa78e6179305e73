#!/bin/sh
# no_descriptor.sh TARGET REAL GENERATED_DIR RUNTIME_DIR WORK_DIR [HOST_CC] - the guard macro
# EOM_NO_DESCRIPTOR on double_pendulum.c emitted for REAL (double or float) in GENERATED_DIR, for
# TARGET host (HOST_CC) or m4f (Cortex-M4F, run under QEMU's mps2-an386):
#   1. the object compiled without the macro defines double_pendulum_model (so that step 2 could
#      fail), the object compiled with it defines no descriptor and no adapter (*_any);
#   2. controller_min.c, which calls double_pendulum_default_params and double_pendulum_rhs only,
#      links with that object alone (no runtime, no registry), with unused sections dropped
#      (-ffunction-sections -fdata-sections --gc-sections), and the only global double_pendulum_
#      symbols in the program are those two functions;
#   3. the program runs and its rhs agrees with the hand-written equations (controller_min.c).
# Exits 77 (skip) for m4f where the cross tools are missing (cortex_m4f.sh).
set -eu
here=$(cd "$(dirname "$0")" && pwd)
. "$here/cortex_m4f.sh"
target=$1 real=$2 gen=$3 runtime=$4 work=$5 host_cc=${6:-cc}
case $real in
double) defs="" ;;
float) defs="-DEOM_REAL_IS_FLOAT $EOM_M4F_FLOAT_WARNINGS" ;;
*) echo "no_descriptor.sh: unknown real type $real" >&2; exit 2 ;;
esac
mkdir -p "$work"
cd "$work"
sections="-ffunction-sections -fdata-sections"
case $target in
host)
    cc=$host_cc nm=nm
    flags="-std=c99 -O2 $EOM_M4F_WARNINGS -Wconversion -Wdouble-promotion"
    link="-Wl,--gc-sections"
    run="./controller_min"
    ;;
m4f)
    eom_m4f_require "$EOM_M4F_CC" newlib arm-none-eabi-nm qemu-system-arm
    cc=$EOM_M4F_CC nm=arm-none-eabi-nm
    flags="$EOM_M4F_FLAGS $EOM_M4F_WARNINGS"
    link="-Wl,--gc-sections --specs=rdimon.specs -T $here/mps2_an386.ld $here/startup_m4f.c"
    run="timeout 60 qemu-system-arm -M mps2-an386 -nographic -monitor none -serial none -semihosting-config enable=on,target=native -kernel controller_min"
    ;;
*) echo "no_descriptor.sh: unknown target $target" >&2; exit 2 ;;
esac
flags="$flags $defs"
inc="-I$gen -I$runtime"

# shellcheck disable=SC2086
$cc $flags $inc -c "$gen/double_pendulum.c" -o with_descriptor.o
# shellcheck disable=SC2086
$cc $flags $sections $inc -DEOM_NO_DESCRIPTOR -c "$gen/double_pendulum.c" -o no_descriptor.o
if ! $nm -g --defined-only with_descriptor.o | grep -q ' double_pendulum_model$'; then
    echo "FAIL: double_pendulum.o compiled without EOM_NO_DESCRIPTOR defines no double_pendulum_model"
    exit 1
fi
if $nm no_descriptor.o | grep -E '_model$|_any$|param_offsets'; then
    echo "FAIL: double_pendulum.o compiled with EOM_NO_DESCRIPTOR has the symbols above"
    exit 1
fi

# shellcheck disable=SC2086
$cc $flags $sections $inc -DEOM_NO_DESCRIPTOR "$here/controller_min.c" no_descriptor.o $link -lm -o controller_min
globals=$($nm -g --defined-only controller_min | awk '$3 ~ /^double_pendulum_/ {print $3}' | sort | tr '\n' ' ')
if [ "$globals" != "double_pendulum_default_params double_pendulum_rhs " ]; then
    echo "FAIL: the program's global double_pendulum_ symbols are: $globals"
    echo "      (expected double_pendulum_default_params double_pendulum_rhs)"
    exit 1
fi
echo "program's model symbols: $($nm controller_min | awk '$3 ~ /^double_pendulum_/ {print $2, $3}' | tr '\n' ',')"
$run
