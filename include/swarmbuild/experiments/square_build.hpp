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

namespace swarmbuild::experiments {

/// The conditions of a square build.
struct SquareBuild {
  std::string algorithm = "communicative";
  int robots = 1;
  int side = 21;
  int attach_time = 1;
  int message_delay = 1;
  /// A blocked robot waits; after k steps blocked it gives up and leaves with probability
  /// min(1, k / give_up_steps) a step (§4.1's cure for gridlock; 0: it waits for ever).
  double give_up_steps = 50.0;
  /// No attachment for this many steps: gridlocked (§6.2 used 12000).
  std::int64_t stall_steps = 12000;
};

/// The scenario of a square build with the run seed `seed` (through sim::square_scenario).
[[nodiscard]] world::Scenario square_build_scenario(const SquareBuild& b, std::uint64_t seed);

/// The number of sites where attachment is permissible now (Fig. 11): Algorithm 1's sites
/// (algorithms::inert::permissible_sites) or those the communicative blocks would grant.
[[nodiscard]] std::int64_t available_sites(const world::Scenario& sc, const world::World& w);

/// Records the number of available sites at step 0 and every `every` steps (Fig. 11).
class SitesRecorder final : public sim::Observer {
 public:
  explicit SitesRecorder(std::int64_t every) : every_(every < 1 ? 1 : every) {}
  void on_start(const world::Scenario& sc, const world::World& w) override;
  void on_step(const world::Scenario& sc, const world::World& w) override;
  /// (step, sites) pairs in step order.
  [[nodiscard]] const std::vector<std::pair<std::int64_t, std::int64_t>>& samples() const { return samples_; }

 private:
  std::int64_t every_;
  std::vector<std::pair<std::int64_t, std::int64_t>> samples_;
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
