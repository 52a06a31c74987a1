#pragma once
/// \file
/// The target structure (paper §5.2): the set of lattice cells to fill, the marker at the
/// origin. Finite targets come from shape files or builders; the unbounded target stands for
/// the infinite sheet that Algorithm 1 grows (§4.1) and the unbounded growth of §6.1.

#include <cstdint>
#include <vector>

#include "swarmbuild/lattice/cell.hpp"
#include "swarmbuild/lattice/grid.hpp"

namespace swarmbuild::shape {

using lattice::Box;
using lattice::Cell;

/// A read-only target shape in lattice coordinates, marker at (0, 0).
class Shape {
 public:
  /// The unbounded target: every cell belongs to it.
  [[nodiscard]] static Shape unbounded();
  /// A finite target from its cells, translated so that `marker` lands on (0, 0).
  /// Duplicate cells are merged. Precondition: `marker` is one of `cells`.
  [[nodiscard]] static Shape from_cells(const std::vector<Cell>& cells, Cell marker);
  /// The n-by-n square with the marker at its centre (for even n, the centre's south-west cell).
  [[nodiscard]] static Shape square(int n);
  /// The w-by-h rectangle with the marker at its centre (south-west of centre for even sizes).
  [[nodiscard]] static Shape rectangle(int w, int h);

  [[nodiscard]] bool bounded() const { return bounded_; }
  /// True when `c` is a target cell.
  [[nodiscard]] bool contains(Cell c) const { return !bounded_ || mask_.get(c) != 0; }
  /// The target cells, sorted by (y, x); empty for the unbounded target.
  [[nodiscard]] const std::vector<Cell>& cells() const { return cells_; }
  /// Number of target cells, counting the marker; 0 for the unbounded target.
  [[nodiscard]] std::int64_t size() const { return static_cast<std::int64_t>(cells_.size()); }
  /// The bounding box of the target cells (empty for the unbounded target).
  [[nodiscard]] Box bounds() const { return bounds_; }
  /// The marker cell, always the origin.
  [[nodiscard]] static constexpr Cell marker() { return Cell{0, 0}; }

 private:
  bool bounded_ = true;
  std::vector<Cell> cells_;
  Box bounds_;
  lattice::Grid<std::uint8_t> mask_{0};
};

}  // namespace swarmbuild::shape
