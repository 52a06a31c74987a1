#pragma once
/// \file
/// A baseline without the paper's rules: a robot attaches wherever Fig. 2 allows inside the
/// target, with no corner rule and no messages. It shows why the rules exist: it seals off
/// target cells between two blocks in a row (no two adjacent free sides are left to slide a
/// block in), so it leaves most shapes unfinished (docs/algorithms.md).

#include <vector>

#include "swarmbuild/algorithms/algorithm.hpp"

namespace swarmbuild::algorithms::baseline {

/// Fig. 2 read from a robot's local view: its own cell is free of blocks, touches the
/// structure, and has two adjacent sides free of blocks.
[[nodiscard]] bool attachable(const LocalView& view);

/// Every empty target cell where Fig. 2 allows a block now, each once, sorted.
[[nodiscard]] std::vector<Cell> open_sites(const Scenario& sc, const World& w);

/// The baseline controller, as registered.
[[nodiscard]] const Algorithm& algorithm();

}  // namespace swarmbuild::algorithms::baseline
