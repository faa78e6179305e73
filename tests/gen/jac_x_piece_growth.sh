#!/usr/bin/env bash
# jac_x route (3) (--spelling articulated, gen/emit/articulated_jacobian.h) emits one piece per
# state column whose operations are O(n): the closed-form bracket costs two dot products per joint
# below the column's joint and the solve one inward and one outward pass, about 28 + 19 operations
# per link on the planar chain. So the largest piece of the planar 20- and 40-link pendulums
# (scripts/nlink.sh) is at most 55 operations per link, and doubling n at most 2.2 times it (a
# residual's DAG derivative costs about 118 per link at 40 links).
#   jac_x_piece_growth.sh EOMGEN TEMPLATES NLINK_SH
set -eu
eomgen=$1 templates=$2 nlink=$3
d=$(mktemp -d)
trap 'rm -rf "$d"' EXIT
largest() {  # largest N: the most operations of a jac_x piece of scripts/nlink.sh N planar
  bash "$nlink" "$1" planar "m_$1" > "$d/m_$1.def"
  "$eomgen" --spelling articulated --templates "$templates" -o "$d" "$d/m_$1.def"
  grep -A1 '^/\* column' "$d/m_$1.c" | grep -o '[0-9]* operations \*/' | sort -n | tail -1 | grep -o '^[0-9]*'
}
small=$(largest 20) large=$(largest 40)
[ -n "$small" ] && [ -n "$large" ] || { echo "no jac_x piece found"; exit 1; }
echo "largest jac_x piece: $small operations at n = 20, $large at n = 40 (ratio $(awk -v a="$large" -v b="$small" 'BEGIN {printf "%.2f", a / b}'))"
status=0
[ "$small" -le $((55 * 20)) ] && [ "$large" -le $((55 * 40)) ] || { echo "a piece exceeds 55 operations per link"; status=1; }
[ $((10 * large)) -le $((22 * small)) ] || { echo "the largest piece grows faster than n"; status=1; }
exit $status
