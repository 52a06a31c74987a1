#include "swarmbuild/experiments/large_n.hpp"

#include <algorithm>

#include "swarmbuild/algorithms/registry.hpp"
#include "swarmbuild/sim/scenarios.hpp"
#include "swarmbuild/sim/step.hpp"

namespace swarmbuild::experiments {

using lattice::Cell;

std::vector<LargeNStep> large_n_growth(const std::string& algorithm, std::int64_t max_blocks, std::uint64_t seed,
                                       sim::Observer* observer, const world::AlgorithmParams& params) {
  world::Params p;
  p.algorithm = algorithm;
  p.algorithm_params = params;
  p.robots = 0;
  p.seed = seed;
  p.message_delay = 0;
  const world::Scenario sc = sim::unbounded_scenario(max_blocks, p);
  const algorithms::Algorithm& alg = algorithms::algorithm_named(algorithm);
  const algorithms::BlockRule* blocks = alg.blocks();
  world::World w = sim::make_world(sc, alg);
  if (observer) observer->on_start(sc, w);
  std::vector<LargeNStep> out;
  for (std::int64_t step = 1; static_cast<std::int64_t>(w.block_count()) < max_blocks; ++step) {
    // the sites legal at the start of the step
    std::vector<Cell> sites = alg.sites(sc, w);
    std::sort(sites.begin(), sites.end());
    for (std::size_t i = sites.size(); i > 1; --i)
      std::swap(sites[i - 1], sites[w.rng.below(static_cast<std::uint32_t>(i))]);
    // at the end of the step a robot attaches at each of them that is still legal
    LargeNStep s;
    s.step = step;
    w.step = step;
    s.sites = static_cast<std::int64_t>(sites.size());
    for (const Cell c : sites) {
      if (!sim::attachment_legal(w, c)) continue;
      if (blocks != nullptr && !blocks->confirm_site(sc, w, c)) continue;
      const world::BlockId b = w.add_block(c);
      if (blocks != nullptr) blocks->on_attached(sc, w, b);
      ++s.attached;
      if (observer) observer->on_attach(sc, w, world::RobotId{}, c);
    }
    if (observer) observer->on_step(sc, w);
    s.blocks = static_cast<std::int64_t>(w.block_count());
    out.push_back(s);
    if (s.attached == 0) break;  // nothing can ever be attached again
  }
  if (observer) observer->on_finish(sc, w);
  return out;
}

}  // namespace swarmbuild::experiments
