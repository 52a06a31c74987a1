// Algorithm 1 (§4.1): the corner rule of Fig. 3 and 4, the permissible sites, and exact
// completion of the fenced square and of unbounded sheets with many robots.

#include "swarmbuild/algorithms/inert.hpp"

#include <gtest/gtest.h>

#include "support/test_support.hpp"

namespace swarmbuild {
namespace {

using algorithms::LocalView;
using algorithms::inert::Decision;
using algorithms::inert::Memory;
using lattice::Cell;
using lattice::Dir;

LocalView left_corner_view() {
  LocalView v;
  v.set_block(0, 1);  // wall on the left (north) of a robot heading east, ending here
  return v;
}

LocalView right_corner_view() {
  LocalView v;
  v.set_block(0, 1);
  v.set_block(1, 0);
  return v;
}

TEST(AlgorithmOne, AttachesAtARightCornerWhateverTheFlag) {
  for (const bool flag : {false, true}) {
    Memory m{flag};
    EXPECT_EQ(algorithms::inert::decide(right_corner_view(), Dir::east, m), Decision::attach);
  }
}

TEST(AlgorithmOne, PassesTheFirstLeftCornerAndAttachesAtTheNext) {
  Memory m{false};
  EXPECT_EQ(algorithms::inert::decide(left_corner_view(), Dir::east, m), Decision::move);
  EXPECT_TRUE(m.passed_left_corner);
  EXPECT_EQ(algorithms::inert::decide(left_corner_view(), Dir::east, m), Decision::attach);
}

TEST(AlgorithmOne, NeverAttachesAlongAStraightWall) {
  LocalView v;
  v.set_block(0, 1);
  v.set_block(1, 1);
  Memory m{true};
  EXPECT_EQ(algorithms::inert::decide(v, Dir::east, m), Decision::move);
}

TEST(AlgorithmOne, TheFenceForbidsALeftCornerOutsideItButItStillCountsAsPassed) {
  LocalView v = left_corner_view();
  v.set_fenced_out(0, 0);
  Memory m{true};
  EXPECT_EQ(algorithms::inert::decide(v, Dir::east, m), Decision::move);
  EXPECT_TRUE(m.passed_left_corner);
}

TEST(PermissibleSites, TheMarkerAloneHasFourAndADominoHasFour) {
  world::Params p;
  p.algorithm = "inert";
  const world::Scenario sc = sim::unbounded_scenario(100, p);
  world::World w = testing::bare_world(sc);
  EXPECT_EQ(algorithms::inert::permissible_sites(sc, w).size(), 4U);
  testing::place(sc, w, Cell{1, 0});
  const std::vector<Cell> sites = algorithms::inert::permissible_sites(sc, w);
  const std::vector<Cell> expected = {Cell{-1, 0}, Cell{0, 1}, Cell{1, -1}, Cell{2, 0}};
  EXPECT_EQ(sites, expected);
}

TEST(PermissibleSites, ACaseThreeLeftCornerAfterARightCornerIsNotASite) {
  // Fig. 4 case 3: a partial bottom row x = 0..1 under a full row x = 0..3; heading east
  // along y = -1 the robot turns right at (2,-1) and then meets the left corner at (3,-1):
  // attaching there would put two separate blocks in row y = -1
  world::Params p;
  p.algorithm = "inert";
  const world::Scenario sc = sim::unbounded_scenario(100, p);
  world::World w = testing::bare_world(sc);
  for (const Cell c : {Cell{1, 0}, Cell{2, 0}, Cell{3, 0}, Cell{0, -1}, Cell{1, -1}}) testing::place(sc, w, c);
  const std::vector<Cell> sites = algorithms::inert::permissible_sites(sc, w);
  EXPECT_NE(std::find(sites.begin(), sites.end(), Cell{2, -1}), sites.end()) << "the right corner";
  EXPECT_EQ(std::find(sites.begin(), sites.end(), Cell{3, -1}), sites.end()) << "case 3";
}

TEST(InertCompletion, BuildsTheFencedSquareExactlyWithOneToAHundredRobots) {
  for (const int n : {1, 4, 9, 21})
    for (const int robots : {1, 2, 5, 10, 30, 100})
      for (const int attach : {1, 3})
        for (std::uint64_t seed = 1; seed <= 3; ++seed) {
          world::Params p;
          p.algorithm = "inert";
          p.robots = robots;
          p.attach_time = attach;
          p.seed = seed;
          const testing::CheckedRun r = testing::run_checked(sim::square_scenario(n, p), 64);
          ASSERT_TRUE(r.violations.empty()) << r.violations.front() << " n=" << n << " robots=" << robots;
          ASSERT_TRUE(r.summary.completed) << "n=" << n << " robots=" << robots << " seed=" << seed;
          ASSERT_EQ(r.summary.structure_blocks, std::int64_t{n} * n);
        }
}

TEST(InertCompletion, GrowsAnUnboundedSheetWithoutGapsToTheRequestedSize) {
  for (const int robots : {1, 7, 40}) {
    world::Params p;
    p.algorithm = "inert";
    p.robots = robots;
    const testing::CheckedRun r = testing::run_checked(sim::unbounded_scenario(300, p), 32);
    EXPECT_TRUE(r.violations.empty()) << (r.violations.empty() ? "" : r.violations.front());
    EXPECT_TRUE(r.summary.completed);
    EXPECT_EQ(r.summary.structure_blocks, 300);
  }
}

}  // namespace
}  // namespace swarmbuild
