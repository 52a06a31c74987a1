// Error correction (§7.2, docs/repair.md): a faulty block is replaced while construction goes
// on; the structure stays legal, gap-free and connected after every step, and the run ends with
// the exact target.

#include <gtest/gtest.h>

#include <string>

#include "support/test_support.hpp"
#include "swarmbuild/experiments/invariants.hpp"
#include "swarmbuild/experiments/run.hpp"
#include "swarmbuild/sim/random_shape.hpp"
#include "swarmbuild/sim/scenarios.hpp"
#include "swarmbuild/sim/step.hpp"
#include "swarmbuild/world/faults.hpp"

namespace swarmbuild {
namespace {

using lattice::Cell;

struct Outcome {
  experiments::Summary summary;
  std::vector<std::string> violations;
  std::vector<Cell> final_cells;
};

Outcome run_repair(const world::Scenario& sc) {
  world::World w = sim::make_world(sc);
  experiments::InvariantChecker invariants(1);  // the whole structure after every step
  experiments::ConnectivityChecker connected;   // and after every removal
  sim::Observer* obs[] = {&invariants, &connected};
  Outcome o{experiments::run(sc, w, obs), invariants.violations(), w.structure_cells()};
  o.violations.insert(o.violations.end(), connected.violations().begin(), connected.violations().end());
  return o;
}

std::string at(Cell c, std::int64_t t) {
  return std::to_string(c.x) + "," + std::to_string(c.y) + "@" + std::to_string(t);
}

void expect_exact(const Outcome& o, const world::Scenario& sc, std::int64_t replacements) {
  ASSERT_TRUE(o.violations.empty()) << o.violations.front();
  ASSERT_TRUE(o.summary.completed) << o.summary.stuck_reason;
  EXPECT_EQ(o.summary.structure_blocks, sc.target.size());
  for (const Cell c : o.final_cells) EXPECT_TRUE(sc.target.contains(c));
  EXPECT_EQ(o.summary.replaced_blocks, replacements);
  EXPECT_GE(o.summary.removed_blocks, replacements);
  EXPECT_EQ(o.summary.rebuilt_blocks, o.summary.removed_blocks);  // every cell taken out is built again
  EXPECT_EQ(o.summary.refused_attachments, 0);
}

TEST(Repair, ASquareReplacesABlockWithAnyRobotsDelaysAndAttachTimes) {
  for (const int robots : {1, 5, 30})
    for (const int delay : {0, 1, 4})
      for (const int attach : {1, 3}) {
        world::Params p;
        p.robots = robots;
        p.message_delay = delay;
        p.attach_time = attach;
        p.seed = static_cast<std::uint64_t>(robots * 100 + delay * 10 + attach);
        p.replace = "2,3@150";
        const world::Scenario sc = sim::square_scenario(11, p);
        SCOPED_TRACE("robots " + std::to_string(robots) + " delay " + std::to_string(delay) + " attach " +
                     std::to_string(attach));
        expect_exact(run_repair(sc), sc, 1);
      }
}

TEST(Repair, ABlockThatLandsAfterItsStepIsFaultyOnArrivalAndAFinishedStructureIsRepairedToo) {
  world::Params p;
  p.robots = 10;
  p.seed = 4;
  // (5, 5) is the square's far corner: still empty at step 1; the run would end near step 250
  p.replace = "5,5@1;-3,2@5000";
  const world::Scenario sc = sim::square_scenario(11, p);
  const Outcome o = run_repair(sc);
  expect_exact(o, sc, 2);
  EXPECT_GT(o.summary.steps, 5000);
}

TEST(Repair, RandomShapesReplaceRandomBlocksExactly) {
  const int shapes = testing::env_int("SWARMBUILD_STRESS_SHAPES", 60) / 2;
  world::Rng rng(20261217);
  struct Case {
    int robots, delay, attach, caches, replacements;
  };
  const Case cases[] = {{20, 1, 1, 0, 1}, {5, 0, 2, 0, 2}, {40, 3, 3, 0, 1}, {10, 1, 1, 2, 1}};
  for (int i = 0; i < shapes; ++i) {
    const shape::Shape target = sim::random_shape(rng, 10 + static_cast<int>(rng.below(200)));
    std::vector<Cell> cells;
    for (const Cell c : target.cells())
      if (c != Cell{0, 0}) cells.push_back(c);
    for (const Case& c : cases) {
      world::Params p;
      p.robots = c.robots;
      p.message_delay = c.delay;
      p.attach_time = c.attach;
      p.caches = c.caches;
      p.seed = rng.next();
      std::string replace;
      for (int k = 0; k < c.replacements; ++k) {
        const Cell faulty = cells[rng.below(static_cast<std::uint32_t>(cells.size()))];
        if (k > 0) replace += ';';
        replace += at(faulty, rng.below(static_cast<std::uint32_t>(8 * target.size())));
      }
      p.replace = replace;
      const world::Scenario sc = sim::shape_scenario(target, p);
      SCOPED_TRACE("shape " + std::to_string(i) + " robots " + std::to_string(c.robots) + " delay " +
                   std::to_string(c.delay) + " attach " + std::to_string(c.attach) + " caches " +
                   std::to_string(c.caches) + " replace " + replace + " seed " + std::to_string(p.seed) +
                   testing::describe(sc));
      expect_exact(run_repair(sc), sc, c.replacements);
    }
  }
}

TEST(Repair, RobotsLostWhilePullingBlocksOutLetGoAndTheRepairFinishes) {
  // half the robots leave while the quadrant comes out (A = 30: many are in the act); before the
  // fix the blocks they gripped stayed held for good and five of these eight runs stalled
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    world::Params p;
    p.robots = 30;
    p.attach_time = 30;
    p.replace = at({2, 2}, 300);
    p.lose_robots = "0.5@420";
    p.seed = seed;
    const world::Scenario sc = sim::square_scenario(15, p);
    SCOPED_TRACE(::testing::Message() << "seed " << seed);
    expect_exact(run_repair(sc), sc, 1);
  }
}

TEST(Repair, ARepairOverLossyLinksFinishes) {
  // a quadrant's block taken out while its last round message to a neighbour was still being
  // retransmitted took the message with it; before the fix two of these eight runs stalled
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    world::Params p;
    p.robots = 30;
    p.message_delay = 2;
    p.message_loss = 0.2;
    p.message_jitter = 2;
    p.replace = at({0, -1}, 50);
    p.seed = seed;
    const world::Scenario sc = sim::square_scenario(15, p);
    SCOPED_TRACE(::testing::Message() << "seed " << seed);
    expect_exact(run_repair(sc), sc, 1);
  }
}

