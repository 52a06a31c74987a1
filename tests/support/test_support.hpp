#pragma once
// Shared test helpers: running a scenario under the invariant checker.

#include <cstdint>
#include <string>
#include <vector>

#include "swarmbuild/experiments/invariants.hpp"
#include "swarmbuild/experiments/run.hpp"
#include "swarmbuild/sim/scenarios.hpp"
#include "swarmbuild/sim/step.hpp"

namespace swarmbuild::testing {

/// The outcome of a checked run.
struct CheckedRun {
  experiments::Summary summary;
  std::vector<std::string> violations;
  world::World world;
};

/// Runs `sc` to its end with the invariants checked at every attachment and, every
/// `full_every` steps, over the whole structure.
CheckedRun run_checked(const world::Scenario& sc, std::int64_t full_every = 0);

/// A text description of a target for failure messages (the shape as a text grid).
std::string describe(const world::Scenario& sc);

/// An integer from the environment, or `fallback` (lets a developer run a test harder).
int env_int(const char* name, int fallback);

}  // namespace swarmbuild::testing
