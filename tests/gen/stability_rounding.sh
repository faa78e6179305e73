#!/usr/bin/env bash
# `eomgen stability` and tableaus published as long decimals: coefficients of z^k (k <= order)
# that miss 1/k! by the decimals' rounding (below 1e-20 relative) are taken as 1/k! and said so;
# a tableau of too few digits (rk4 in 16 digits, 1e-16 off), or one whose R(z) lacks a power up to
# its declared order, is analysed as written, unsnapped.
set -eu
eomgen=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

"$eomgen" stability --method vern8 > "$work/vern8"
grep -q '^  coefficients of z^1..z^8 within [0-9.]*E-3[6-9] of 1/k! (relative).*taken as 1/k! exactly$' "$work/vern8" ||
  { echo "vern8: no note of the snapped coefficients"; cat "$work/vern8"; exit 1; }
grep -q '^  R(z) = 1 + z + 1/2\*z^2 + 1/6\*z^3 + 1/24\*z^4 + 1/120\*z^5 + 1/720\*z^6 + 1/5040\*z^7 + 1/40320\*z^8 + [0-9]' "$work/vern8" ||
  { echo "vern8: R(z) does not start with the exact Taylor polynomial of degree 8"; exit 1; }
# |R(iy)| - 1 is 1e-18 at y = 0.1 and 7e-9 at y = 1 (docs/runtime.md): no interval, exactly
grep -q '^  imaginary-axis stability interval: 0$' "$work/vern8" || { echo "vern8: interval"; exit 1; }

cat > "$work/t.txt" <<'T'
method rk4short 4 4
c 0 0.5 0.5 1
a 0 0 0 0
a 0.5 0 0 0
a 0 0.5 0 0
a 0 0 1 0
b 0.1666666666666667 0.3333333333333333 0.3333333333333333 0.1666666666666667
end
T
"$eomgen" stability --tableaus "$work/t.txt" --method rk4short > "$work/short"
if grep -q 'taken as 1/k!' "$work/short"; then echo "rk4short: snapped 1e-16 differences"; exit 1; fi
grep -q '^  R(z) = 1 + z + 1/2\*z^2 + 1/6\*z^3 + 1/24\*z^4$' "$work/short" &&
  { echo "rk4short: R(z) printed as if exact"; exit 1; }
# a coefficient of z^k (k <= declared order) that is zero is no rounding: Heun's 2-stage method
# declared of order 3, its z^2 coefficient 2e-30 off 1/2 and no z^3 term
cat > "$work/t2.txt" <<'T'
method two 2 3
c 0 1
a 0 0
a 1 0
b 0.500000000000000000000000000001 0.499999999999999999999999999999
end
T
"$eomgen" stability --tableaus "$work/t2.txt" --method two > "$work/two"
if grep -q 'taken as 1/k!' "$work/two"; then echo "two: snapped a missing z^3 term"; exit 1; fi
echo "stability_rounding: ok"
