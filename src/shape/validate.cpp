#include "swarmbuild/shape/validate.hpp"

#include <fmt/format.h>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace swarmbuild::shape {

namespace {

constexpr std::uint8_t kTarget = 1;
constexpr std::uint8_t kSeen = 2;

/// The target's bounding box grown by one empty cell on every side, one byte per cell: the
/// margin connects every outside cell, so one flood fill from a corner finds the outside.
class Raster {
 public:
  explicit Raster(const Shape& s) {
    const Box b = s.bounds().grown(1);
    origin_ = b.min;
    width_ = b.width();
    height_ = b.height();
    flags_.assign(static_cast<std::size_t>(width_ * height_), 0);
    for (const Cell c : s.cells()) flags_[index(c)] = kTarget;
  }

  [[nodiscard]] std::int64_t width() const { return width_; }
  [[nodiscard]] std::int64_t height() const { return height_; }
  [[nodiscard]] std::size_t size() const { return flags_.size(); }
  [[nodiscard]] std::size_t index(Cell c) const {
    return static_cast<std::size_t>((std::int64_t{c.y} - origin_.y) * width_ + (std::int64_t{c.x} - origin_.x));
  }
  [[nodiscard]] Cell cell(std::size_t i) const {
    const auto k = static_cast<std::int64_t>(i);
    return Cell{static_cast<std::int32_t>(origin_.x + k % width_), static_cast<std::int32_t>(origin_.y + k / width_)};
  }
  [[nodiscard]] bool target(std::size_t i) const { return (flags_[i] & kTarget) != 0; }
  [[nodiscard]] bool seen(std::size_t i) const { return (flags_[i] & kSeen) != 0; }

  /// Marks every cell 4-connected to `start` with the same target flag as `start` as seen, and
  /// returns how many were newly marked.
  std::int64_t fill(std::size_t start) {
    const bool want = target(start);
    std::int64_t count = 0;
    stack_.clear();
    stack_.push_back(static_cast<std::uint32_t>(start));
    flags_[start] |= kSeen;
    while (!stack_.empty()) {
      const std::size_t i = stack_.back();
      stack_.pop_back();
      ++count;
      const auto k = static_cast<std::int64_t>(i);
      const std::int64_t x = k % width_;
      const std::int64_t y = k / width_;
      // visit the four neighbours that stay inside the raster
      const auto visit = [&](std::size_t j) {
        if (!seen(j) && target(j) == want) {
          flags_[j] |= kSeen;
          stack_.push_back(static_cast<std::uint32_t>(j));
        }
      };
      if (x > 0) visit(i - 1);
      if (x + 1 < width_) visit(i + 1);
      if (y > 0) visit(i - static_cast<std::size_t>(width_));
      if (y + 1 < height_) visit(i + static_cast<std::size_t>(width_));
    }
    return count;
  }

 private:
  Cell origin_;
  std::int64_t width_ = 0;
  std::int64_t height_ = 0;
  std::vector<std::uint8_t> flags_;
  std::vector<std::uint32_t> stack_;  // at most 4098 * 4098 cells, so 32-bit indices suffice
};

/// Calls `f(i)` for every raster index, north row first, west to east within a row.
template <typename F>
void scan_north_to_south(const Raster& r, F f) {
  for (std::int64_t y = r.height() - 1; y >= 0; --y)
    for (std::int64_t x = 0; x < r.width(); ++x) f(static_cast<std::size_t>(y * r.width() + x));
}

}  // namespace

std::vector<Problem> validate(const Shape& s) {
  std::vector<Problem> problems;
  if (!s.bounded()) return problems;
  if (s.size() == 0) {
    problems.push_back({"target has no cells", {}, Problem::Kind::empty});
    return problems;
  }

  // size limits: a box beyond kMaxExtent is not rasterised at all
  const Box b = s.bounds();
  if (s.size() > kMaxCells)
    problems.push_back({fmt::format("target has {} cells, more than the limit of {}", s.size(), kMaxCells),
                        {},
                        Problem::Kind::too_large});
  if (b.width() > kMaxExtent || b.height() > kMaxExtent) {
    problems.push_back(
        {fmt::format("target's bounding box is {} by {} cells, more than the limit of {} in width or height", b.width(),
                     b.height(), kMaxExtent),
         {},
         Problem::Kind::too_large});
    return problems;
  }

  Raster r(s);
  const Cell marker = Shape::marker();
  const bool has_marker = b.contains(marker) && r.target(r.index(marker));
  if (!has_marker) problems.push_back({"the marker cell (0, 0) is not a target cell", {}, Problem::Kind::no_marker});

  // connectivity: flood the marker's component, then name one cell of every other component
  if (has_marker) r.fill(r.index(marker));
  Problem cut_off{"target is not connected: cell is cut off from the marker", {}, Problem::Kind::disconnected};
  scan_north_to_south(r, [&](std::size_t i) {
    if (r.target(i) && !r.seen(i)) {
      cut_off.where.push_back(r.cell(i));
      r.fill(i);
    }
  });
  if (!cut_off.where.empty()) problems.push_back(std::move(cut_off));

  // holes: flood the outside from a margin corner; every empty region left unseen is enclosed
  r.fill(0);
  scan_north_to_south(r, [&](std::size_t i) {
    if (!r.target(i) && !r.seen(i)) {
      const Cell first = r.cell(i);
      const std::int64_t n = r.fill(i);
      problems.push_back(
          {fmt::format("hole: {} empty cell{} enclosed by the target, unreachable by robots", n, n == 1 ? "" : "s"),
           {first},
           Problem::Kind::hole});
    }
  });

  // gaps: an empty cell of the box whose two neighbours along a row, or along a column, are both target
  const auto target_at = [&](Cell c) { return r.target(r.index(c)); };
  scan_north_to_south(r, [&](std::size_t i) {
    const Cell c = r.cell(i);
    if (r.target(i) || !b.contains(c)) return;
    const bool row =
        target_at(lattice::neighbour(c, lattice::Dir::west)) && target_at(lattice::neighbour(c, lattice::Dir::east));
    const bool column =
        target_at(lattice::neighbour(c, lattice::Dir::south)) && target_at(lattice::neighbour(c, lattice::Dir::north));
    if (!row && !column) return;
    const char* along = row && column ? "its row and its column" : (row ? "its row" : "its column");
    problems.push_back(
        {fmt::format("gap one cell wide: empty cell between target cells along {}", along), {c}, Problem::Kind::gap});
  });
  return problems;
}

}  // namespace swarmbuild::shape
