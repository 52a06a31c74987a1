// The rule-free baseline: Fig. 2 read from the local view agrees with the world's rule on every
// neighbourhood; the world never has to refuse it; and it seals target cells off, so it leaves
// shapes unfinished where Algorithm 2 completes them (docs/algorithms.md).

#include <gtest/gtest.h>

#include <algorithm>

#include "support/test_support.hpp"
#include "swarmbuild/algorithms/baseline.hpp"
#include "swarmbuild/experiments/invariants.hpp"
#include "swarmbuild/experiments/run.hpp"
#include "swarmbuild/sim/step.hpp"

namespace swarmbuild::algorithms::baseline {
namespace {

TEST(Baseline, ItsReadingOfFig2AgreesWithTheWorldsOnEveryNeighbourhood) {
  world::Params p;
  p.algorithm = "baseline";
  const world::Scenario sc = sim::unbounded_scenario(100, p);
  // every subset of the four sides and the four diagonals around an empty cell (1, 1)
  for (unsigned mask = 1; mask < 256; ++mask) {
    world::World w = testing::bare_world(sc);
    const lattice::Cell around[8] = {{2, 1}, {1, 2}, {0, 1}, {1, 0}, {2, 2}, {0, 2}, {0, 0}, {2, 0}};
    for (int i = 0; i < 8; ++i)
      if ((mask & (1U << i)) != 0 && !w.has_block(around[i])) (void)w.add_block(around[i]);
    const lattice::Cell c{1, 1};
    EXPECT_EQ(attachable(look(sc, w, c, false)), world::attachment_legal(w, c)) << "mask " << mask;
  }
}

TEST(Baseline, TheWorldNeverRefusesItButItLeavesShapesUnfinished) {
  int unfinished = 0;
  int gaps = 0;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    world::Params p;
    p.algorithm = "baseline";
    p.robots = 10;
    p.seed = seed;
    p.stall_steps = 2000;
    const world::Scenario sc = sim::square_scenario(15, p);
    world::World w = sim::make_world(sc);
    experiments::InvariantChecker checker(1);
    sim::Observer* obs[] = {&checker};
    const experiments::Summary s = experiments::run(sc, w, obs);
    EXPECT_EQ(s.refused_attachments, 0);
    unfinished += s.completed ? 0 : 1;
    for (const std::string& v : checker.violations()) {
      EXPECT_EQ(v.find("connected"), std::string::npos) << v;
      EXPECT_EQ(v.find("illegal"), std::string::npos) << v;
      gaps += v.find("gap") != std::string::npos ? 1 : 0;
    }
  }
  EXPECT_EQ(unfinished, 6) << "the baseline completed a 15x15 square; the paper's rules would be pointless";
  EXPECT_GT(gaps, 0);
}

TEST(Baseline, ItsSitesAreWhereFig2AllowsABlockInTheTarget) {
  world::Params p;
  p.algorithm = "baseline";
  const world::Scenario sc = sim::square_scenario(5, p);
  world::World w = testing::bare_world(sc);
  // the marker alone: its four neighbours
  EXPECT_EQ(open_sites(sc, w).size(), 4U);
  (void)w.add_block({1, 0});
  (void)w.add_block({-1, 0});
  // a row of three: the two ends and the three cells above and below it, one neighbour each
  const auto sites = open_sites(sc, w);
  for (const lattice::Cell c : sites) EXPECT_TRUE(world::attachment_legal(w, c) && sc.target.contains(c));
  EXPECT_EQ(sites.size(), 8U);
  // with (-1, -1) and (1, -1) in place, (0, -1) has three sides taken: sealed off for good
  (void)w.add_block({0, 1});
  (void)w.add_block({1, 1});
  (void)w.add_block({-1, 1});
  (void)w.add_block({1, -1});
  (void)w.add_block({-1, -1});
  const auto later = open_sites(sc, w);
  EXPECT_EQ(std::count(later.begin(), later.end(), lattice::Cell{0, -1}), 0)
      << "between (-1,-1) and (1,-1) with (0,0) above";
}

}  // namespace
}  // namespace swarmbuild::algorithms::baseline
