#pragma once
/// \file
/// Records a run into a Trace as it happens (an Observer: the core knows nothing of pictures).

#include <cstdint>
#include <vector>

#include "swarmbuild/algorithms/algorithm.hpp"
#include "swarmbuild/render/frame.hpp"
#include "swarmbuild/render/trace.hpp"
#include "swarmbuild/sim/observer.hpp"

namespace swarmbuild::render {

/// Builds the trace of one run. Attach it to experiments::run(), then call finish().
///
/// It is fed by the events the world applies (docs/visualisation.md, "What a trace records"):
/// each block comes from its on_attach, each removal from its on_remove, each new target from
/// on_target_changed, so it cannot count blocks otherwise than the world does. Trace blocks are
/// world block ids: block b of the trace is the world's block b.
class TraceRecorder final : public sim::Observer {
 public:
  void on_start(const world::Scenario& sc, const world::World& w) override;
  void on_attach(const world::Scenario& sc, const world::World& w, world::RobotId robot, lattice::Cell cell) override;
  void on_remove(const world::Scenario& sc, const world::World& w, world::RobotId robot, world::BlockId block,
                 lattice::Cell cell) override;
  void on_target_changed(const world::Scenario& next, const world::World& w) override;
  void on_step(const world::Scenario& sc, const world::World& w) override;
  void on_finish(const world::Scenario& sc, const world::World& w) override;

  /// The trace so far, with `name` and the run's JSON `summary` added. Precondition: the run
  /// has finished.
  [[nodiscard]] Trace finish(const std::string& name, const nlohmann::json& summary) const;
  /// The trace so far (for tests that stop a run part-way).
  [[nodiscard]] const Trace& trace() const { return trace_; }

 private:
  /// The run's algorithm, looked up once in on_start.
  const algorithms::Algorithm* alg_ = nullptr;
  void record_frame(const world::Scenario& sc, const world::World& w);
  void record_robots(const world::World& w);
  void record_blocks(const world::World& w);
  void record_sides(const world::Scenario& sc, const world::World& w, std::size_t first_new, bool changed, bool afresh);
  /// The target the run builds now (the first, or the last that took over).
  [[nodiscard]] const shape::Shape& target() const;
  /// Every empty cell of the target now that touches the structure, as the frontier.
  void rebuild_frontier(const world::World& w);
  void record_sites(const world::Scenario& sc, const world::World& w, bool changed);
  void record_counts(const world::World& w);
  void diff_side(const world::World& w, std::uint32_t b);
  void touch(std::uint32_t b);
  void frontier_add(lattice::Cell c);
  void frontier_remove(lattice::Cell c);

  Trace trace_;
  /// Robots as a decoder of the stream sees them after the last frame, and the frame before.
  std::vector<RobotMark> last_robots_;
  std::vector<RobotMark> before_last_robots_;
  std::size_t last_frame_offset_ = 0;
  /// A block attached since the last frame, as its on_attach told it.
  struct Attached {
    std::uint32_t block = 0;
    lattice::Cell cell{0, 0};
    std::int32_t robot = -1;
  };
  std::vector<Attached> attached_;
  /// Blocks removed since the last frame (world ids).
  std::vector<std::uint32_t> removed_;
  /// Something other than attachments and messages changed the structure or the target since the
  /// last frame (a removal, a new target): sides and sites are looked at afresh.
  bool reshaped_ = false;
  /// The world was repairing at the last frame (§7.2 relearns side states by fiat).
  bool was_repairing_ = false;
  /// Side states as last recorded (0xff: not yet recorded).
  std::vector<std::array<std::uint8_t, 4>> last_sides_;
  /// Blocks whose sides may have changed this step, and those messages were travelling to.
  std::vector<std::uint32_t> touched_;
  std::vector<std::uint8_t> touched_mark_;
  std::vector<std::uint32_t> in_flight_;
  world::Counters last_counters_{};
  /// Empty target cells that touch the structure: the candidates for available sites.
  std::vector<lattice::Cell> frontier_;
  lattice::Grid<std::int32_t> frontier_index_{-1};
};

}  // namespace swarmbuild::render
