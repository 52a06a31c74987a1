#include "swarmbuild/shape/validate.hpp"

#include <gtest/gtest.h>

#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

namespace swarmbuild::shape {
namespace {

/// A shape drawn as rows of '#' (target), 'M' (the marker's target cell) and '.', north row first.
Shape picture(std::initializer_list<std::string_view> rows) {
  std::vector<Cell> cells;
  Cell marker{};
  int line = 0;
  for (const std::string_view row : rows) {
    for (std::size_t i = 0; i < row.size(); ++i) {
      const Cell c{static_cast<int>(i), -line};
      if (row[i] == 'M') marker = c;
      if (row[i] == '#' || row[i] == 'M') cells.push_back(c);
    }
    ++line;
  }
  return Shape::from_cells(cells, marker);
}

std::vector<std::string> whats(const std::vector<Problem>& problems) {
  std::vector<std::string> out;
  for (const Problem& p : problems) out.push_back(p.what);
  return out;
}

TEST(Validate, AcceptsAFilledSquare) { EXPECT_TRUE(validate(Shape::square(21)).empty()); }

TEST(Validate, AcceptsTheUnboundedTarget) { EXPECT_TRUE(validate(Shape::unbounded()).empty()); }

TEST(Validate, ReportsATargetWithNoCells) {
  const auto problems = validate(Shape{});
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0].what, "target has no cells");
}

TEST(Validate, ReportsDisconnectedTargetNamingOneCellOfEachCutOffComponent) {
  // marker at line 3 col 1; the pieces at the top right and bottom right are cut off
  const Shape s = picture({
      "....##",
      "#.....",
      "M.....",
      "....#.",
      "....##",
  });
  const auto problems = validate(s);
  ASSERT_EQ(problems.size(), 1u) << ::testing::PrintToString(whats(problems));
  EXPECT_EQ(problems[0].what, "target is not connected: cell is cut off from the marker");
  // first cell of each component in north-to-south, west-to-east order, in lattice coordinates
  const std::vector<Cell> expected = {Cell{4, 2}, Cell{4, -1}};
  EXPECT_EQ(problems[0].where, expected);
}

TEST(Validate, ReportsAHoleOnceNamingItsNorthWestCell) {
  const Shape s = picture({
      "#####",
      "#...#",
      "#...#",
      "#...#",
      "M####",
  });
  const auto problems = validate(s);
  ASSERT_EQ(problems.size(), 1u) << ::testing::PrintToString(whats(problems));
  EXPECT_EQ(problems[0].what, "hole: 9 empty cells enclosed by the target, unreachable by robots");
  EXPECT_EQ(problems[0].where, std::vector<Cell>{(Cell{1, 3})});
}

TEST(Validate, ReportsEachHoleSeparately) {
  const Shape s = picture({
      "#######",
      "#..#..#",
      "#..#..#",
      "M######",
  });
  const auto problems = validate(s);
  ASSERT_EQ(problems.size(), 2u) << ::testing::PrintToString(whats(problems));
  EXPECT_EQ(problems[0].where, std::vector<Cell>{(Cell{1, 2})});
  EXPECT_EQ(problems[1].where, std::vector<Cell>{(Cell{4, 2})});
  EXPECT_EQ(problems[0].what, "hole: 4 empty cells enclosed by the target, unreachable by robots");
}

TEST(Validate, ReportsARingClosedOnlyDiagonallyAsAHole) {
  // the north-east corner is missing: the ring closes through a corner contact, which robots
  // moving between 4-connected cells cannot pass
  const Shape s = picture({
      "####.",
      "#...#",
      "#...#",
      "#...#",
      "M####",
  });
  const auto problems = validate(s);
  ASSERT_EQ(problems.size(), 1u) << ::testing::PrintToString(whats(problems));
  EXPECT_EQ(problems[0].what, "hole: 9 empty cells enclosed by the target, unreachable by robots");
  EXPECT_EQ(problems[0].where, std::vector<Cell>{(Cell{1, 3})});
}

TEST(Validate, ReportsAOneCellHoleAlsoAsAGapAlongRowAndColumn) {
  const Shape s = picture({
      "###",
      "#.#",
      "M##",
  });
  const auto problems = validate(s);
  ASSERT_EQ(problems.size(), 2u) << ::testing::PrintToString(whats(problems));
  EXPECT_EQ(problems[0].what, "hole: 1 empty cell enclosed by the target, unreachable by robots");
  EXPECT_EQ(problems[1].what, "gap one cell wide: empty cell between target cells along its row and its column");
  EXPECT_EQ(problems[1].where, std::vector<Cell>{(Cell{1, 1})});
}

TEST(Validate, ReportsEveryCellOfAOneWideSlotAsAGapAlongItsRow) {
  const Shape s = picture({
      "#.#",
      "#.#",
      "#M#",
  });
  const auto problems = validate(s);
  ASSERT_EQ(problems.size(), 2u) << ::testing::PrintToString(whats(problems));
  for (const Problem& p : problems)
    EXPECT_EQ(p.what, "gap one cell wide: empty cell between target cells along its row");
  EXPECT_EQ(problems[0].where, std::vector<Cell>{(Cell{0, 2})});
  EXPECT_EQ(problems[1].where, std::vector<Cell>{(Cell{0, 1})});
}

TEST(Validate, ReportsEveryCellOfAOneWideSlotAsAGapAlongItsColumn) {
  const Shape s = picture({
      "###",
      "M..",
      "###",
  });
  const auto problems = validate(s);
  ASSERT_EQ(problems.size(), 2u) << ::testing::PrintToString(whats(problems));
  for (const Problem& p : problems)
    EXPECT_EQ(p.what, "gap one cell wide: empty cell between target cells along its column");
  EXPECT_EQ(problems[0].where, std::vector<Cell>{(Cell{1, 0})});
  EXPECT_EQ(problems[1].where, std::vector<Cell>{(Cell{2, 0})});
}

