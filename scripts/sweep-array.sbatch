#!/bin/bash
# sweep-array.sbatch - one run of an eomsim-sweep plan per task of a Slurm job array.
#
#   scripts/eomsim-sweep NAME --sweep ... --out DIR --plan-only      # writes DIR/commands.txt
#   sbatch --array=1-$(wc -l < DIR/commands.txt) scripts/sweep-array.sbatch DIR
#   scripts/eomsim-sweep --summarize DIR                           # after the array (afterany)
#
# Task K runs line K of DIR/commands.txt: run K's eomsim, which writes DIR/run-K.csv, .err and
# its exit status to .rc. docs/sweeps.md has the whole procedure.
#SBATCH --job-name=eomsim-sweep
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
#SBATCH --time=00:30:00
#SBATCH --output=slurm-%A_%a.out
set -eu
dir=${1:?usage: sbatch --array=1-N sweep-array.sbatch DIR}
line=$(sed -n "${SLURM_ARRAY_TASK_ID:?not a job array task}p" "$dir/commands.txt")
[ -n "$line" ] || { echo "sweep-array: no run $SLURM_ARRAY_TASK_ID in $dir/commands.txt" >&2; exit 2; }
bash -c "$line"
