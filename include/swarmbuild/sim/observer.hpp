#pragma once
/// \file
/// Experiment hooks (ARGoS loop functions without the singleton). The class lives in the world
/// layer, where the engine (algorithms/engine.hpp) notifies it; sim::Observer is its usual name.

#include "swarmbuild/world/observer.hpp"

namespace swarmbuild::sim {

using world::Observer;
using world::Scenario;
using world::World;

}  // namespace swarmbuild::sim
