// The tiled grid behind the world's block ids: it reads back every value written, wherever
// (negative coordinates, tile edges, far apart), and allocates tiles only where values are.

#include "swarmbuild/lattice/tiled_grid.hpp"

#include <gtest/gtest.h>

#include <map>
#include <utility>

#include "swarmbuild/world/rng.hpp"

namespace swarmbuild::lattice {
namespace {

TEST(TiledGrid, ReadsTheFillValueWhereNothingWasWritten) {
  const TiledGrid<int> g(-1);
  EXPECT_EQ(g.get(Cell{0, 0}), -1);
  EXPECT_EQ(g.get(Cell{-2'000'000'000, 2'000'000'000}), -1);
  EXPECT_EQ(g.tile_count(), 0U);
}

TEST(TiledGrid, KeepsEveryValueAcrossTileEdgesAndSigns) {
  TiledGrid<int> g(-1);
  constexpr int kSide = TiledGrid<int>::kSide;
  std::map<std::pair<int, int>, int> written;
  int v = 0;
  // both sides of every tile edge near the origin, on both axes
  for (const int x : {-kSide - 1, -kSide, -1, 0, kSide - 1, kSide})
    for (const int y : {-kSide - 1, -kSide, -1, 0, kSide - 1, kSide}) {
      g.set(Cell{x, y}, v);
      written[{x, y}] = v++;
    }
  // and cells at random over a wide area, some written twice
  world::Rng rng(7);
  for (int i = 0; i < 5000; ++i) {
    const int x = static_cast<int>(rng.below(20'000)) - 10'000;
    const int y = static_cast<int>(rng.below(20'000)) - 10'000;
    g.set(Cell{x, y}, v);
    written[{x, y}] = v++;
  }
  for (const auto& [xy, value] : written) EXPECT_EQ(g.get(Cell{xy.first, xy.second}), value);
  // a neighbour of each written cell not itself written reads as the fill
  for (const auto& [xy, value] : written) {
    const Cell n{xy.first + 1, xy.second};
    if (written.count({n.x, n.y}) == 0) {
      EXPECT_EQ(g.get(n), -1);
    }
  }
  // the copy is deep: changing it leaves the original as it was
  TiledGrid<int> copy = g;
  copy.set(Cell{0, 0}, 12345);
  EXPECT_EQ(copy.get(Cell{0, 0}), 12345);
  EXPECT_EQ(g.get(Cell{0, 0}), (written[{0, 0}]));
}

TEST(TiledGrid, AllocatesOnlyTheTilesWrittenInto) {
  TiledGrid<int> g(-1);
  constexpr int kSide = TiledGrid<int>::kSide;
  // 100 short runs of cells, 16 tiles apart on a diagonal, each inside one tile: 100 tiles over
  // a box of about 10^5 x 10^5 cells
  constexpr int kApart = 16 * kSide;
  for (int i = 0; i < 100; ++i)
    for (int k = 0; k < kSide / 2; ++k) g.set(Cell{i * kApart + k, -i * kApart}, i);
  EXPECT_EQ(g.tile_count(), 100U);
  EXPECT_EQ(g.get(Cell{99 * kApart + 3, -99 * kApart}), 99);
  // writing the fill where nothing is allocates nothing
  g.set(Cell{-5'000'000, 5'000'000}, -1);
  EXPECT_EQ(g.tile_count(), 100U);
  // the tiles and their directory: a hundredth of what one int a cell over the box would take
  EXPECT_GE(g.bytes(), 100 * TiledGrid<int>::kTileCells * sizeof(int));
  const std::size_t box_side = 99 * kApart + kSide;
  EXPECT_LT(g.bytes(), box_side * box_side * sizeof(int) / 100);
}

}  // namespace
}  // namespace swarmbuild::lattice
