#include "swarmbuild/experiments/square_build.hpp"

#include "swarmbuild/algorithms/registry.hpp"
#include "swarmbuild/sim/scenarios.hpp"
#include "swarmbuild/sim/step.hpp"

namespace swarmbuild::experiments {

world::Scenario square_build_scenario(const SquareBuild& b, std::uint64_t seed) {
  world::Params p;
  p.algorithm = b.algorithm;
  p.robots = b.robots;
  p.seed = seed;
  p.attach_time = b.attach_time;
  p.message_delay = b.message_delay;
  p.give_up_steps = b.give_up_steps;
  p.stall_steps = b.stall_steps;
  return sim::square_scenario(b.side, p);
}

std::int64_t available_sites(const world::Scenario& sc, const world::World& w) {
  if (sim::complete(sc, w)) return 0;
  const auto n = algorithms::algorithm_named(sc.params.algorithm).sites(sc, w).size();
  return static_cast<std::int64_t>(n);
}

void SitesRecorder::on_start(const world::Scenario& sc, const world::World& w) {
  samples_.clear();
  samples_.emplace_back(w.step, available_sites(sc, w));
}

void SitesRecorder::on_step(const world::Scenario& sc, const world::World& w) {
  if (w.step % every_ == 0) samples_.emplace_back(w.step, available_sites(sc, w));
}

SquareBuildResult run_square_build(const SquareBuild& b, std::uint64_t seed,
                                   std::span<sim::Observer* const> observers) {
  const world::Scenario sc = square_build_scenario(b, seed);
  world::World w = sim::make_world(sc);
  SquareBuildResult r;
  r.summary = run(sc, w, observers);
  r.robot_steps = w.counters.robot_steps;
  r.gridlocked = r.summary.stuck && !r.summary.completed;
  return r;
}

}  // namespace swarmbuild::experiments
