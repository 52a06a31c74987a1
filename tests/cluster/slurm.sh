#!/usr/bin/env bash
# The Slurm scripts of examples/slurm/, run as plain shell with the variables Slurm would set
# (as far as one machine without Slurm goes): the MPI job over MPIRUN with 2 ranks, the job
# array as 3 tasks one after the other, then the merge; both must give EXPECTED's bytes, and
# docs/cluster.md must show each script as it is. Usage: slurm.sh SWARMBUILD MPIRUN WORK EXPECTED
set -euo pipefail
bin="$1"
mpirun="$2"
work="$3"
expected="$4"
root="$(cd "$(dirname "$0")/../.." && pwd)"
scripts="$root/examples/slurm"
cd "$work"
fail() {
  echo "FAIL: $*" >&2
  exit 1
}
for s in sweep_mpi sweep_array merge; do
  bash -n "$scripts/$s.sbatch" || fail "$s.sbatch is not valid bash"
  /usr/bin/python3 -c 'import sys; sys.exit(open(sys.argv[2]).read() not in open(sys.argv[1]).read())' \
    "$root/docs/cluster.md" "$scripts/$s.sbatch" || fail "docs/cluster.md does not show $s.sbatch as it is"
done
# the MPI job, killed and submitted again
SWARMBUILD="$bin" MPIRUN="$mpirun -n 2" CONFIG=grid.toml OUT=slurm-mpi bash "$scripts/sweep_mpi.sbatch"
head -c 1800 slurm-mpi/results.csv >cut.csv && mv cut.csv slurm-mpi/results.csv
SWARMBUILD="$bin" MPIRUN="$mpirun -n 2" CONFIG=grid.toml OUT=slurm-mpi bash "$scripts/sweep_mpi.sbatch"
cmp slurm-mpi/results.csv "$expected" || fail "sweep_mpi.sbatch's results differ"
# the job array, then the merge
for i in 1 2 3; do
  SWARMBUILD="$bin" SLURM_ARRAY_TASK_ID=$i SLURM_ARRAY_TASK_COUNT=3 SLURM_CPUS_PER_TASK=1 CONFIG=grid.toml \
    OUT=slurm-array bash "$scripts/sweep_array.sbatch"
done
SWARMBUILD="$bin" OUT=slurm-array K=3 bash "$scripts/merge.sbatch"
cmp slurm-array/merged/results.csv "$expected" || fail "sweep_array.sbatch + merge.sbatch's results differ"
# a merge before every task is done is refused
rm -r slurm-array/shard-2 slurm-array/merged
if SWARMBUILD="$bin" OUT=slurm-array K=3 bash "$scripts/merge.sbatch" 2>err.txt; then fail "merged a missing shard"; fi
grep -q "^error: merge: slurm-array/shard-2: not a folder" err.txt || fail "$(cat err.txt)"
