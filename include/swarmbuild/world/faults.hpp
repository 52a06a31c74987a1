#pragma once
/// \file
/// Faults (§8: "robust to the temporary or permanent loss of robots, so long as some robots
/// remain"): robots that leave or freeze at a given step, robots that fail at random, and
/// block-to-block transmissions that are lost or delayed (docs/faults.md). Every fault draws
/// from its own random stream derived from the run's seed, so the main stream (robot order,
/// entry points, give-ups) draws exactly what it would without faults until a fault acts; with
/// every fault parameter at its default, nothing here runs at all.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "swarmbuild/world/scenario.hpp"
#include "swarmbuild/world/world.hpp"

namespace swarmbuild::world {

/// "F@T": at step T, a fraction F of the robots (lose_robots, freeze_robots).
struct FaultAt {
  double fraction = 0.0;  ///< in [0, 1]
  std::int64_t step = 0;  ///< >= 0
};

/// Reads "F@T" (F a finite number in 0..1, T a whole number of steps in 0..10^12) into `out`;
/// the empty text means no fault and leaves `out` alone. Returns "" or what is wrong ("expected
/// F@T, a fraction of the robots and a step, like 0.5@1000, not 'x'").
[[nodiscard]] std::string parse_fault_at(std::string_view text, FaultAt* out = nullptr);

/// Reads "X,Y@T", several joined with ';', into `out` (in the order given); the empty text means
/// none. Returns "" or what is wrong. The marker's cell (0, 0) is refused: §7.1's criterion 3
/// keeps the marker's block in place.
[[nodiscard]] std::string parse_replacements(std::string_view text, std::vector<Replacement>* out = nullptr);

/// Reads "FILE@T", several joined with ';', into `out`, in step order (the order given among
/// equal steps); the empty text means none. FILE is everything before the last '@' and must not
/// be empty; T is a whole number of steps in 0..10^12. Returns "" or what is wrong. The files are
/// read where the scenario is built (docs/reuse.md).
[[nodiscard]] std::string parse_then_shapes(std::string_view text, std::vector<ThenShapeAt>* out = nullptr);

/// The problem with text parameter `name` holding `value` ("" when fine): lose_robots and
/// freeze_robots must be empty or F@T, replace empty or X,Y@T;..., then_shape empty or FILE@T;..., approach_path,
/// give_up_rule, inert_fence, reenter and update_order one of their rules (world/rules.hpp). Other text parameters are
/// checked elsewhere (the algorithm by the registry).
[[nodiscard]] std::string text_param_problem(std::string_view name, std::string_view value);

/// Some fault parameter of `p` differs from its default.
[[nodiscard]] bool any_fault(const Params& p);

/// The seed of fault stream `stream` (0 robots, 1 links) of a run with seed `seed`.
[[nodiscard]] std::uint64_t fault_seed(std::uint64_t seed, std::uint64_t stream);

/// Sets up w.faults from the scenario's parameters (sim::make_world calls it).
void init_faults(const Scenario& sc, World& w);

/// The robot faults due at the start of step w.step: lose_robots and freeze_robots at their
/// step, then robot_failure_rate for every robot still working. A lost robot leaves the grid
/// with its block; a frozen one stays where it stands, phase idle. Sets w.faults.fatal when
/// the run can no longer finish: every robot has failed, or a frozen robot stands on a target
/// cell still to be built (no block can ever go there). Precondition: w.faults.robots.
void apply_robot_faults(const Scenario& sc, World& w);

/// Takes robot `i` out of the run for good, as `how` (lost or frozen).
void fail_robot(const Scenario& sc, World& w, std::size_t i, RobotHealth how);

// --- silent blocks (block_failure_rate; docs/faults.md, "Silent blocks")

/// Steps after a block falls silent at which its neighbours find out: the longest round trip of
/// one hop, 2 (message_delay + message_jitter) + 1, the time-out of the links of docs/faults.md.
[[nodiscard]] std::int64_t silence_timeout(const Scenario& sc);

/// Block `b` has stopped answering (and is still in the structure).
[[nodiscard]] inline bool is_silent(const World& w, BlockId b) {
  return b.value < w.faults.silent_since.size() && w.faults.silent_since[b.value] >= 0 && !w.removed(b);
}

/// Block `b` is silent and its neighbours have not found out yet.
[[nodiscard]] bool silent_unnoticed(const Scenario& sc, const World& w, BlockId b);

/// The block faults due at the start of step w.step: every attached block but the marker that
/// still answers falls silent with probability block_failure_rate (from its own stream), and the
/// silent blocks whose time-out has passed are found out and queued for replacement (unless one
/// is already the block being replaced). Precondition: w.faults.blocks.
void apply_block_faults(const Scenario& sc, World& w);

/// Block `b` has been taken out of the structure: if it was silent, one fewer is left.
void on_block_removed(World& w, BlockId b);

}  // namespace swarmbuild::world
