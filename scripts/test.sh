#!/usr/bin/env bash
# Installs what is missing, builds, and runs every test (the README's test command).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh -DSWARMBUILD_WERROR=ON
ctest --test-dir build --output-on-failure -j "$(nproc)"
