#!/usr/bin/env bash
# `eomgen stability` prints the long rational coefficients of tableaus given as decimals (dop853,
# vern8) as 20-digit decimals, and the exact rationals with --exact. Checked against the exact
# output with bc (arbitrary precision, independent of GiNaC): every polynomial has the same terms
# in both forms; each decimal is within half a unit of its 20th digit of the rational (relative
# 5e-20, taken as 1e-19), an exact coefficient of the default output is the --exact one, and no
# coefficient of the default output is longer than 26 characters (the exact ones of dop853's
# R(z) run to hundreds of digits).
set -eu
eomgen=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# The coefficients of one printed polynomial line (after "LABEL"), one a line, sign included;
# a term without a coefficient (z, y^2) has coefficient 1.
coefficients() {
  sed -n "s/^  $1 *//p" "$2" | sed 's/ - / + -/g; s/ + /\n/g' |
    sed -E 's/^(-?)[zy](\^[0-9]+)?$/\11/; s/\*[zy](\^[0-9]+)?$//'
}

# In bc syntax: 1.5e-10 -> 1.5*10^(-10).
to_bc() {
  sed -E 's/e([-+]?)([0-9]+)$/*10^(\1\2)/; s/\(\+/(/'
}

for m in dop853 vern8; do
  "$eomgen" stability --method "$m" > "$work/dec"
  "$eomgen" stability --method "$m" --exact > "$work/exact"
  longest=$(grep -E '^  (numerator|denominator|\|Q)' "$work/dec" | tr ' *' '\n\n' | awk '{ if (length($0) > n) n = length($0) } END { print n }')
  [ "$longest" -le 26 ] || { echo "$m: a coefficient of $longest characters in the default output"; exit 1; }
  grep -q '[0-9]\{200\}' "$work/exact" || { echo "$m: --exact printed no long rational"; exit 1; }
  checked=0
  for label in 'numerator:' 'denominator:' '|Q(iy)|^2 - |P(iy)|^2 ='; do
    key=$(printf '%s' "$label" | sed 's/\^/\\^/g') # a sed pattern: only ^ is special in it
    coefficients "$key" "$work/dec" > "$work/d"
    coefficients "$key" "$work/exact" > "$work/e"
    [ "$(wc -l < "$work/d")" -eq "$(wc -l < "$work/e")" ] && [ -s "$work/d" ] ||
      { echo "$m: $label: the two outputs have different terms"; exit 1; }
    while IFS= read -r d <&3 && IFS= read -r e <&4; do
      case $d in
        *e*)
          ok=$(printf 'scale=600\nd=%s\ne=%s\nr=(d-e)/e\nif (r < 0) r = -r\nr < 10^(-19)\n' \
                 "$(printf '%s' "$d" | to_bc)" "$e" | BC_LINE_LENGTH=0 bc 2>&1)
          [ "$ok" = 1 ] || { echo "$m: $label: $d is not $e to 20 digits"; exit 1; } ;;
        *)
          [ "$d" = "$e" ] || { echo "$m: $label: exact $d differs from --exact $e"; exit 1; } ;;
      esac
      checked=$((checked + 1))
    done 3< "$work/d" 4< "$work/e"
  done
  echo "$m: $checked coefficients checked"
done
