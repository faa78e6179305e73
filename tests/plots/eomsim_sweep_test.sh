#!/usr/bin/env bash
# scripts/eomsim-sweep on the damped pendulum: a sweep of its length l gives, for every grid
# point, the final q of a single eomsim run with --set l=...; a two-parameter grid covers every
# pair once; a run that fails (J = -0.5 makes m l^2 + J negative) is named on stderr, kept in the
# summary with its exit status, and fails the sweep; Monte Carlo samples follow their
# distribution and repeat with the seed; a plan run task by task through the Slurm array script
# (SLURM_ARRAY_TASK_ID set by hand) and summarized gives the same summary as the sweep.
#   eomsim_sweep_test.sh EOMSIM SWEEP SBATCH_SCRIPT
set -u
eomsim=$1
sweep=$2
array=$3
export EOMSIM=$eomsim
. "$(dirname "$0")/test_lib.sh"
# single NAME=VALUE...: the final q of one eomsim run (as the sweep's runs: --t-end 3).
single() {
    local sets=() a
    for a in "$@"; do sets+=(--set "$a"); done
    "$eomsim" damped_pendulum "${sets[@]}" --t-end 3 | tail -n 1 | cut -d, -f2
}

# 1. l over 4 points.
msg=$("$sweep" damped_pendulum --sweep l=0.25:1.75:4 --final q --out s1 --jobs 2 -- --t-end 3)
check $? "sweep of l: exit status ($msg)"
[ "$(cut -d, -f2 s1/summary.csv | tail -n +2 | paste -sd' ')" = "0.25 0.75 1.25 1.75" ]
check $? "the summary's l are not 0.25 0.75 1.25 1.75: $(cut -d, -f2 s1/summary.csv | paste -sd' ')"
[ "$(head -n 1 s1/summary.csv)" = "run,l,final_q,exit" ]
check $? "summary header: $(head -n 1 s1/summary.csv)"
for l in 0.25 0.75 1.25 1.75; do
    want=$(single "l=$l")
    got=$(awk -F, -v l="$l" '$2 == l && $4 == 0 { print $3 }' s1/summary.csv)
    [ -n "$want" ] && [ "$got" = "$want" ]
    check $? "l = $l: the sweep's final q $got, a single run's $want"
done
[ "$(od -An -c -j1 -N3 s1/summary.png | tr -d ' ')" = PNG ]
check $? "no summary.png"
[ "$(ls s1/run-*.csv | wc -l)" = 4 ]
check $? "not one CSV per run: $(ls s1)"

# 2. A 3 x 2 grid: every pair once.
"$sweep" damped_pendulum --sweep l=0.5:1.5:3 --sweep c=0:0.2:2 --final q --out s2 -- --t-end 3 > /dev/null
check $? "3 x 2 grid: exit status"
pairs=$(tail -n +2 s2/summary.csv | cut -d, -f2,3 | sort | paste -sd' ')
[ "$pairs" = "0.5,0 0.5,0.2 1,0 1,0.2 1.5,0 1.5,0.2" ]
check $? "grid pairs: $pairs"
want=$(single l=1.5 c=0.2)
got=$(awk -F, '$2 == 1.5 && $3 == 0.2 { print $4 }' s2/summary.csv)
[ "$got" = "$want" ]
check $? "l = 1.5, c = 0.2: sweep $got, single run $want"

# 3. A failing run.
"$sweep" damped_pendulum --sweep J=-0.5:0.5:3 --final q --out s3 -- --t-end 3 > out3.txt 2> err3.txt
rc=$?
[ $rc -eq 1 ]
check $? "a failed run: sweep exit status $rc, expected 1"
grep -qx "eomsim-sweep: run 1 (J=-0.5) failed (exit 1): eomsim: rk4 step 1 of damped_pendulum from t = 0 failed: mass matrix not positive definite" err3.txt
check $? "the failure is not named: $(cat err3.txt)"
grep -q "^eomsim-sweep: 1 of 3 runs failed" err3.txt
check $? "no failure count: $(cat err3.txt)"
[ "$(sed -n 2p s3/summary.csv)" = "1,-0.5,,1" ] && [ "$(awk -F, 'NR > 2 && $4 == 0 && $3 != ""' s3/summary.csv | wc -l)" = 2 ]
check $? "summary of the failing sweep: $(cat s3/summary.csv)"

# 4. Monte Carlo: l ~ N(1, 0.1), 40 samples.
"$sweep" damped_pendulum --monte-carlo 40 --normal l=1,0.1 --seed 3 --final q --out s4 -- --t-end 3 > /dev/null
check $? "Monte Carlo: exit status"
read -r n mean sd < <(awk -F, 'NR > 1 { n++; s += $2; ss += $2 * $2 } END { m = s / n; printf "%d %.6f %.6f\n", n, m, sqrt((ss - n * m * m) / (n - 1)) }' s4/summary.csv)
awk -v n="$n" -v m="$mean" -v s="$sd" 'BEGIN { d = m - 1; d = d < 0 ? -d : d; exit !(n == 40 && d < 3 * 0.1 / sqrt(40) && s > 0.06 && s < 0.14) }'
check $? "Monte Carlo samples: n = $n, mean $mean (1 +- 0.047), sd $sd (0.1)"
l=$(sed -n 8p s4/summary.csv | cut -d, -f2)
[ "$(sed -n 8p s4/summary.csv | cut -d, -f3)" = "$(single "l=$l")" ]
check $? "Monte Carlo run 7 (l = $l) differs from a single run"
"$sweep" damped_pendulum --monte-carlo 40 --normal l=1,0.1 --seed 3 --final q --out s4b --plan-only > /dev/null
"$sweep" damped_pendulum --monte-carlo 40 --normal l=1,0.1 --seed 4 --final q --out s4c --plan-only > /dev/null
cmp -s s4/runs.csv s4b/runs.csv && ! cmp -s s4/runs.csv s4c/runs.csv
check $? "the seed does not fix the samples"

