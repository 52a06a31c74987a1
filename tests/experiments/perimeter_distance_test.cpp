// The D(n) experiment of §6.1 (Fig. 8): the fast-forwarded approach is exactly the walk in from
// the circle, and the experiment's basic properties hold at small sizes.

#include <gtest/gtest.h>

#include <cmath>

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

}  // namespace
}  // namespace swarmbuild
