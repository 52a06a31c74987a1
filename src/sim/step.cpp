#include "swarmbuild/sim/step.hpp"

#include <algorithm>
#include <bit>
#include <cassert>
#include <cmath>
#include <numbers>

#include "swarmbuild/algorithms/engine.hpp"
#include "swarmbuild/algorithms/registry.hpp"

namespace swarmbuild::sim {

using algorithms::Action;
using algorithms::Algorithm;
using algorithms::LocalView;
using lattice::Cell;
using lattice::Dir;
using lattice::neighbour;
using world::Robot;
using world::RobotId;
using world::RobotPhase;

namespace {

using algorithms::engine_detail::free_cell;
using algorithms::engine_detail::nearest_cache;

/// A random cell of the disc of radius `radius` outside `keep_out`, free of everything.
Cell random_workspace_cell(World& w, double radius, lattice::Box keep_out) {
  const auto span = static_cast<std::uint32_t>(2 * std::lround(radius) + 1);
  for (;;) {
    const Cell c{static_cast<std::int32_t>(w.rng.below(span)) - static_cast<std::int32_t>(std::lround(radius)),
                 static_cast<std::int32_t>(w.rng.below(span)) - static_cast<std::int32_t>(std::lround(radius))};
    if (std::hypot(c.x, c.y) > radius || keep_out.contains(c) || !free_cell(w, c)) continue;
    return c;
  }
}

}  // namespace

World make_world(const Scenario& sc) { return make_world(sc, algorithms::algorithm_named(sc.params.algorithm)); }

World make_world(const Scenario& sc, const Algorithm& alg) {
  World w;
  w.rng.reseed(sc.params.seed);
  const double radius = entry_radius(sc, w);
  const auto reach = static_cast<std::int32_t>(std::ceil(radius)) + 2;
  w.reserve(lattice::Box{{-reach, -reach}, {reach, reach}});
  // the marker is the seed block of the structure
  const world::BlockId marker = w.add_block(Cell{0, 0});
  alg.on_attached(sc, w, marker);
  w.robots.resize(static_cast<std::size_t>(std::max(0, sc.params.robots)));
  if (sc.params.caches <= 0) {
    // L = 0: every robot holds a block and enters from the circle
    for (Robot& r : w.robots) {
      r.phase = RobotPhase::outside;
      r.carrying = true;
    }
    return w;
  }
  // caches and robots deployed at random in the workspace, clear of the target
  const lattice::Box keep_out = (sc.target.bounded() ? sc.target.bounds() : lattice::Box{{0, 0}, {0, 0}}).grown(3);
  for (int k = 0; k < sc.params.caches; ++k) w.add_cache(random_workspace_cell(w, radius, keep_out));
  for (std::size_t i = 0; i < w.robots.size(); ++i) {
    const Cell c = random_workspace_cell(w, radius, keep_out.grown(-2));
    w.put_robot(RobotId{static_cast<std::uint32_t>(i)}, c);
    w.robots[i].phase = RobotPhase::to_cache;
    w.robots[i].carrying = false;
    w.robots[i].cache = nearest_cache(w, c);
    w.robots[i].origin = c;
  }
  return w;
}

bool complete(const Scenario& sc, const World& w) {
  return static_cast<std::int64_t>(w.block_count()) >= sc.goal_blocks();
}

void step(const Scenario& sc, World& w, std::span<Observer* const> observers) {
  step(sc, algorithms::algorithm_named(sc.params.algorithm), w, observers);
}

void step(const Scenario& sc, const Algorithm& alg, World& w, std::span<Observer* const> observers) {
  alg.step(sc, w, observers);
}

}  // namespace swarmbuild::sim
