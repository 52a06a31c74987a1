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

/// The robot's local view, relative to its own cell: one word, three 9-bit masks (blocks,
/// robots and other obstacles, the fence), so it travels in a register.
class LocalView {
 public:
  /// Bit for offset (ox, oy), each in {-1, 0, 1}, within one mask.
  [[nodiscard]] static constexpr std::uint16_t bit(int ox, int oy) {
    return static_cast<std::uint16_t>(1U << ((ox + 1) + 3 * (oy + 1)));
  }
  void set_block(int ox, int oy) { bits_ |= std::uint32_t{bit(ox, oy)} << kBlocks; }
  void set_robot(int ox, int oy) { bits_ |= std::uint32_t{bit(ox, oy)} << kRobots; }
  void set_fenced_out(int ox, int oy) { bits_ |= std::uint32_t{bit(ox, oy)} << kFence; }
  /// Adds whole layers at once, one bit() per cell.
  void add_layers(std::uint16_t blocks, std::uint16_t robots) {
    bits_ |= (std::uint32_t{blocks} << kBlocks) | (std::uint32_t{robots} << kRobots);
  }

  [[nodiscard]] bool block(int ox, int oy) const { return (bits_ >> kBlocks & bit(ox, oy)) != 0; }
  [[nodiscard]] bool robot(int ox, int oy) const { return (bits_ >> kRobots & bit(ox, oy)) != 0; }
  [[nodiscard]] bool fenced_out(int ox, int oy) const { return (bits_ >> kFence & bit(ox, oy)) != 0; }
  /// A block one step in direction `d`.
  [[nodiscard]] bool block(Dir d) const { return block(lattice::dx(d), lattice::dy(d)); }
  [[nodiscard]] bool robot(Dir d) const { return robot(lattice::dx(d), lattice::dy(d)); }
  /// A block at the diagonal reached by one step in `a` then one in `b`.
  [[nodiscard]] bool block(Dir a, Dir b) const {
    return block(lattice::dx(a) + lattice::dx(b), lattice::dy(a) + lattice::dy(b));
  }
  /// The four sides as 4 bits, bit index(d) set when a block lies one step in direction d.
  [[nodiscard]] unsigned side_blocks() const {
    const std::uint32_t m = bits_ >> kBlocks;
    return ((m >> 5) & 1U) | (((m >> 7) & 1U) << 1) | (((m >> 3) & 1U) << 2) | (((m >> 1) & 1U) << 3);
  }
  /// The robot's own cell lies outside the fence (no attachment there).
  [[nodiscard]] bool here_fenced_out() const { return fenced_out(0, 0); }
  /// Touches the structure: a block on at least one of the four sides.
  [[nodiscard]] bool touches_structure() const {
    return (bits_ & (std::uint32_t{bit(1, 0) | bit(-1, 0) | bit(0, 1) | bit(0, -1)} << kBlocks)) != 0;
  }

 private:
  static constexpr int kBlocks = 0;
  static constexpr int kRobots = 10;
  static constexpr int kFence = 20;
  std::uint32_t bits_ = 0;
};

namespace detail {
/// Marks the cells of the view at `p` that lie outside the target (the fence of a fenced build).
void add_fence(const world::Scenario& sc, Cell p, LocalView& v);
}  // namespace detail

/// The view of a robot at `p`: blocks, robots and caches (both obstacles), and for inert
/// blocks on a finite target the fence. The one place where the world becomes a robot's senses.
/// Inline: it is the innermost call of every robot's step (docs/performance.md).
[[nodiscard]] [[gnu::always_inline]] inline LocalView look(const world::Scenario& sc, const world::World& w, Cell p) {
  LocalView v;
  // the 3x3 block of the occupancy layer as two bit masks, in one read without branches
  const auto m = w.occupancy().flags3x3(p, world::World::kBlockFlag, world::World::kRobotFlag | world::World::kCacheFlag);
  // the robot's own cell is not an obstacle to itself
  const unsigned obstacles = m.b & ~static_cast<unsigned>(LocalView::bit(0, 0));
  v.add_layers(static_cast<std::uint16_t>(m.a), static_cast<std::uint16_t>(obstacles));
  if (sc.params.algorithm == world::Algorithm::inert && sc.fenced()) detail::add_fence(sc, p, v);
  return v;
}

}  // namespace swarmbuild::algorithms
