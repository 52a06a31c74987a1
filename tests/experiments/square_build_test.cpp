// The §6.2 square builds (Fig. 10, Fig. 11) at small sizes.

#include <gtest/gtest.h>

#include <string>
#include <string_view>
#include <utility>

#include "swarmbuild/experiments/invariants.hpp"
#include "swarmbuild/experiments/square_build.hpp"

namespace swarmbuild {
namespace {

using experiments::SquareBuild;

TEST(SquareBuild, CommunicativeBlocksFinishTheSquareAndNeverGridlock) {
  for (const int robots : {1, 5, 40}) {
    SquareBuild b;
    b.algorithm = "communicative";
    b.robots = robots;
    b.side = 11;
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      const auto r = experiments::run_square_build(b, seed);
      EXPECT_TRUE(r.summary.completed) << robots << " robots, seed " << seed;
      EXPECT_FALSE(r.gridlocked);
      EXPECT_EQ(r.summary.structure_blocks, 121);
    }
  }
}

TEST(SquareBuild, CrowdedInertRobotsThatOnlyWaitGridlockAndAreCounted) {
  SquareBuild b;
  b.algorithm = "inert";
  b.robots = 60;
  b.side = 11;
  b.give_up_steps = 0.0;  // nobody ever gives up
  b.stall_steps = 500;
  int gridlocked = 0;
  for (std::uint64_t seed = 1; seed <= 4; ++seed)
    gridlocked += experiments::run_square_build(b, seed).gridlocked ? 1 : 0;
  EXPECT_GT(gridlocked, 0);
  // with the give-up rule of §4.1 the same builds finish
  b.give_up_steps = 50.0;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) EXPECT_TRUE(experiments::run_square_build(b, seed).summary.completed);
}

TEST(SquareBuild, TheSitesRecorderSamplesEveryKStepsAndEndsAtZero) {
  for (const auto a : {"inert", "communicative"}) {
    SquareBuild b;
    b.algorithm = a;
    b.robots = 5;
    b.side = 9;
    experiments::SitesRecorder rec(4);
    sim::Observer* obs[] = {&rec};
    const auto r = experiments::run_square_build(b, 3, obs);
    ASSERT_TRUE(r.summary.completed);
    ASSERT_GE(rec.samples().size(), 3U);
    EXPECT_EQ(rec.samples().front().first, 0);
    EXPECT_EQ(rec.samples().front().second, 4) << "the lone marker has four sites";
    for (const auto& [step, sites] : rec.samples()) {
      EXPECT_EQ(step % 4, 0);
      EXPECT_GE(sites, 0);
    }
    if (r.summary.steps % 4 == 0) {
      EXPECT_EQ(rec.samples().back().second, 0);
    }
  }
}

TEST(SquareBuild, CommunicativeBlocksOpenMoreSitesThanInertOnes) {
  double mean[2] = {0.0, 0.0};
  for (const auto a : {"inert", "communicative"}) {
    double total = 0.0;
    double count = 0.0;
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
      SquareBuild b;
      b.algorithm = a;
      b.robots = 5;
      b.side = 15;
      experiments::SitesRecorder rec(1);
      sim::Observer* obs[] = {&rec};
      (void)experiments::run_square_build(b, seed, obs);
      for (const auto& [step, sites] : rec.samples()) {
        total += static_cast<double>(sites);
        count += 1.0;
      }
    }
    mean[std::string_view(a) == "inert" ? 0 : 1] = total / count;
  }
  EXPECT_GT(mean[1], 1.5 * mean[0]);
}

