#include "swarmbuild/sim/scenarios.hpp"

#include <algorithm>

namespace swarmbuild::sim {

world::Scenario square_scenario(int n, world::Params params) {
  return shape_scenario(shape::Shape::square(n), params);
}

world::Scenario unbounded_scenario(std::int64_t blocks, world::Params params) {
  world::Scenario sc;
  sc.target = shape::Shape::unbounded();
  params.block_limit = blocks;
  sc.params = params;
  return sc;
}

world::Scenario shape_scenario(shape::Shape target, world::Params params) {
  world::Scenario sc;
  sc.target = std::move(target);
  sc.params = params;
  return sc;
}

std::int64_t default_max_steps(const world::Scenario& sc) {
  const std::int64_t n = std::max<std::int64_t>(1, sc.goal_blocks());
  // generous: a lone robot on an elongated inert structure needs about n^2 / 2 steps
  return 100'000 + 4'000 * n + std::min<std::int64_t>(n * n, 50'000'000);
}

}  // namespace swarmbuild::sim
