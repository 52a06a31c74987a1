#include "swarmbuild/sim/step.hpp"

#include <algorithm>
#include <bit>
#include <cassert>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

#include "swarmbuild/algorithms/engine.hpp"
#include "swarmbuild/algorithms/registry.hpp"

namespace swarmbuild::sim {

using algorithms::Action;
using algorithms::Algorithm;
using algorithms::LocalView;
using lattice::Cell;
using lattice::Dir;
using lattice::neighbour;
using world::Robot;
using world::RobotId;
using world::RobotPhase;

namespace {

using algorithms::engine_detail::free_cell;
using algorithms::engine_detail::nearest_cache;

/// A random cell of the disc of radius `radius` outside `keep_out`, free of everything.
/// workspace_problem() has checked that at least half the disc's free cells stay free, so a
/// try succeeds with probability above a quarter; the bound on tries is a safety net.
Cell random_workspace_cell(World& w, double radius, lattice::Box keep_out) {
  const auto span = static_cast<std::uint32_t>(2 * std::lround(radius) + 1);
  for (int tries = 0;; ++tries) {
    if (tries > 100'000'000)
      throw std::runtime_error("no free cell left in the workspace for a cache or a robot (see --caches, --robots)");
    const Cell c{static_cast<std::int32_t>(w.rng.below(span)) - static_cast<std::int32_t>(std::lround(radius)),
                 static_cast<std::int32_t>(w.rng.below(span)) - static_cast<std::int32_t>(std::lround(radius))};
    if (std::hypot(c.x, c.y) > radius || keep_out.contains(c) || !free_cell(w, c)) continue;
    return c;
  }
}

}  // namespace

namespace {

/// The cells of the disc of radius `r` round the marker that lie outside the box `keep_out`,
/// counted row by row (random_workspace_cell draws from exactly these).
double free_workspace_cells(double r, lattice::Box keep_out) {
  const std::int64_t reach = std::lround(r);
  double count = 0.0;
  for (std::int64_t y = -reach; y <= reach; ++y) {
    const double half = r * r - static_cast<double>(y * y);
    if (half < 0.0) continue;
    const auto x = static_cast<std::int64_t>(std::floor(std::sqrt(half)));
    double row = static_cast<double>(2 * x + 1);
    if (y >= keep_out.min.y && y <= keep_out.max.y) {
      const std::int64_t lo = std::max<std::int64_t>(-x, keep_out.min.x);
      const std::int64_t hi = std::min<std::int64_t>(x, keep_out.max.x);
      if (hi >= lo) row -= static_cast<double>(hi - lo + 1);
    }
    count += row;
  }
  return count;
}

lattice::Box cache_keep_out(const Scenario& sc) {
  lattice::Box b = sc.target.bounded() ? sc.target.bounds() : lattice::Box{{0, 0}, {0, 0}};
  // clear of every target the run will have (then_shape, docs/reuse.md)
  for (const Scenario& later : sc.then) {
    b.include(later.target.bounds().min);
    b.include(later.target.bounds().max);
  }
  return b.grown(3);
}

/// The radius of the workspace caches and robots are placed in: the entry circle's, or the
/// largest of every target's the run will have (then_shape).
double workspace_radius(const Scenario& sc, const World& w) {
  double r = world::entry_radius(sc, w);
  for (const Scenario& later : sc.then) r = std::max(r, world::entry_radius(later, w));
  return r;
}

}  // namespace

std::string workspace_problem(const Scenario& sc) {
  // a replacement (§7.2) waits for a block at its cell: one outside the target would wait for ever
  if (!sc.params.replace.empty() && sc.target.bounded()) {
    std::vector<world::Replacement> list;
    if (world::parse_replacements(sc.params.replace, &list).empty())
      for (const world::Replacement& r : list)
        if (!sc.target.contains(r.cell))
          return fmt::format("replace: ({}, {}) is not a cell of the target, so no block there can be replaced",
                             r.cell.x, r.cell.y);
  }
  const double radius = workspace_radius(sc, World{});
  if (sc.params.caches <= 0) return {};
  const lattice::Box keep_out = cache_keep_out(sc);
  // caches and robots take at most half the free cells, so random placement stays quick
  const double room = free_workspace_cells(radius, keep_out.grown(-2)) / 2.0;
  const double wanted = static_cast<double>(sc.params.caches) + static_cast<double>(sc.params.robots);
  if (wanted > room)
    return fmt::format(
        "caches: {} caches and {} robots do not fit in the workspace: the disc of radius {:.1f} round the target "
        "holds room for {:.0f} (at most half its free cells); use fewer, or a larger --entry-radius",
        sc.params.caches, sc.params.robots, radius, std::max(0.0, room));
  // caches stand farther out (clear of the target by three cells, robots by one): they need room
  // of their own there, or placing them would never end (the run fuzzer found a disc too small)
  const double cache_room = free_workspace_cells(radius, keep_out) / 2.0;
  if (static_cast<double>(sc.params.caches) > cache_room)
    return fmt::format(
        "caches: {} caches do not fit in the workspace: the disc of radius {:.1f} holds room for {:.0f} of them "
        "(at most half its free cells three cells clear of the targets); use fewer, or a larger --entry-radius",
        sc.params.caches, radius, std::max(0.0, cache_room));
  return {};
}

World make_world(const Scenario& sc) { return make_world(sc, algorithms::algorithm_named(sc.params.algorithm)); }

World make_world(const Scenario& sc, const Algorithm& alg) { return make_world(sc, alg, World::kLayersFloorCells); }

World make_world(const Scenario& sc, const Algorithm& alg, std::int64_t layers_floor_cells) {
  World w;
  w.layers_floor_cells = layers_floor_cells;
  w.rng.reseed(sc.params.seed);
  w.rules = world::rules_of(sc.params);
  // faults (§8) have their own random streams; with none configured the world holds none
  if (world::any_fault(sc.params)) world::init_faults(sc, w);
  // replacements (§7.2), checked when the parameter was set
  if (!sc.params.replace.empty()) (void)world::parse_replacements(sc.params.replace, &w.repairs.pending);
  // the targets that take over later (docs/reuse.md)
  if (!sc.then.empty()) w.reuse.next_step = sc.then_steps.front();
  const double radius = workspace_radius(sc, w);
  const auto reach = static_cast<std::int32_t>(std::ceil(radius)) + 2;
  // the layers cover the target (the core) and, where that is not out of proportion to it, the
  // entry disc; robots beyond are kept by their cells (World::layers_budget_cells)
  w.include_in_core(sc.target.bounded() ? sc.target.bounds() : lattice::Box{{0, 0}, {0, 0}});
  const lattice::Box disc{{-reach, -reach}, {reach, reach}};
  if (disc.width() * disc.height() <= w.layers_budget_cells()) w.reserve(disc);
  // a finite structure's blocks: room for all of them at once (a doubling array would briefly
  // hold two copies, half again its final size past the need)
  if (sc.target.bounded()) w.reserve_blocks(static_cast<std::size_t>(std::max<std::int64_t>(1, sc.goal_blocks())));
  // the marker is the seed block of the structure
  const world::BlockId marker = w.add_block(Cell{0, 0});
  if (const auto* blocks = alg.blocks()) blocks->on_attached(sc, w, marker);
  // a disassembly starts from the completed structure (§7.1)
  if (sc.disassemble)
    for (const Cell c : sc.target.cells())
      if (c != Cell{0, 0}) w.add_block(c);
  w.robots.resize(static_cast<std::size_t>(std::max(0, sc.params.robots)));
  if (sc.params.caches <= 0) {
    // L = 0: every robot holds a block (empty-handed to take one away) and enters from the circle
    for (Robot& r : w.robots) {
      r.phase = RobotPhase::outside;
      r.carrying = !sc.disassemble;
    }
    return w;
  }
  // caches and robots deployed at random in the workspace, clear of the target
  if (const std::string problem = workspace_problem(sc); !problem.empty()) throw std::invalid_argument(problem);
  const lattice::Box keep_out = cache_keep_out(sc);
  for (int k = 0; k < sc.params.caches; ++k) w.add_cache(random_workspace_cell(w, radius, keep_out));
  for (std::size_t i = 0; i < w.robots.size(); ++i) {
    const Cell c = random_workspace_cell(w, radius, keep_out.grown(-2));
    w.put_robot(RobotId{static_cast<std::uint32_t>(i)}, c);
    w.robots[i].phase = sc.disassemble ? RobotPhase::approach : RobotPhase::to_cache;
    w.robots[i].carrying = false;
    w.robots[i].cache = nearest_cache(w, c);
    w.robots[i].origin = c;
  }
  return w;
}

const Scenario& current(const Scenario& sc, const World& w) {
  if (sc.then.empty() || w.reuse.stage == 0) return sc;
  return sc.then[std::min(w.reuse.stage, sc.then.size()) - 1];
}

bool complete(const Scenario& sc, const World& w) {
  if (sc.disassemble) return w.block_count() == 0;
  return static_cast<std::int64_t>(w.block_count()) >= current(sc, w).goal_blocks() && !w.repairing();
}

void step(const Scenario& sc, World& w, std::span<Observer* const> observers) {
  step(sc, algorithms::algorithm_named(sc.params.algorithm), w, observers);
}

void step(const Scenario& sc, const Algorithm& alg, World& w, std::span<Observer* const> observers) {
  // a then_shape's step has come: its target takes over (docs/reuse.md)
  if (w.reuse.next_step >= 0 && w.step >= w.reuse.next_step && w.reuse.stage < sc.then.size()) {
    const std::size_t i = w.reuse.stage++;
    w.reuse.next_step = i + 1 < sc.then.size() ? sc.then_steps[i + 1] : -1;
    if (const auto* reuse = alg.reuse()) reuse->on_target_changed(sc.then[i], w);
    for (Observer* o : observers) o->on_target_changed(sc.then[i], w);
  }
  alg.step(current(sc, w), w, observers);
}

}  // namespace swarmbuild::sim
