#!/usr/bin/env bash
# eomsim's progress line and wall time, on a pseudo-terminal (script(1) of util-linux): a run of
# a few seconds shows "eomsim: t = ... of T_END, steps N, rhs calls M, h = H" on its terminal, with
# rhs calls = 4 steps (rk4) and t = steps h; --quiet, a stderr that is a file and a short run show
# nothing; the CSV is the same with and without the line; --stats' wall_time lies within the
# elapsed time measured around the process.
#   eomsim_progress_test.sh EOMSIM
set -u
eomsim=$1
. "$(dirname "$0")/test_lib.sh"
# 1e7 rk4 steps of the double pendulum: about 2 s on one core.
long=(double_pendulum --h 1e-5 --t-end 100 --every 100000)
on_tty() { # on_tty OUT.csv ARGS...: runs eomsim on a terminal, prints what the terminal shows
    local out=$1
    shift
    script -q -e -c "$(printf '%q ' "$eomsim" "$@") > $out" /dev/null | tr '\r' '\n'
}

start=$(date +%s.%N)
on_tty tty.csv "${long[@]}" --stats > tty.txt
check $? "long run on a terminal: exit status"
end=$(date +%s.%N)
lines=$(grep -c '^eomsim: t = ' tty.txt)
[ "$lines" -ge 1 ]
check $? "no progress line on the terminal for a long run: $(head -c 300 tty.txt)"
# Each line's counts: t = steps h, rhs calls = 4 steps, h as given.
awk '/^eomsim: t = / {
        n++
        if (!match($0, /^eomsim: t = [0-9.e+-]+ of 100, steps [0-9]+, rhs calls [0-9]+, h = 1e-05 *$/)) bad++
        t = $4; steps = $8 + 0; rhs = $11 + 0
        d = t - steps * 1e-5; d = d < 0 ? -d : d
        if (rhs != 4 * steps || d > 1e-6 * t + 1e-9 || t <= 0 || t > 100) bad++
     } END { exit !(n > 0 && bad == 0) }' tty.txt
check $? "progress lines do not match their counts: $(grep '^eomsim: t = ' tty.txt | head -3)"
wall=$(sed -n 's/^eomsim: stats: .* wall_time=\([0-9.e+-]*\)s *$/\1/p' tty.txt)
awk -v w="$wall" -v a="$start" -v b="$end" 'BEGIN { exit !(w > 0 && w <= b - a && w >= 0.5 * (b - a)) }'
check $? "wall_time=$wall s, outside the process's elapsed time $(awk -v a="$start" -v b="$end" 'BEGIN { print b - a }') s"

on_tty quiet.csv "${long[@]}" --quiet > quiet.txt
check $? "--quiet: exit status"
! grep -q 'eomsim: t = ' quiet.txt
check $? "--quiet still shows progress: $(head -c 200 quiet.txt)"
cmp -s tty.csv quiet.csv
check $? "the CSV differs with and without the progress line"

script -q -e -c "$(printf '%q ' "$eomsim" "${long[@]}") > file.csv 2> err.txt" /dev/null > shown.txt
check $? "stderr to a file: exit status"
[ ! -s err.txt ] && ! grep -q 'eomsim: t = ' shown.txt
check $? "progress with stderr not a terminal: $(head -c 200 err.txt)"

on_tty short.csv double_pendulum --t-end 10 > short.txt
[ ! -s short.txt ]
check $? "a short run shows something: $(head -c 200 short.txt)"

finish "eomsim progress"
