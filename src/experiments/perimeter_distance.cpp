#include "swarmbuild/experiments/perimeter_distance.hpp"

#include "swarmbuild/algorithms/engine.hpp"
#include "swarmbuild/algorithms/registry.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

#include "swarmbuild/sim/scenarios.hpp"
#include "swarmbuild/sim/step.hpp"

namespace swarmbuild::experiments {

using lattice::Cell;
using lattice::Dir;

const char* to_string(Approach a) { return world::rule_name(a, world::kApproachPathNames).data(); }

bool parse_approach(std::string_view text, Approach& out) {
  return world::parse_rule(text, world::kApproachPathNames, out);
}

std::string parse_dn_target(const std::string& text, const ShapeLoader& load, DnTarget& out) {
  DnTarget t;
  t.text = text;
  // a size after "square:" or "disc:", within [lo, hi]
  const auto size_after = [&](std::size_t prefix, long lo, long hi, long& v) -> std::string {
    const std::string digits = text.substr(prefix);
    char* end = nullptr;
    v = digits.empty() ? 0 : std::strtol(digits.c_str(), &end, 10);
    if (digits.empty() || end == nullptr || *end != '\0' || v < lo || v > hi)
      return fmt::format("'{}': the size must be a whole number in {}..{}", text, lo, hi);
    return {};
  };
  if (text == "unbounded") {
    t.shape = shape::Shape::unbounded();
  } else if (text.rfind("square:", 0) == 0) {
    long side = 0;
    if (std::string problem = size_after(7, 2, 4095, side); !problem.empty()) return problem;
    t.shape = shape::Shape::square(static_cast<int>(side));
  } else if (text.rfind("disc:", 0) == 0) {
    long radius = 0;
    if (std::string problem = size_after(5, 1, 1000, radius); !problem.empty()) return problem;
    // the cells within the radius of the marker
    std::vector<Cell> cells;
    for (long y = -radius; y <= radius; ++y)
      for (long x = -radius; x <= radius; ++x)
        if (x * x + y * y <= radius * radius)
          cells.push_back(Cell{static_cast<std::int32_t>(x), static_cast<std::int32_t>(y)});
    t.shape = shape::Shape::from_cells(cells, Cell{0, 0});
  } else {
    if (!load) return fmt::format("'{}': not unbounded, square:S or disc:R", text);
    std::string error;
    if (!load(text, t.shape, error)) return fmt::format("'{}': {}", text, error);
    if (!t.shape.bounded() || t.shape.size() < 2) return fmt::format("'{}': the shape needs at least two cells", text);
  }
  out = std::move(t);
  return {};
}

namespace {

std::int64_t sign(std::int64_t v) { return v > 0 ? 1 : (v < 0 ? -1 : 0); }

bool touches(const world::World& w, Cell c) {
  for (const Dir d : lattice::kAllDirs)
    if (w.has_block(lattice::neighbour(c, d))) return true;
  return false;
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

/// `origin` with `i` moves made along x and `j` along y toward the marker.
Cell moved_toward(Cell origin, std::int64_t i, std::int64_t j) {
  return Cell{static_cast<std::int32_t>(origin.x - sign(origin.x) * i),
              static_cast<std::int32_t>(origin.y - sign(origin.y) * j)};
}

/// The URBG interface over the world's generator, for the binomial draws of random_manhattan.
struct RngBits {
  using result_type = std::uint64_t;
  static constexpr result_type min() { return 0; }
  static constexpr result_type max() { return ~result_type{0}; }
  world::Rng* rng;
  result_type operator()() { return rng->next(); }
};

}  // namespace

Cell approach_cell_after(Cell origin, std::int64_t k, Approach approach) {
  const std::int64_t ax = std::llabs(origin.x);
  const std::int64_t ay = std::llabs(origin.y);
  if (k <= 0) return origin;
  if (k >= ax + ay) return Cell{0, 0};
  switch (approach) {
    case Approach::line:
      return line_cell_after(origin, k);
    case Approach::axis_first:
      // all of x first, then y
      return k <= ax ? moved_toward(origin, k, 0) : moved_toward(origin, ax, k - ax);
    case Approach::larger_first: {
      // the larger difference alone until the two are equal, then x and y in turn, x first
      const std::int64_t diff = std::llabs(ax - ay);
      const bool x_larger = ax >= ay;
      if (k <= diff) return x_larger ? moved_toward(origin, k, 0) : moved_toward(origin, 0, k);
      const std::int64_t j = k - diff;
      const std::int64_t xs = (j + 1) / 2 + (x_larger ? diff : 0);
      const std::int64_t ys = j / 2 + (x_larger ? 0 : diff);
      return moved_toward(origin, xs, ys);
    }
    case Approach::random_manhattan:
      break;
  }
  throw std::invalid_argument("approach_cell_after: random_manhattan has no closed form");
}

Cell approach_contact(const world::World& w, Cell entry, Approach approach, world::Rng* rng) {
  const lattice::Box b = w.structure_bounds();
  // no cell farther than `reach` from the marker on either axis can touch the structure
  const std::int64_t reach =
      std::max({std::llabs(b.min.x), std::llabs(b.max.x), std::llabs(b.min.y), std::llabs(b.max.y)}) + 2;
  const lattice::Box near = b.grown(1);
  world::Rng fallback(1);
  world::Rng& draws = rng != nullptr ? *rng : fallback;
  Cell p = entry;
  if (approach != Approach::random_manhattan) {
    // jump along the path to its last cell outside the box of cells that could touch the
    // structure (the path moves monotonically toward the marker, so once in it stays in)
    if (!near.contains(entry)) {
      std::int64_t outside = 0;
      std::int64_t inside = std::llabs(entry.x) + std::llabs(entry.y);
      while (inside - outside > 1) {
        const std::int64_t mid = outside + (inside - outside) / 2;
        (near.contains(approach_cell_after(entry, mid, approach)) ? inside : outside) = mid;
      }
      p = approach_cell_after(entry, outside, approach);
    }
  } else {
    // random_manhattan: jump in binomial strides while the stride can neither reach the box nor
    // exhaust an axis (so every move of it is x or y with probability 1/2), and straight along an
    // exhausted axis
    RngBits bits{&draws};
    for (int guard = 0; guard < 10'000; ++guard) {
      const std::int64_t ax = std::llabs(p.x);
      const std::int64_t ay = std::llabs(p.y);
      const std::int64_t far = std::max(ax, ay) - reach - 1;
      if (far <= 0) break;
      if (ax > 0 && ay > 0) {
        const std::int64_t m = std::min(far, std::min(ax, ay));
        if (m < 2) {
          // an axis nearly exhausted: one move as the engine makes it
          Dir moves[2]{};
          (void)algorithms::engine_detail::approach_moves(approach, p, entry, draws, moves);
          p = lattice::neighbour(p, moves[0]);
          continue;
        }
        std::binomial_distribution<std::int64_t> xs(m, 0.5);
        const std::int64_t i = xs(bits);
        p = moved_toward(p, i, m - i);
      } else {
        p = moved_toward(p, ax > 0 ? far : 0, ay > 0 ? far : 0);
        break;
      }
    }
  }
  // then move by move, as the engine moves a robot
  for (std::int64_t guard = 0; !touches(w, p); ++guard) {
    if (guard > 8 * reach + 16) throw std::logic_error("approach_contact: the path missed the structure");
    Dir moves[2];
    if (algorithms::engine_detail::approach_moves(approach, p, entry, draws, moves) == 0)
      throw std::logic_error("approach_contact: at the marker");
    p = lattice::neighbour(p, moves[0]);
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
  world::Params p;
  p.algorithm = o.algorithm;
  p.algorithm_params = o.algorithm_params;
  p.robots = 1;
  p.seed = seed;
  p.message_delay = o.message_delay;
  p.attach_time = 1;
  p.give_up_steps = 0.0;
  p.approach_path = to_string(o.approach);
  if (o.walk) p.entry_radius = o.radius;
  // one block more than the largest n, so D is measured with n = max_blocks blocks in place;
  // a communicative structure may have a finite target instead
  const algorithms::Algorithm& alg = algorithms::algorithm_named(o.algorithm);
  const bool finite = o.target.bounded() && alg.builds_shapes();
  const world::Scenario sc = finite ? sim::shape_scenario(o.target, p) : sim::unbounded_scenario(o.max_blocks + 1, p);
  world::Scenario circle = sc;
  circle.params.entry_radius = o.radius;
  world::World w = sim::make_world(sc, alg);
  world::Robot& robot = w.robots[0];
  DistanceRecorder recorder;
  std::vector<sim::Observer*> observers = {&recorder};
  observers.insert(observers.end(), extra.begin(), extra.end());
  for (sim::Observer* x : extra) x->on_start(sc, w);
  std::vector<DnSample> d;
  d.reserve(static_cast<std::size_t>(std::max<std::int64_t>(0, o.max_blocks)));
  const std::int64_t bound = 1'000'000 + 400 * o.max_blocks;
  while (static_cast<std::int64_t>(w.block_count()) <= o.max_blocks && !sim::complete(sc, w)) {
    if (!o.walk) {
      // the robot is far away: the messages in flight arrive before it does
      robot.phase = world::RobotPhase::idle;
      while (!w.messages.empty()) sim::step(sc, alg, w, extra);
      // a random point of the large circle, and the robot's own path from it to the perimeter
      const double radius = sim::entry_radius(circle, w);
      const double theta = 2.0 * std::numbers::pi * w.rng.uniform();
      const Cell entry{static_cast<std::int32_t>(std::lround(radius * std::cos(theta))),
                       static_cast<std::int32_t>(std::lround(radius * std::sin(theta)))};
      const Cell contact = approach_contact(w, entry, o.approach, &w.rng);
      w.put_robot(world::RobotId{0}, contact);
      robot.origin = entry;
      robot.phase = world::RobotPhase::approach;
      w.memory.clear(0);  // it sets out afresh, as the engine's robots do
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
