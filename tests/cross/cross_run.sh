#!/bin/sh
# cross_run.sh REAL GENERATED_DIR DOUBLE_GENERATED_DIR RUNTIME_DIR WORK_DIR HOST_CC COMPARE_RUNS -
# builds pendulum_sim.c with the model emitted for REAL (double or float) in GENERATED_DIR and the
# runtime's fixed-step files, once for the host (HOST_CC) and once for a Cortex-M4F, runs the
# second under QEMU (mps2-an386, output through semihosting), and compares the outputs with
# COMPARE_RUNS (compare_runs.c states the bound). For float it also runs the host program in
# double (DOUBLE_GENERATED_DIR) and reports the float-versus-double spread.
# Exits 77 (skip) where the cross tools are missing (cortex_m4f.sh).
set -eu
here=$(cd "$(dirname "$0")" && pwd)
. "$here/cortex_m4f.sh"
real=$1 gen=$2 gen_double=$3 runtime=$4 work=$5 host_cc=$6 compare=$7
eom_m4f_require "$EOM_M4F_CC" newlib qemu-system-arm
mkdir -p "$work"
cd "$work"
case $real in
double) defs="" warn="" ;;
float) defs="-DEOM_REAL_IS_FLOAT" warn=$EOM_M4F_FLOAT_WARNINGS ;;
*) echo "cross_run.sh: unknown real type $real" >&2; exit 2 ;;
esac
runtime_sources=""
for f in $EOM_FIXED_STEP_SOURCES; do runtime_sources="$runtime_sources $runtime/$f"; done

# build OUT GEN_DIR DEFS CC FLAGS...: the simulation with the model in GEN_DIR
build()
{
    out=$1 g=$2 d=$3
    shift 3
    # shellcheck disable=SC2086
    "$@" $d -I"$g" -I"$runtime" "$here/pendulum_sim.c" "$g/double_pendulum.c" $runtime_sources -lm -o "$out"
}
m4f_link="-ffunction-sections -fdata-sections -Wl,--gc-sections --specs=rdimon.specs -T $here/mps2_an386.ld $here/startup_m4f.c"
# shellcheck disable=SC2086
build sim_host_$real "$gen" "$defs" "$host_cc" -std=c99 -Os $EOM_M4F_WARNINGS $warn
# shellcheck disable=SC2086
build sim_m4f_$real.elf "$gen" "$defs" "$EOM_M4F_CC" $EOM_M4F_FLAGS $EOM_M4F_WARNINGS $warn $m4f_link
./sim_host_$real > host_$real.txt
timeout 120 qemu-system-arm -M mps2-an386 -nographic -monitor none -serial none \
    -semihosting-config enable=on,target=native -kernel sim_m4f_$real.elf > m4f_$real.txt
if [ "$real" = float ]; then
    # shellcheck disable=SC2086
    build sim_host_double_ref "$gen_double" "" "$host_cc" -std=c99 -Os $EOM_M4F_WARNINGS
    ./sim_host_double_ref > host_double_ref.txt
    "$compare" m4f_$real.txt host_$real.txt host_double_ref.txt
else
    "$compare" m4f_$real.txt host_$real.txt
fi
