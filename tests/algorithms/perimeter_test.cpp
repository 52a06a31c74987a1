// Perimeter following and the corners of Fig. 3, from the robot's 3x3 view alone.

#include "swarmbuild/algorithms/perimeter.hpp"

#include <gtest/gtest.h>

#include <set>

#include "support/test_support.hpp"

namespace swarmbuild {
namespace {

using algorithms::Corner;
using algorithms::LocalView;
using lattice::Cell;
using lattice::Dir;

/// A view from a 3x3 picture, first row north: '#' block, anything else free.
LocalView view(const char* north, const char* middle, const char* south) {
  LocalView v;
  const char* rows[3] = {north, middle, south};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      if (rows[r][c] == '#') v.set_block(c - 1, 1 - r);
  return v;
}

TEST(Corners, ALeftCornerIsWhereTheWallOnTheLeftEnds) {
  // heading east along the south face of a block: the wall ends ahead
  EXPECT_EQ(algorithms::corner_at(view("...", "...", "..."), Dir::east), Corner::none);
  EXPECT_EQ(algorithms::corner_at(view(".#.", "...", "..."), Dir::east), Corner::left);
  EXPECT_EQ(algorithms::corner_at(view(".##", "...", "..."), Dir::east), Corner::none) << "the wall goes on";
}

TEST(Corners, ARightCornerHasBlocksOnTheLeftAndAhead) {
  EXPECT_EQ(algorithms::corner_at(view(".#.", "..#", "..."), Dir::east), Corner::right);
  // the same nook seen heading north: the wall is on the west, the block ahead to the north
  EXPECT_EQ(algorithms::corner_at(view(".#.", "#..", "..."), Dir::north), Corner::right);
}

TEST(Corners, ADiagonalCellRoundAConvexCornerIsNoCorner) {
  // the robot has stepped past the end of the wall: nothing on its left
  EXPECT_EQ(algorithms::corner_at(view("#..", "...", "..."), Dir::east), Corner::none);
}

TEST(Perimeter, ArrivalPutsTheStructureOnTheLeft) {
  EXPECT_EQ(algorithms::arrival_heading(view(".#.", "...", "...")), Dir::east);
  EXPECT_EQ(algorithms::arrival_heading(view("...", "#..", "...")), Dir::north);
  EXPECT_EQ(algorithms::arrival_heading(view("...", "...", ".#.")), Dir::west);
  EXPECT_EQ(algorithms::arrival_heading(view("...", "..#", "...")), Dir::south);
}

TEST(Perimeter, TheLeftHandRuleCirclesASingleBlockCounterClockwiseThroughItsEightNeighbours) {
  world::Params p;
  const world::Scenario sc = sim::unbounded_scenario(10, p);
  const world::World w = testing::bare_world(sc);
  Cell pos{0, -1};
  Dir heading = Dir::east;
  std::vector<Cell> path;
  for (int i = 0; i < 8; ++i) {
    const Dir d = algorithms::perimeter_move(algorithms::look(sc, w, pos, false), heading);
    pos = lattice::neighbour(pos, d);
    heading = d;
    path.push_back(pos);
  }
  const std::vector<Cell> expected = {{1, -1}, {1, 0}, {1, 1}, {0, 1}, {-1, 1}, {-1, 0}, {-1, -1}, {0, -1}};
  EXPECT_EQ(path, expected);
}

TEST(Perimeter, EveryCellOfTheTourTouchesTheStructureOrItsCorner) {
  world::Params p;
  const world::Scenario sc = sim::unbounded_scenario(10, p);
  world::World w = testing::bare_world(sc);
  for (const Cell c : {Cell{1, 0}, Cell{2, 0}, Cell{2, 1}, Cell{0, -1}}) testing::place(sc, w, c);
  Cell pos{-1, 0};
  Dir heading = Dir::south;
  std::set<Cell> seen;
  for (int i = 0; i < 40; ++i) {
    const algorithms::LocalView v = algorithms::look(sc, w, pos, false);
    bool near = false;
    for (int ox = -1; ox <= 1; ++ox)
      for (int oy = -1; oy <= 1; ++oy) near = near || v.block(ox, oy);
    ASSERT_TRUE(near) << lattice::to_string(pos);
    ASSERT_FALSE(w.has_block(pos));
    seen.insert(pos);
    const Dir d = algorithms::perimeter_move(v, heading);
    pos = lattice::neighbour(pos, d);
    heading = d;
  }
  EXPECT_GE(seen.size(), 14U);
}

TEST(PerimeterMove, TableAgreesWithTheLeftHandRuleForEveryNeighbourhood) {
  for (unsigned blocks = 0; blocks < 512; ++blocks)
    for (const Dir heading : lattice::kAllDirs) {
      algorithms::LocalView v;
      for (int oy = -1; oy <= 1; ++oy)
        for (int ox = -1; ox <= 1; ++ox)
          if ((blocks & algorithms::LocalView::bit(ox, oy)) != 0) v.set_block(ox, oy);
      // the rule as §4.1 states it: left if free, else ahead, else right, else back
      Dir expected = heading;
      for (const Dir d : {lattice::left_of(heading), heading, lattice::right_of(heading), lattice::opposite(heading)})
        if (!v.block(d)) {
          expected = d;
          break;
        }
      ASSERT_EQ(algorithms::perimeter_move(v, heading), expected)
          << "blocks " << blocks << " heading " << lattice::to_string(heading);
    }
}

}  // namespace
}  // namespace swarmbuild
