// Robot faults (§8; docs/faults.md): robots that leave or freeze at a step, robots that fail at
// random. The structure stays legal whatever fails, a run that can no longer finish ends at once
// and says why, and a fault draws from its own stream so it never disturbs a run without it.

#include "swarmbuild/world/faults.hpp"

#include <gtest/gtest.h>

#include <fmt/format.h>

#include "support/test_support.hpp"
#include "swarmbuild/io/shape_file.hpp"

namespace swarmbuild {
namespace {

using world::FaultAt;
using world::parse_fault_at;
using world::RobotHealth;

world::Scenario square(int n, int robots, std::uint64_t seed) {
  world::Params p;
  p.robots = robots;
  p.seed = seed;
  return sim::square_scenario(n, p);
}

/// A compound shape (§5.2): a plus with a notch, marker at the centre.
world::Scenario compound(int robots, std::uint64_t seed) {
  const io::LoadedShape s = io::parse_text_grid(
      "..###..\n"
      "..###..\n"
      "#######\n"
      "###M###\n"
      "#######\n"
      "..#.#..\n"
      "..#.#..\n",
      "plus");
  world::Params p;
  p.robots = robots;
  p.seed = seed;
  return sim::shape_scenario(s.shape, p);
}

int count(const world::World& w, RobotHealth h) {
  int n = 0;
  for (const world::Robot& r : w.robots) n += r.health == h ? 1 : 0;
  return n;
}

TEST(FaultAtText, ReadsAFractionAndAStep) {
  FaultAt f;
  EXPECT_EQ(parse_fault_at("0.5@1000", &f), "");
  EXPECT_EQ(f.fraction, 0.5);
  EXPECT_EQ(f.step, 1000);
  EXPECT_EQ(parse_fault_at("1@0", &f), "");
  EXPECT_EQ(f.fraction, 1.0);
  EXPECT_EQ(f.step, 0);
  EXPECT_EQ(parse_fault_at("", &f), "") << "empty: no fault";
}

TEST(FaultAtText, RefusesEverythingElse) {
  for (const char* bad : {"0.5", "@10", "0.5@", "x@10", "0.5@-1", "0.5@1e3", "-0.1@10", "1.5@10", "nan@10", "inf@1",
                          " 0.5@10", "0.5@10 ", "0.5@@10", "0.5@10@3", "0.5@99999999999999999999"})
    EXPECT_NE(parse_fault_at(bad), "") << bad;
  EXPECT_EQ(world::text_param_problem("lose_robots", "2@3"),
            "lose_robots: the fraction 2 of '2@3' is out of range 0..1");
}

TEST(FaultParameters, AreCheckedWhenSetFromAnySource) {
  world::Params p;
  EXPECT_NE(world::set_param(p, "lose_robots", world::ParamValue{std::string("half@10")}), "");
  EXPECT_NE(world::set_param(p, "freeze_robots", world::ParamValue{std::string("0.5@x")}), "");
  EXPECT_EQ(p, world::Params{}) << "a refused value leaves the parameters alone";
  EXPECT_EQ(world::set_param(p, "lose_robots", world::ParamValue{std::string("0.25@100")}), "");
  EXPECT_EQ(p.lose_robots, "0.25@100");
  EXPECT_NE(world::set_param(p, "message_loss", world::ParamValue{0.95}), "");
  EXPECT_NE(world::set_param(p, "robot_failure_rate", world::ParamValue{1.5}), "");
}

TEST(FaultParameters, EnterTheCanonicalTextOnlyWhenSetSoOldSweepsKeepTheirSeeds) {
  world::Params p;
  const std::string before = world::canonical_text(p);
  EXPECT_EQ(before.find("lose_robots"), std::string::npos);
  EXPECT_EQ(before.find("message_loss"), std::string::npos);
  p.message_loss = 0.1;
  EXPECT_NE(world::canonical_text(p).find("message_loss=0.1;"), std::string::npos);
}

TEST(FaultStreams, WithoutFaultsNothingIsSetUp) {
  const world::Scenario sc = square(9, 5, 3);
  const world::World w = sim::make_world(sc);
  EXPECT_FALSE(w.faults.robots);
  EXPECT_FALSE(w.faults.links);
}

TEST(FaultStreams, AFaultDueLaterLeavesTheRunUntilThenAsItWas) {
  // the same run with and without a fault at step 300: identical for the first 300 steps
  world::Scenario plain = square(15, 10, 7);
  world::Scenario faulty = plain;
  faulty.params.lose_robots = "0.5@300";
  world::World a = sim::make_world(plain);
  world::World b = sim::make_world(faulty);
  for (int s = 0; s < 300; ++s) {
    sim::step(plain, a);
    sim::step(faulty, b);
  }
  EXPECT_EQ(a.block_cells(), b.block_cells());
  EXPECT_EQ(a.counters.robot_moves, b.counters.robot_moves);
  sim::step(faulty, b);
  EXPECT_EQ(count(b, RobotHealth::lost), 5);
}

TEST(LoseRobots, AFractionLeavesForGoodWithTheirBlocksAndTheRestFinishLegally) {
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    for (const char* at : {"0.5@0", "0.9@200", "0.3@1500"}) {
      world::Scenario sc = seed % 2 == 0 ? square(11, 10, seed) : compound(10, seed);
      sc.params.lose_robots = at;
      const auto r = testing::run_checked(sc, 1);
      EXPECT_TRUE(r.violations.empty()) << at << " seed " << seed << ": " << r.violations.front();
      EXPECT_TRUE(r.summary.completed) << at << " seed " << seed << ": " << r.summary.stuck_reason;
      for (const world::Robot& rb : r.world.robots)
        if (rb.health == RobotHealth::lost) {
          EXPECT_FALSE(rb.on_grid);
        }
    }
  }
}

TEST(LoseRobots, AFractionRoundsDownAndLeavesTheLastWorkingRobotUnlessItIsOne) {
  // (robots, lose, freeze) -> robots lost, robots frozen, both at step 0
  struct Case {
    int robots;
    const char* lose;
    const char* freeze;
    int lost;
    int frozen;
  };
  for (const Case& c : {Case{10, "0.95@0", "", 9, 0}, Case{10, "0.25@0", "", 2, 0}, Case{100, "0.29@0", "", 29, 0},
                        Case{10, "", "0.99@0", 0, 9}, Case{3, "0.5@0", "", 1, 0}, Case{1, "0.9@0", "", 0, 0},
                        Case{10, "0.5@0", "0.9@0", 5, 4}, Case{10, "1@0", "", 10, 0}}) {
    world::Scenario sc = square(11, c.robots, 3);
    sc.params.lose_robots = c.lose;
    sc.params.freeze_robots = c.freeze;
    world::World w = sim::make_world(sc);
    sim::step(sc, w);
    EXPECT_EQ(count(w, RobotHealth::lost), c.lost) << c.robots << " robots, lose " << c.lose;
    EXPECT_EQ(count(w, RobotHealth::frozen), c.frozen) << c.robots << " robots, freeze " << c.freeze;
  }
}

TEST(LoseRobots, LosingEveryRobotEndsTheRunAtOnceSayingWhy) {
  world::Scenario sc = square(11, 10, 5);
  sc.params.lose_robots = "1@100";
  const auto r = testing::run_checked(sc, 1);
  EXPECT_TRUE(r.violations.empty());
  EXPECT_FALSE(r.summary.completed);
  EXPECT_TRUE(r.summary.stuck);
  EXPECT_EQ(r.summary.stuck_reason, "every robot has failed");
  EXPECT_EQ(r.summary.steps, 101) << "the run ends the step the last robot goes";
  EXPECT_EQ(r.summary.robots_failed, 10);
}

TEST(FreezeRobots, FrozenRobotsStayAsObstaclesAndTheStructureStaysLegal) {
  int completed = 0;
  int blocked = 0;
  for (std::uint64_t seed = 1; seed <= 16; ++seed) {
    world::Scenario sc = seed % 2 == 0 ? square(11, 10, seed) : compound(10, seed);
    sc.params.freeze_robots = seed % 3 == 0 ? "0.2@0" : "0.2@400";
    const auto r = testing::run_checked(sc, 1);
    EXPECT_TRUE(r.violations.empty()) << "seed " << seed << ": " << r.violations.front();
    EXPECT_TRUE(r.summary.completed || r.summary.stuck) << "seed " << seed;
    completed += r.summary.completed ? 1 : 0;
    if (r.summary.stuck && r.summary.stuck_reason.find("frozen robot") != std::string::npos) ++blocked;
    // a frozen robot on the grid never moved again and no block lies under it
    for (const world::Robot& rb : r.world.robots)
      if (rb.health == RobotHealth::frozen && rb.on_grid) {
        EXPECT_FALSE(r.world.has_block(rb.pos));
        EXPECT_TRUE(r.world.has_robot(rb.pos));
      }
  }
  EXPECT_GT(completed + blocked, 0);
}

TEST(FreezeRobots, AFrozenRobotOnACellStillToBeBuiltEndsTheRunAtOnceSayingWhere) {
  // freeze every robot once they crowd the structure: some stand on cells still to be built
  bool seen = false;
  for (std::uint64_t seed = 1; seed <= 10 && !seen; ++seed) {
    world::Scenario sc = square(11, 20, seed);
    sc.params.freeze_robots = "1@60";
    const auto r = testing::run_checked(sc, 1);
    ASSERT_TRUE(r.summary.stuck);
    EXPECT_TRUE(r.violations.empty());
    if (r.summary.stuck_reason.rfind("a frozen robot at (", 0) != 0) continue;
    seen = true;
    EXPECT_EQ(r.summary.steps, 61);
    int x = 0;
    int y = 0;
    ASSERT_EQ(std::sscanf(r.summary.stuck_reason.c_str(), "a frozen robot at (%d, %d)", &x, &y), 2);
    EXPECT_TRUE(sc.target.contains({x, y}));
    EXPECT_FALSE(r.world.has_block({x, y}));
    EXPECT_TRUE(r.world.has_robot({x, y}));
    EXPECT_NE(r.summary.stuck_reason.find("stands on a cell still to be built"), std::string::npos);
  }
  EXPECT_TRUE(seen);
}

TEST(RobotFailureRate, RobotsFailOneByOneAndTheRunEndsLegallyAndSaysWhy) {
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    for (const double rate : {1e-4, 1e-3, 1e-2}) {
      world::Scenario sc = seed % 2 == 0 ? square(11, 10, seed) : compound(10, seed);
      sc.params.robot_failure_rate = rate;
      const auto r = testing::run_checked(sc, 1);
      EXPECT_TRUE(r.violations.empty()) << rate << " seed " << seed << ": " << r.violations.front();
      ASSERT_TRUE(r.summary.completed || r.summary.stuck) << rate << " seed " << seed;
      EXPECT_EQ(r.summary.robots_failed, count(r.world, RobotHealth::frozen));
      if (r.summary.stuck) {
        EXPECT_TRUE(r.summary.stuck_reason == "every robot has failed" ||
                    r.summary.stuck_reason.rfind("a frozen robot at (", 0) == 0 ||
                    r.summary.stuck_reason.rfind("no ", 0) == 0)
            << r.summary.stuck_reason;
      }
    }
  }
}

TEST(RobotFaults, TheSameSeedGivesTheSameRun) {
  world::Scenario sc = compound(10, 11);
  sc.params.lose_robots = "0.3@100";
  sc.params.freeze_robots = "0.1@200";
  sc.params.robot_failure_rate = 1e-4;
  world::World a = sim::make_world(sc);
  world::World b = sim::make_world(sc);
  const auto sa = experiments::run(sc, a);
  const auto sb = experiments::run(sc, b);
  EXPECT_EQ(sa.steps, sb.steps);
  EXPECT_EQ(sa.stuck_reason, sb.stuck_reason);
  EXPECT_EQ(a.block_cells(), b.block_cells());
  EXPECT_EQ(a.counters.robot_moves, b.counters.robot_moves);
}

}  // namespace
}  // namespace swarmbuild