TEST(SquareBuild, EveryApproachPathGiveUpRuleFenceRuleAndApproachCostBuildsTheSquareWithTheInvariantsHeld) {
  // the rules the paper leaves unstated (world/rules.hpp), each against the default's others
  struct Case {
    const char* path;
    const char* give_up;
    const char* fence;
    bool free;
  };
  const Case cases[] = {{"line", "linear", "passed", false},         {"axis_first", "linear", "passed", false},
                        {"larger_first", "linear", "passed", false}, {"random_manhattan", "linear", "passed", false},
                        {"line", "fixed", "passed", false},          {"line", "ahead_blocked", "passed", false},
                        {"line", "linear", "ignored", false},        {"line", "linear", "passed", true},
                        {"axis_first", "fixed", "passed", true}};
  for (const Case& c : cases)
    for (const auto a : {"inert", "communicative"}) {
      SquareBuild b;
      b.algorithm = a;
      b.robots = 12;
      b.side = 11;
      b.approach_path = c.path;
      b.give_up_rule = c.give_up;
      b.inert_fence = c.fence;
      b.free_approach = c.free;
      b.stall_steps = 3000;
      experiments::InvariantChecker invariants;
      sim::Observer* observers[] = {&invariants};
      const auto r = experiments::run_square_build(b, 5, observers);
      const std::string what =
          std::string(a) + " " + c.path + " " + c.give_up + " " + c.fence + (c.free ? " free" : "");
      EXPECT_TRUE(invariants.violations().empty()) << what << ": " << invariants.violations().front();
      // the inert fence ignored may stall a robot alone at the square (docs/reproduce.md); the rest finish
      if (std::string_view(c.fence) == "passed") {
        EXPECT_TRUE(r.summary.completed) << what;
      }
    }
}

TEST(SquareBuild, TheReentryPointAndTheUpdateOrderReachTheRunAndChangeIt) {
  SquareBuild b;
  b.algorithm = "inert";
  b.robots = 84;
  const auto base = run_square_build(b, 3);
  for (const auto& [reenter, order] :
       {std::pair{"same_point", "sequential_random"}, std::pair{"new_point", "synchronous"}}) {
    b.reenter = reenter;
    b.update_order = order;
    const world::Scenario sc = square_build_scenario(b, 3);
    EXPECT_EQ(sc.params.reenter, reenter);
    EXPECT_EQ(sc.params.update_order, order);
    const auto r = run_square_build(b, 3);
    EXPECT_TRUE(r.summary.completed) << reenter << " " << order;
    EXPECT_NE(r.summary.steps * 1'000'003 + r.summary.give_ups, base.summary.steps * 1'000'003 + base.summary.give_ups)
        << reenter << " " << order;
  }
}

TEST(SquareBuild, AFreeApproachTakesFewerStepsThanAWalkedOne) {
  SquareBuild b;
  b.algorithm = "communicative";
  b.robots = 1;
  b.side = 11;
  const auto walked = experiments::run_square_build(b, 2);
  b.free_approach = true;
  const auto free = experiments::run_square_build(b, 2);
  ASSERT_TRUE(walked.summary.completed);
  ASSERT_TRUE(free.summary.completed);
  EXPECT_LT(free.summary.steps, walked.summary.steps);
  EXPECT_LT(free.summary.robot_moves, walked.summary.robot_moves);
}

TEST(SquareBuild, TheSiteCountsAgreeOnEmptyStructuresAndSegmentsNeverExceedSites) {
  for (const auto a : {"inert", "communicative"}) {
    SquareBuild b;
    b.algorithm = a;
    b.robots = 20;
    b.side = 11;
    experiments::SitesRecorder rec(5);
    sim::Observer* observers[] = {&rec};
    (void)experiments::run_square_build(b, 9, observers);
    ASSERT_EQ(rec.counts().size(), rec.samples().size());
    for (const auto& c : rec.counts()) {
      EXPECT_LE(c.segments, c.granted);
      EXPECT_GE(c.occupied, 0);
      EXPECT_LE(c.occupied, 20);
    }
    // at the start the marker alone: every count agrees that no robot is at a site yet
    EXPECT_EQ(rec.counts().front().granted, rec.samples().front().second);
    EXPECT_EQ(rec.counts().front().occupied, 0);
  }
}

}  // namespace
}  // namespace swarmbuild
