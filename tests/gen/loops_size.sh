#!/usr/bin/env bash
# loops_size.sh EOMGEN TEMPLATES NLINK_SH - jac_x as loops over the state columns
# (gen/emit/articulated_loops.h) is code of O(n) size: from the 20- to the 40-link planar pendulum
# (scripts/nlink.sh) its printed operations (eomgen --stats) and the bytes of its functions grow
# by at most 2.2 times, where the work they do grows 4 times. The straight-line route (3) of the
# same models, whose size is O(n^2), must grow by at least 3.5 times: the measure can tell the two
# apart, so a loop form that unrolled its columns would fail.
set -eu
eomgen=$1 templates=$2 nlink=$3
d=$(mktemp -d)
trap 'rm -rf "$d"' EXIT
status=0
ops() { awk '$2 == "jac_x" {print $3}' "$1"; }
# the bytes of jac_x and of the static functions it calls (its pieces)
bytes() { awk -v m="$2" 'index($0, m "_jac_x") && /^(static void|int) / {on = 1} on {n += length($0) + 1} /^}/ {on = 0} END {print n}' "$1"; }
for n in 20 40; do
    bash "$nlink" $n planar p$n > "$d/p$n.def"
    for form in loops straight_line; do
        "$eomgen" --templates "$templates" --spelling articulated --jac-x-form $form --stats -o "$d/$form$n" "$d/p$n.def" > "$d/$form$n.stats"
    done
done
grep -q '_jac_x_loops0(' "$d/loops40/p40.c" || { echo "FAIL: p40 --jac-x-form loops has no loop pieces"; exit 1; }
for form in loops straight_line; do
    o20=$(ops "$d/${form}20.stats") o40=$(ops "$d/${form}40.stats")
    b20=$(bytes "$d/${form}20/p20.c" p20) b40=$(bytes "$d/${form}40/p40.c" p40)
    echo "$form: jac_x operations $o20 -> $o40, bytes $b20 -> $b40"
    if [ $form = loops ]; then
        awk -v a="$o20" -v b="$o40" -v c="$b20" -v e="$b40" 'BEGIN {exit !(b <= 2.2 * a && e <= 2.2 * c)}' ||
            { echo "FAIL: the loop form grew by more than 2.2 times"; status=1; }
    else
        awk -v a="$o20" -v b="$o40" -v c="$b20" -v e="$b40" 'BEGIN {exit !(b >= 3.5 * a && e >= 3.5 * c)}' ||
            { echo "FAIL: the straight-line route grew by less than 3.5 times: the measure cannot tell the forms apart"; status=1; }
    fi
done
exit $status
