// Whole workloads: complete 21x21 builds (the paper's §6.2 setting), reported in robot-steps
// per second, and the wall time of `reproduce` with the paper's 100 runs.

#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "bench_algorithms.hpp"
#include "swarmbuild/experiments/reproduce.hpp"
#include "swarmbuild/experiments/run.hpp"
#include "swarmbuild/experiments/seeds.hpp"
#include "swarmbuild/sim/scenarios.hpp"
#include "swarmbuild/sim/step.hpp"

namespace swarmbuild {
namespace {

using bench::kAlgorithms;

/// Complete builds of the 21x21 square, a new seed each; robot-steps per second.
void BM_Build21x21(benchmark::State& state) {
  const std::string a = kAlgorithms[state.range(0)];
  world::Params p;
  p.algorithm = a;
  p.robots = static_cast<int>(state.range(1));
  std::int64_t turns = 0;
  std::uint64_t run = 0;
  for (auto _ : state) {
    p.seed = experiments::run_seed(1, "bench", "square21", run++);
    const world::Scenario sc = sim::square_scenario(21, p);
    world::World w = sim::make_world(sc);
    const experiments::Summary s = experiments::run(sc, w);
    benchmark::DoNotOptimize(s.steps);
    turns += w.counters.robot_steps;
  }
  state.counters["robot_steps_per_s"] = benchmark::Counter(static_cast<double>(turns), benchmark::Counter::kIsRate);
  state.counters["builds_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Build21x21)
    ->ArgNames({"algorithm", "robots"})
    ->Args({1, 100})
    ->Args({0, 100})
    ->Args({1, 1})
    ->Args({0, 1})
    ->Unit(benchmark::kMillisecond);

/// `swarmbuild reproduce --runs R` (R = $SWARMBUILD_BENCH_RUNS, default 100) into a temporary
/// folder, figures left out; on every core. Wall time.
void BM_Reproduce(benchmark::State& state) {
  const char* env = std::getenv("SWARMBUILD_BENCH_RUNS");
  experiments::ReproduceOptions o;
  o.runs = env ? std::atoi(env) : 100;
  o.version = "bench";
  o.out = (std::filesystem::temp_directory_path() / "swarmbuild-bench-reproduce").string();
  for (auto _ : state) {
    std::filesystem::remove_all(o.out);
    std::filesystem::create_directories(o.out);
    const experiments::ReproduceResult r = experiments::reproduce(o);
    benchmark::DoNotOptimize(r.files.size());
  }
  std::filesystem::remove_all(o.out);
  state.counters["runs"] = o.runs;
}
BENCHMARK(BM_Reproduce)->Iterations(1)->UseRealTime()->Unit(benchmark::kSecond);

}  // namespace
}  // namespace swarmbuild
