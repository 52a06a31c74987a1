#pragma once
/// \file
/// Algorithm 1 (§4.1): a robot holding an inert block follows the perimeter counter-clockwise
/// and attaches at a right corner, or at a left corner reached after passing a left corner.

#include <cstdint>
#include <vector>

#include "swarmbuild/algorithms/algorithm.hpp"
#include "swarmbuild/algorithms/local_view.hpp"
#include "swarmbuild/algorithms/perimeter.hpp"
#include "swarmbuild/world/rules.hpp"

namespace swarmbuild::algorithms::inert {

/// What the robot does at its current cell.
enum class Decision : std::uint8_t { attach, move };

/// The robot's memory for Algorithm 1 (its robot_memory(), kept by the engine beside each
/// robot and zeroed as it sets out, so each trip starts with no corner passed).
struct Memory {
  bool passed_left_corner = false;
  /// One more than the robot's perimeter_moves when the corner rule was last applied: the rule
  /// is applied once per cell visited, and waiting there does not apply it again.
  std::int64_t evaluated_at = 0;
};

/// Applies Algorithm 1's corner rule at the robot's cell, once per cell visited.
/// Cells outside the fence of a fenced build are never attachment sites; a left corner there
/// still counts as a left corner passed (the fence plays the role of the structure's edge), or
/// with `fence` ignored is forgotten at once (the paper does not say; docs/reproduce.md).
[[nodiscard]] Decision decide(const LocalView& view, Dir heading, Memory& memory,
                              world::InertFence fence = world::InertFence::passed);

/// Every cell where a robot following the perimeter could legally attach by Algorithm 1 now
/// (Fig. 9, Fig. 11): the right corners, and the left corners whose previous corner on the
/// counter-clockwise tour of the outer perimeter is a left corner (one inside the fence, with
/// sc.params.inert_fence ignored), inside the fence if any.
[[nodiscard]] std::vector<Cell> permissible_sites(const world::Scenario& sc, const world::World& w);

/// The controller, as registered (algorithms/registry.hpp).
[[nodiscard]] const Algorithm& algorithm();

}  // namespace swarmbuild::algorithms::inert
