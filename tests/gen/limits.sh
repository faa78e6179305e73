#!/usr/bin/env bash
# Long and deep inputs at the budget (docs/generator.md, "Resource limits"):
# - a flat sum of 20,000 terms, der(x) = x/1 + x/2 + ... + x/20000, generates, and its rhs at
#   x = 1 is the harmonic number H(20000) summed in awk (to 1e-12);
# - a chain of 4,999 lets w_k = a*w_(k-1)*x + 1 (w_0 = x), composed depth 4k + 2 = 19,998, the
#   deepest the budget admits, generates on the generator thread's stack (no crash), and its rhs
#   at x = 1, a = 0.5 is w_4999 from the recurrence in awk; one more let is rejected at its value
#   with the depth limit's message;
# - the largest integer exponents, der(x) = (x + 1/1000)^1024 - (x + 1/1000)^(-1024), generate as
#   pow() calls (not as 1024 factors) and the rhs at x = 1 is 1.001^1024 - 1.001^-1024 from awk;
# - the chain and models.def under an address space limit too small for the 1 GiB stack (on the
#   smaller one), and the message and exit 2 below that one;
# - a chain of 6,000 constants a_k = sin(a_(k-1)) + 1 generates within 30 s of CPU, and its rhs at
#   x = 1 is a_6000 from the recurrence in awk;
# - a file one byte over 1 MiB (a model padded with a comment) is rejected at 1:1.
set -u
eomgen=$1 templates=$2 cc=$3 runtime=$4 sanitized=${5:-0}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail=0
flags="-std=c99 -Wall -Wextra -Wpedantic -Werror"

. "$(dirname "$0")/rhs_at_one.sh"

{ echo 'model m "flat sum"'; echo '  state x = 1'; printf '  der(x) = x/1'
  for k in $(seq 2 20000); do printf ' + x/%d' "$k"; done; printf '\nend\n'; } > "$work/flat.def"
# generates FILE into DIR and compares its rhs at x = 1 with WANT; LABEL names the case
expect_rhs() {  # label file dir want
  if "$eomgen" --templates "$templates" -o "$3" "$2"; then
    local got
    got=$(rhs_at_one "$3")
    close "$got" "$4" || { echo "$1: rhs $got, expected $4"; fail=1; }
  else
    echo "$1: generation failed"; fail=1
  fi
}
expect_rhs "flat sum of 20,000 terms (H(20000))" "$work/flat.def" "$work/flat" \
  "$(awk 'BEGIN { for (k = 20000; k >= 1; k--) s += 1 / k; printf "%.17g", s }')"

chain() {  # lines
  { echo 'model m "let chain"'; echo '  state x = 1'; echo '  parameter a = 0.5'; echo '  let w0 = x'
    for k in $(seq 1 "$1"); do echo "  let w$k = a*w$((k - 1))*x + 1"; done
    echo "  der(x) = w$1"; echo 'end'; } > "$work/chain$1.def"
}
chain 4999
expect_rhs "let chain of composed depth 19,998 (recurrence)" "$work/chain4999.def" "$work/chain" \
  "$(awk 'BEGIN { w = 1; for (k = 1; k <= 4999; k++) w = 0.5 * w * 1 + 1; printf "%.17g", w }')"
