#!/bin/bash
#SBATCH --job-name=swarmbuild-shard
#SBATCH --array=1-16
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=4
#SBATCH --time=04:00:00
#SBATCH --output=swarmbuild-shard-%A-%a.log
# A job array without MPI (docs/cluster.md): task I of K runs the I-th slice of the sweep into a
# folder of its own, on the task's cores; merge.sbatch joins the K folders afterwards. A task
# submitted again (sbatch --array=I ...) finishes its slice (--resume).
#   sbatch --export=ALL,CONFIG=my_sweep.toml,OUT=results/my_sweep sweep_array.sbatch
set -euo pipefail
CONFIG="${CONFIG:?set CONFIG to the sweep config}"
OUT="${OUT:?set OUT to the output folder}"
SWARMBUILD="${SWARMBUILD:-swarmbuild}"
I="${SLURM_ARRAY_TASK_ID:?run as a job array}"
K="${SLURM_ARRAY_TASK_COUNT:?run as a job array}"
"$SWARMBUILD" sweep "$CONFIG" --out "$OUT/shard-$I" --shard "$I/$K" --threads "${SLURM_CPUS_PER_TASK:-0}" \
  --resume --quiet
