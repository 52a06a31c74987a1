#!/usr/bin/env bash
# Builds into build-asan/ with AddressSanitizer, UBSan and asserts on, and runs every test there.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
# RelWithDebInfo without its -DNDEBUG: this is the build whose asserts are checked
cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -g" \
  -DSWARMBUILD_SANITIZE=ON -DSWARMBUILD_WERROR=ON -DSWARMBUILD_BUILD_BENCH=OFF
cmake --build build-asan
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir build-asan --output-on-failure -j "$(nproc)" -LE "library|lint|results"

# fuzz the shape-file parsers for a short while (libFuzzer needs clang)
if command -v clang++ >/dev/null; then
  mkdir -p build-asan/fuzz build-asan/fuzz-corpus
  clang++ -std=c++20 -g -O1 -fsanitize=fuzzer,address,undefined -Iinclude \
    src/lattice/cell.cpp src/shape/shape.cpp src/shape/validate.cpp src/io/shape_file.cpp fuzz/shape_file_fuzz.cpp \
    -lpng -lfmt -o build-asan/fuzz/shape_file_fuzz
  build-asan/fuzz/shape_file_fuzz -max_total_time="${SWARMBUILD_FUZZ_SECONDS:-30}" -max_len=65536 -rss_limit_mb=4096 \
    build-asan/fuzz-corpus examples/shapes
else
  echo "clang++ not found: the parser fuzz run needs it" >&2
  exit 1
fi
