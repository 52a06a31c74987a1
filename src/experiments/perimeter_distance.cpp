#include "swarmbuild/experiments/perimeter_distance.hpp"

#include "swarmbuild/algorithms/registry.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <numbers>
#include <stdexcept>
#include <string>

#include "swarmbuild/sim/scenarios.hpp"
#include "swarmbuild/sim/step.hpp"

namespace swarmbuild::experiments {

using lattice::Cell;
using lattice::Dir;

const char* to_string(Approach a) { return a == Approach::line ? "line" : "axis_first"; }

bool parse_approach(std::string_view text, Approach& out) {
  if (text == "line") {
    out = Approach::line;
    return true;
  }
  if (text == "axis_first") {
    out = Approach::axis_first;
    return true;
  }
  return false;
}

namespace {

std::int64_t sign(std::int64_t v) { return v > 0 ? 1 : (v < 0 ? -1 : 0); }

bool touches(const world::World& w, Cell c) {
  for (const Dir d : lattice::kAllDirs)
    if (w.has_block(lattice::neighbour(c, d))) return true;
  return false;
}

/// The next cell of the simulator's straight-line approach from `origin` to the marker: the
/// first choice of sim/step.cpp's greedy_moves (a lone robot is never blocked).
Cell next_on_line(Cell p, Cell origin) {
  const std::int64_t ddx = -std::int64_t{p.x};
  const std::int64_t ddy = -std::int64_t{p.y};
  const Cell mx = lattice::neighbour(p, ddx > 0 ? Dir::east : Dir::west);
  const Cell my = lattice::neighbour(p, ddy > 0 ? Dir::north : Dir::south);
  if (ddx == 0 || ddy == 0) return ddx != 0 ? mx : my;
  const std::int64_t lx = -std::int64_t{origin.x};
  const std::int64_t ly = -std::int64_t{origin.y};
  const auto off = [&](Cell c) {
    const std::int64_t v = (std::int64_t{c.x} - origin.x) * ly - (std::int64_t{c.y} - origin.y) * lx;
    return v < 0 ? -v : v;
  };
  return off(mx) <= off(my) ? mx : my;
}

/// The cell the straight-line approach from `origin` occupies after `k` moves. Every cell of
/// that path lies within half the line's Manhattan length of the line (in units of the cross
/// product used by greedy_moves), and the cells k moves from the origin are spaced exactly that
/// length apart, so the path's cell is the one nearest the line, ties going to the x move as in
/// greedy_moves. Valid while neither coordinate has reached the marker's.
Cell line_cell_after(Cell origin, std::int64_t k) {
  const std::int64_t ax = std::llabs(origin.x);
  const std::int64_t ay = std::llabs(origin.y);
  const std::int64_t total = ax + ay;
  const std::int64_t i = (2 * k * ax + total) / (2 * total);
  return Cell{static_cast<std::int32_t>(origin.x - sign(origin.x) * i),
              static_cast<std::int32_t>(origin.y - sign(origin.y) * (k - i))};
}

}  // namespace

Cell approach_contact(const world::World& w, Cell entry, Approach approach) {
  const lattice::Box b = w.structure_bounds();
  // no cell farther than `reach` from the marker on either axis can touch the structure
  const std::int64_t reach =
      std::max({std::llabs(b.min.x), std::llabs(b.max.x), std::llabs(b.min.y), std::llabs(b.max.y)}) + 2;
  Cell p = entry;
  if (approach == Approach::line) {
    // jump along the path to its last cell outside the box of cells that could touch the
    // structure (the path moves monotonically toward the marker, so once in it stays in),
    // then follow it move by move
    const lattice::Box near = b.grown(1);
    if (!near.contains(entry)) {
      std::int64_t outside = 0;
      std::int64_t inside = std::llabs(entry.x) + std::llabs(entry.y);
      while (inside - outside > 1) {
        const std::int64_t mid = outside + (inside - outside) / 2;
        (near.contains(line_cell_after(entry, mid)) ? inside : outside) = mid;
      }
      p = line_cell_after(entry, outside);
    }
    for (std::int64_t guard = 0; !touches(w, p); ++guard) {
      if (guard > 8 * reach + 16) throw std::logic_error("approach_contact: the line missed the structure");
      p = next_on_line(p, entry);
    }
    return p;
  }
  // axis first: along the row to the marker's column, then along that column
  if (std::llabs(entry.y) > reach) {
    p = Cell{0, static_cast<std::int32_t>(sign(entry.y) * (reach + 1))};
  } else if (std::llabs(entry.x) > reach) {
    p = Cell{static_cast<std::int32_t>(sign(entry.x) * (reach + 1)), entry.y};
  }
  for (std::int64_t guard = 0; !touches(w, p); ++guard) {
    if (guard > 8 * reach + 16) throw std::logic_error("approach_contact: the axis path missed the structure");
    if (p.x != 0) {
      p.x -= static_cast<std::int32_t>(sign(p.x));
    } else {
      p.y -= static_cast<std::int32_t>(sign(p.y));
    }
  }
  return p;
}

namespace {

/// Notes the perimeter distance of each attachment (D of §6.1).
class DistanceRecorder final : public sim::Observer {
 public:
  void on_attach(const world::Scenario& /*sc*/, const world::World& w, world::RobotId robot, Cell /*c*/) override {
    last = w.robots[robot.value].perimeter_moves;
    attached = true;
  }
  std::int64_t last = 0;
  bool attached = false;
};

}  // namespace

std::vector<DnSample> measure_dn(const DnOptions& o, std::uint64_t seed, std::span<sim::Observer* const> extra) {
  if (o.walk && o.approach != Approach::line)
    throw std::invalid_argument("measure_dn: walking in is only the simulator's own (line) approach");
  world::Params p;
  p.algorithm = o.algorithm;
  p.robots = 1;
  p.seed = seed;
  p.message_delay = o.message_delay;
  p.attach_time = 1;
  p.give_up_steps = 0.0;
  if (o.walk) p.entry_radius = o.radius;
  // one block more than the largest n, so D is measured with n = max_blocks blocks in place
  const world::Scenario sc = sim::unbounded_scenario(o.max_blocks + 1, p);
  world::Scenario circle = sc;
  circle.params.entry_radius = o.radius;
  const algorithms::Algorithm& alg = algorithms::algorithm_named(sc.params.algorithm);
  world::World w = sim::make_world(sc, alg);
  world::Robot& robot = w.robots[0];
  DistanceRecorder recorder;
  std::vector<sim::Observer*> observers = {&recorder};
  observers.insert(observers.end(), extra.begin(), extra.end());
  for (sim::Observer* x : extra) x->on_start(sc, w);
  std::vector<DnSample> d;
  d.reserve(static_cast<std::size_t>(std::max<std::int64_t>(0, o.max_blocks)));
  const std::int64_t bound = 1'000'000 + 400 * o.max_blocks;
  while (static_cast<std::int64_t>(w.block_count()) <= o.max_blocks) {
    if (!o.walk) {
      // the robot is far away: the messages in flight arrive before it does
      robot.phase = world::RobotPhase::idle;
      while (!w.messages.empty()) sim::step(sc, alg, w, extra);
      // a random point of the large circle, and the robot's own path from it to the perimeter
      const double radius = sim::entry_radius(circle, w);
      const double theta = 2.0 * std::numbers::pi * w.rng.uniform();
      const Cell entry{static_cast<std::int32_t>(std::lround(radius * std::cos(theta))),
                       static_cast<std::int32_t>(std::lround(radius * std::sin(theta)))};
      const Cell contact = approach_contact(w, entry, o.approach);
      w.put_robot(world::RobotId{0}, contact);
      robot.origin = entry;
      robot.phase = world::RobotPhase::approach;
      robot.carrying = true;
      robot.stuck = 0;
      robot.wall_mode = false;
    }
    // follow the perimeter (and, walking, first come in from the circle) until attached
    DnSample sample;
    sample.n = static_cast<std::int64_t>(w.block_count());
    sample.width = w.structure_bounds().width();
    sample.height = w.structure_bounds().height();
    recorder.attached = false;
    for (std::int64_t k = 0; !recorder.attached; ++k) {
      if (k > bound)
        throw std::runtime_error("D(n): no site found within " + std::to_string(bound) +
                                 " steps at n = " + std::to_string(w.block_count()));
      sim::step(sc, alg, w, observers);
    }
    sample.d = recorder.last;
    d.push_back(sample);
  }
  for (sim::Observer* x : extra) x->on_finish(sc, w);
  return d;
}

}  // namespace swarmbuild::experiments