# An address space limit below the 1 GiB stack's reservation (ulimit -v 1000000 KiB, as on
# shared login nodes): the same chain generates on the smaller stack, and an unlimited run's
# check of models.def reads the same; a limit below the small stack is exit 2 with the message,
# nothing written. Not under the sanitizers, whose shadow memory needs no such limit.
if [ "$sanitized" != 1 ]; then
  expect_rhs_limited() { (ulimit -v 1000000; expect_rhs "$@"; exit $fail) || fail=1; }
  expect_rhs_limited "let chain of composed depth 19,998 under ulimit -v 1000000" "$work/chain4999.def" \
    "$work/chain_limited" "$(awk 'BEGIN { w = 1; for (k = 1; k <= 4999; k++) w = 0.5 * w * 1 + 1; printf "%.17g", w }')"
  models=$(dirname "$templates")/models.def
  want=$("$eomgen" --check "$models" 2>&1)
  got=$(ulimit -v 1000000; "$eomgen" --check "$models" 2>&1) || { echo "models.def under ulimit -v 1000000: $got"; fail=1; }
  [ "$got" = "$want" ] || { echo "models.def under ulimit -v 1000000 reads otherwise"; fail=1; }
  got=$(ulimit -v 200000; "$eomgen" --templates "$templates" -o "$work/tiny" "$work/chain4999.def" 2>&1)
  status=$?
  want="eomgen: cannot start the generator thread with a stack of 256 MiB (Resource temporarily unavailable): the address space limit (ulimit -v) is too small"
  [ "$status" = 2 ] && [ "$got" = "$want" ] && [ ! -e "$work/tiny/m.c" ] ||
    { printf 'ulimit -v 200000: exit %s\n  got:  %s\n  want: %s\n' "$status" "$got" "$want"; fail=1; }
fi

chain 5000
got=$("$eomgen" --check "$work/chain5000.def" 2>&1)
status=$?
want="$work/chain5000.def:5004:15: expression 20002 levels deep with the definitions of the names it uses substituted: at most 20000 are allowed (split a chain of lets into independent parts)"
[ "$status" = 1 ] && [ "$got" = "$want" ] || { printf 'let chain beyond the limit: exit %s\n  got:  %s\n  want: %s\n' "$status" "$got" "$want"; fail=1; }

# 6,000 constants a_k = sin(a_(k-1)) + 1 (a_0 = 1): each line's check approximates from the
# earlier constants' approximations, not from its whole definition (which made the chain
# quadratic in its length: 35 s of CPU at 5,000 lines, 1.5 s now); under a CPU limit of 30 s
# against such a hang, and the rhs at x = 1 is a_6000 from the recurrence in awk.
{ echo 'model m "constant chain"'; echo '  constant a0 = 1'
  for k in $(seq 1 6000); do echo "  constant a$k = sin(a$((k - 1))) + 1"; done
  echo '  state x = 1'; echo '  der(x) = a6000*x'; echo 'end'; } > "$work/constants.def"
mkdir -p "$work/constants"
if (ulimit -t 30; "$eomgen" --templates "$templates" -o "$work/constants" "$work/constants.def"); then
  got=$(rhs_at_one "$work/constants")
  want=$(awk 'BEGIN { a = 1; for (k = 1; k <= 6000; k++) a = sin(a) + 1; printf "%.17g", a }')
  close "$got" "$want" || { echo "constant chain: rhs $got, expected $want"; fail=1; }
else
  echo "constant chain: generation failed within 30 s of CPU"; fail=1
fi

printf 'model m "powers"\n  state x = 1\n  der(x) = (x + 1/1000)^1024 - (x + 1/1000)^(-1024)\nend\n' > "$work/pow.def"
expect_rhs "integer exponents of 1024 (pow)" "$work/pow.def" "$work/pow" \
  "$(awk 'BEGIN { b = 1.001; printf "%.17g", exp(1024 * log(b)) - exp(-1024 * log(b)) }')"
grep -q 'pow(' "$work/pow/m.c" || { echo "x^1024 is not emitted as a pow() call"; fail=1; }

{ printf 'model m "d"\n  state x = 1\n  der(x) = -x\nend\n#'; head -c $((1048576 + 1 - 45)) /dev/zero | tr '\0' c; } > "$work/big.def"
got=$("$eomgen" --check "$work/big.def" 2>&1)
status=$?
want="$work/big.def:1:1: model file of 1048577 bytes: at most 1048576 are read"
[ "$status" = 1 ] && [ "$got" = "$want" ] || { printf 'file over 1 MiB: exit %s\n  got:  %s\n  want: %s\n' "$status" "$got" "$want"; fail=1; }
exit $fail
