#!/usr/bin/env bash
# jac_x route (3) (--spelling articulated, gen/emit/articulated_jacobian.h) costs O(n) operations
# per state column: the closed-form bracket two dot products per joint below the column's joint
# and the solve one inward and one outward pass, about 28 + 19 operations per link on the planar
# chain. So on the planar 20- and 40-link pendulums (scripts/nlink.sh) jac_x counts at most 55
# operations per link and column (n links, 2n columns), doubling n multiplies it at most 4.4
# times (a residual's DAG derivative costs about 118 per link and column at 40 links and grows
# faster), and no piece of it exceeds the default --piece-operations (2000).
#   jac_x_piece_growth.sh EOMGEN TEMPLATES NLINK_SH
set -eu
eomgen=$1 templates=$2 nlink=$3
d=$(mktemp -d)
trap 'rm -rf "$d"' EXIT
status=0
ops() {  # ops N: jac_x's operations of scripts/nlink.sh N planar; fails if its pieces are too large (run in $(...))
  bash "$nlink" "$1" planar "m_$1" > "$d/m_$1.def"
  "$eomgen" --spelling articulated --templates "$templates" -o "$d" --stats "$d/m_$1.def" > "$d/stats_$1"
  largest=$(grep -A1 'of m_'"$1"'_jac_x' "$d/m_$1.c" | grep -o '[0-9]* operations \*/' | grep -o '^[0-9]*' | sort -n | tail -1)
  [ -n "$largest" ] || { echo "n = $1: jac_x is not in pieces" >&2; exit 1; }
  [ "$largest" -le 2000 ] || { echo "n = $1: a jac_x piece has $largest operations" >&2; exit 1; }
  awk '$2 == "jac_x" {print $3}' "$d/stats_$1"
}
small=$(ops 20)
large=$(ops 40)
[ -n "$small" ] && [ -n "$large" ] || { echo "no jac_x operations in --stats"; exit 1; }
echo "jac_x: $small operations at n = 20, $large at n = 40 (ratio $(awk -v a="$large" -v b="$small" 'BEGIN {printf "%.2f", a / b}'))"
[ "$small" -le $((55 * 20 * 40)) ] && [ "$large" -le $((55 * 40 * 80)) ] || { echo "jac_x exceeds 55 operations per link and column"; status=1; }
[ $((10 * large)) -le $((44 * small)) ] || { echo "jac_x grows faster than n per column"; status=1; }
exit $status