TEST(Validate, ReportsMoreCellsThanTheLimit) {
  const Shape s = Shape::rectangle(4001, 4000);
  const auto problems = validate(s);
  ASSERT_EQ(problems.size(), 1u) << ::testing::PrintToString(whats(problems));
  EXPECT_EQ(problems[0].what, "target has 16004000 cells, more than the limit of 16000000");
  EXPECT_TRUE(problems[0].where.empty());
}

TEST(Validate, AcceptsExactlyTheCellLimit) { EXPECT_TRUE(validate(Shape::rectangle(4000, 4000)).empty()); }

TEST(Validate, ReportsABoundingBoxWiderThanTheLimit) {
  // two cells 4097 columns apart: also disconnected, but the box is refused before anything else
  const Shape s = Shape::from_cells({Cell{0, 0}, Cell{4096, 0}}, Cell{0, 0});
  const auto problems = validate(s);
  ASSERT_EQ(problems.size(), 1u) << ::testing::PrintToString(whats(problems));
  EXPECT_EQ(problems[0].what,
            "target's bounding box is 4097 by 1 cells, more than the limit of 4096 in width or height");
}

TEST(Validate, ReportsABoundingBoxTallerThanTheLimit) {
  const Shape s = Shape::rectangle(1, 4097);
  const auto problems = validate(s);
  ASSERT_EQ(problems.size(), 1u) << ::testing::PrintToString(whats(problems));
  EXPECT_NE(problems[0].what.find("1 by 4097"), std::string::npos);
}

TEST(Validate, AcceptsABoundingBoxExactlyAtTheLimit) {
  EXPECT_TRUE(validate(Shape::rectangle(4096, 1)).empty());
  EXPECT_TRUE(validate(Shape::rectangle(1, 4096)).empty());
}

TEST(Validate, AcceptsAUWithATwoWideSlot) {
  EXPECT_TRUE(validate(picture({
                           "#..#",
                           "#..#",
                           "#..#",
                           "#M##",
                       }))
                  .empty());
}

TEST(Validate, AcceptsAComb) {
  EXPECT_TRUE(validate(picture({
                           "#..#..#..#",
                           "#..#..#..#",
                           "#..#..#..#",
                           "####M#####",
                       }))
                  .empty());
}

TEST(Validate, AcceptsASpiralWithTwoWideCorridors) {
  EXPECT_TRUE(validate(picture({
                           "M#############",
                           "##############",
                           "............##",
                           "............##",
                           "##########..##",
                           "##########..##",
                           "##..##..##..##",
                           "##..##..##..##",
                           "##..##......##",
                           "##..##......##",
                           "##..##########",
                           "##..##########",
                           "##............",
                           "##............",
                       }))
                  .empty());
}

TEST(Validate, DiagonalPinchIsNotAProblemByItself) {
  // two squares touching only at a corner: the one problem is the disconnection, nothing about the pinch
  const auto apart = validate(picture({
      "..##",
      "..##",
      "M#..",
      "##..",
  }));
  ASSERT_EQ(apart.size(), 1u) << ::testing::PrintToString(whats(apart));
  EXPECT_EQ(apart[0].what, "target is not connected: cell is cut off from the marker");
  EXPECT_EQ(apart[0].where, std::vector<Cell>{(Cell{2, 2})});

  // a single cell diagonal from a square: same, no gap and no hole reported
  const auto corner = validate(picture({
      "..#",
      "M#.",
      "##.",
  }));
  ASSERT_EQ(corner.size(), 1u) << ::testing::PrintToString(whats(corner));
  EXPECT_EQ(corner[0].where, std::vector<Cell>{(Cell{2, 1})});
}

TEST(Validate, ReportsProblemsOfDifferentKindsTogetherInOrder) {
  const Shape s = picture({
      "####....#",
      "#..#.....",
      "#..#.#.#.",
      "####.###.",
      "M........",
  });
  const auto problems = validate(s);
  ASSERT_EQ(problems.size(), 5u) << ::testing::PrintToString(whats(problems));
  EXPECT_EQ(problems[0].what, "target is not connected: cell is cut off from the marker");
  EXPECT_EQ(problems[0].where, (std::vector<Cell>{Cell{8, 4}, Cell{5, 2}}));
  EXPECT_EQ(problems[1].what, "hole: 4 empty cells enclosed by the target, unreachable by robots");
  EXPECT_EQ(problems[1].where, std::vector<Cell>{(Cell{1, 3})});
  const std::vector<Cell> gaps = {Cell{4, 2}, Cell{6, 2}, Cell{4, 1}};
  for (std::size_t i = 0; i < gaps.size(); ++i) {
    EXPECT_EQ(problems[2 + i].what, "gap one cell wide: empty cell between target cells along its row");
    EXPECT_EQ(problems[2 + i].where, std::vector<Cell>{gaps[i]});
  }
}

TEST(Validate, HandlesALargeValidShapeQuickly) {
  // a comb spanning the full extent: one flood fill per pass, so this is fast even at the limits
  std::vector<Cell> cells;
  for (int x = 0; x < 4096; ++x) cells.push_back(Cell{x, 0});
  for (int x = 0; x < 4096; x += 4)
    for (int y = 1; y < 240; ++y) {
      cells.push_back(Cell{x, y});
      cells.push_back(Cell{x + 1, y});
    }
  const Shape s = Shape::from_cells(cells, Cell{0, 0});
  ASSERT_LE(s.size(), kMaxCells);
  EXPECT_TRUE(validate(s).empty());
}

}  // namespace
}  // namespace swarmbuild::shape
