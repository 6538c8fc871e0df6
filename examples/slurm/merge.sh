#!/bin/bash
# Joins the shards that examples/slurm/sweep-array.sh wrote into the CSV and summary of one
# unsharded run (byte for byte; docs/sweeps.md). Submit it to run after the array:
#
#   sbatch --dependency=afterok:$jid examples/slurm/merge.sh
#
# sweep-merge checks that every case of the sweep is there exactly once and fails, naming
# the file and line, otherwise. Same environment as sweep-array.sh, plus
#   OUT     the merged CSV (default NAME.csv, NAME the sweep file's name; the summary goes
#           beside it as NAME.summary.txt)
#SBATCH --job-name=rnsim-merge
#SBATCH --time=00:10:00
set -euo pipefail
sweep=${SWEEP:-models/sweeps/paper-area.yaml}
name=$(basename "$sweep" .yaml)
out=${OUT:-$name.csv}
exec "${RNSIM:-rnsim}" sweep-merge --sweep "$sweep" -o "$out" --summary "${out%.csv}.summary.txt" \
  "${SHARDS:-shards}/$name".*.csv
