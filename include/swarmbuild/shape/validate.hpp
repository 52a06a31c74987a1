#pragma once
/// \file
/// The conditions a finite target must meet before the swarm can build it (paper §5.2): one
/// 4-connected piece, no holes, no gaps one cell wide, and a size within the simulator's limits.

#include <cstdint>
#include <string>
#include <vector>

#include "swarmbuild/lattice/cell.hpp"
#include "swarmbuild/shape/shape.hpp"

namespace swarmbuild::shape {

/// One reason a target cannot be built, with the lattice cells it concerns (marker at (0, 0),
/// y growing north). `where` may be empty when the problem concerns the shape as a whole.
struct Problem {
  /// What kind of problem it is, for code that mends shapes (sim::repaired()).
  enum class Kind : std::uint8_t { empty, too_large, no_marker, disconnected, hole, gap };
  std::string what;
  std::vector<lattice::Cell> where;
  Kind kind = Kind::empty;
};

/// The most target cells a finite target may have: a 4000-square, room for the ten-million-block
/// runs of docs/performance.md from a shape file (the MIT logo magnified 231 times).
inline constexpr std::int64_t kMaxCells = 16'000'000;
/// The largest width or height, in cells, of a finite target's bounding box.
inline constexpr std::int64_t kMaxExtent = 4096;

/// Checks a finite target against §5.2: 4-connected; no hole (a 4-connected region of non-target cells
/// that cannot reach outside the bounding box; note a ring closed only diagonally IS a hole, since robots
/// move 4-connected); no gap one cell wide (a non-target cell with target cells on both sides along a row,
/// or along a column); size within the limits. Returns every problem found, empty when valid.
///
/// The problems come in this order, each group scanned north to south, west to east:
/// - size: more than kMaxCells cells, or a bounding box wider or taller than kMaxExtent (no `where`;
///   when the box is too large, nothing else is checked, since checking costs one byte per box cell);
/// - the marker (0, 0) missing from the target (only possible for a hand-made Shape);
/// - disconnection: one problem whose `where` holds one cell of each component not containing the marker;
/// - holes: one problem per hole, `where` holding its first cell;
/// - gaps: one problem per gap cell (a cell inside a hole may also be reported as a gap).
/// A diagonal pinch (two target cells touching only at a corner) is not a problem by itself, but note that
/// in a 4-connected target a pinch always closes a ring, so one of its two empty cells lies in a hole.
/// The unbounded target is valid by definition. Runs in time and memory linear in the bounding box.
[[nodiscard]] std::vector<Problem> validate(const Shape& s);

}  // namespace swarmbuild::shape
