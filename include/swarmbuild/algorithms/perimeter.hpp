#pragma once
/// \file
/// Counter-clockwise perimeter following (§4.1, Fig. 3-4): the structure stays on the robot's
/// left. Corners are named by the turn the robot's path makes: a left corner is a convex corner
/// of the structure (the path turns left around it), a right corner a concave one (the path
/// turns right, and the robot's cell has blocks ahead and to its left).

#include "swarmbuild/algorithms/local_view.hpp"

namespace swarmbuild::algorithms {

enum class Corner : std::uint8_t { none, left, right };

/// The heading a robot takes on first touching the structure: the first direction (in
/// counter-clockwise order from east) with a block on its left and no block ahead.
/// Precondition: view.touches_structure().
[[nodiscard]] Dir arrival_heading(const LocalView& view);

/// The next move by the left-hand rule: turn left if free, else straight, else right, else back.
[[nodiscard]] Dir perimeter_move(const LocalView& view, Dir heading);

/// The corner at the robot's cell for a robot heading `heading` along the wall.
/// Right corner: blocks on the left and ahead. Left corner: a block on the left, none ahead
/// and none ahead-left, so the wall ends here and the path turns left around it.
[[nodiscard]] Corner corner_at(const LocalView& view, Dir heading);

}  // namespace swarmbuild::algorithms
