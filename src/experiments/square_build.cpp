#include "swarmbuild/experiments/square_build.hpp"

#include <algorithm>

#include "swarmbuild/algorithms/engine.hpp"
#include "swarmbuild/algorithms/registry.hpp"
#include "swarmbuild/sim/scenarios.hpp"
#include "swarmbuild/sim/step.hpp"

namespace swarmbuild::experiments {

world::Scenario square_build_scenario(const SquareBuild& b, std::uint64_t seed) {
  world::Params p;
  p.algorithm = b.algorithm;
  p.algorithm_params = b.algorithm_params;
  p.robots = b.robots;
  p.seed = seed;
  p.attach_time = b.attach_time;
  p.message_delay = b.message_delay;
  p.give_up_steps = b.give_up_steps;
  p.stall_steps = b.stall_steps;
  p.approach_path = b.approach_path;
  p.give_up_rule = b.give_up_rule;
  p.inert_fence = b.inert_fence;
  p.reenter = b.reenter;
  p.update_order = b.update_order;
  return sim::square_scenario(b.side, p);
}

std::int64_t available_sites(const world::Scenario& sc, const world::World& w) {
  if (sim::complete(sc, w)) return 0;
  const auto n = algorithms::algorithm_named(sc.params.algorithm).sites(sc, w).size();
  return static_cast<std::int64_t>(n);
}

void SitesRecorder::on_start(const world::Scenario& sc, const world::World& w) {
  samples_.clear();
  counts_.clear();
  last_pos_.assign(w.robots.size(), lattice::Cell{0, 0});
  for (std::size_t i = 0; i < w.robots.size(); ++i) last_pos_[i] = w.robots[i].pos;
  sample(sc, w);
}

void SitesRecorder::on_step(const world::Scenario& sc, const world::World& w) {
  if (w.step % every_ == 0) sample(sc, w);
  for (std::size_t i = 0; i < w.robots.size() && i < last_pos_.size(); ++i) last_pos_[i] = w.robots[i].pos;
}

void SitesRecorder::sample(const world::Scenario& sc, const world::World& w) {
  SiteCounts c;
  if (!sim::complete(sc, w)) {
    std::vector<lattice::Cell> granted = algorithms::algorithm_named(sc.params.algorithm).sites(sc, w);
    std::sort(granted.begin(), granted.end());
    c.granted = static_cast<std::int64_t>(granted.size());
    // runs of adjacent granted cells in a row
    std::vector<lattice::Cell> by_row = granted;
    std::sort(by_row.begin(), by_row.end(),
              [](lattice::Cell a, lattice::Cell b) { return a.y != b.y ? a.y < b.y : a.x < b.x; });
    for (std::size_t i = 0; i < by_row.size(); ++i)
      if (i == 0 || by_row[i].y != by_row[i - 1].y || by_row[i].x != by_row[i - 1].x + 1) ++c.segments;
    // the cells robots are at: attaching, at a granted site, or waiting for an answer
    std::vector<lattice::Cell> at;
    for (std::size_t i = 0; i < w.robots.size(); ++i) {
      const world::Robot& r = w.robots[i];
      if (!r.on_grid) continue;
      const bool attaching = r.phase == world::RobotPhase::attaching;
      const bool following = r.phase == world::RobotPhase::follow && r.carrying;
      const bool at_site = following && std::binary_search(granted.begin(), granted.end(), r.pos);
      const bool waiting = following && i < last_pos_.size() && last_pos_[i] == r.pos && r.stuck == 0;
      if (attaching || at_site || waiting) at.push_back(r.pos);
    }
    std::sort(at.begin(), at.end());
    c.occupied = static_cast<std::int64_t>(std::unique(at.begin(), at.end()) - at.begin());
  }
  counts_.push_back(c);
  samples_.emplace_back(w.step, c.granted);
}

SquareBuildResult run_square_build(const SquareBuild& b, std::uint64_t seed,
                                   std::span<sim::Observer* const> observers) {
  const world::Scenario sc = square_build_scenario(b, seed);
  world::World w = sim::make_world(sc);
  SquareBuildResult r;
  RunLoop loop(sc, w, observers);
  const world::ApproachPath path = world::rule_of<world::ApproachPath>(b.approach_path, world::kApproachPathNames);
  while (!loop.advance(1)) {
    if (!b.free_approach) continue;
    // a free approach: robots that entered this step go straight to the structure
    for (std::size_t i = 0; i < w.robots.size(); ++i) {
      world::Robot& robot = w.robots[i];
      if (robot.phase != world::RobotPhase::approach || !robot.on_grid || robot.pos != robot.origin) continue;
      const world::RobotId id{static_cast<std::uint32_t>(i)};
      for (int guard = 0; guard < 1'000'000; ++guard) {
        if (algorithms::look(sc, w, robot, false).touches_structure()) break;
        lattice::Dir moves[2];
        const int n = algorithms::engine_detail::approach_moves(path, robot.pos, robot.origin, w.rng, moves);
        bool moved = false;
        for (int k = 0; k < n && !moved; ++k) moved = w.try_move_robot(id, moves[k]);
        if (!moved) break;
      }
    }
  }
  r.summary = loop.summary();
  r.robot_steps = w.counters.robot_steps;
  r.gridlocked = r.summary.stuck && !r.summary.completed;
  return r;
}

}  // namespace swarmbuild::experiments
