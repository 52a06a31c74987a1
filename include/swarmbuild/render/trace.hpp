#pragma once
/// \file
/// The compact record of a whole run, from which every picture, panel, video and browser replay
/// is drawn (docs/visualisation.md, "Trace format"). Robots are stored as one code byte per robot
/// per step (a unit move, a jump, a change of phase), blocks and block side states as events, the
/// available-site count as deltas; the body is deflated. A trace file is the same bytes the HTML
/// viewer embeds, so the viewer opens either.

#include <cstdint>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "swarmbuild/lattice/cell.hpp"
#include "swarmbuild/lattice/grid.hpp"
#include "swarmbuild/shape/shape.hpp"
#include "swarmbuild/world/world.hpp"

namespace swarmbuild::render {

/// The trace format's newest version; decode_trace() reads it and every older one: version 3
/// (before targets that take over during the run), version 2 (before the per-frame messages in
/// flight and give-ups) and version 1 (before removals: its robot state bytes are read into
/// version 2's layout). encode_trace() writes the oldest version that holds what a trace has, so
/// a trace of a run with one target is the version 3 file it always was.
inline constexpr int kTraceVersion = 4;

/// A block attached during the run (the marker is block 0, frame 0, no robot), by world id.
struct BlockEvent {
  std::int64_t frame = 0;  ///< the first frame that shows it
  lattice::Cell cell{0, 0};
  std::int32_t robot = -1;    ///< who attached it; -1 for the marker and a disassembly's blocks
  std::int64_t removed = -1;  ///< the first frame that no longer shows it (§7); -1: never removed
  friend bool operator==(const BlockEvent&, const BlockEvent&) = default;
};

/// A block side taking a new state (Fig. 6); a new block's four sides appear as events too.
struct SideEvent {
  std::int64_t frame = 0;
  std::uint32_t block = 0;
  lattice::Dir dir = lattice::Dir::east;
  world::SideState state = world::SideState::open;
  friend bool operator==(const SideEvent&, const SideEvent&) = default;
};

/// A target taking over during the run (then_shape, docs/reuse.md): from frame `frame` on, the
/// run builds `target`, which holds `goal_blocks` blocks (marker included) when complete.
struct Retarget {
  std::int64_t frame = 0;
  shape::Shape target = shape::Shape::unbounded();
  std::int64_t goal_blocks = 0;
};

/// Robot stream codes: the low three bits move the robot, bit 3 says a state byte follows.
namespace robot_code {
inline constexpr std::uint8_t kStay = 0;  ///< 1..4: one cell east, north, west, south
inline constexpr std::uint8_t kJump = 5;  ///< followed by zigzag varints x, y (absolute)
inline constexpr std::uint8_t kMoveMask = 7;
inline constexpr std::uint8_t kState = 8;  ///< followed by a state byte (below)
}  // namespace robot_code

/// A robot's state byte: phase | carrying << 4 | on_grid << 5 (version 1: phase | carrying << 3
/// | on_grid << 4, with phases up to idle).
namespace robot_state {
inline constexpr std::uint8_t kPhaseMask = 15;
inline constexpr std::uint8_t kCarrying = 16;
inline constexpr std::uint8_t kOnGrid = 32;
}  // namespace robot_state

/// A recorded run. Frame f is the world after f steps; there are `frames` of them.
struct Trace {
  /// What was built and how: {"name", "params", "summary"} (the run's JSON summary).
  nlohmann::json info = nlohmann::json::object();
  shape::Shape target = shape::Shape::unbounded();
  std::vector<lattice::Cell> caches;
  std::int32_t robot_count = 0;
  std::int64_t frames = 0;
  /// The box pictures show by default: the target (or final structure) and a margin.
  lattice::Box view;
  /// Blocks a completed run holds (marker included).
  std::int64_t goal_blocks = 0;
  /// Block side states were recorded (communicative blocks).
  bool has_sides = false;
  /// Blocks in placement order.
  std::vector<BlockEvent> blocks;
  /// Side state changes, in frame order.
  std::vector<SideEvent> sides;
  /// Available sites at each frame.
  std::vector<std::int32_t> sites;
  /// Robot codes, frame after frame, robot after robot (see robot_code).
  std::vector<std::uint8_t> robot_stream;

  /// Some block was removed during the run (§7).
  bool has_removals = false;

  /// Block-to-block messages not yet delivered, and give-ups so far (§4.1), at each frame, as
  /// experiments::SeriesRecorder counts them. Version 3; empty in a trace read from version 1 or 2.
  std::vector<std::int64_t> messages_in_flight;
  std::vector<std::int64_t> give_ups;

  /// The targets that took over during the run, in frame order (version 4; none before).
  std::vector<Retarget> retargets;

  /// The target the run was building at frame `f`: `target`, or the last retarget at or before f.
  [[nodiscard]] const shape::Shape& target_at(std::int64_t f) const {
    const shape::Shape* s = &target;
    for (const Retarget& r : retargets)
      if (r.frame <= f) s = &r.target;
    return *s;
  }
  /// The blocks a completed structure holds at frame `f` (goal_blocks, or a retarget's).
  [[nodiscard]] std::int64_t goal_at(std::int64_t f) const {
    std::int64_t g = goal_blocks;
    for (const Retarget& r : retargets)
      if (r.frame <= f) g = r.goal_blocks;
    return g;
  }

  /// The trace holds messages_in_flight and give_ups (version 3 on).
  [[nodiscard]] bool has_counts() const { return !messages_in_flight.empty(); }

  /// The step of the last frame (the run's step count).
  [[nodiscard]] std::int64_t last_step() const { return frames - 1; }
  /// Block `b` is in the structure at frame `f`.
  [[nodiscard]] bool shows(std::size_t b, std::int64_t f) const {
    return blocks[b].frame <= f && (blocks[b].removed < 0 || f < blocks[b].removed);
  }
};

/// Thrown by decode_trace() on bytes that are not a valid trace; what() says why.
class TraceError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The trace as file bytes: "SWBTRACE", version, header JSON, deflated body. A trace without
/// message counts (read from version 1 or 2) is written as version 2, which lacks them too.
/// Precondition: with message counts, one of each per frame.
[[nodiscard]] std::string encode_trace(const Trace& t);

/// Reads bytes written by encode_trace(). Throws TraceError (naming `where`) when they are not.
[[nodiscard]] Trace decode_trace(std::string_view bytes, const std::string& where = "trace");

/// Reads and decodes a trace file. Throws TraceError when it cannot be read or decoded.
[[nodiscard]] Trace read_trace_file(const std::string& path);

}  // namespace swarmbuild::render
