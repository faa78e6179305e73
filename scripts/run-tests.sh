#!/usr/bin/env bash
# The whole test suite: installs what is missing, then builds and runs ctest twice, once
# optimized and once with AddressSanitizer and UndefinedBehaviorSanitizer.
set -eu
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
# install-deps.sh has installed the cross tools: a cross test that cannot find them fails
# instead of skipping (tests/cross/cortex_m4f.sh).
export EOM_CROSS_REQUIRED=1
jobs=$(nproc)
status=0
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$jobs"
(cd build && ctest --output-on-failure -j"$jobs") || status=1
cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=Debug -DEOM_SANITIZE=ON >/dev/null
cmake --build build-sanitize -j"$jobs"
# LeakSanitizer stays off: CLN keeps static allocations alive until exit by design.
(cd build-sanitize && ASAN_OPTIONS=detect_leaks=0 UBSAN_OPTIONS=print_stacktrace=1 ctest --output-on-failure -j"$jobs") || status=1
exit $status
