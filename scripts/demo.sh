#!/usr/bin/env bash
# Installs what is missing, builds, and runs the default demonstration (the README's first command).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh
# the demo writes into build/demo/, which git ignores, so the two commands leave the tree as it was
build/bin/swarmbuild demo --out build/demo
