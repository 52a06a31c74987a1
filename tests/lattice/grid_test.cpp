// The lattice: directions turn as the paper's counter-clockwise tour needs, and the growable
// grid keeps every value as it grows in any direction.

#include "swarmbuild/lattice/grid.hpp"

#include <gtest/gtest.h>

namespace swarmbuild::lattice {
namespace {

TEST(Directions, LeftIsAQuarterTurnCounterClockwise) {
  EXPECT_EQ(left_of(Dir::east), Dir::north);
  EXPECT_EQ(left_of(Dir::south), Dir::east);
  EXPECT_EQ(right_of(Dir::east), Dir::south);
  EXPECT_EQ(opposite(Dir::west), Dir::east);
  EXPECT_EQ(neighbour(Cell{2, 3}, Dir::north), (Cell{2, 4}));
  EXPECT_EQ(axis_of(Dir::west), Axis::row);
  EXPECT_EQ(manhattan(Cell{-1, 2}, Cell{3, -1}), 7);
}

TEST(Grid, ReadsOutsideTheBoxAreTheFillValue) {
  Grid<int> g(-1);
  EXPECT_EQ(g.get(Cell{100, -100}), -1);
  g.set(Cell{0, 0}, 7);
  EXPECT_EQ(g.get(Cell{0, 0}), 7);
  EXPECT_EQ(g.get(Cell{1, 0}), -1);
}

TEST(Grid, GrowingInEveryDirectionKeepsEveryValue) {
  Grid<int> g(0);
  int v = 1;
  std::vector<std::pair<Cell, int>> written;
  for (int r = 0; r < 300; r += 7)
    for (const Cell c : {Cell{r, 0}, Cell{-r, 3}, Cell{5, r * 2}, Cell{-2, -r * 3}}) {
      g.set(c, v);
      written.emplace_back(c, v++);
    }
  for (const auto& [c, value] : written) {
    // later writes to the same cell win
    int expect = value;
    for (const auto& [c2, v2] : written)
      if (c2 == c) expect = v2;
    EXPECT_EQ(g.get(c), expect) << to_string(c);
  }
  EXPECT_TRUE(g.allocated().contains(Cell{-2, -294 * 3}));
}

TEST(Box, IncludeGrowsToHoldEveryCell) {
  Box b;
  EXPECT_TRUE(b.empty());
  b.include(Cell{2, -1});
  b.include(Cell{-3, 4});
  EXPECT_EQ(b.min, (Cell{-3, -1}));
  EXPECT_EQ(b.max, (Cell{2, 4}));
  EXPECT_EQ(b.width(), 6);
  EXPECT_EQ(b.height(), 6);
}

}  // namespace
}  // namespace swarmbuild::lattice
