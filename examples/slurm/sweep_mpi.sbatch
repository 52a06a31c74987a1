#!/bin/bash
#SBATCH --job-name=swarmbuild-sweep
#SBATCH --ntasks=64
#SBATCH --time=04:00:00
#SBATCH --output=swarmbuild-sweep-%j.log
# One MPI job (docs/cluster.md): rank 0 hands the runs out one at a time and writes results.csv;
# every rank runs them. Submitting it again after a timeout finishes the sweep (--resume).
#   sbatch --export=ALL,CONFIG=my_sweep.toml,OUT=results/my_sweep sweep_mpi.sbatch
set -euo pipefail
CONFIG="${CONFIG:?set CONFIG to the sweep config}"
OUT="${OUT:?set OUT to the output folder}"
SWARMBUILD="${SWARMBUILD:-swarmbuild}"
MPIRUN="${MPIRUN:-mpirun}"  # OpenMPI's mpirun takes the ranks from the Slurm allocation
$MPIRUN "$SWARMBUILD" sweep "$CONFIG" --out "$OUT" --resume --quiet
