#!/bin/bash
#SBATCH --job-name=swarmbuild-merge
#SBATCH --ntasks=1
#SBATCH --time=00:30:00
#SBATCH --output=swarmbuild-merge-%j.log
# Joins the K shards of sweep_array.sbatch into OUT/merged (docs/cluster.md), once they are done:
#   jid=$(sbatch --parsable --export=ALL,CONFIG=my_sweep.toml,OUT=results/my_sweep sweep_array.sbatch)
#   sbatch --dependency=afterok:$jid --export=ALL,OUT=results/my_sweep,K=16 merge.sbatch
set -euo pipefail
OUT="${OUT:?set OUT to the output folder of the shards}"
K="${K:?set K to the number of shards}"
SWARMBUILD="${SWARMBUILD:-swarmbuild}"
shards=()
for ((i = 1; i <= K; i++)); do shards+=("$OUT/shard-$i"); done
"$SWARMBUILD" merge "$OUT/merged" "${shards[@]}"
