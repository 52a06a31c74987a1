#!/usr/bin/env bash
# Builds into build-asan/ with AddressSanitizer, UBSan and asserts on, and runs every test there;
# then builds the libFuzzer targets into build-fuzz/ and runs each briefly (docs/testing.md).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
# RelWithDebInfo without its -DNDEBUG: this is the build whose asserts are checked; -O1 as
# AddressSanitizer's documentation advises. The command-line tests (tests/apps) run in the Release
# stage; here the CLI is fuzzed under the sanitizers instead (cli_fuzz below), which keeps CI
# within its 30 minutes on 2 cores. A unity build, and the tests' own code at -O0 (the library
# keeps -O1): the two cut this build's compile time (docs/testing.md has what each saved)
cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" \
  -DSWARMBUILD_SANITIZE=ON -DSWARMBUILD_WERROR=ON -DSWARMBUILD_BUILD_BENCH=OFF -DSWARMBUILD_TEST_CLI=OFF \
  -DCMAKE_UNITY_BUILD=ON -DSWARMBUILD_TEST_COMPILE_OPTIONS=-O0
cmake --build build-asan
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir build-asan --output-on-failure -j "$(nproc)" -LE "library|lint|results|mpi|browser"

# fuzz each parser for a short while (libFuzzer needs clang; docs/testing.md has the hour-long runs):
# the libraries built with the fuzzer's coverage hooks and the sanitizers into build-fuzz/, then
# each target from its seeds, its corpus kept in build-fuzz/corpus/
if ! command -v clang++ >/dev/null; then
  echo "clang++ not found: the fuzz runs need it" >&2
  exit 1
fi
cmake -S . -B build-fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" -DSWARMBUILD_FUZZ=ON -DSWARMBUILD_WERROR=ON \
  -DSWARMBUILD_BUILD_TESTS=OFF -DSWARMBUILD_BUILD_BENCH=OFF
cmake --build build-fuzz --target fuzzers
seconds="${SWARMBUILD_FUZZ_SECONDS:-10}"
# each target runs on one core: two at a time on this 2-core machine, each its full time, its
# output kept in build-fuzz/<name>.log and shown when it ends
fuzz() {
  local name="${1%%:*}" seeds="${1#*:}"
  mkdir -p "build-fuzz/corpus/$name"
  build-fuzz/bin/"${name}_fuzz" -max_total_time="$seconds" -rss_limit_mb=4096 -malloc_limit_mb=4096 \
    -artifact_prefix="build-fuzz/${name}-" -print_final_stats=1 "build-fuzz/corpus/$name" "$seeds" \
    >"build-fuzz/${name}.log" 2>&1
}
failed=0
set -- shape_file:examples/shapes sweep_config:examples/sweeps trace:fuzz/corpus/trace cli:fuzz/corpus/cli run:fuzz/corpus/run
while (($#)); do
  pairs=("$1" "${2:-}")
  pids=()
  for target in "${pairs[@]}"; do
    [[ -n "$target" ]] || continue
    echo "fuzzing ${target%%:*}_fuzz for $seconds s"
    fuzz "$target" &
    pids+=($!)
  done
  for i in "${!pids[@]}"; do
    name="${pairs[$i]%%:*}"
    status=0
    wait "${pids[$i]}" || status=$?
    cat "build-fuzz/${name}.log"
    if ((status)); then
      echo "${name}_fuzz failed (status $status)" >&2
      failed=1
    fi
  done
  shift $((${#pids[@]}))
done
exit "$failed"
