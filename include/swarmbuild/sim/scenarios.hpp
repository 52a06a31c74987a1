#pragma once
/// \file
/// The one place where scenarios are built (Box2D's shared/): the CLI, tests, benchmarks and
/// experiments all construct their runs through these functions.

#include "swarmbuild/world/scenario.hpp"

namespace swarmbuild::sim {

/// An n-by-n square target with the marker at its centre (§6.2 uses n = 21). For inert blocks
/// the square is a fence: no attachment outside it.
[[nodiscard]] world::Scenario square_scenario(int n, world::Params params);

/// Unbounded growth until `blocks` blocks (counting the marker) are placed (§4.1, §6.1).
[[nodiscard]] world::Scenario unbounded_scenario(std::int64_t blocks, world::Params params);

/// A user-specified target (§5.2).
[[nodiscard]] world::Scenario shape_scenario(shape::Shape target, world::Params params);

/// The step bound used when params.max_steps is 0.
[[nodiscard]] std::int64_t default_max_steps(const world::Scenario& sc);

}  // namespace swarmbuild::sim
