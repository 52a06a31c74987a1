// The hot paths of a run: one robot's step (the sense-decide-act of sim::step), one perimeter
// move (local view, corner rule, left-hand move), and block-to-block message delivery; and the
// machine's own cost of a dependent load at random in a working set of a given size, which bounds
// what a crowd's turn can cost (docs/performance.md, "One line a robot").

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <random>
#include <vector>

#include "bench_algorithms.hpp"
#include "swarmbuild/algorithms/communicative.hpp"
#include "swarmbuild/algorithms/inert.hpp"
#include "swarmbuild/algorithms/local_view.hpp"
#include "swarmbuild/algorithms/perimeter.hpp"
#include "swarmbuild/algorithms/registry.hpp"
#include "swarmbuild/sim/scenarios.hpp"
#include "swarmbuild/sim/step.hpp"

namespace swarmbuild {
namespace {

using bench::kAlgorithms;

world::Scenario square(const std::string& a, int robots) {
  world::Params p;
  p.algorithm = a;
  p.robots = robots;
  p.seed = 7;
  return sim::square_scenario(21, p);
}

/// sim::step on the 21x21 square, measured per robot turn; the world is rebuilt (untimed)
/// whenever it completes.
void BM_RobotStep(benchmark::State& state) {
  const std::string a = kAlgorithms[state.range(0)];
  const auto robots = static_cast<int>(state.range(1));
  const world::Scenario sc = square(a, robots);
  const algorithms::Algorithm& alg = algorithms::algorithm_named(a);
  world::World w = sim::make_world(sc);
  std::int64_t turns = 0;
  for (auto _ : state) {
    if (sim::complete(sc, w)) {
      state.PauseTiming();
      w = sim::make_world(sc);
      state.ResumeTiming();
    }
    const std::int64_t before = w.counters.robot_steps;
    sim::step(sc, alg, w);
    turns += w.counters.robot_steps - before;
  }
  state.SetItemsProcessed(turns);
  state.counters["robot_steps_per_s"] = benchmark::Counter(static_cast<double>(turns), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RobotStep)->ArgNames({"algorithm", "robots"})->Args({1, 100})->Args({0, 100})->Args({1, 10});

/// sim::step in a world far larger than the processor's caches: the first steps of the
/// 3163 x 3163 square (10^7 blocks) with `robots` robots walking in from the entry circle, per
/// robot turn (docs/performance.md, "Worlds of ten million blocks": the engine prefetches
/// robots and their cells ahead of their turns). The world is rebuilt (untimed) every 400 steps.
void BM_CrowdWalkIn(benchmark::State& state) {
  world::Params p;
  p.robots = static_cast<int>(state.range(0));
  p.seed = 7;
  const world::Scenario sc = sim::square_scenario(3163, p);
  const algorithms::Algorithm& alg = algorithms::algorithm_named(p.algorithm);
  world::World w = sim::make_world(sc);
  std::int64_t turns = 0;
  for (auto _ : state) {
    if (w.step == 400) {
      state.PauseTiming();
      w = sim::make_world(sc);
      state.ResumeTiming();
    }
    const std::int64_t before = w.counters.robot_steps;
    sim::step(sc, alg, w);
    turns += w.counters.robot_steps - before;
  }
  state.SetItemsProcessed(turns);
  state.counters["robot_steps_per_s"] = benchmark::Counter(static_cast<double>(turns), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_CrowdWalkIn)->ArgNames({"robots"})->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);

/// One perimeter move of a lone robot going round a fixed 21x21 structure: look, the corner
/// rule of Algorithm 1, the left-hand move.
void BM_PerimeterMove(benchmark::State& state) {
  world::Params p;
  p.algorithm = "inert";
  p.robots = 0;
  const world::Scenario sc = sim::unbounded_scenario(1'000'000, p);
  world::World w = sim::make_world(sc);
  for (int y = -10; y <= 10; ++y)
    for (int x = -10; x <= 10; ++x)
      if (x != 0 || y != 0) (void)w.add_block(lattice::Cell{x, y});
  lattice::Cell pos{-11, -11};
  lattice::Dir heading = lattice::Dir::east;
  for (auto _ : state) {
    const algorithms::LocalView v = algorithms::look(sc, w, pos, false);
    benchmark::DoNotOptimize(algorithms::corner_at(v, heading));
    heading = algorithms::perimeter_move(v, heading);
    pos = lattice::neighbour(pos, heading);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_PerimeterMove);

/// Message delivery: a row consultation along a row of `length` communicative blocks, from the
/// request to the grant and the close messages reaching the ends (message delay 1).
void BM_MessageDelivery(benchmark::State& state) {
  const auto length = static_cast<int>(state.range(0));
  world::Params p;
  p.algorithm = "communicative";
  p.robots = 0;
  p.message_delay = 1;
  const world::Scenario sc = sim::unbounded_scenario(1'000'000, p);
  std::int64_t delivered = 0;
  // built and torn down while the clock is stopped: freeing a world's grids is not delivery
  world::World w;
  for (auto _ : state) {
    state.PauseTiming();
    w = sim::make_world(sc);
    for (int x = 1; x < length; ++x) {
      const world::BlockId b = w.add_block(lattice::Cell{x, 0});
      algorithms::communicative::on_attached(sc, w, b);
    }
    w.messages.clear();
    const std::int64_t before = w.counters.messages_delivered;
    state.ResumeTiming();
    // the middle block is asked about the cell north of it, and the row is consulted
    const world::BlockId mid = w.block_at(lattice::Cell{length / 2, 0});
    benchmark::DoNotOptimize(algorithms::communicative::answer(sc, w, mid, lattice::Dir::north));
    while (!w.messages.empty()) {
      ++w.step;
      algorithms::communicative::deliver_due(sc, w);
    }
    delivered += w.counters.messages_delivered - before;
  }
  state.SetItemsProcessed(delivered);
  state.counters["messages_per_s"] = benchmark::Counter(static_cast<double>(delivered), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_MessageDelivery)->Arg(21)->Arg(201);

/// One load at random in a working set of `MiB` mebibytes, each load's address given by the last
/// (a pointer chase through one cycle over every cache line of the set, in random order): what a
/// cache miss costs once the set outgrows the caches.
void BM_RandomLoad(benchmark::State& state) {
  const auto lines = static_cast<std::size_t>(state.range(0)) * 1024 * 1024 / 64;
  constexpr std::size_t kWordsPerLine = 64 / sizeof(std::uint64_t);
  std::vector<std::uint64_t> order(lines);
  std::iota(order.begin(), order.end(), std::uint64_t{0});
  std::shuffle(order.begin(), order.end(), std::mt19937_64{7});
  std::vector<std::uint64_t> next(lines * kWordsPerLine);
  for (std::size_t i = 0; i < lines; ++i) next[order[i] * kWordsPerLine] = order[(i + 1) % lines] * kWordsPerLine;
  std::uint64_t at = 0;
  for (std::size_t i = 0; i < lines; ++i) at = next[at];  // once round, untimed: the pages are mapped
  for (auto _ : state) {
    at = next[at];
    benchmark::DoNotOptimize(at);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_RandomLoad)->ArgNames({"MiB"})->Arg(1)->Arg(4)->Arg(16)->Arg(64)->Arg(256);

}  // namespace
}  // namespace swarmbuild
