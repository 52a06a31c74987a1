#pragma once
/// \file
/// The physical rules every algorithm lives under: where a block can be slid in (Fig. 2) and
/// where robots enter the workspace (§6.1). The engine (algorithms/engine.hpp) enforces them.

#include "swarmbuild/world/world.hpp"

namespace swarmbuild::world {

/// Checks the rule of Fig. 2 for a block at `c`: the cell is empty, touches the structure, and
/// has two adjacent (perpendicular) sides free of blocks.
[[nodiscard]] bool attachment_legal(const World& w, Cell c);

/// The physical half of §7.1's first criterion for the block at `c`: it has at most two
/// neighbours, on adjacent sides, so it can slide out the way it slid in (Fig. 2 reversed).
[[nodiscard]] bool removal_legal(const World& w, Cell c);

/// The radius of the entry circle for the world as it is now (§6.1): params.entry_radius, or
/// entry_margin cells beyond the target's (or, unbounded, the structure's) extent.
[[nodiscard]] double entry_radius(const Scenario& sc, const World& w);

}  // namespace swarmbuild::world