TEST(Repair, IsDeterministic) {
  world::Params p;
  p.robots = 12;
  p.message_delay = 2;
  p.seed = 77;
  p.replace = "1,1@100;-2,-2@300";
  const world::Scenario sc = sim::square_scenario(13, p);
  const Outcome a = run_repair(sc);
  const Outcome b = run_repair(sc);
  EXPECT_EQ(a.summary.steps, b.summary.steps);
  EXPECT_EQ(a.summary.messages_sent, b.summary.messages_sent);
  EXPECT_EQ(a.summary.removed_blocks, b.summary.removed_blocks);
  EXPECT_EQ(a.summary.robot_moves, b.summary.robot_moves);
}

TEST(Repair, BadReplacementsAreRefusedWithAReason) {
  for (const char* bad : {"0,0@5", "1,2", "1@5", "a,b@5", "1,2@-5", "1,2@5;", "1,,2@5", "1,2@1e3"}) {
    SCOPED_TRACE(bad);
    EXPECT_FALSE(world::text_param_problem("replace", bad).empty());
  }
  EXPECT_TRUE(world::text_param_problem("replace", "1,2@5;-3,-4@0").empty());
  world::Params p;
  p.replace = "1,1@5";
  EXPECT_EQ(testing::repair_combination_mistake(p), "");
  p.algorithm = "communicative";
  p.replace = "9,9@5";
  EXPECT_NE(sim::workspace_problem(sim::square_scenario(11, p)).find("not a cell of the target"), std::string::npos);
}

}  // namespace
}  // namespace swarmbuild
