#pragma once
/// \file
/// Checks a recorded trace against the world it came from (docs/visualisation.md, "What a trace
/// records"): a FrameTape observes a run beside the TraceRecorder and keeps, at every frame, what
/// the world itself holds (its blocks, robots, side states, sites, counters and target);
/// trace_mismatches() plays the trace back and names every frame where a picture would differ.
/// The tests, the combination tests and the run fuzzer use it on every feature that changes the
/// structure or the robots.

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "swarmbuild/render/frame.hpp"
#include "swarmbuild/render/trace.hpp"
#include "swarmbuild/sim/observer.hpp"

namespace swarmbuild::render {

/// The world at the end of one step, read from the world itself.
struct WorldFrame {
  std::int64_t step = 0;
  /// The cells of the blocks in the structure, by block id (removed ones left out).
  std::vector<std::pair<std::uint32_t, lattice::Cell>> blocks;
  std::vector<RobotMark> robots;
  /// The side states of the blocks in `blocks`, in the same order (empty without side states).
  std::vector<std::array<world::SideState, 4>> sides;
  /// The algorithm's sites() now (0 in a disassembly), as Fig. 11 counts them.
  std::int32_t sites = 0;
  std::int64_t messages_in_flight = 0;
  std::int64_t give_ups = 0;
  /// The target that holds now: its cell count (0 unbounded) and its goal.
  std::int64_t target_cells = 0;
  std::int64_t goal_blocks = 0;
};

/// Records a WorldFrame at the start, after every step, and (over the last one) at the end, as
/// the TraceRecorder records its frames.
class FrameTape final : public sim::Observer {
 public:
  void on_start(const world::Scenario& sc, const world::World& w) override;
  void on_step(const world::Scenario& sc, const world::World& w) override;
  void on_finish(const world::Scenario& sc, const world::World& w) override;
  [[nodiscard]] const std::vector<WorldFrame>& frames() const { return frames_; }

 private:
  [[nodiscard]] static WorldFrame capture(const world::Scenario& sc, const world::World& w);
  std::vector<WorldFrame> frames_;
};

/// Every difference between trace `t` played back and the world frames `truth`, at most
/// `max_reports` of them, each one line naming the frame ("frame 17: block 12 at (3, 4) shown
/// but not in the world"); empty when every frame agrees. Side states are compared only when the
/// trace holds them.
[[nodiscard]] std::vector<std::string> trace_mismatches(const Trace& t, std::span<const WorldFrame> truth,
                                                        std::size_t max_reports = 10);

}  // namespace swarmbuild::render
