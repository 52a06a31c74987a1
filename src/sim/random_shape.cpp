#include "swarmbuild/sim/random_shape.hpp"

#include <algorithm>
#include <unordered_set>
#include <vector>

#include "swarmbuild/shape/validate.hpp"
#include "swarmbuild/world/rng.hpp"

namespace swarmbuild::sim {

using lattice::Cell;
using shape::Problem;

namespace {

int pick(world::Rng& rng, int lo, int hi) {
  return lo + static_cast<int>(rng.below(static_cast<std::uint32_t>(hi - lo + 1)));
}

void add_rect(std::unordered_set<Cell>& cells, Cell sw, int w, int h) {
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) cells.insert(Cell{sw.x + x, sw.y + y});
}

/// Overlapping rectangles, each touching the ones before it.
std::unordered_set<Cell> blobs(world::Rng& rng, int size) {
  std::unordered_set<Cell> cells;
  std::vector<Cell> list;
  while (static_cast<int>(cells.size()) < size) {
    const int w = pick(rng, 1, std::clamp(size / 6, 2, 12));
    const int h = pick(rng, 1, std::clamp(size / 6, 2, 12));
    Cell anchor{0, 0};
    if (!list.empty()) anchor = list[rng.below(static_cast<std::uint32_t>(list.size()))];
    const Cell sw{anchor.x - pick(rng, 0, w - 1), anchor.y - pick(rng, 0, h - 1)};
    add_rect(cells, sw, w, h);
    list.assign(cells.begin(), cells.end());
    std::sort(list.begin(), list.end());
  }
  return cells;
}

/// A two-wide brush walking the lattice in straight runs with turns: corridors, combs, spirals.
std::unordered_set<Cell> corridors(world::Rng& rng, int size) {
  std::unordered_set<Cell> cells;
  Cell p{0, 0};
  int dir = static_cast<int>(rng.below(4));
  const int dxs[4] = {1, 0, -1, 0};
  const int dys[4] = {0, 1, 0, -1};
  while (static_cast<int>(cells.size()) < size) {
    const int run = pick(rng, 2, 9);
    for (int i = 0; i < run && static_cast<int>(cells.size()) < size; ++i) {
      add_rect(cells, p, 2, 2);
      p = Cell{p.x + dxs[dir], p.y + dys[dir]};
    }
    // turn left or right, now and then start a branch from an earlier cell
    dir = (dir + (rng.below(2) == 0 ? 1 : 3)) % 4;
    if (rng.below(5) == 0) {
      std::vector<Cell> list(cells.begin(), cells.end());
      std::sort(list.begin(), list.end());
      p = list[rng.below(static_cast<std::uint32_t>(list.size()))];
    }
  }
  return cells;
}

}  // namespace

Shape repaired(const Shape& s) {
  std::unordered_set<Cell> cells(s.cells().begin(), s.cells().end());
  for (int round = 0; round < 10000; ++round) {
    const Shape current = Shape::from_cells(std::vector<Cell>(cells.begin(), cells.end()), Cell{0, 0});
    bool changed = false;
    for (const Problem& p : shape::validate(current)) {
      // fill holes (flood from the named cell) and close one-cell gaps
      if (p.kind == Problem::Kind::hole) {
        std::vector<Cell> stack(p.where.begin(), p.where.end());
        while (!stack.empty()) {
          const Cell c = stack.back();
          stack.pop_back();
          if (!cells.insert(c).second) continue;
          changed = true;
          for (const lattice::Dir d : lattice::kAllDirs) {
            const Cell n = lattice::neighbour(c, d);
            if (!cells.count(n)) stack.push_back(n);
          }
        }
      } else {
        for (const Cell c : p.where) changed = cells.insert(c).second || changed;
      }
    }
    if (!changed) return current;
  }
  return Shape::from_cells(std::vector<Cell>(cells.begin(), cells.end()), Cell{0, 0});
}

Shape random_shape(world::Rng& rng, int size, RandomFamily family) {
  size = std::max(1, size);
  if (family == RandomFamily::mixed) family = rng.below(2) == 0 ? RandomFamily::blobs : RandomFamily::corridors;
  Shape fixed;
  // every stroke touches the cells before it, so the repaired shape is valid; check anyway
  do {
    const std::unordered_set<Cell> raw = family == RandomFamily::blobs ? blobs(rng, size) : corridors(rng, size);
    fixed = repaired(Shape::from_cells(std::vector<Cell>(raw.begin(), raw.end()), Cell{0, 0}));
  } while (!shape::validate(fixed).empty());
  // the marker at a random target cell
  const Cell marker = fixed.cells()[rng.below(static_cast<std::uint32_t>(fixed.cells().size()))];
  return Shape::from_cells(fixed.cells(), marker);
}

}  // namespace swarmbuild::sim
