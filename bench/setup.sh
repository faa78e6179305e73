#!/bin/sh
# bench/setup.sh - install what the benchmarks need beyond the main build (Debian 12, as root).
#
#   python3-sympy    SymPy physics.mechanics, the peer in bench/sympy_*.py (runs under /usr/bin/python3)
#   libsundials-dev  CVODE / ARKODE for the integrator benchmarks
#   libgsl-dev       GSL odeiv2 for the integrator benchmarks
#   gcc              compiles the emitted C of the SymPy peer into its timing harness
#   time             GNU time (/usr/bin/time), the peak memory of bench/aba_bench.sh
#   hyperfine        optional: command-line timing
#
# Idempotent: a package already installed is left alone, and `apt-get update` runs only when
# something is missing. No other network access. Exit status is nonzero only when a required
# package could not be installed (hyperfine is optional).
set -u

REQUIRED="python3-sympy libsundials-dev libgsl-dev gcc time"
OPTIONAL="hyperfine"

# installed PKG: true when dpkg reports PKG as fully installed
installed() {
    dpkg-query -W -f='${Status}' "$1" 2>/dev/null | grep -q "install ok installed"
}

missing_req=""
for p in $REQUIRED; do installed "$p" || missing_req="$missing_req $p"; done
missing_opt=""
for p in $OPTIONAL; do installed "$p" || missing_opt="$missing_opt $p"; done

if [ -z "$missing_req$missing_opt" ]; then
    echo "bench/setup.sh: all benchmark packages already installed"
    exit 0
fi

if [ "$(id -u)" -ne 0 ]; then
    echo "bench/setup.sh: missing:$missing_req$missing_opt; run as root to install" >&2
    [ -z "$missing_req" ] && exit 0
    exit 1
fi

export DEBIAN_FRONTEND=noninteractive
# Wait (up to 10 min) for the dpkg lock instead of failing when another apt-get is running.
APT="apt-get -o DPkg::Lock::Timeout=600"
echo "bench/setup.sh: installing:$missing_req$missing_opt"
$APT update -q || echo "bench/setup.sh: apt-get update failed; trying the cached lists" >&2

status=0
if [ -n "$missing_req" ]; then
    # shellcheck disable=SC2086  # word splitting of the package list is intended
    $APT install -y -q --no-install-recommends $missing_req || status=1
fi
if [ -n "$missing_opt" ]; then
    # shellcheck disable=SC2086
    $APT install -y -q --no-install-recommends $missing_opt \
        || echo "bench/setup.sh: optional package(s)$missing_opt not installed" >&2
fi

# Check the result: SymPy must import under Debian's python (not a pyenv one on PATH).
if ! /usr/bin/python3 -c "import sympy" 2>/dev/null; then
    echo "bench/setup.sh: /usr/bin/python3 cannot import sympy" >&2
    status=1
fi
exit $status
