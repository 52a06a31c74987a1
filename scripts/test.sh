#!/usr/bin/env bash
# Installs what is missing, builds, and runs every test (the README's test command).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
# a unity build (each layer's sources compiled a batch at a time, their shared headers parsed once a
# batch: docs/testing.md); the fuzz build of scripts/test-sanitizers.sh compiles every source alone
scripts/build.sh -DSWARMBUILD_WERROR=ON -DCMAKE_UNITY_BUILD=ON
ctest --test-dir build --output-on-failure -j "$(nproc)"
