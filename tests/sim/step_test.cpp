// The world's rules, whatever the algorithm: the attachment rule of Fig. 2, robots never
// sharing a cell or entering a block, the entry circle, caches, and stuck detection.

#include "swarmbuild/sim/step.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "support/test_support.hpp"
#include "swarmbuild/io/shape_file.hpp"

namespace swarmbuild {
namespace {

using lattice::Cell;

world::World world_with(const std::vector<Cell>& blocks) {
  world::Params p;
  const world::Scenario sc = sim::unbounded_scenario(100, p);
  world::World w = testing::bare_world(sc);
  for (const Cell c : blocks) w.add_block(c);
  return w;
}

TEST(AttachmentRule, ASiteNeedsTwoAdjacentOpenSides) {
  // Fig. 2: a C-shaped structure around (1,1): blocks W, N and E of it
  const world::World w = world_with({{1, 0}, {2, 0}, {0, 1}, {0, 2}, {1, 2}, {2, 2}, {2, 1}});
  EXPECT_FALSE(sim::attachment_legal(w, Cell{1, 1})) << "D: three sides taken";
  EXPECT_TRUE(sim::attachment_legal(w, Cell{-1, 0})) << "A: one neighbour";
  EXPECT_TRUE(sim::attachment_legal(w, Cell{1, -1})) << "B: one neighbour";
  EXPECT_TRUE(sim::attachment_legal(w, Cell{3, 1})) << "a nook with two perpendicular neighbours";
}

TEST(AttachmentRule, ACellBetweenTwoOppositeBlocksIsRefused) {
  const world::World w2 = world_with({{2, 0}, {1, 1}, {1, -1}});
  EXPECT_FALSE(sim::attachment_legal(w2, Cell{1, 0})) << "C: a tunnel, three sides taken";
  const world::World w3 = world_with({{2, 0}});
  EXPECT_FALSE(sim::attachment_legal(w3, Cell{1, 0}))
      << "between the marker and (2,0): the open sides are opposite, not adjacent";
}

TEST(AttachmentRule, NoAttachmentAwayFromTheStructureOrOnABlock) {
  const world::World w = world_with({});
  EXPECT_FALSE(sim::attachment_legal(w, Cell{5, 5}));
  EXPECT_FALSE(sim::attachment_legal(w, Cell{0, 0}));
}

/// Checks the physical rules after every step.
class PhysicsChecker final : public sim::Observer {
 public:
  void on_step(const world::Scenario&, const world::World& w) override {
    std::set<Cell> cells;
    for (const world::Robot& r : w.robots) {
      if (r.phase == world::RobotPhase::outside) continue;
      if (!cells.insert(r.pos).second) ++shared;
      if (w.has_block(r.pos)) ++inside_block;
      if (w.robot_at(r.pos).value != static_cast<std::uint32_t>(&r - w.robots.data())) ++grid_mismatch;
    }
  }
  int shared = 0;
  int inside_block = 0;
  int grid_mismatch = 0;
};

TEST(Physics, RobotsNeverShareACellNorStandInABlock) {
  for (const auto a : {"communicative", "inert"})
    for (const int caches : {0, 3}) {
      world::Params p;
      p.algorithm = a;
      p.robots = 60;
      p.caches = caches;
      const world::Scenario sc = sim::square_scenario(15, p);
      world::World w = sim::make_world(sc);
      PhysicsChecker checker;
      sim::Observer* obs[] = {&checker};
      const auto s = experiments::run(sc, w, obs);
      EXPECT_TRUE(s.completed) << a << " caches=" << caches;
      EXPECT_EQ(checker.shared, 0);
      EXPECT_EQ(checker.inside_block, 0);
      EXPECT_EQ(checker.grid_mismatch, 0);
    }
}

TEST(Delivery, RobotsEnterOnTheCircleBeyondTheTarget) {
  world::Params p;
  p.robots = 1;
  const world::Scenario sc = sim::square_scenario(21, p);
  world::World w = sim::make_world(sc);
  const double r = sim::entry_radius(sc, w);
  EXPECT_GT(r, std::hypot(10.0, 10.0) + 1.0);
  sim::step(sc, w);
  const Cell c = w.robots[0].pos;
  EXPECT_NEAR(std::hypot(c.x, c.y), r, 0.75);
}

TEST(Delivery, WithCachesRobotsFetchBlocksAndTheDistanceShowsInTheTime) {
  world::Params p;
  p.robots = 10;
  p.caches = 2;
  p.pickup_time = 2;
  const testing::CheckedRun with = testing::run_checked(sim::square_scenario(11, p));
  p.caches = 0;
  const testing::CheckedRun without = testing::run_checked(sim::square_scenario(11, p));
  EXPECT_TRUE(with.summary.completed);
  EXPECT_TRUE(with.violations.empty());
  EXPECT_TRUE(without.summary.completed);
  EXPECT_GT(with.summary.steps, without.summary.steps) << "L > 0: the round trip to a cache costs time";
}

TEST(StuckDetection, ARunThatCanNoLongerProgressIsReportedStuckNotLeftLooping) {
  const io::LoadedShape u = io::load_shape_file(std::string(SWARMBUILD_SOURCE_DIR) + "/examples/shapes/u.txt");
  world::Params p;
  p.robots = 10;
  p.literal_rules = true;
  p.max_steps = 10'000'000;
  const auto r = testing::run_checked(sim::shape_scenario(u.shape, p));
  EXPECT_TRUE(r.summary.stuck);
  EXPECT_FALSE(r.summary.completed);
  EXPECT_LT(r.summary.steps, 20'000) << "detected well before the step bound";
  EXPECT_NE(r.summary.stuck_reason.find("no site"), std::string::npos);
}

TEST(StuckDetection, NoAttachmentForTheStallWindowIsStuck) {
  // inert robots that never give up, packed around a small fenced square, can gridlock
  int stuck = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    world::Params p;
    p.algorithm = "inert";
    p.robots = 100;
    p.give_up_steps = 0;
    p.stall_steps = 500;
    p.seed = seed;
    const auto r = testing::run_checked(sim::square_scenario(9, p));
    if (r.summary.stuck) {
      ++stuck;
      EXPECT_NE(r.summary.stuck_reason.find("500 steps"), std::string::npos);
    } else {
      EXPECT_TRUE(r.summary.completed);
    }
  }
  EXPECT_GT(stuck, 0) << "without giving up, a crowd this dense gridlocks at least once";
}

TEST(StepBound, ARunStopsUnfinishedAtMaxSteps) {
  world::Params p;
  p.robots = 1;
  p.max_steps = 50;
  const auto r = testing::run_checked(sim::square_scenario(21, p));
  EXPECT_FALSE(r.summary.completed);
  EXPECT_FALSE(r.summary.stuck);
  EXPECT_EQ(r.summary.steps, 50);
}

TEST(Memory, AFiniteStructuresBlocksAreStoredWithoutReallocating) {
  // the per-block arrays are sized once for the whole target, so a large structure never holds
  // two copies of them while one grows (docs/performance.md, "Worlds of ten million blocks")
  world::Params p;
  p.robots = 40;
  p.seed = 3;
  const world::Scenario sc = sim::square_scenario(31, p);
  world::World w = sim::make_world(sc);
  ASSERT_GE(w.block_cells().capacity(), static_cast<std::size_t>(sc.goal_blocks()));
  ASSERT_GE(w.sides.capacity(), static_cast<std::size_t>(sc.goal_blocks()));
  const lattice::Cell* cells = w.block_cells().data();
  const auto* sides = w.sides.data();
  const auto s = experiments::run(sc, w);
  EXPECT_TRUE(s.completed);
  EXPECT_EQ(w.block_cells().data(), cells);
  EXPECT_EQ(w.sides.data(), sides);
}

TEST(Crowds, ADenseCrowdOfThousandsKeepsEveryInvariant) {
  // many more robots than the engine looks ahead in its turn order (engine.hpp, kPrefetchTurns),
  // jostling round a small square: the structure is checked whole on a sample of steps
  world::Params p;
  p.robots = 3000;
  p.seed = 11;
  const auto r = testing::run_checked(sim::square_scenario(61, p), 97);
  EXPECT_TRUE(r.summary.completed);
  EXPECT_TRUE(r.violations.empty()) << r.violations.front();
}

}  // namespace
}  // namespace swarmbuild

namespace swarmbuild {
namespace {

// found by the run fuzzer: caches stand three cells clear of the target, robots one, but the
// room was counted for both one cell clear, so a small disc passed the check and placing the
// caches never ended (a hundred million tries, then an uncaught exception)
TEST(Workspace, CachesThatCannotStandClearOfTheTargetAreRefusedNotSoughtForEver) {
  world::Params p;
  p.robots = 1;
  p.caches = 2;
  p.entry_radius = 5;  // a 5 x 5 square reaches 2 out: no cell of the disc is 3 clear of it
  const world::Scenario sc = sim::square_scenario(5, p);
  const std::string problem = sim::workspace_problem(sc);
  EXPECT_NE(problem.find("caches: 2 caches do not fit"), std::string::npos) << problem;
  // with room enough, they are placed
  p.entry_radius = 12;
  const world::Scenario roomy = sim::square_scenario(5, p);
  ASSERT_EQ(sim::workspace_problem(roomy), "");
  const world::World w = sim::make_world(roomy);
  EXPECT_EQ(w.caches.size(), 2U);
}

}  // namespace
}  // namespace swarmbuild
