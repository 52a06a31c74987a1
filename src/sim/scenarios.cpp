#include "swarmbuild/sim/scenarios.hpp"

#include <algorithm>
#include <cmath>

#include "swarmbuild/algorithms/registry.hpp"
#include "swarmbuild/world/physics.hpp"
#include "swarmbuild/world/world.hpp"

namespace swarmbuild::sim {

std::string TargetSpec::name() const {
  if (square > 0) return "square " + std::to_string(square);
  if (blocks > 0) return "unbounded, " + std::to_string(blocks) + " blocks";
  return scale > 1 ? shape + " x" + std::to_string(scale) : shape;
}

std::string set_target_key(TargetSpec& t, std::string_view key, const world::ParamValue& v) {
  const std::string name(key);
  if (key == "shape") {
    const auto* s = std::get_if<std::string>(&v);
    if (s == nullptr) return "shape: expected a string";
    if (s->empty()) return "shape: empty file name";
    t.shape = *s;
    return {};
  }
  if (key != "square" && key != "blocks" && key != "scale")
    return "'" + name + "' is not a target (square, blocks or shape)";
  const std::int64_t hi = key == "square"  ? TargetSpec::kMaxSquare
                          : key == "scale" ? TargetSpec::kMaxScale
                                           : TargetSpec::kMaxBlocks;
  std::int64_t n = 0;
  if (const auto* i = std::get_if<std::int64_t>(&v))
    n = *i;
  else if (const auto* u = std::get_if<std::uint64_t>(&v))
    n = *u > static_cast<std::uint64_t>(hi) ? hi + 1 : static_cast<std::int64_t>(*u);
  else
    return name + ": expected an integer";
  if (n < 1 || n > hi) return name + ": " + world::value_text(v) + " is out of range 1.." + std::to_string(hi);
  if (key == "square")
    t.square = static_cast<int>(n);
  else if (key == "scale")
    t.scale = static_cast<int>(n);
  else
    t.blocks = n;
  return {};
}

std::string combination_problem(const TargetSpec& t, const world::Params& p) {
  if (t.given() != 1) return "give exactly one target: square N, blocks N or a shape file";
  if (t.scale > 1 && t.shape.empty()) return "scale: magnifies a shape file only (give --shape FILE)";
  const algorithms::Algorithm* alg = algorithms::find_algorithm(p.algorithm);
  if (alg == nullptr) return algorithms::algorithm_problem(p.algorithm);
  if (t.blocks > 0 && p.caches > 0)
    return "caches: caches need a finite target (square or shape); unbounded growth (blocks) would engulf them";
  if (!p.replace.empty()) {
    if (alg->repair() == nullptr)
      return "replace: algorithm " + p.algorithm +
             " cannot replace a block; error correction needs communicative blocks (§7.2: with inert blocks there is "
             "no straightforward way)";
    if (t.blocks > 0) return "replace: error correction needs a finite target (square or shape), not blocks N";
    if (p.literal_rules) return "replace: error correction keeps the segment-scoped rules; drop literal_rules";
  }
  if (!p.then_shape.empty()) {
    if (alg->reuse() == nullptr)
      return "then_shape: algorithm " + p.algorithm +
             " cannot take a structure over for another shape; reuse needs communicative blocks (docs/reuse.md)";
    if (t.blocks > 0) return "then_shape: reuse needs a finite first target (square or shape), not blocks N";
    if (p.literal_rules) return "then_shape: reuse keeps the segment-scoped rules; drop literal_rules";
    if (!p.replace.empty()) return "then_shape: not combined with replace yet (docs/reuse.md)";
    if (p.block_failure_rate > 0.0) return "then_shape: not combined with block_failure_rate yet (docs/reuse.md)";
  }
  // a silent block is replaced through error correction (docs/faults.md, "Silent blocks")
  if (p.block_failure_rate > 0.0) {
    if (alg->repair() == nullptr)
      return "block_failure_rate: algorithm " + p.algorithm +
             " cannot replace a silent block; error correction needs communicative blocks (§7.2: with inert blocks "
             "there is no straightforward way)";
    if (t.blocks > 0)
      return "block_failure_rate: replacing silent blocks needs a finite target (square or shape), not blocks N";
    if (p.literal_rules)
      return "block_failure_rate: error correction keeps the segment-scoped rules; drop literal_rules";
  }
  if (!t.shape.empty() && !alg->builds_shapes())
    return "algorithm " + p.algorithm + ": " + std::string(alg->name()) +
           " blocks cannot build a user-specified shape (paper §4.1); use blocks N for an unbounded sheet or square N "
           "for the fenced square, or algorithm communicative";
  return {};
}

std::string disassembly_problem(const TargetSpec& t, const world::Params& p) {
  if (t.given() != 1 || t.blocks > 0) return "give exactly one structure to take apart: square N or a shape file";
  const algorithms::Algorithm* alg = algorithms::find_algorithm(p.algorithm);
  if (alg == nullptr) return algorithms::algorithm_problem(p.algorithm);
  if (alg->disassembly() == nullptr)
    return "algorithm " + p.algorithm + ": its robots cannot take a structure apart; use communicative or inert";
  // every fault of §8 is modelled (docs/disassembly.md): a failing robot lets go of the block it
  // pulls, and late or lost messages leave the pins safe
  if (!p.replace.empty()) return "replace: a disassembly takes every block away; replace is for run";
  if (!p.then_shape.empty()) return "then_shape: a disassembly takes every block away; then_shape is for run";
  if (p.block_failure_rate > 0.0)
    return "block_failure_rate: a disassembly takes every block away; silent blocks are replaced in run only";
  return {};
}

world::Scenario square_scenario(int n, world::Params params) { return shape_scenario(shape::Shape::square(n), params); }

world::Scenario unbounded_scenario(std::int64_t blocks, world::Params params) {
  world::Scenario sc;
  sc.target = shape::Shape::unbounded();
  sc.block_limit = blocks;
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
  // each target after the first: its step, then as long as building it from nothing would take
  if (!sc.then.empty()) {
    world::Scenario first = sc;
    first.then.clear();
    first.then_steps.clear();
    std::int64_t bound = default_max_steps(first);
    for (std::size_t i = 0; i < sc.then.size(); ++i)
      bound = std::max(bound, sc.then_steps[i]) + default_max_steps(sc.then[i]);
    return bound;
  }
  const std::int64_t n = std::max<std::int64_t>(1, sc.goal_blocks());
  // generous: a lone robot on an elongated inert structure needs about n^2 / 2 steps; and each
  // block at least one crossing of the workspace and back (4R: a large --entry-radius)
  const auto crossing = static_cast<std::int64_t>(4.0 * std::ceil(world::entry_radius(sc, world::World{})));
  return 100'000 + std::max<std::int64_t>(4'000, crossing) * n + std::min<std::int64_t>(n * n, 50'000'000);
}

std::int64_t step_bound(const world::Scenario& sc) {
  return sc.params.max_steps > 0 ? sc.params.max_steps : default_max_steps(sc);
}

world::Scenario then_shape_scenario(world::Scenario sc, shape::Shape next, std::int64_t step) {
  // the new target's scenario: `sc`'s parameters, copied without its targets (which may be large)
  std::vector<world::Scenario> then = std::move(sc.then);
  std::vector<std::int64_t> then_steps = std::move(sc.then_steps);
  shape::Shape first = std::move(sc.target);
  sc.then.clear();
  sc.then_steps.clear();
  sc.target = shape::Shape::unbounded();
  world::Scenario later = sc;
  later.target = std::move(next);
  sc.target = std::move(first);
  sc.then = std::move(then);
  sc.then_steps = std::move(then_steps);
  // in step order, the order added among equal steps
  const auto at = std::upper_bound(sc.then_steps.begin(), sc.then_steps.end(), step);
  const auto i = at - sc.then_steps.begin();
  sc.then_steps.insert(at, step);
  sc.then.insert(sc.then.begin() + i, std::move(later));
  return sc;
}

}  // namespace swarmbuild::sim
