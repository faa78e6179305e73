#!/usr/bin/env bash
# eomsim --html on the command line, as docs/runtime.md describes it: the CSV is the same as
# without --html; the page holds one sample per CSV row at the CSV's times, and the positions
# of the double pendulum's bobs from the CSV's angles by hand (l1 = l2 = 1); an ODE model is a
# usage error (exit 2) that leaves no file; an unreadable template and an unwritable page exit 1
# with one "eomsim: --html:" line.
#   html_cli_test.sh EOMSIM
set -u
eomsim=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

"$eomsim" double_pendulum --t-end 1 --h 0.05 > "$dir/plain.csv" || fail "plain run"
"$eomsim" double_pendulum --t-end 1 --h 0.05 --html "$dir/dp.html" > "$dir/with.csv" || fail "--html run"
cmp -s "$dir/plain.csv" "$dir/with.csv" || fail "the CSV differs with --html"
# The data line of the page: [t, x, y, z, x, y, z] per sample, one per line after "samples".
sed -n '/^"samples": \[/,/\]}$/p' "$dir/dp.html" | sed 's/^"samples": \[//; s/\]}$//; s/^,//' |
  grep '^\[' | tr -d '[]' > "$dir/samples.txt"
rows=$(($(wc -l < "$dir/plain.csv") - 1))
[ "$(wc -l < "$dir/samples.txt")" -eq "$rows" ] || fail "$(wc -l < "$dir/samples.txt") samples for $rows CSV rows"
paste -d, <(tail -n +2 "$dir/plain.csv") "$dir/samples.txt" | awk -F, '
  { t = $1; q1 = $2; q2 = $3; pt = $6
    x1 = sin(q1); y1 = -cos(q1); x2 = x1 + sin(q1 + q2); y2 = y1 - cos(q1 + q2)
    d = 0
    d += (pt - t) ^ 2
    d += ($7 - x1) ^ 2 + ($8 - y1) ^ 2 + $9 ^ 2 + ($10 - x2) ^ 2 + ($11 - y2) ^ 2 + $12 ^ 2
    if (d > 1e-14) { printf "FAIL: row %d: page differs from the hand positions by %g\n", NR, sqrt(d); bad = 1 } }
  END { exit bad }' || failures=$((failures + 1))

"$eomsim" oscillator --t-end 1 --html "$dir/osc.html" > /dev/null 2> "$dir/err"
[ $? -eq 2 ] || fail "oscillator --html: exit status not 2"
[ ! -e "$dir/osc.html" ] || fail "oscillator --html left a file"
grep -qx 'eomsim: --html: needs a mechanical model (named points)' "$dir/err" || fail "oscillator message: $(cat "$dir/err")"

EOMSIM_HTML_TEMPLATE=$dir/none "$eomsim" double_pendulum --t-end 1 --html "$dir/x.html" > /dev/null 2> "$dir/err"
[ $? -eq 1 ] || fail "missing template: exit status not 1"
grep -qx "eomsim: --html: cannot read the page template $dir/none" "$dir/err" || fail "template message: $(cat "$dir/err")"

"$eomsim" double_pendulum --t-end 1 --html "$dir/no/such/dir.html" > /dev/null 2> "$dir/err"
[ $? -eq 1 ] || fail "unwritable page: exit status not 1"
grep -qx "eomsim: --html: cannot write $dir/no/such/dir.html" "$dir/err" || fail "page message: $(cat "$dir/err")"

echo "$failures failed"
[ "$failures" -eq 0 ]
