#!/usr/bin/env bash
# A real MPI job on this machine (docs/cluster.md): `mpirun -n 2 swarmbuild sweep` and
# `reproduce` write the bytes one process writes; a killed MPI sweep resumes under mpirun to the
# same bytes; the Slurm scripts of docs/cluster.md run as plain shell (one task) to the same
# bytes too; every rank loads a sweep's plug-ins (docs/plugins.md). Usage: run.sh SWARMBUILD
# MPIEXEC SCRATCH_DIR [PLUGIN.so]
set -euo pipefail
bin="$1"
mpiexec="$2"
work="$3"
plugin="${4:-}"
here="$(cd "$(dirname "$0")" && pwd)"
rm -rf "$work"
mkdir -p "$work"
cd "$work"
mpirun=("$mpiexec" --oversubscribe)
# OpenMPI refuses root unless told; CI containers run as root
if [[ "$(id -u)" == 0 ]]; then mpirun+=(--allow-run-as-root); fi
fail() {
  echo "FAIL: $*" >&2
  exit 1
}
same() { cmp "$1" "$2" || fail "$1 and $2 differ"; }

cat >grid.toml <<'TOML'
runs = 4
seed = 13
[target]
square = 11
[params]
stall_steps = 4000
[grid]
algorithm = ["inert", "communicative"]
robots = [1, 8, 30]
TOML

echo "one process"
"$bin" sweep grid.toml --out single --quiet --threads 1
echo "mpirun -n 2"
"${mpirun[@]}" -n 2 "$bin" sweep grid.toml --out mpi --quiet
same single/results.csv mpi/results.csv
same single/sweep.json mpi/sweep.json

if [[ -n "$plugin" ]]; then
  echo "mpirun -n 2, a plug-in's algorithm: each rank loads the config's plug-ins"
  cat >plugin.toml <<TOML
plugins = ["$plugin"]
runs = 3
seed = 5
[target]
square = 9
[grid]
algorithm = ["inert", "plugin-inert"]
TOML
  "$bin" sweep plugin.toml --out plugin-single --quiet --threads 1
  "${mpirun[@]}" -n 2 "$bin" sweep plugin.toml --out plugin-mpi --quiet
  same plugin-single/results.csv plugin-mpi/results.csv
  same plugin-single/sweep.json plugin-mpi/sweep.json
  grep -q '"plugins"' plugin-mpi/sweep.json || fail "sweep.json does not record the plug-in"
fi

echo "mpirun -n 3 (more ranks than cores), --mpi"
"${mpirun[@]}" -n 3 "$bin" sweep grid.toml --out mpi3 --quiet --mpi
same single/results.csv mpi3/results.csv

echo "a killed MPI sweep: the rows streamed so far, cut inside a row, resumed under mpirun"
head -c 2500 single/results.csv >mpi/results.csv
"${mpirun[@]}" -n 2 "$bin" sweep grid.toml --out mpi --quiet --resume
same single/results.csv mpi/results.csv
echo "... and resumed without mpirun"
head -c 1500 single/results.csv >mpi/results.csv
"$bin" sweep grid.toml --out mpi --quiet --resume
same single/results.csv mpi/results.csv

echo "an MPI sweep killed mid-way: the rows streamed before the kill stay, --resume finishes it"
cat >long.toml <<'TOML'
runs = 24
seed = 3
[target]
square = 151
[params]
robots = 5
TOML
"$bin" sweep long.toml --out long-single --quiet --threads 2
"${mpirun[@]}" -n 2 "$bin" sweep long.toml --out long-mpi --quiet &
job=$!
seen=0
for ((i = 0; i < 1500; i++)); do
  seen=$(($({ cat long-mpi/results.csv 2>/dev/null || true; } | wc -l) - 1))
  ((seen >= 3)) && break
  sleep 0.02
done
kill -TERM "$job" || true
wait "$job" || true
kept=$(($(wc -l <long-mpi/results.csv) - 1))
((seen >= 3 && kept >= seen && kept < 24)) || fail "killed after $seen rows, $kept of 24 kept (expected some, not all)"
echo "killed with $kept of 24 runs recorded"
"${mpirun[@]}" -n 2 "$bin" sweep long.toml --out long-mpi --quiet --resume
same long-single/results.csv long-mpi/results.csv

echo "one shard over MPI"
"$bin" sweep grid.toml --out shard2 --shard 2/3 --quiet
"${mpirun[@]}" -n 2 "$bin" sweep grid.toml --out mpishard2 --shard 2/3 --quiet
same shard2/results.csv mpishard2/results.csv

echo "a refusal under mpirun is rank 0's one line, and the job's status is 2"
set +e
"${mpirun[@]}" -n 2 "$bin" sweep grid.toml --out mpi --quiet 2>err.txt
status=$?
set -e
[[ $status == 2 ]] || fail "mpirun over a full --out exited $status, not 2"
[[ "$(grep -c '^error: ' err.txt)" == 1 ]] || fail "not one error line: $(cat err.txt)"
grep -q "^error: --out: mpi already holds a sweep's results" err.txt || fail "$(cat err.txt)"

echo "reproduce under mpirun"
small=(--runs 2 --dn-max-blocks 40 --dn-approach-runs 1 --large-n-max-blocks 300 --large-n-inert-max-blocks 80
  --large-n-runs 1 --no-plots --quiet)
"$bin" reproduce --out rep1 "${small[@]}" --threads 1
"${mpirun[@]}" -n 2 "$bin" reproduce --out rep2 "${small[@]}"
for f in dn.csv dn_approach.csv large_n.csv robots.csv sites.csv large_n_cells.csv summary.json; do
  if [[ "$f" == summary.json ]]; then
    # the wall time differs; everything else is the same
    diff <(grep -v wall_seconds rep1/$f) <(grep -v wall_seconds rep2/$f) || fail "rep1/$f and rep2/$f differ"
  else
    same rep1/$f rep2/$f
  fi
done

echo "the Slurm scripts of docs/cluster.md, run as plain shell"
bash "$here/slurm.sh" "$bin" "${mpirun[*]}" "$work" single/results.csv
echo "cluster: all the same"
