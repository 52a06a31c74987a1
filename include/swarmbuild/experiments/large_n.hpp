#pragma once
/// \file
/// The large-N limit of §6.1 (Fig. 9, Table 1): with arbitrarily many robots and no
/// interference, at the end of each step of length A a block is attached at every site where
/// that is legal. Inert blocks: every site Algorithm 1 allows (right corners, and left corners
/// after a left corner; algorithms::inert::permissible_sites). Communicative blocks: every site
/// the blocks would grant (algorithms::communicative::grantable_sites), except that an open row
/// segment takes only one first block per step, as the row consultation (§5.1) allows one.

#include <cstdint>
#include <string>
#include <vector>

#include "swarmbuild/sim/observer.hpp"
#include "swarmbuild/world/scenario.hpp"

namespace swarmbuild::experiments {

/// One step of the large-N growth.
struct LargeNStep {
  std::int64_t step = 0;      ///< 1, 2, ...
  std::int64_t sites = 0;     ///< legal sites at the start of the step
  std::int64_t attached = 0;  ///< blocks attached at the end of the step
  std::int64_t blocks = 0;    ///< structure size after the step, marker included
};

/// Grows an unbounded structure from the marker in the large-N limit until it holds at least
/// `max_blocks` blocks (the last step is completed, so it may hold a few more).
///
/// Within a step the sites are taken in an order shuffled by `seed`, each attached if it is
/// still legal: Fig. 2's rule for both algorithms, and for communicative blocks the yes of
/// every adjacent block (asked exactly as a robot asks, with instantaneous messages, which
/// is what lets the first site of an open row segment win it and closes the rest of the row).
/// The random order picks which site of an open row segment gets the one first block.
/// `observer`, if given, sees each attachment (robot id invalid) and the end of each step;
/// `params` are the algorithm's own parameters (algorithms/parameters.hpp).
[[nodiscard]] std::vector<LargeNStep> large_n_growth(const std::string& algorithm, std::int64_t max_blocks,
                                                     std::uint64_t seed, sim::Observer* observer = nullptr,
                                                     const world::AlgorithmParams& params = {});

}  // namespace swarmbuild::experiments
