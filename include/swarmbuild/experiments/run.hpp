#pragma once
/// \file
/// Running a scenario to its end: completion, the step bound, or stuck detection, with the
/// summary a researcher reads (and the CLI prints as JSON).

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "swarmbuild/algorithms/algorithm.hpp"

#include "swarmbuild/sim/observer.hpp"
#include "swarmbuild/world/world.hpp"

namespace swarmbuild::experiments {

using world::Scenario;
using world::World;

// clang-format off
// The results of a run, one row each: X(type, member, help). The Summary's members, the JSON
// summary's keys (beside every parameter) and the result columns of a sweep's results.csv are
// made from this list, in this order.
#define SWARMBUILD_RUN_RESULTS(X)                                                                          \
  X(bool, completed, "the structure holds every block of the target")                                     \
  X(bool, stuck, "the run could no longer progress (stuck_reason says why)")                              \
  X(std::int64_t, steps, "steps simulated")                                                               \
  X(std::int64_t, structure_blocks, "blocks in the structure at the end, marker included")                \
  X(std::int64_t, target_blocks, "blocks of the completed target, marker included")                       \
  X(std::int64_t, refused_attachments, "attachments the world refused (Fig. 2 or outside the target)")   \
  X(std::int64_t, messages_sent, "block-to-block messages sent")                                          \
  X(std::int64_t, give_ups, "times a robot gave up and left (§4.1)")                                      \
  X(std::int64_t, robot_moves, "cells moved by all robots")                                               \
  X(std::int64_t, robot_steps, "robot turns taken (robots on duty times steps)")                          \
  X(double, mean_perimeter_distance, "D: mean perimeter cells a robot travelled per block attached (§6.1)")
// clang-format on

/// The outcome of one run.
struct Summary {
#define SWARMBUILD_RESULT_MEMBER(type, member, help) type member{};
  SWARMBUILD_RUN_RESULTS(SWARMBUILD_RESULT_MEMBER)
#undef SWARMBUILD_RESULT_MEMBER
  std::string stuck_reason;
  /// Set when an observer ended the run (Observer::stop_reason).
  std::string stop_reason;
  /// What faults did (§8, docs/faults.md), all 0 without them. Not in the results table (so a
  /// sweep's results.csv keeps its columns); the JSON summary holds them as "faults".
  std::int64_t robots_failed = 0;
  std::int64_t transmissions = 0;  ///< link transmissions, data and acknowledgements
  std::int64_t messages_lost = 0;  ///< transmissions lost
  std::int64_t retransmissions = 0;
  std::int64_t blocks_failed = 0;  ///< blocks that fell silent (block_failure_rate)
  world::Params params;
  std::int64_t block_limit = 0;  ///< the scenario's, for an unbounded target
  // a disassembly (§7.1, Scenario::disassemble): the blocks at the start, taken out, left
  bool disassembly = false;
  std::int64_t initial_blocks = 0;
  std::int64_t removed_blocks = 0;
  std::int64_t remaining_blocks = 0;
  /// Removals the world refused (the block could not slide out).
  std::int64_t refused_removals = 0;
  // error correction (§7.2, Params::replace): faulty blocks replaced, and the blocks put back
  // where repairs had taken blocks out (removed_blocks counts those taken out)
  std::int64_t replaced_blocks = 0;
  std::int64_t rebuilt_blocks = 0;
  // reuse for another shape (Params::then_shape, docs/reuse.md): the blocks taken away when the
  // target changed (removed_blocks counts them too); of them, those the new target holds that had
  // to go (kept_out: a second piece of a row or column, or cut off from the marker; eroded: to
  // free a block no removal could reach)
  std::int64_t then_shape_removed_blocks = 0;
  std::int64_t then_shape_kept_out_blocks = 0;
  std::int64_t then_shape_eroded_blocks = 0;
};

/// One result field, for tables and documentation.
struct ResultInfo {
  std::string_view name;
  std::string_view type;  ///< "bool", "integer" or "number"
  std::string_view help;
};
[[nodiscard]] std::span<const ResultInfo> result_table();

/// Calls `f(info, member)` for every result of `s`, in table order.
template <class S, class F>
void for_each_result(S& s, F&& f) {
  std::size_t i = 0;
  const auto table = result_table();
#define SWARMBUILD_RESULT_VISIT(type, member, help) f(table[i++], s.member);
  SWARMBUILD_RUN_RESULTS(SWARMBUILD_RESULT_VISIT)
#undef SWARMBUILD_RESULT_VISIT
}

/// The result columns of results.csv, comma-separated, and one run's values for them
/// (booleans as 1/0, reals with six decimals).
[[nodiscard]] std::string result_csv_header();
[[nodiscard]] std::string result_csv(const Summary& s);

/// Steps the world until it completes, reaches max_steps, is stuck, or an observer asks it to
/// stop (Observer::stop_reason, asked after every step). RunLoop's steps, all at once.
[[nodiscard]] Summary run(const Scenario& sc, World& w, std::span<sim::Observer* const> observers = {});

/// The loop of run(), stepped by its caller a piece at a time (Python's World): the same
/// steps, stop conditions and summary as run(), however the steps are split.
class RunLoop {
 public:
  /// Starts the run (the observers' on_start). `sc`, `w` and the observers must outlive it.
  RunLoop(const Scenario& sc, World& w, std::span<sim::Observer* const> observers = {});
  /// Advances by at most `n` steps, fewer when the run ends (it completes, reaches max_steps, is
  /// stuck, or an observer stops it; then the observers' on_finish runs). Returns ended().
  bool advance(std::int64_t n);
  /// The run has ended: advance() does nothing more.
  [[nodiscard]] bool ended() const { return ended_; }
  /// The summary so far; once ended, the one run() returns.
  [[nodiscard]] Summary summary() const;

 private:
  void fill(Summary& s) const;
  void end();
  const Scenario& sc_;
  World& w_;
  std::vector<sim::Observer*> observers_;
  const algorithms::Algorithm& alg_;
  std::int64_t max_steps_;
  std::int64_t blocks_at_start_;
  Summary s_;
  bool ended_ = false;
};

/// Is the run stuck? Faults have made it unfinishable (w.faults.fatal: every robot has failed,
/// or a frozen robot stands on a cell still to be built; run() checks this after every step);
/// or no attachment for stall_window() steps in which no message was in flight
/// (World's quiet_steps: steps spent waiting for messages do not count); or, when no attachment was made for
/// 64 steps, nothing is in flight, no robot is attaching and the algorithm says it cannot
/// progress (Algorithm::may_progress: for communicative blocks, no site can be granted).
[[nodiscard]] bool detect_stuck(const Scenario& sc, const World& w, std::string* reason = nullptr);
/// The quiet steps after which a run is called stuck: stall_steps, or, when the entry circle is
/// so large that walking across the workspace and back (4 x its radius) takes longer, that.
[[nodiscard]] std::int64_t stall_window(const Scenario& sc, const World& w);

}  // namespace swarmbuild::experiments
