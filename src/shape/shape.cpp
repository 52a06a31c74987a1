#include "swarmbuild/shape/shape.hpp"

#include <algorithm>

namespace swarmbuild::shape {

Shape Shape::unbounded() {
  Shape s;
  s.bounded_ = false;
  return s;
}

Shape Shape::from_cells(const std::vector<Cell>& cells, Cell marker) {
  Shape s;
  s.cells_.reserve(cells.size());
  for (const Cell c : cells) s.cells_.push_back(Cell{c.x - marker.x, c.y - marker.y});
  // sort by row then column (rectangles and grids come sorted already), and merge duplicates
  const auto row_major = [](Cell a, Cell b) { return a.y != b.y ? a.y < b.y : a.x < b.x; };
  if (!std::is_sorted(s.cells_.begin(), s.cells_.end(), row_major))
    std::sort(s.cells_.begin(), s.cells_.end(), row_major);
  s.cells_.erase(std::unique(s.cells_.begin(), s.cells_.end()), s.cells_.end());
  for (const Cell c : s.cells_) s.bounds_.include(c);
  s.mask_.reserve(s.bounds_);
  for (const Cell c : s.cells_) s.mask_.set(c, 1);
  return s;
}

Shape Shape::rectangle(int w, int h) {
  std::vector<Cell> cells;
  cells.reserve(static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) cells.push_back(Cell{x, y});
  return from_cells(cells, Cell{(w - 1) / 2, (h - 1) / 2});
}

Shape Shape::square(int n) { return rectangle(n, n); }

}  // namespace swarmbuild::shape
