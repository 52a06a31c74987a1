#include "swarmbuild/algorithms/inert.hpp"

#include <algorithm>

namespace swarmbuild::algorithms::inert {

Decision decide(const LocalView& view, Dir heading, Memory& memory) {
  const Corner corner = corner_at(view, heading);
  // attach at a right corner, or at a left corner that follows a left corner
  const bool site = corner == Corner::right || (corner == Corner::left && memory.passed_left_corner);
  if (site && !view.here_fenced_out()) return Decision::attach;
  // otherwise remember passing a left corner and keep following the perimeter
  if (corner == Corner::left) memory.passed_left_corner = true;
  return Decision::move;
}

std::vector<Cell> permissible_sites(const world::Scenario& sc, const world::World& w) {
  std::vector<Cell> out;
  if (w.block_count() == 0) return out;
  // start below the lowest, then leftmost, block, heading east with the structure on the left
  Cell low = w.block_cells().front();
  for (const Cell c : w.block_cells())
    if (c.y < low.y || (c.y == low.y && c.x < low.x)) low = c;
  const Cell start = lattice::neighbour(low, Dir::south);
  // one counter-clockwise tour of the outer perimeter, noting each corner
  struct Seen {
    Cell cell;
    Corner corner;
    bool fenced_out;
  };
  std::vector<Seen> corners;
  Cell p = start;
  Dir heading = Dir::east;
  const std::size_t limit = 8 * w.block_count() + 16;
  for (std::size_t i = 0; i < limit; ++i) {
    const LocalView v = look(sc, w, p);
    const Corner c = corner_at(v, heading);
    if (c != Corner::none) corners.push_back({p, c, v.here_fenced_out()});
    const Dir d = perimeter_move(v, heading);
    p = lattice::neighbour(p, d);
    heading = d;
    if (p == start && heading == Dir::east) break;
  }
  // right corners always; left corners right after a left corner
  for (std::size_t i = 0; i < corners.size(); ++i) {
    const Seen& c = corners[i];
    const Seen& prev = corners[(i + corners.size() - 1) % corners.size()];
    const bool ok = c.corner == Corner::right || prev.corner == Corner::left;
    if (ok && !c.fenced_out) out.push_back(c.cell);
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace swarmbuild::algorithms::inert
