#pragma once
/// \file
/// The static half of a simulation (MuJoCo's mjModel): the target and every parameter,
/// read-only while the world evolves. Build one through sim/scenarios.hpp.

#include <cstdint>
#include <vector>

#include "swarmbuild/shape/shape.hpp"
#include "swarmbuild/world/params.hpp"

namespace swarmbuild::world {

/// A target plus parameters: everything that does not change during a run.
struct Scenario {
  shape::Shape target = shape::Shape::unbounded();
  Params params;
  /// For the unbounded target: the run completes when this many blocks (counting the marker)
  /// are placed (§4.1, §6.1).
  std::int64_t block_limit = 0;
  /// Take the structure apart instead (§7.1): the world starts as the complete target and the
  /// run completes when no block is left (sim::make_disassembly_world).
  bool disassemble = false;
  /// The targets that take over from this one in turn (then_shape, docs/reuse.md): then[i], the
  /// same scenario with another target (and no `then` of its own), from step then_steps[i] on.
  /// Build them with sim::then_shape_scenario().
  std::vector<Scenario> then;
  std::vector<std::int64_t> then_steps;
  /// The number of blocks (marker included) a completed run holds.
  [[nodiscard]] std::int64_t goal_blocks() const { return target.bounded() ? target.size() : block_limit; }
};

}  // namespace swarmbuild::world