# --uniform: 200 samples of l ~ U(0.5, 1.5), all inside, mean within 3 standard errors of 1
"$sweep" damped_pendulum --monte-carlo 200 --uniform l=0.5,1.5 --seed 2 --final q --out s4u --plan-only > /dev/null
check $? "--uniform: exit status"
awk -F, 'NR > 1 { n++; s += $2; if ($2 < 0.5 || $2 > 1.5) bad++ } END { d = s / n - 1; d = d < 0 ? -d : d; exit !(n == 200 && !bad && d < 3 * 0.2887 / sqrt(200)) }' s4u/runs.csv
check $? "--uniform samples out of [0.5, 1.5] or off the mean: $(head -3 s4u/runs.csv)"

# 5. The Slurm array: plan, one task per line, summarize.
"$sweep" damped_pendulum --sweep l=0.25:1.75:4 --final q --out s5 --plan-only -- --t-end 3 > /dev/null
check $? "--plan-only"
[ "$(wc -l < s5/commands.txt)" = 4 ] && [ ! -e s5/run-0001.csv ]
check $? "--plan-only ran something or planned $(wc -l < s5/commands.txt) runs"
"$sweep" --summarize s5 > /dev/null 2> err5.txt
[ $? -eq 1 ] && [ "$(grep -c 'failed (exit not run)' err5.txt)" = 4 ]
check $? "summary of a plan not run: $(cat err5.txt)"
for k in 1 2 3 4; do
    SLURM_ARRAY_TASK_ID=$k bash "$array" s5
    check $? "array task $k"
done
"$sweep" --summarize s5 > /dev/null
check $? "--summarize after the array"
cmp -s s1/summary.csv s5/summary.csv
check $? "the array's summary differs from the sweep's: $(cat s5/summary.csv)"

# 6. Checks before anything is written (exit 2): the number of runs against --max-runs (10^9
# grid points are refused, not planned), an unknown parameter, an unknown --final column.
"$sweep" damped_pendulum --sweep l=1:2:1000000000 --plan-only --out s6 > /dev/null 2> err6.txt
[ $? -eq 2 ] && [ ! -e s6 ] && grep -q "the plan has more than 100000 runs" err6.txt
check $? "a plan of 10^9 runs: $(cat err6.txt; ls -d s6 2> /dev/null)"
"$sweep" damped_pendulum --sweep l=1:2:4 --sweep c=0:1:3 --monte-carlo 2 --normal k=1,0.1 --max-runs 23 --plan-only --out s6 > /dev/null 2> err6.txt
[ $? -eq 2 ] && [ ! -e s6 ] && grep -q "the plan has more than 23 runs" err6.txt
check $? "4 x 3 x 2 runs over --max-runs 23: $(cat err6.txt)"
"$sweep" damped_pendulum --sweep l=1:2:4 --sweep c=0:1:3 --monte-carlo 2 --normal k=1,0.1 --max-runs 24 --plan-only --out s6 > /dev/null
[ $? -eq 0 ] && [ "$(wc -l < s6/commands.txt)" = 24 ]
check $? "4 x 3 x 2 runs within --max-runs 24"
"$sweep" damped_pendulum --sweep nosuch=1:2:3 --out s7 -- --t-end 3 > /dev/null 2> err7.txt
[ $? -eq 2 ] && [ ! -e s7 ] && grep -q "model damped_pendulum has no parameter 'nosuch'" err7.txt
check $? "an unknown --sweep parameter: $(cat err7.txt)"
"$sweep" damped_pendulum --sweep l=1:2:2 --final nosuch --out s7 -- --t-end 3 > /dev/null 2> err7.txt
[ $? -eq 2 ] && [ ! -e s7 ] && grep -q "^eomsim-sweep: --final nosuch: model damped_pendulum has no column 'nosuch' (its columns: t, q, q_dot)" err7.txt
check $? "an unknown --final column: $(cat err7.txt)"
"$sweep" damped_pendulum --sweep l=1:2:2 --final T --out s7 -- --t-end 3 --extra > /dev/null
check $? "--final T of --extra's columns"

# 7. An interrupted plan (10^6 runs, stopped while it writes) leaves no plan file, or only whole
# ones: never a commands.txt shorter than runs.csv.
timeout 2 "$sweep" damped_pendulum --sweep l=1:2:1000000 --max-runs 1000000 --plan-only --out s8 > /dev/null 2>&1
ls -A s8 > ls8.txt 2> /dev/null
[ ! -s ls8.txt ] || { [ "$(wc -l < s8/runs.csv)" = 1000001 ] && [ "$(wc -l < s8/commands.txt)" = 1000000 ]; }
check $? "an interrupted plan left: $(cat ls8.txt; wc -l s8/* 2> /dev/null)"

finish "eomsim-sweep"
