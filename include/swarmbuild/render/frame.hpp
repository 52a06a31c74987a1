#pragma once
/// \file
/// One moment of a run as the pictures show it (Figs. 5-7): where every robot is and what it is
/// doing, how many blocks are placed, and each block side's state (Fig. 6). Frames come from a
/// recorded trace (trace_player.hpp), so a picture drawn during a run and one drawn from a trace
/// file months later are the same picture.

#include <array>
#include <cstdint>
#include <vector>

#include "swarmbuild/lattice/cell.hpp"
#include "swarmbuild/world/world.hpp"

namespace swarmbuild::render {

/// What a picture needs to know about one robot.
struct RobotMark {
  lattice::Cell pos{0, 0};
  world::RobotPhase phase = world::RobotPhase::outside;
  bool carrying = false;
  /// On the lattice (drawn); false while it is off the grid fetching its next block (L = 0).
  bool on_grid = false;
  friend bool operator==(const RobotMark&, const RobotMark&) = default;
};

/// The state of a run at the end of one step (frame 0: before the first step).
struct Frame {
  std::int64_t step = 0;
  /// Blocks placed so far: the first `blocks` entries of the trace's placement list.
  std::size_t blocks = 0;
  /// Of those, the ones taken out again (§7; Trace::shows tells which).
  std::size_t removed = 0;
  /// Blocks in the structure.
  [[nodiscard]] std::size_t in_structure() const { return blocks - removed; }
  std::vector<RobotMark> robots;
  /// Side states of the placed blocks, indexed by block then lattice::Dir (empty for inert runs).
  std::vector<std::array<world::SideState, 4>> sides;
  /// Sites where a robot could attach now (Fig. 11's "available sites").
  std::int32_t available_sites = 0;
  /// Working robots holding a block (not idle ones), as the series' robots_carrying counts them.
  [[nodiscard]] std::int64_t carrying() const {
    std::int64_t n = 0;
    for (const RobotMark& r : robots) n += r.carrying && r.phase != world::RobotPhase::idle ? 1 : 0;
    return n;
  }
};

/// The robot marks of a live world, for recording and for tests.
[[nodiscard]] std::vector<RobotMark> robot_marks(const world::World& w);

}  // namespace swarmbuild::render
