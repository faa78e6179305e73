#!/usr/bin/env bash
# The operation count of mass_forcing (the emitted comment of <model>_mass_forcing_lower) grows no
# faster than n^2 from an n-coordinate chain to one of 2n coordinates: M has n^2 entries, each O(1)
# operations where every link's share of the recursion is built once. Planar chains of 10 and 20
# links, 3-D chains of 5 and 10 (10 and 20 coordinates), from scripts/nlink.sh.
#   mass_forcing_growth.sh EOMGEN TEMPLATES NLINK_SH
set -eu
eomgen=$1 templates=$2 nlink=$3
d=$(mktemp -d)
trap 'rm -rf "$d"' EXIT
ops() {  # ops KIND N: mass_forcing's operations of scripts/nlink.sh N KIND
  bash "$nlink" "$2" "$1" "m_$1_$2" > "$d/$1_$2.def"
  "$eomgen" --templates "$templates" -o "$d" "$d/$1_$2.def"
  # the comment may name the spelling and run over two lines
  grep -A1 '^/\* M (lower triangle' "$d/m_$1_$2.c" | tr '\n' ' ' | sed 's/ \* / /g' | sed -n 's/.* of M udot = f[^;]*; \([0-9]*\) operations.*/\1/p'
}
status=0
for pair in "planar 10 20" "3d 5 10"; do
  set -- $pair
  small=$(ops "$1" "$2") large=$(ops "$1" "$3")
  [ -n "$small" ] && [ -n "$large" ] || { echo "$1: no mass_forcing operation count found"; exit 1; }
  echo "$1: mass_forcing $small operations at n = $2, $large at n = $3 (ratio $(awk -v a="$large" -v b="$small" 'BEGIN {printf "%.2f", a / b}'), n^2 allows 4)"
  [ "$large" -le $((4 * small)) ] || { echo "$1: mass_forcing grows faster than n^2"; status=1; }
done
exit $status
