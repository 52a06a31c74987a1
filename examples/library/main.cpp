// swarmbuild as a library: 10 robots with communicative blocks build a plus-shaped target, using
// only swarmbuild::core (the simulator; its headers need only the standard library), and the
// summary is printed as JSON. tests/library/run.sh builds this against an install and checks
// that `swarmbuild run` gives the same run.

#include <cstdio>
#include <swarmbuild/swarmbuild.hpp>
#include <vector>

int main() {
  using namespace swarmbuild;
  // a plus: two 9-cell bars crossing at the marker
  std::vector<lattice::Cell> cells;
  for (int i = -4; i <= 4; ++i) {
    cells.push_back({i, 0});
    if (i != 0) cells.push_back({0, i});
  }
  world::Params params;
  params.robots = 10;
  params.seed = 1;
  const world::Scenario sc = sim::shape_scenario(shape::Shape::from_cells(cells, {0, 0}), params);
  world::World w = sim::make_world(sc);
  const algorithms::Algorithm& alg = algorithms::algorithm_named(sc.params.algorithm);
  const std::int64_t bound = sim::default_max_steps(sc);
  while (!sim::complete(sc, w) && w.step < bound) sim::step(sc, alg, w);
  std::printf(
      "{\"completed\": %s, \"steps\": %lld, \"structure_blocks\": %zu, \"target_blocks\": %lld, "
      "\"messages_sent\": %lld, \"robot_moves\": %lld, \"algorithm\": \"%s\", \"version\": \"%s\"}\n",
      sim::complete(sc, w) ? "true" : "false", static_cast<long long>(w.step), w.block_count(),
      static_cast<long long>(sc.goal_blocks()), static_cast<long long>(w.counters.messages_sent),
      static_cast<long long>(w.counters.robot_moves), sc.params.algorithm.c_str(),
      std::string(swarmbuild::version()).c_str());
  return sim::complete(sc, w) ? 0 : 1;
}
