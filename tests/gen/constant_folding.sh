#!/usr/bin/env bash
# Constants whose double arithmetic would cancel or meet a pole: a part of an expression that
# holds no symbol is one number of the emitted C, the exact value rounded once. Each rhs at x = 1
# is compared (to 1e-12 relative) with the value from its Taylor series, summed in awk:
# - 1 - cos(h), h = 1e-10: h^2/2 - h^4/24 (cos(1e-10) is 1 in double, so 1 - cos(h) would be 0);
# - exp(h) - 1, h = 1e-20: h + h^2/2 (exp(1e-20) is 1 in double);
# - pi - 3.141592653589793: 2.3846264338327950288e-16, from pi's digits 3.14159265358979323846...
#   (the literal is the double nearest pi, so the difference would be 0);
# - tan(pi/2 - e), e = 1e-300: cot(e) = 1/e - e/3 (pi/2 - e is pi/2 in double, and tan of that
#   1.6e16);
# - 1 - cos(h), h = 1e-100: h^2/2, below the first precisions tried (at 40 and 80 digits it is 0);
# - step(1 - cos(1e-100)): 1 (the step of a positive number; its argument is folded, the step is
#   not: a precision at which its argument is 0 would give 1/2);
# - sin(pi*10^20 + 1/2): sin(1/2), an integer multiple of 2 pi apart (pi*10^20 is far from a
#   multiple of 2 pi in double).
set -u
eomgen=$1 templates=$2 cc=$3 runtime=$4
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail=0
flags="-std=c99 -Wall -Wextra -Wpedantic -Werror"
. "$(dirname "$0")/rhs_at_one.sh"
check() {  # label expression want
  local dir="$work/$1"
  mkdir -p "$dir"
  printf 'model m "constant"\n  constant c = %s\n  state x = 1\n  der(x) = c*x\nend\n' "$2" > "$dir/m.def"
  if ! "$eomgen" --templates "$templates" -o "$dir" "$dir/m.def"; then echo "$1: generation failed"; fail=1; return; fi
  local got
  got=$(rhs_at_one "$dir") || { echo "$1: the emitted C does not compile or run"; fail=1; return; }
  close "$got" "$3" || { echo "$1: rhs $got, expected $3"; fail=1; }
}
check "1 - cos(1e-10)" "1 - cos(1e-10)" "$(awk 'BEGIN { h = 1e-10; printf "%.17g", h * h / 2 - h * h * h * h / 24 }')"
check "exp(1e-20) - 1" "exp(1e-20) - 1" "$(awk 'BEGIN { h = 1e-20; printf "%.17g", h + h * h / 2 }')"
check "pi - 3.141592653589793" "pi - 3.141592653589793" "2.3846264338327950288e-16"
check "tan(pi/2 - 1e-300)" "tan(pi/2 - 1e-300)" "$(awk 'BEGIN { e = 1e-300; printf "%.17g", 1 / e - e / 3 }')"
check "1 - cos(1e-100)" "1 - cos(1e-100)" "$(awk 'BEGIN { h = 1e-100; printf "%.17g", h * h / 2 }')"
check "step(1 - cos(1e-100))" "step(1 - cos(1e-100))" 1
check "sin(pi*10^20 + 1/2)" "sin(pi*10^20 + 1/2)" "$(awk 'BEGIN { printf "%.17g", sin(0.5) }')"
exit $fail
