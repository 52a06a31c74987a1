#pragma once
/// \file
/// The static half of a simulation (MuJoCo's mjModel): the target, the algorithm and every
/// parameter, read-only while the world evolves. Build one through sim/scenarios.hpp.

#include <cstdint>
#include <string>
#include <string_view>

#include "swarmbuild/shape/shape.hpp"

namespace swarmbuild::world {

/// Which construction algorithm the robots (and blocks) run.
enum class Algorithm : std::uint8_t {
  inert,          ///< Algorithm 1 (§4.1): inert blocks, robots sense corners.
  communicative,  ///< Algorithm 2 (§5.1-5.2): blocks keep side states and pass messages.
};

[[nodiscard]] const char* to_string(Algorithm a);
/// Parses "inert" or "communicative"; returns false on anything else.
[[nodiscard]] bool parse_algorithm(std::string_view text, Algorithm& out);

/// Every run parameter. Defaults follow §6: L = 0 (robots enter from a circle with a block),
/// A = 1, one cell of travel per step.
struct Params {
  Algorithm algorithm = Algorithm::communicative;
  int robots = 10;
  std::uint64_t seed = 1;
  /// Steps after which the run stops unfinished; 0 picks a generous bound from the target size.
  std::int64_t max_steps = 0;
  /// Steps a message takes per block-to-block hop; 0 delivers at once (§5.1, "finite speed").
  int message_delay = 1;
  /// A: steps a robot spends attaching a block.
  int attach_time = 1;
  /// Radius of the entry circle (§6.1); 0 picks a margin beyond the target's extent.
  double entry_radius = 0.0;
  /// Cells between the target's extent and the entry circle when entry_radius is 0.
  int entry_margin = 4;
  /// K: caches placed at random in the workspace (§3); 0 means L = 0 delivery from the circle.
  int caches = 0;
  /// Steps a robot spends picking a block up at a cache.
  int pickup_time = 1;
  /// For the unbounded target: stop when this many blocks (counting the marker) are placed.
  std::int64_t block_limit = 0;
  /// Gridlock give-up (§4.1): a robot unable to move for k steps leaves with probability
  /// min(1, k / give_up_steps) each further step; 0 disables giving up.
  double give_up_steps = 50.0;
  /// Run Algorithm 2 exactly as the paper states it: side states, close messages and f()
  /// follow whole lattice rows, across cells outside the target. Fails on many compound
  /// shapes (docs/decisions/0002-segment-scoped-side-states.md); kept to show why.
  bool literal_rules = false;
  /// A run with no attachment for this many steps is reported stuck (§6.2 used 12000).
  std::int64_t stall_steps = 12000;
};

/// A target plus parameters: everything that does not change during a run.
struct Scenario {
  shape::Shape target = shape::Shape::unbounded();
  Params params;
  /// For Algorithm 1 with a finite target: the fence (no attachment outside it, §6.2 note 1).
  [[nodiscard]] bool fenced() const { return target.bounded(); }
  /// The number of blocks (marker included) a completed run holds.
  [[nodiscard]] std::int64_t goal_blocks() const {
    return target.bounded() ? target.size() : params.block_limit;
  }
};

}  // namespace swarmbuild::world
