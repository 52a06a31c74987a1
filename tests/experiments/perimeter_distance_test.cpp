// The D(n) experiment of §6.1 (Fig. 8): the fast-forwarded approach is exactly the walk in from
// the circle, and the experiment's basic properties hold at small sizes.

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>

#include "swarmbuild/algorithms/engine.hpp"

#include "swarmbuild/experiments/perimeter_distance.hpp"
#include "swarmbuild/experiments/stats.hpp"
#include "swarmbuild/sim/scenarios.hpp"
#include "swarmbuild/sim/step.hpp"

namespace swarmbuild {
namespace {

using experiments::Approach;
using experiments::DnOptions;
using experiments::DnSample;

std::vector<std::int64_t> distances(const std::vector<DnSample>& s) {
  std::vector<std::int64_t> d;
  for (const DnSample& x : s) d.push_back(x.d);
  return d;
}

TEST(PerimeterDistance, FastForwardedApproachGivesExactlyTheDistancesOfWalkingInFromTheCircle) {
  for (const auto a : {"inert", "communicative"})
    for (const std::uint64_t seed : {1ULL, 2ULL, 3ULL}) {
      DnOptions o;
      o.algorithm = a;
      o.max_blocks = 120;
      o.radius = 400.0;
      DnOptions walk = o;
      walk.walk = true;
      const auto fast = measure_dn(o, seed);
      const auto slow = measure_dn(walk, seed);
      ASSERT_EQ(fast.size(), 120U);
      EXPECT_EQ(distances(fast), distances(slow)) << a << " seed " << seed;
    }
}

TEST(PerimeterDistance, TheStraightLineShortcutLandsOnTheSameCellAsFollowingTheLineStepByStep) {
  // the jump along the digital line must agree with the move-by-move path for any entry point
  world::Params p;
  p.algorithm = "inert";
  p.robots = 0;
  const world::Scenario sc = sim::unbounded_scenario(1000, p);
  world::World w = sim::make_world(sc);
  for (int x = -3; x <= 4; ++x) (void)w.add_block(lattice::Cell{x, 1});
  world::Rng rng(99);
  for (int i = 0; i < 2000; ++i) {
    const double theta = 2.0 * 3.141592653589793 * rng.uniform();
    const double r = 30.0 + 3000.0 * rng.uniform();
    const lattice::Cell entry{static_cast<std::int32_t>(std::lround(r * std::cos(theta))),
                              static_cast<std::int32_t>(std::lround(r * std::sin(theta)))};
    // the reference: walk the whole line with the simulator's rule, a cell at a time
    lattice::Cell c = entry;
    const auto touches = [&](lattice::Cell q) {
      for (const lattice::Dir d : lattice::kAllDirs)
        if (w.has_block(lattice::neighbour(q, d))) return true;
      return false;
    };
    while (!touches(c)) {
      const std::int64_t ddx = -c.x;
      const std::int64_t ddy = -c.y;
      const lattice::Cell mx = lattice::neighbour(c, ddx > 0 ? lattice::Dir::east : lattice::Dir::west);
      const lattice::Cell my = lattice::neighbour(c, ddy > 0 ? lattice::Dir::north : lattice::Dir::south);
      if (ddx == 0 || ddy == 0) {
        c = ddx != 0 ? mx : my;
        continue;
      }
      const auto off = [&](lattice::Cell q) {
        const std::int64_t v = (std::int64_t{q.x} - entry.x) * (-std::int64_t{entry.y}) -
                               (std::int64_t{q.y} - entry.y) * (-std::int64_t{entry.x});
        return v < 0 ? -v : v;
      };
      c = off(mx) <= off(my) ? mx : my;
    }
    EXPECT_EQ(experiments::approach_contact(w, entry, Approach::line), c) << lattice::to_string(entry);
  }
}

TEST(PerimeterDistance, CommunicativeDistancesGrowMoreSlowlyThanInertOnesAtSmallSizes) {
  // a small-size version of Fig. 8: mean D over 8 runs for n up to 200
  double mean[2] = {0.0, 0.0};
  for (const auto a : {"inert", "communicative"}) {
    double total = 0.0;
    for (std::uint64_t seed = 1; seed <= 8; ++seed) {
      DnOptions o;
      o.algorithm = a;
      o.max_blocks = 200;
      for (const DnSample& s : measure_dn(o, seed)) total += static_cast<double>(s.d);
    }
    mean[std::string_view(a) == "inert" ? 0 : 1] = total / (8.0 * 200.0);
  }
  EXPECT_GT(mean[0], mean[1]);
}

TEST(PerimeterDistance, TheAxisFirstApproachGrowsInertBlocksIntoALineWithLinearDistance) {
  DnOptions o;
  o.algorithm = "inert";
  o.approach = Approach::axis_first;
  o.max_blocks = 300;
  const auto s = measure_dn(o, 5);
  EXPECT_EQ(std::min(s.back().width, s.back().height), 1);
  std::vector<double> n;
  std::vector<double> d;
  for (const DnSample& x : s) {
    n.push_back(static_cast<double>(x.n));
    d.push_back(static_cast<double>(x.d));
  }
  EXPECT_NEAR(experiments::fit_power_law(n, d).slope, 1.0, 0.1);
}

TEST(PerimeterDistance, EverySampleRecordsTheStructureItMet) {
  DnOptions o;
  o.algorithm = "communicative";
  o.max_blocks = 50;
  const auto s = measure_dn(o, 11);
  ASSERT_EQ(s.size(), 50U);
  for (std::size_t i = 0; i < s.size(); ++i) {
    EXPECT_EQ(s[i].n, static_cast<std::int64_t>(i + 1));
    EXPECT_GE(s[i].d, 0);
    EXPECT_GE(s[i].width * s[i].height, s[i].n);
  }
}

TEST(PerimeterDistance, EveryDeterministicApproachFastForwardedGivesExactlyTheDistancesOfWalkingIn) {
  // the engine walks the robot in on the run parameter approach_path, move by move through sim::step
  for (const Approach path : {Approach::axis_first, Approach::larger_first})
    for (const auto a : {"inert", "communicative"})
      for (const std::uint64_t seed : {1ULL, 2ULL}) {
        DnOptions o;
        o.algorithm = a;
        o.approach = path;
        o.max_blocks = 80;
        o.radius = 300.0;
        DnOptions walk = o;
        walk.walk = true;
        EXPECT_EQ(distances(measure_dn(o, seed)), distances(measure_dn(walk, seed)))
            << experiments::to_string(path) << " " << a << " seed " << seed;
      }
}

/// The structure of the shortcut tests: a bar and a column off the marker.
world::World shortcut_world() {
  world::Params p;
  p.algorithm = "inert";
  p.robots = 0;
  world::World w = sim::make_world(sim::unbounded_scenario(1000, p));
  for (int x = -3; x <= 4; ++x) (void)w.add_block(lattice::Cell{x, 1});
  for (int y = -5; y <= -1; ++y) (void)w.add_block(lattice::Cell{2, y});
  return w;
}

bool touches_in(const world::World& w, lattice::Cell q) {
  for (const lattice::Dir d : lattice::kAllDirs)
    if (w.has_block(lattice::neighbour(q, d))) return true;
  return false;
}

lattice::Cell random_entry(world::Rng& rng) {
  const double theta = 2.0 * 3.141592653589793 * rng.uniform();
  const double r = 30.0 + 3000.0 * rng.uniform();
  return lattice::Cell{static_cast<std::int32_t>(std::lround(r * std::cos(theta))),
                       static_cast<std::int32_t>(std::lround(r * std::sin(theta)))};
}

TEST(PerimeterDistance, TheAxisFirstAndLargerFirstShortcutsLandOnTheSameCellAsMovingStepByStep) {
  const world::World w = shortcut_world();
  world::Rng rng(7);
  for (const Approach path : {Approach::line, Approach::axis_first, Approach::larger_first})
    for (int i = 0; i < 2000; ++i) {
      const lattice::Cell entry = random_entry(rng);
      // the reference: the path's own rule, a cell at a time from the entry point
      lattice::Cell c = entry;
      while (!touches_in(w, c)) {
        const std::int64_t ax = std::llabs(c.x);
        const std::int64_t ay = std::llabs(c.y);
        bool x_move = ay == 0;
        if (ax != 0 && ay != 0) x_move = path == Approach::axis_first ? true : ax >= ay;
        if (path == Approach::line) {
          lattice::Dir moves[2];
          (void)algorithms::engine_detail::greedy_moves(c, entry, lattice::Cell{0, 0}, moves);
          c = lattice::neighbour(c, moves[0]);
          continue;
        }
        if (x_move)
          c.x -= c.x > 0 ? 1 : -1;
        else
          c.y -= c.y > 0 ? 1 : -1;
      }
      EXPECT_EQ(experiments::approach_contact(w, entry, path), c)
          << experiments::to_string(path) << " from " << lattice::to_string(entry);
    }
}

TEST(PerimeterDistance, TheClosedFormsOfTheApproachPathsMatchTheirMoveByMovePaths) {
  world::Rng rng(11);
  world::Rng unused(1);
  for (const Approach path : {Approach::line, Approach::axis_first, Approach::larger_first})
    for (int i = 0; i < 300; ++i) {
      const lattice::Cell entry = random_entry(rng);
      lattice::Cell c = entry;
      const std::int64_t total = std::llabs(entry.x) + std::llabs(entry.y);
      for (std::int64_t k = 0; k < total; ++k) {
        ASSERT_EQ(experiments::approach_cell_after(entry, k, path), c)
            << experiments::to_string(path) << " from " << lattice::to_string(entry) << " after " << k;
        lattice::Dir moves[2];
        ASSERT_GT(algorithms::engine_detail::approach_moves(path, c, entry, unused, moves), 0);
        c = lattice::neighbour(c, moves[0]);
      }
    }
}

TEST(PerimeterDistance, TheRandomManhattanShortcutReachesTheStructureWithTheDistributionOfMovingStepByStep) {
  // the binomial strides against a walk of single random moves: where on the structure robots
  // from one entry point arrive, counted over many draws
  const world::World w = shortcut_world();
  const lattice::Cell entry{300, -420};
  std::map<std::pair<int, int>, double> jumped;
  std::map<std::pair<int, int>, double> walked;
  world::Rng a(3);
  world::Rng b(4);
  const int draws = 4000;
  for (int i = 0; i < draws; ++i) {
    const lattice::Cell j = experiments::approach_contact(w, entry, Approach::random_manhattan, &a);
    jumped[{j.x, j.y}] += 1.0;
    lattice::Cell c = entry;
    while (!touches_in(w, c)) {
      lattice::Dir moves[2];
      (void)algorithms::engine_detail::approach_moves(Approach::random_manhattan, c, entry, b, moves);
      c = lattice::neighbour(c, moves[0]);
    }
    walked[{c.x, c.y}] += 1.0;
  }
  // every contact cell's share agrees within five standard errors (and a little for rare ones)
  std::set<std::pair<int, int>> cells;
  for (const auto& [k, v] : jumped) cells.insert(k);
  for (const auto& [k, v] : walked) cells.insert(k);
  for (const auto& k : cells) {
    const double p = (jumped[k] + walked[k]) / (2.0 * draws);
    const double se = std::sqrt(2.0 * p * (1.0 - p) / draws);
    EXPECT_NEAR(jumped[k] / draws, walked[k] / draws, 5.0 * se + 0.002) << k.first << "," << k.second;
  }
}

TEST(PerimeterDistance, AFiniteTargetEndsTheCommunicativeMeasurementWhenComplete) {
  DnOptions o;
  o.algorithm = "communicative";
  o.max_blocks = 500;
  experiments::DnTarget t;
  ASSERT_EQ(experiments::parse_dn_target("square:9", nullptr, t), "");
  o.target = t.shape;
  const auto s = measure_dn(o, 3);
  // D measured for n = 1 .. 80: the 81st block completes the square
  ASSERT_EQ(s.size(), 80U);
  EXPECT_LE(s.back().width, 9);
  EXPECT_LE(s.back().height, 9);
  // an inert structure ignores the target and grows without bound
  o.algorithm = "inert";
  o.max_blocks = 120;
  EXPECT_EQ(measure_dn(o, 3).size(), 120U);
}

TEST(PerimeterDistance, DnTargetsAreReadOrRefusedWithTheProblem) {
  experiments::DnTarget t;
  EXPECT_EQ(experiments::parse_dn_target("unbounded", nullptr, t), "");
  EXPECT_FALSE(t.shape.bounded());
  EXPECT_EQ(experiments::parse_dn_target("disc:5", nullptr, t), "");
  EXPECT_EQ(t.shape.size(), 81);  // the cells within 5 of the marker
  EXPECT_EQ(experiments::parse_dn_target("square:45", nullptr, t), "");
  EXPECT_EQ(t.shape.size(), 45 * 45);
  EXPECT_NE(experiments::parse_dn_target("square:", nullptr, t), "");
  EXPECT_NE(experiments::parse_dn_target("square:1", nullptr, t), "");
  EXPECT_NE(experiments::parse_dn_target("disc:x", nullptr, t), "");
  EXPECT_NE(experiments::parse_dn_target("no-such-file.txt", nullptr, t), "");
  EXPECT_EQ(t.text, "square:45");  // unchanged by a refusal
}

}  // namespace
}  // namespace swarmbuild
