#pragma once
/// \file
/// Running a scenario to its end: completion, the step bound, or stuck detection, with the
/// summary a researcher reads (and the CLI prints as JSON).

#include <span>
#include <string>

#include "swarmbuild/sim/observer.hpp"
#include "swarmbuild/world/world.hpp"

namespace swarmbuild::experiments {

using world::Scenario;
using world::World;

/// The outcome of one run.
struct Summary {
  bool completed = false;
  /// The run could no longer progress (no attachment possible, or none for stall_steps).
  bool stuck = false;
  std::string stuck_reason;
  std::int64_t steps = 0;
  std::int64_t structure_blocks = 0;  ///< marker included
  std::int64_t target_blocks = 0;     ///< marker included
  std::int64_t refused_attachments = 0;
  std::int64_t messages_sent = 0;
  std::int64_t give_ups = 0;
  std::int64_t robot_moves = 0;
  double mean_perimeter_distance = 0.0;  ///< D: mean perimeter cells travelled per block
  world::Params params;
};

/// Steps the world until it completes, reaches max_steps, or is stuck.
[[nodiscard]] Summary run(const Scenario& sc, World& w, std::span<sim::Observer* const> observers = {});

/// Is the run stuck? Communicative blocks: nothing in flight, no attachment under way and no
/// site any robot could be granted. Either algorithm: no attachment for stall_steps steps.
[[nodiscard]] bool detect_stuck(const Scenario& sc, const World& w, std::string* reason = nullptr);

}  // namespace swarmbuild::experiments
