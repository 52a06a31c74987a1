#pragma once
/// \file
/// Counter-clockwise perimeter following (§4.1, Fig. 3-4): the structure stays on the robot's
/// left. Corners are named by the turn the robot's path makes: a left corner is a convex corner
/// of the structure (the path turns left around it), a right corner a concave one (the path
/// turns right, and the robot's cell has blocks ahead and to its left).

#include <array>

#include "swarmbuild/algorithms/local_view.hpp"

namespace swarmbuild::algorithms {

enum class Corner : std::uint8_t { none, left, right };

/// The heading a robot takes on first touching the structure: the first direction (in
/// counter-clockwise order from east) with a block on its left and no block ahead.
/// Precondition: view.touches_structure().
[[nodiscard]] Dir arrival_heading(const LocalView& view);

namespace detail {
/// perimeter_move for every heading and every set of blocked sides (LocalView::side_blocks).
inline constexpr auto kPerimeterMoves = [] {
  std::array<Dir, 64> t{};
  for (int h = 0; h < 4; ++h)
    for (unsigned sides = 0; sides < 16; ++sides) {
      const Dir heading = lattice::dir_from_index(h);
      const Dir order[4] = {lattice::left_of(heading), heading, lattice::right_of(heading), lattice::opposite(heading)};
      Dir move = heading;
      for (const Dir d : order)
        if ((sides & (1U << lattice::index(d))) == 0) {
          move = d;
          break;
        }
      t[static_cast<std::size_t>(h * 16 + static_cast<int>(sides))] = move;
    }
  return t;
}();
}  // namespace detail

/// The next move by the left-hand rule: turn left if free, else straight, else right, else
/// back (boxed in: the heading). One table lookup: it runs at every perimeter step.
[[nodiscard]] inline Dir perimeter_move(const LocalView& view, Dir heading) {
  return detail::kPerimeterMoves[static_cast<std::size_t>(lattice::index(heading) * 16) + view.side_blocks()];
}

/// The corner at the robot's cell for a robot heading `heading` along the wall.
/// Right corner: blocks on the left and ahead. Left corner: a block on the left, none ahead
/// and none ahead-left, so the wall ends here and the path turns left around it.
[[nodiscard]] Corner corner_at(const LocalView& view, Dir heading);

}  // namespace swarmbuild::algorithms
