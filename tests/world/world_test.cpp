// The world's layers: block ids in tiles where the blocks are, robots keep their slot through every growth, a
// robot's 3x3 view read from its slot always equals the bounds-checked view of its cell, and past
// the layers' budget robots and caches are kept by their cells and seen the same.

#include "swarmbuild/world/world.hpp"

#include <gtest/gtest.h>

#include <set>
#include <utility>

#include "swarmbuild/algorithms/local_view.hpp"
#include "swarmbuild/world/rng.hpp"

namespace swarmbuild::world {
namespace {

using lattice::Cell;
using lattice::Dir;

/// Every on-grid robot with a slot: the slot indexes its cell, off the edge ring; one without
/// (kept by its cell, past the layers' budget) stands where its 3x3 is not all in storage. Both
/// see from their slot what the bounds-checked view of their cell shows.
void expect_consistent(const Scenario& sc, const World& w) {
  const lattice::Box inner = w.occupancy().allocated().grown(-1);
  for (const Robot& r : w.robots) {
    if (!r.on_grid) continue;
    ASSERT_TRUE(w.has_robot(r.pos));
    if (r.slot >= 0) {
      ASSERT_EQ(r.slot, w.occupancy().index(r.pos));
      ASSERT_EQ(w.occupancy().get(r.pos) & World::kEdgeFlag, 0);
      ASSERT_TRUE(inner.contains(r.pos)) << lattice::to_string(r.pos);
    } else {
      ASSERT_FALSE(inner.contains(r.pos)) << lattice::to_string(r.pos);
    }
    const algorithms::LocalView a = algorithms::look(sc, w, r, false);
    const algorithms::LocalView b = algorithms::look(sc, w, r.pos, false);
    for (int oy = -1; oy <= 1; ++oy)
      for (int ox = -1; ox <= 1; ++ox) {
        ASSERT_EQ(a.block(ox, oy), b.block(ox, oy));
        ASSERT_EQ(a.robot(ox, oy), b.robot(ox, oy));
      }
    for (const Dir d : lattice::kAllDirs) ASSERT_EQ(w.block_beside(r, d), w.block_at(lattice::neighbour(r.pos, d)));
  }
}

TEST(World, BlockIdsTakeTilesWhereTheBlocksAreNotTheBoxAroundThem) {
  World w;
  const BlockId a = w.add_block(Cell{0, 0});
  const BlockId b = w.add_block(Cell{100'000, 0});
  const BlockId c = w.add_block(Cell{100'000, 1});
  EXPECT_EQ(w.block_at(Cell{0, 0}), a);
  EXPECT_EQ(w.block_at(Cell{100'000, 0}), b);
  EXPECT_EQ(w.block_at(Cell{100'000, 1}), c);
  EXPECT_FALSE(w.block_at(Cell{50'000, 0}).valid());
  // two 64 x 64 tiles of 4-byte ids and a directory of one int a tile, against 4 bytes a cell
  // over the layers (at least the 100,009 x 9 cells of the structure's box and margin)
  EXPECT_LT(w.block_id_bytes(), std::size_t{512} << 10);
  const lattice::Box box = w.occupancy().allocated();
  EXPECT_GT(static_cast<std::size_t>(box.width() * box.height()) * sizeof(std::int32_t), w.block_id_bytes() * 10);
  w.remove_block(b);
  EXPECT_FALSE(w.block_at(Cell{100'000, 0}).valid());
  EXPECT_EQ(w.block_at(Cell{100'000, 1}), c);
}

TEST(World, RobotsWalkingOffTheLayersGrowThemAndKeepTheirSlots) {
  Scenario sc;
  World w;
  w.reserve(lattice::Box{{-3, -3}, {3, 3}});
  (void)w.add_block(Cell{0, 0});
  w.robots.resize(3);
  w.put_robot(RobotId{0}, Cell{2, 0});
  w.put_robot(RobotId{1}, Cell{0, 2});
  w.put_robot(RobotId{2}, Cell{-2, -2});
  expect_consistent(sc, w);
  Rng rng(3);
  // random walks, mostly outward, with blocks dropped far away now and then (both grow the layers)
  for (int step = 0; step < 4000; ++step) {
    const auto id = RobotId{rng.below(3)};
    const Dir d = step % 5 == 4 ? lattice::dir_from_index(static_cast<int>(rng.below(4)))
                                : lattice::dir_from_index(static_cast<int>(id.value));
    const Cell to = lattice::neighbour(w.robots[id.value].pos, d);
    const bool free = !w.has_block(to) && !w.has_robot(to);
    ASSERT_EQ(w.try_move_robot(id, d), free);
    if (step % 97 == 0) {
      const Cell far{static_cast<std::int32_t>(rng.below(400)) - 200, static_cast<std::int32_t>(rng.below(400)) - 200};
      if (!w.has_block(far) && !w.has_robot(far)) (void)w.add_block(far);
    }
    expect_consistent(sc, w);
  }
  EXPECT_GT(w.occupancy().allocated().width(), 100);
}

TEST(World, AStructureGrowingOneWayGrowsTheLayersThatWayOnly) {
  // a branch growing east, then north, a block at a time (as a communicative D(n) structure's do)
  World w;
  for (std::int32_t x = 0; x < 4000; ++x) (void)w.add_block(Cell{x, 0});
  for (std::int32_t y = 1; y < 600; ++y) (void)w.add_block(Cell{3999, y});
  const lattice::Box a = w.occupancy().allocated();
  // the layers hold the core (every block, 4 cells round) and at most half the box more on the
  // sides it grew toward, none on the others
  EXPECT_TRUE(a.contains(Cell{-World::kCoreMargin, -World::kCoreMargin}));
  EXPECT_TRUE(a.contains(Cell{3999 + World::kCoreMargin, 599 + World::kCoreMargin}));
  EXPECT_GE(a.min.x, -World::kCoreMargin - 16);
  EXPECT_GE(a.min.y, -World::kCoreMargin - 16);
  EXPECT_LE(a.width(), 4000 * 3 / 2 + 64);
  EXPECT_LE(a.height(), 600 * 3 / 2 + 64);
  for (const std::int32_t x : {0, 777, 3999}) EXPECT_TRUE(w.has_block(Cell{x, 0}));
  EXPECT_TRUE(w.has_block(Cell{3999, 599}));
  EXPECT_FALSE(w.has_block(Cell{3998, 1}));
}

TEST(World, TryMoveRefusesBlocksRobotsAndCaches) {
  Scenario sc;
  World w;
  w.reserve(lattice::Box{{-5, -5}, {5, 5}});
  (void)w.add_block(Cell{1, 0});
  w.add_cache(Cell{0, 1});
  w.robots.resize(2);
  w.put_robot(RobotId{0}, Cell{0, 0});
  w.put_robot(RobotId{1}, Cell{-1, 0});
  EXPECT_FALSE(w.try_move_robot(RobotId{0}, Dir::east));
  EXPECT_FALSE(w.try_move_robot(RobotId{0}, Dir::north));
  EXPECT_FALSE(w.try_move_robot(RobotId{0}, Dir::west));
  EXPECT_TRUE(w.try_move_robot(RobotId{0}, Dir::south));
  EXPECT_EQ(w.robots[0].pos, (Cell{0, -1}));
  EXPECT_EQ(w.robot_at(Cell{0, -1}).value, 0U);
  EXPECT_FALSE(w.has_robot(Cell{0, 0}));
  expect_consistent(sc, w);
}

TEST(World, PastTheBudgetRobotsAndCachesAreKeptByTheirCellsAndSeenTheSame) {
  // a budget of 16 x the core (the 9 x 9 box round the marker), so robots walking out leave the
  // layers; a plain model of every robot, cache and block says what each cell holds
  Scenario sc;
  World w;
  w.layers_floor_cells = 0;
  (void)w.add_block(Cell{0, 0});
  const std::int64_t budget = w.layers_budget_cells();
  EXPECT_EQ(budget, World::kLayersPerCoreCell * 81);
  std::set<std::pair<int, int>> robots_at;
  std::set<std::pair<int, int>> blocks_at{{0, 0}};
  std::set<std::pair<int, int>> caches_at;
  const auto key = [](Cell c) { return std::pair<int, int>{c.x, c.y}; };
  for (const Cell c : {Cell{300, 5}, Cell{-200, -200}, Cell{2, 3}}) {
    w.add_cache(c);
    caches_at.insert(key(c));
  }
  EXPECT_EQ(w.far_cells(), 2U);  // the two far caches; (2, 3) lies on the layers
  w.robots.resize(6);
  const Cell starts[] = {{2, 0}, {0, 2}, {-2, -2}, {-401, 4}, {-400, 3}, {299, 5}};
  for (std::uint32_t i = 0; i < 6; ++i) {
    w.put_robot(RobotId{i}, starts[i]);
    robots_at.insert(key(starts[i]));
  }
  expect_consistent(sc, w);
  Rng rng(11);
  bool saw_far = false;
  bool saw_near = false;
  for (int step = 0; step < 20000; ++step) {
    const auto id = RobotId{rng.below(6)};
    Robot& r = w.robots[id.value];
    // a walk biased outward for the first three robots and inward for the others
    const bool out = id.value < 3 ? rng.below(4) != 0 : rng.below(4) == 0;
    Dir d = lattice::dir_from_index(static_cast<int>(rng.below(4)));
    if (rng.below(2) == 0) {
      const bool east = (r.pos.x >= 0) == out;
      const bool north = (r.pos.y >= 0) == out;
      d = rng.below(2) == 0 ? (east ? Dir::east : Dir::west) : (north ? Dir::north : Dir::south);
    }
    const Cell to = lattice::neighbour(r.pos, d);
    const bool free = !blocks_at.contains(key(to)) && !robots_at.contains(key(to)) && !caches_at.contains(key(to));
    const Cell from = r.pos;
    ASSERT_EQ(w.try_move_robot(id, d), free) << step;
    if (free) {
      robots_at.erase(key(from));
      robots_at.insert(key(to));
    }
    saw_far = saw_far || r.slot < 0;
    saw_near = saw_near || (id.value >= 3 && r.slot >= 0);
    // now and then a block beside the structure, which grows the core and may take robots in
    if (step % 500 == 0) {
      const Cell b{static_cast<std::int32_t>(rng.below(40)) - 20, static_cast<std::int32_t>(rng.below(40)) - 20};
      if (!blocks_at.contains(key(b)) && !robots_at.contains(key(b)) && !caches_at.contains(key(b))) {
        (void)w.add_block(b);
        blocks_at.insert(key(b));
      }
    }
    // and now and then a robot lifted off and put back where it stood
    if (step % 777 == 0) {
      w.lift_robot(id);
      ASSERT_FALSE(w.has_robot(r.pos));
      w.put_robot(id, r.pos);
    }
    ASSERT_LE(w.occupancy().allocated().width() * w.occupancy().allocated().height(), w.layers_budget_cells());
    expect_consistent(sc, w);
    for (const Robot& other : w.robots) {
      const algorithms::LocalView view = algorithms::look(sc, w, other, false);
      for (int oy = -1; oy <= 1; ++oy)
        for (int ox = -1; ox <= 1; ++ox) {
          const Cell c{other.pos.x + ox, other.pos.y + oy};
          ASSERT_EQ(w.has_robot(c), robots_at.contains(key(c))) << step;
          ASSERT_EQ(w.has_block(c), blocks_at.contains(key(c))) << step;
          ASSERT_EQ(w.is_cache(c), caches_at.contains(key(c))) << step;
          ASSERT_EQ(view.block(ox, oy), blocks_at.contains(key(c))) << step;
          if (ox != 0 || oy != 0) {
            ASSERT_EQ(view.robot(ox, oy), robots_at.contains(key(c)) || caches_at.contains(key(c))) << step;
          }
        }
    }
  }
  EXPECT_TRUE(saw_far);
  EXPECT_TRUE(saw_near);
  for (const auto& [x, y] : caches_at) EXPECT_TRUE(w.is_cache(Cell{x, y}));
}

}  // namespace
}  // namespace swarmbuild::world
