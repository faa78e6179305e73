# cortex_m4f.sh - sourced by the cross tests (tests/cross/) and scripts/embedded-sizes.sh: the one
# place that names the Cortex-M4F target, its flags and the runtime files a fixed-step controller
# takes.

# A Cortex-M4 with its single-precision FPU, hard-float calling convention, optimized for size.
# In ISO mode (-std=c99, not gnu99) gcc does not contract a*b+c into the FPU's fused vfma but
# emits vmla, which rounds the product: every operation is rounded as on the host.
EOM_M4F_CC=${EOM_M4F_CC:-arm-none-eabi-gcc}
EOM_M4F_FLAGS="-std=c99 -mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16 -Os"
EOM_M4F_WARNINGS="-Wall -Wextra -Wpedantic -Werror"
# Extra warnings for code emitted with eomgen --real float: no double arithmetic sneaks in.
EOM_M4F_FLOAT_WARNINGS="-Wdouble-promotion -Wconversion -Wfloat-conversion"

# The runtime files of the fixed-step integrators RK4 (eom_erk_step on eom_rk_rk4) and symplectic
# Euler (eom_symplectic_euler_step), relative to runtime/.
EOM_FIXED_STEP_SOURCES="eom_erk.c eom_tableau.c eom_symplectic.c eom_vec.c"

# eom_m4f_require TOOL...: returns when every TOOL is on PATH (TOOL newlib: when the cross
# compiler finds newlib's rdimon.specs). Otherwise exits 77, which the cross tests declare as
# ctest's SKIP_RETURN_CODE, or 1 where EOM_CROSS_REQUIRED=1 (scripts/run-tests.sh, which installs
# the tools first): there a missing tool is a failure, not a skip.
eom_m4f_require()
{
    missing=""
    for tool in "$@"; do
        if [ "$tool" = newlib ]; then
            specs=$("$EOM_M4F_CC" -print-file-name=rdimon.specs 2>/dev/null || true)
            [ -f "$specs" ] || missing="$missing newlib"
        else
            command -v "$tool" >/dev/null 2>&1 || missing="$missing $tool"
        fi
    done
    [ -z "$missing" ] && return 0
    if [ "${EOM_CROSS_REQUIRED:-0}" = 1 ]; then
        echo "FAIL: missing$missing, and EOM_CROSS_REQUIRED=1 (scripts/install-deps.sh installs them)" >&2
        exit 1
    fi
    echo "SKIP: missing$missing (Debian: gcc-arm-none-eabi libnewlib-arm-none-eabi qemu-system-arm, or scripts/install-deps.sh)"
    exit 77
}
