#!/usr/bin/env bash
# Installs what is missing, builds, and runs the default demonstration (the README's first command).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh
build/bin/swarmbuild demo
