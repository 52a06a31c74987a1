#!/usr/bin/env bash
# Regenerates the data of docs/results (reproduce --runs 100 --sensitivity, the committed
# reproduction, without its figures) and checks every CSV against docs/results/CHECKSUMS.sha256, so the committed
# report, figures and summary are still what the simulator computes. With --sweep it also reruns
# the gridlock sweep (16 s on 2 cores). Usage: check.sh SWARMBUILD SCRATCH [--sweep]
set -euo pipefail
bin="$1"
scratch="$2"
here="$(cd "$(dirname "$0")/../.." && pwd)"
rm -rf "$scratch"
mkdir -p "$scratch"
"$bin" reproduce --out "$scratch" --runs 100 --sensitivity --no-plots --quiet
if [[ "${3:-}" == "--sweep" ]]; then
  "$bin" sweep "$here/examples/sweeps/gridlock_give_up_scale.toml" --out "$scratch/gridlock_give_up_scale" --quiet
  sums=$(cat "$here/docs/results/CHECKSUMS.sha256")
else
  sums=$(grep -v gridlock_give_up_scale/ "$here/docs/results/CHECKSUMS.sha256")
fi
cd "$scratch"
echo "$sums" | sha256sum --check --strict
