#!/usr/bin/env bash
# Makes the README's pictures with the project's own commands (docs/visualisation.md):
#   docs/images/panel-mit.png    a panel of the MIT logo being built (as in the paper's Fig. 7)
#   docs/images/replay-still.png a still of the browser replay of the same run
# Usage: scripts/render-readme-images.sh [BUILD_DIR]   (default: build; needs a built swarmbuild)
set -euo pipefail
cd "$(dirname "$0")/.."
build="${1:-build}"
bin="$(cd "$build" && pwd)/bin/swarmbuild"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
# 30 robots with communicative blocks build the MIT logo (seed 1 takes 1133 steps): nine tiles
"$bin" run --shape examples/shapes/mit.txt --robots 30 --seed 1 --quiet \
  --panel docs/images/panel-mit.png --every 140 --panel-columns 3 --cell-px 6 --html "$tmp/mit.html"
# the replay two thirds of the way through, side states shown
tests/browser/run.sh "$bin" "$(cd "$build" && pwd)/browser" still.mjs "$tmp/mit.html" 700 \
  "$(pwd)/docs/images/replay-still.png" trails
echo "wrote docs/images/panel-mit.png and docs/images/replay-still.png"
