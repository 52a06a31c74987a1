#pragma once
/// \file
/// One step of the simulation, in fixed phases (ARGoS CSpace::Update, MuJoCo mj_step).
///
/// Update rule (docs/architecture.md): every step the robots act one at a time in a fresh
/// seeded random order; each senses its 3x3 neighbourhood as it is at its turn (so it sees
/// what robots earlier in the order did), decides, and its move or attachment is applied at
/// once. A robot whose next cell holds another robot waits. Then block-to-block messages due
/// this step are delivered, then observers record the step.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "swarmbuild/algorithms/algorithm.hpp"
#include "swarmbuild/sim/observer.hpp"
#include "swarmbuild/world/physics.hpp"
#include "swarmbuild/world/world.hpp"

namespace swarmbuild::sim {

/// What keeps `sc`'s world from being built, or the empty string: the world's layers cover the
/// entry circle and may take at most 4 GiB (entry_radius up to about 14,600), and caches and
/// robots placed at random in the workspace (the disc of the entry circle outside the target)
/// may take at most half of its free cells; every cell to be replaced (replace) lies in the target.
[[nodiscard]] std::string workspace_problem(const Scenario& sc);

/// Builds the initial world: the marker block (in a disassembly, sc.disassemble, the whole
/// target, robots empty-handed), caches, robots off-grid (or, with caches,
/// deployed at random in the workspace). The algorithm is sc.params.algorithm, looked up in
/// the registry. Throws std::invalid_argument for an unknown name, or for caches and robots
/// that do not fit (workspace_problem).
[[nodiscard]] World make_world(const Scenario& sc);
/// make_world() with the algorithm given.
[[nodiscard]] World make_world(const Scenario& sc, const algorithms::Algorithm& alg);
/// make_world() with the floor of the layers' budget given (World::layers_floor_cells): tests
/// lower it to keep robots off the layers and check that the run is the same.
[[nodiscard]] World make_world(const Scenario& sc, const algorithms::Algorithm& alg, std::int64_t layers_floor_cells);

/// The rules of world/physics.hpp, under their usual names.
using world::attachment_legal;
using world::entry_radius;

/// Advances the world by one step, with the algorithm named by sc.params.algorithm (looked up
/// each call; loops that step often resolve it once and call the overload below).
void step(const Scenario& sc, World& w, std::span<Observer* const> observers = {});
/// Advances the world by one step with algorithm `alg` (its Algorithm::step: the engine of
/// algorithms/engine.hpp).
void step(const Scenario& sc, const algorithms::Algorithm& alg, World& w, std::span<Observer* const> observers = {});

/// The scenario whose target holds now: `sc`, or the then_shape target that has taken over
/// (Scenario::then, docs/reuse.md). A scenario with no `then` is its own.
[[nodiscard]] const Scenario& current(const Scenario& sc, const World& w);

/// True when the structure holds the goal number of blocks (in a disassembly: when none is left)
/// of the current target, with no repair under way and no target left to take over.
[[nodiscard]] bool complete(const Scenario& sc, const World& w);

}  // namespace swarmbuild::sim
