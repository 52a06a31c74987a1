// The world's layers: one index serves both, robots keep their slot through every growth, and
// a robot's 3x3 view read from its slot always equals the bounds-checked view of its cell.

#include "swarmbuild/world/world.hpp"

#include <gtest/gtest.h>

#include "swarmbuild/algorithms/local_view.hpp"
#include "swarmbuild/world/rng.hpp"

namespace swarmbuild::world {
namespace {

using lattice::Cell;
using lattice::Dir;

/// Every on-grid robot's slot indexes its cell, lies off the edge ring, and its view from the
/// slot matches the view from its cell.
void expect_consistent(const Scenario& sc, const World& w) {
  for (const Robot& r : w.robots) {
    if (!r.on_grid) continue;
    ASSERT_EQ(r.slot, w.occupancy().index(r.pos));
    ASSERT_TRUE(w.has_robot(r.pos));
    ASSERT_EQ(w.occupancy().get(r.pos) & World::kEdgeFlag, 0);
    const lattice::Box inner = w.occupancy().allocated().grown(-1);
    ASSERT_TRUE(inner.contains(r.pos)) << lattice::to_string(r.pos);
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

}  // namespace
}  // namespace swarmbuild::world
