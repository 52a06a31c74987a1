#pragma once
/// \file
/// The experiments of §6.2 (Fig. 10, Fig. 11): N robots build the 21x21 square with L = 0 and
/// A = 1, entering from a circle around it; a robot blocked by the one in front waits. A run in
/// which no block is attached for 12000 steps is gridlocked (§6.2, note 2).

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "swarmbuild/experiments/run.hpp"
#include "swarmbuild/sim/observer.hpp"
#include "swarmbuild/world/params.hpp"

namespace swarmbuild::experiments {

/// The conditions of a square build.
struct SquareBuild {
  std::string algorithm = "communicative";
  /// The algorithm's own parameters (algorithms/parameters.hpp).
  world::AlgorithmParams algorithm_params;
  int robots = 1;
  int side = 21;
  int attach_time = 1;
  int message_delay = 1;
  /// A blocked robot waits; after k steps blocked it gives up and leaves with probability
  /// min(1, k / give_up_steps) a step (§4.1's cure for gridlock; 0: it waits for ever).
  double give_up_steps = 50.0;
  /// No attachment for this many steps: gridlocked (§6.2 used 12000).
  std::int64_t stall_steps = 12000;
  /// The run parameters of the rules the paper leaves unstated (world/rules.hpp), by name, with
  /// the parameter table's defaults.
  std::string approach_path = world::Params{}.approach_path;
  std::string give_up_rule = world::Params{}.give_up_rule;
  std::string inert_fence = world::Params{}.inert_fence;
  std::string reenter = world::Params{}.reenter;
  std::string update_order = world::Params{}.update_order;
  /// Fig. 10's approach cost: false (counted) the walk from the entry circle takes a step a
  /// cell; true (free) a robot that has just entered is moved along its approach path at once,
  /// at no cost in steps, until it touches the structure or the next cell holds a robot (the
  /// entering step itself remains), as the paper's t = n(L + D + A) with L = 0 suggests.
  bool free_approach = false;
};

/// The scenario of a square build with the run seed `seed` (through sim::square_scenario).
[[nodiscard]] world::Scenario square_build_scenario(const SquareBuild& b, std::uint64_t seed);

/// The number of sites where attachment is permissible now (Fig. 11): Algorithm 1's sites
/// (algorithms::inert::permissible_sites) or those the communicative blocks would grant.
[[nodiscard]] std::int64_t available_sites(const world::Scenario& sc, const world::World& w);

/// Fig. 11's count under the three definitions a reader could mean (docs/reproduce.md).
struct SiteCounts {
  /// Sites where a block would be granted now (available_sites; the default).
  std::int64_t granted = 0;
  /// Sites a robot is at or consulting on: the distinct cells of robots attaching, of robots
  /// following with a block at a granted site, and of robots following with a block that stayed
  /// put last step without being blocked (waiting for their row's answer).
  std::int64_t occupied = 0;
  /// Open row segments: the granted sites grouped into maximal runs of adjacent cells in a row.
  std::int64_t segments = 0;
};

/// Records the number of available sites at step 0 and every `every` steps (Fig. 11).
class SitesRecorder final : public sim::Observer {
 public:
  explicit SitesRecorder(std::int64_t every) : every_(every < 1 ? 1 : every) {}
  void on_start(const world::Scenario& sc, const world::World& w) override;
  void on_step(const world::Scenario& sc, const world::World& w) override;
  /// (step, sites) pairs in step order.
  [[nodiscard]] const std::vector<std::pair<std::int64_t, std::int64_t>>& samples() const { return samples_; }
  /// The three counts at each sample, in the same order.
  [[nodiscard]] const std::vector<SiteCounts>& counts() const { return counts_; }

 private:
  void sample(const world::Scenario& sc, const world::World& w);
  std::int64_t every_;
  std::vector<std::pair<std::int64_t, std::int64_t>> samples_;
  std::vector<SiteCounts> counts_;
  /// Each robot's cell at the end of the previous step (to tell a waiting robot).
  std::vector<lattice::Cell> last_pos_;
};

/// The outcome of one square build.
struct SquareBuildResult {
  Summary summary;
  /// Robot turns simulated (robots times steps, entering robots included).
  std::int64_t robot_steps = 0;
  /// No block attached for stall_steps steps (left out of the means, as the paper did).
  bool gridlocked = false;
};

/// Runs one square build; `observers` see every step.
[[nodiscard]] SquareBuildResult run_square_build(const SquareBuild& b, std::uint64_t seed,
                                                 std::span<sim::Observer* const> observers = {});

}  // namespace swarmbuild::experiments
