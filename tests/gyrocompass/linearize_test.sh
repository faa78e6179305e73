#!/usr/bin/env bash
# linearize_test.sh EOMGEN MODELS.def CHECKER - `eomgen linearize --model gyrocompass --format csv`
# for the paper's cases (section 3.1.3: damped and undamped, K = 90 and 45 deg; section 3.2.3:
# v = 0), one CSV each, then CHECKER (test_gyro_linearize.c) against the reference.
set -eu
eomgen=$1 models=$2 checker=$3
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
undamped=(--set c11=0 --set c22=0 --set c33=0 --set c44=0)
lin() { out=$1; shift; "$eomgen" linearize --model gyrocompass --format csv "$@" "$models" > "$tmp/$out"; }
lin damped.csv
lin undamped.csv "${undamped[@]}"
lin k45.csv --set K=0.7853981633974483
lin k45_undamped.csv --set K=0.7853981633974483 "${undamped[@]}"
lin v0.csv --set v=0
lin v0_undamped.csv --set v=0 "${undamped[@]}"
"$checker" "$tmp"
