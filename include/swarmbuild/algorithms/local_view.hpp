#pragma once
/// \file
/// What a robot senses (§3): the 3x3 neighbourhood around it: blocks, other robots, and the
/// fence of a fenced build. Controllers decide from this alone, never from the world's arrays.

#include <cstdint>

#include "swarmbuild/lattice/cell.hpp"
#include "swarmbuild/world/world.hpp"

namespace swarmbuild::algorithms {

using lattice::Cell;
using lattice::Dir;

/// The robot's local view, relative to its own cell, in one word that travels in a register:
/// three bits a cell (block, robot, cache: the world's occupancy flags as they are) for the 3x3
/// block, then a bit a cell for the fence.
class LocalView {
 public:
  /// Bit for offset (ox, oy), each in {-1, 0, 1}, in a 9-bit mask of cells.
  [[nodiscard]] static constexpr std::uint16_t bit(int ox, int oy) {
    return static_cast<std::uint16_t>(1U << cell(ox, oy));
  }
  /// A view from the packed cells of lattice::Grid::packed3x3 (bit 0 block, bit 1 robot, bit 2
  /// cache, three bits a cell); the robot's own cell's robot and cache bits are dropped.
  [[nodiscard]] static LocalView from_packed(std::uint32_t packed) {
    LocalView v;
    v.bits_ = packed & ~(std::uint64_t{6} << (3 * cell(0, 0)));
    return v;
  }
  void set_block(int ox, int oy) { bits_ |= std::uint64_t{1} << (3 * cell(ox, oy)); }
  void set_robot(int ox, int oy) { bits_ |= std::uint64_t{2} << (3 * cell(ox, oy)); }
  void set_fenced_out(int ox, int oy) { bits_ |= std::uint64_t{1} << (kFence + cell(ox, oy)); }

  [[nodiscard]] bool block(int ox, int oy) const { return ((bits_ >> (3 * cell(ox, oy))) & 1U) != 0; }
  /// Another robot, or a cache: an obstacle that is not part of the structure.
  [[nodiscard]] bool robot(int ox, int oy) const { return ((bits_ >> (3 * cell(ox, oy))) & 6U) != 0; }
  [[nodiscard]] bool fenced_out(int ox, int oy) const { return ((bits_ >> (kFence + cell(ox, oy))) & 1U) != 0; }
  /// A block one step in direction `d`.
  [[nodiscard]] bool block(Dir d) const { return block(lattice::dx(d), lattice::dy(d)); }
  [[nodiscard]] bool robot(Dir d) const { return robot(lattice::dx(d), lattice::dy(d)); }
  /// Nothing at all one step in direction `d`: the robot can move there.
  [[nodiscard]] bool free(Dir d) const { return ((bits_ >> (3 * cell(lattice::dx(d), lattice::dy(d)))) & 7U) == 0; }
  /// A block at the diagonal reached by one step in `a` then one in `b`.
  [[nodiscard]] bool block(Dir a, Dir b) const {
    return block(lattice::dx(a) + lattice::dx(b), lattice::dy(a) + lattice::dy(b));
  }
  /// The four sides as 4 bits, bit index(d) set when a block lies one step in direction d.
  [[nodiscard]] unsigned side_blocks() const {
    return static_cast<unsigned>(((bits_ >> kEast) & 1U) | ((bits_ >> (kNorth - 1)) & 2U) |
                                 ((bits_ >> (kWest - 2)) & 4U) | ((bits_ << (3 - kSouth)) & 8U));
  }
  /// A block anywhere in the 3x3 (a robot rounding a convex corner touches it only diagonally).
  [[nodiscard]] bool sees_block() const { return (bits_ & kBlockBits) != 0; }
  /// The robot's own cell lies outside the fence (no attachment there).
  [[nodiscard]] bool here_fenced_out() const { return fenced_out(0, 0); }
  /// Touches the structure: a block on at least one of the four sides.
  [[nodiscard]] bool touches_structure() const {
    return (bits_ & ((std::uint64_t{1} << kEast) | (std::uint64_t{1} << kNorth) | (std::uint64_t{1} << kWest) |
                     (std::uint64_t{1} << kSouth))) != 0;
  }

 private:
  [[nodiscard]] static constexpr int cell(int ox, int oy) { return (ox + 1) + 3 * (oy + 1); }
  // the block bit of each side's cell
  static constexpr int kEast = 3 * 5;   // cell(1, 0)
  static constexpr int kNorth = 3 * 7;  // cell(0, 1)
  static constexpr int kWest = 3 * 3;   // cell(-1, 0)
  static constexpr int kSouth = 3 * 1;  // cell(0, -1)
  static constexpr int kFence = 32;
  /// The block bit of each of the nine cells.
  static constexpr std::uint64_t kBlockBits = 0b001001001'001001001'001001001;
  std::uint64_t bits_ = 0;
};

namespace detail {
/// Marks the cells of the view at `p` that lie outside the target (the fence of a fenced build).
void add_fence(const world::Scenario& sc, Cell p, LocalView& v);
}  // namespace detail

/// The view of a robot at `p`: blocks, robots and caches (both obstacles), and, when
/// `sense_target` (an algorithm whose robots sense the target's edge, like Algorithm 1's fence
/// on a finite target), the cells outside the target. The one place where the world becomes a
/// robot's senses. Inline: it is the innermost call of every robot's step (docs/performance.md).
[[nodiscard]] [[gnu::always_inline]] inline LocalView look(const world::Scenario& sc, const world::World& w, Cell p,
                                                           bool sense_target) {
  // the 3x3 block of the occupancy layer, three flag bits a cell, in one read without branches
  static_assert(world::World::kBlockFlag == 1 && world::World::kRobotFlag == 2 && world::World::kCacheFlag == 4);
  LocalView v = LocalView::from_packed(w.packed3x3(p));
  if (sense_target) detail::add_fence(sc, p, v);
  return v;
}

/// look() for a robot on the grid, from its slot: the world keeps the 3x3 of every robot with a
/// slot in storage, so no index is worked out and no bound is checked.
[[nodiscard]] [[gnu::always_inline]] inline LocalView look(const world::Scenario& sc, const world::World& w,
                                                           const world::Robot& r, bool sense_target) {
  LocalView v = LocalView::from_packed(w.packed3x3(r));
  if (sense_target) detail::add_fence(sc, r.pos, v);
  return v;
}

}  // namespace swarmbuild::algorithms
