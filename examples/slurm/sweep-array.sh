#!/bin/bash
# A sweep as a Slurm job array: array task K of N runs shard K/N (docs/sweeps.md).
# Submit from the directory the paths below are relative to, e.g. the repository root:
#
#   mkdir -p shards
#   jid=$(sbatch --parsable examples/slurm/sweep-array.sh)
#   sbatch --dependency=afterok:$jid examples/slurm/merge.sh
#
# The array must be numbered 1..N with no gaps (the default 1-16, or --array=1-N on the
# sbatch line); N is taken from Slurm. Settings come from the environment (sbatch passes it on):
#   SWEEP   the sweep file                 (default models/sweeps/paper-area.yaml)
#   SHARDS  the directory for the shards   (default shards; it must exist)
#   RNSIM   the rnsim executable           (default rnsim, from PATH)
#SBATCH --job-name=rnsim-sweep
#SBATCH --array=1-16
#SBATCH --cpus-per-task=8
#SBATCH --time=00:30:00
set -euo pipefail
sweep=${SWEEP:-models/sweeps/paper-area.yaml}
shards=${SHARDS:-shards}
k=${SLURM_ARRAY_TASK_ID:?not a Slurm array task (submit with sbatch)}
n=${SLURM_ARRAY_TASK_COUNT:?not a Slurm array task (submit with sbatch)}
if [ "${SLURM_ARRAY_TASK_MIN:-1}" != 1 ] || [ "${SLURM_ARRAY_TASK_MAX:-$n}" != "$n" ]; then
  echo "sweep-array.sh: the array must be 1-$n (it is ${SLURM_ARRAY_TASK_MIN}-${SLURM_ARRAY_TASK_MAX}): task K runs shard K/N" >&2
  exit 2
fi
exec "${RNSIM:-rnsim}" sweep "$sweep" -j "${SLURM_CPUS_PER_TASK:-1}" -q \
  --shard "$k/$n" -o "$shards/$(basename "$sweep" .yaml).$k.csv"
