#!/bin/sh
# Builds and runs the self-checks of the hand-written Kane references (tests/kane/) on their own,
# with the strict C99 warnings and AddressSanitizer/UndefinedBehaviorSanitizer:
#   sh tests/kane/run_checks.sh [build-dir]        (default: a fresh temporary directory)
set -eu
here=$(cd "$(dirname "$0")" && pwd)
out=${1:-$(mktemp -d)}
mkdir -p "$out"
cc=${CC:-gcc}
flags="-std=c99 -Wall -Wextra -Wpedantic -Werror -Wconversion -Wdouble-promotion -g -O1
  -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer"
for t in rolling_disk free_body; do
  case $t in
    rolling_disk) srcs="rolling_disk_ref.c rolling_disk_alt.c" ;;
    free_body) srcs="free_body_ref.c" ;;
  esac
  set --
  for s in $srcs test_${t}_ref.c kane_check.c; do set -- "$@" "$here/$s"; done
  # shellcheck disable=SC2086
  $cc $flags -o "$out/test_${t}_ref" "$@" -lm
  "$out/test_${t}_ref"
done
