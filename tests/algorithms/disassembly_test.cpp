// Disassembly (§7.1): robots take every valid structure apart, the structure stays one piece
// after every step, the marker goes last, and the Fig. 12 pair is never removed together.

#include <gtest/gtest.h>

#include <cstdio>
#include <map>
#include <string>

#include "support/test_support.hpp"
#include "swarmbuild/algorithms/communicative.hpp"
#include "swarmbuild/algorithms/engine.hpp"
#include "swarmbuild/algorithms/registry.hpp"
#include "swarmbuild/algorithms/removal.hpp"
#include "swarmbuild/experiments/invariants.hpp"
#include "swarmbuild/sim/random_shape.hpp"

namespace swarmbuild {
namespace {

using lattice::Cell;
using lattice::Dir;

struct Outcome {
  experiments::Summary summary;
  std::vector<std::string> violations;
};

Outcome disassemble(world::Scenario sc) {
  sc.disassemble = true;
  world::World w = sim::make_world(sc);
  experiments::ConnectivityChecker checker;
  sim::Observer* obs[] = {&checker};
  Outcome o{experiments::run(sc, w, obs), checker.violations()};
  return o;
}

TEST(RemovalCriteria, FollowTheThreeCriteriaOfSection7) {
  // views centred on the block: blocks at the given offsets
  const auto view = [](std::initializer_list<std::pair<int, int>> cells) {
    algorithms::LocalView v;
    v.set_block(0, 0);
    for (const auto& [x, y] : cells) v.set_block(x, y);
    return v;
  };
  EXPECT_TRUE(algorithms::removable(view({{1, 0}})));                    // a leaf
  EXPECT_FALSE(algorithms::removable(view({{1, 0}, {-1, 0}})));          // opposite sides: it cannot slide out
  EXPECT_FALSE(algorithms::removable(view({{1, 0}, {0, 1}})));           // Fig. 12's X: nothing between them
  EXPECT_TRUE(algorithms::removable(view({{1, 0}, {0, 1}, {1, 1}})));    // criterion 2 holds
  EXPECT_FALSE(algorithms::removable(view({{1, 0}, {0, 1}, {0, -1}})));  // three neighbours
  EXPECT_FALSE(algorithms::removable(view({{1, 0}}), true));             // the marker goes last
  EXPECT_TRUE(algorithms::removable(view({}), true));
}

TEST(Disassembly, SquaresComeApartWithEveryAlgorithmAndRobotCount) {
  for (const char* alg : {"communicative", "inert"})
    for (const int robots : {1, 2, 10, 50})
      for (const int delay : {0, 1, 5})
        for (const int attach : {1, 3}) {
          world::Params p;
          p.algorithm = alg;
          p.robots = robots;
          p.message_delay = delay;
          p.attach_time = attach;
          p.seed = static_cast<std::uint64_t>(robots * 100 + delay * 10 + attach);
          const Outcome o = disassemble(sim::square_scenario(11, p));
          SCOPED_TRACE(std::string(alg) + " robots=" + std::to_string(robots) + " delay=" + std::to_string(delay) +
                       " attach=" + std::to_string(attach));
          ASSERT_TRUE(o.violations.empty()) << o.violations.front();
          EXPECT_TRUE(o.summary.completed) << o.summary.stuck_reason;
          EXPECT_EQ(o.summary.initial_blocks, 121);
          EXPECT_EQ(o.summary.removed_blocks, 121);
          EXPECT_EQ(o.summary.remaining_blocks, 0);
          EXPECT_EQ(o.summary.refused_removals, 0);
        }
}

TEST(Disassembly, RandomValidShapesComeApartConnectedAfterEveryStep) {
  const int shapes = testing::env_int("SWARMBUILD_STRESS_SHAPES", 40);
  world::Rng rng(20261216);
  struct Case {
    int robots, delay, attach, caches;
    double loss = 0.0;
    int jitter = 0;
  };
  // the last two: messages lost and overtaking each other (docs/faults.md's reliable links)
  const Case cases[] = {{1, 1, 1, 0},  {5, 0, 2, 0},          {20, 3, 3, 0},        {40, 1, 1, 2},
                        {8, 10, 4, 0}, {10, 2, 2, 0, 0.3, 0}, {10, 1, 3, 0, 0.1, 6}};
  for (int i = 0; i < shapes; ++i) {
    const shape::Shape target = sim::random_shape(rng, 10 + static_cast<int>(rng.below(200)));
    for (const char* alg : {"communicative", "inert"})
      for (const Case& c : cases) {
        world::Params p;
        p.algorithm = alg;
        p.robots = c.robots;
        p.message_delay = c.delay;
        p.attach_time = c.attach;
        p.caches = c.caches;
        p.message_loss = c.loss;
        p.message_jitter = c.jitter;
        p.seed = rng.next();
        const world::Scenario sc = sim::shape_scenario(target, p);
        const Outcome o = disassemble(sc);
        SCOPED_TRACE(std::string(alg) + " robots=" + std::to_string(c.robots) + " delay=" + std::to_string(c.delay) +
                     " attach=" + std::to_string(c.attach) + " caches=" + std::to_string(c.caches) +
                     " loss=" + std::to_string(c.loss) + " jitter=" + std::to_string(c.jitter) +
                     " seed=" + std::to_string(p.seed) + testing::describe(sc));
        ASSERT_TRUE(o.violations.empty()) << o.violations.front();
        ASSERT_TRUE(o.summary.completed) << o.summary.stuck_reason;
        EXPECT_EQ(o.summary.removed_blocks, target.size());
        EXPECT_EQ(o.summary.refused_removals, 0);
      }
  }
}

TEST(Disassembly, RandomShapesComeApartWhileRobotsFail) {
  // §8's robot faults during §7.1: lost robots leave with what they carry, frozen ones stand as
  // obstacles, and one that fails while pulling a block out lets go of it; the structure stays
  // one piece, and a run ends either with no block left or saying why
  const int shapes = testing::env_int("SWARMBUILD_STRESS_SHAPES", 40) / 2;
  world::Rng rng(20261217);
  int finished = 0, runs = 0;
  std::map<std::string, int> reasons;
  for (int i = 0; i < shapes; ++i) {
    const shape::Shape target = sim::random_shape(rng, 10 + static_cast<int>(rng.below(150)));
    for (const char* alg : {"communicative", "inert"})
      for (int fault = 0; fault < 3; ++fault) {
        world::Params p;
        p.algorithm = alg;
        p.robots = 4 + static_cast<int>(rng.below(30));
        p.attach_time = 1 + static_cast<int>(rng.below(8));
        p.message_delay = static_cast<int>(rng.below(3));
        p.seed = rng.next();
        p.stall_steps = 3000;
        const std::string when = std::to_string(5 + rng.below(200));
        if (fault == 0) p.lose_robots = "0.6@" + when;
        if (fault == 1) p.freeze_robots = "0.3@" + when;
        if (fault == 2) p.robot_failure_rate = 0.0005;
        const world::Scenario sc = sim::shape_scenario(target, p);
        const Outcome o = disassemble(sc);
        SCOPED_TRACE(std::string(alg) + " fault " + std::to_string(fault) + " robots=" + std::to_string(p.robots) +
                     " attach=" + std::to_string(p.attach_time) + " seed=" + std::to_string(p.seed) +
                     testing::describe(sc));
        ASSERT_TRUE(o.violations.empty()) << o.violations.front();
        ++runs;
        if (o.summary.completed) {
          ++finished;
          EXPECT_EQ(o.summary.removed_blocks, target.size());
        } else {
          EXPECT_FALSE(o.summary.stuck_reason.empty());
          EXPECT_GT(o.summary.remaining_blocks, 0);
          ++reasons[o.summary.stuck_reason.substr(0, o.summary.stuck_reason.find(" for "))];
        }
        // with robots only lost (never in the way) the rest always finish
        if (fault == 0) {
          EXPECT_TRUE(o.summary.completed) << o.summary.stuck_reason;
        }
      }
  }
  std::printf("%d of %d runs with robot faults finished\n", finished, runs);
  for (const auto& [reason, count] : reasons) std::printf("  %d stuck: %s\n", count, reason.c_str());
}

TEST(Disassembly, IsDeterministic) {
  for (const char* alg : {"communicative", "inert"}) {
    world::Params p;
    p.algorithm = alg;
    p.robots = 12;
    p.attach_time = 2;
    p.seed = 99;
    const Outcome a = disassemble(sim::square_scenario(15, p));
    const Outcome b = disassemble(sim::square_scenario(15, p));
    EXPECT_EQ(a.summary.steps, b.summary.steps);
    EXPECT_EQ(a.summary.robot_moves, b.summary.robot_moves);
    EXPECT_EQ(a.summary.messages_sent, b.summary.messages_sent);
  }
}

// --- Fig. 12's pair: b and d, each removable alone, that together part n2's side from n1's.
//
//   . d n2 t1 t2        d = (1, 1), n2 = (2, 1), t1 = (3, 1), t2 = (4, 1)
//   M n1 b              M = (0, 0), n1 = (1, 0), b = (2, 0)
const std::vector<Cell> kFig12 = {{0, 0}, {1, 0}, {2, 0}, {1, 1}, {2, 1}, {3, 1}, {4, 1}};

/// A controller without the coordination of §7.1: it removes any block that meets the criteria
/// when it decides, and never looks again.
class Naive final : public algorithms::Algorithm, public algorithms::Disassembly {
 public:
  [[nodiscard]] std::string_view name() const override { return "naive-removal"; }
  [[nodiscard]] std::string_view description() const override { return "test only"; }
  [[nodiscard]] algorithms::Action at_perimeter(algorithms::RobotTurn&) const override {
    return algorithms::Action::follow;
  }
  [[nodiscard]] const algorithms::Disassembly* disassembly() const override { return this; }
  [[nodiscard]] algorithms::Action at_perimeter_empty(algorithms::RobotTurn& turn) const override {
    for (const Dir d : lattice::kAllDirs) {
      if (!turn.view.block(d)) continue;
      if (!algorithms::removable(turn.around(d), lattice::neighbour(turn.robot.pos, d) == Cell{0, 0})) continue;
      turn.remove_dir = d;
      return algorithms::Action::remove;
    }
    return algorithms::Action::follow;
  }
  [[nodiscard]] std::vector<Cell> sites(const world::Scenario&, const world::World&) const override { return {}; }
};

struct Race {
  std::vector<std::string> violations;
  int most_gripping = 0;  ///< robots holding a block at once
};

/// Two robots beside b and d, each deciding to remove its block in the same step (A = 3).
Race race_fig12(const algorithms::Algorithm& alg, int delay) {
  world::Params p;
  p.robots = 2;
  p.attach_time = 3;
  p.message_delay = delay;
  world::Scenario sc = sim::shape_scenario(shape::Shape::from_cells(kFig12, Cell{0, 0}), p);
  sc.disassemble = true;
  world::World w = sim::make_world(sc, alg);
  // robot 0 east of b, robot 1 west of d, both following the perimeter
  const Cell at[2] = {{3, 0}, {0, 1}};
  const Dir heading[2] = {Dir::north, Dir::south};
  for (std::uint32_t i = 0; i < 2; ++i) {
    w.put_robot(world::RobotId{i}, at[i]);
    w.robots[i].phase = world::RobotPhase::seek;
    w.robots[i].heading = heading[i];
  }
  experiments::ConnectivityChecker checker;
  sim::Observer* obs[] = {&checker};
  Race race;
  for (int s = 0; s < 6 + 6 * delay && w.block_count() > 0; ++s) {
    sim::step(sc, alg, w, obs);
    int gripping = 0;
    for (const world::Robot& r : w.robots) gripping += r.phase == world::RobotPhase::removing ? 1 : 0;
    race.most_gripping = std::max(race.most_gripping, gripping);
  }
  race.violations = checker.violations();
  return race;
}

TEST(Disassembly, TheFig12PairIsPulledOutTogetherWithoutCoordination) {
  // the race is real: the uncoordinated controller parts the structure
  const Naive naive;
  const Race r = race_fig12(naive, 1);
  EXPECT_EQ(r.most_gripping, 2);
  ASSERT_FALSE(r.violations.empty());
  EXPECT_NE(r.violations.front().find("not connected"), std::string::npos) << r.violations.front();
}

TEST(Disassembly, TheFig12PairIsNeverPulledOutTogetherByInertOrCommunicativeRules) {
  for (const int delay : {0, 1, 3}) {
    for (const char* name : {"inert", "communicative"}) {
      const Race r = race_fig12(algorithms::algorithm_named(name), delay);
      EXPECT_TRUE(r.violations.empty()) << name << " delay " << delay << ": " << r.violations.front();
      // inert robots both grip (each judged alone) and the second lets go; communicative blocks
      // settle it before either is gripped
      EXPECT_EQ(r.most_gripping, std::string(name) == "inert" ? 2 : 1) << name << " delay " << delay;
    }
  }
}

TEST(CommunicativeRemoval, TheSmallerOfTheFig12PairWinsAndTheOtherWithdraws) {
  world::Params p;
  p.message_delay = 2;
  world::Scenario sc = sim::shape_scenario(shape::Shape::from_cells(kFig12, Cell{0, 0}), p);
  sc.disassemble = true;
  world::World w = sim::make_world(sc);
  using algorithms::communicative::Answer;
  const world::BlockId b = w.block_at({2, 0});
  const world::BlockId d = w.block_at({1, 1});
  // both are asked in the same step: both ask the other to stay
  EXPECT_EQ(algorithms::communicative::removal_answer(sc, w, b), Answer::wait);
  EXPECT_EQ(algorithms::communicative::removal_answer(sc, w, d), Answer::wait);
  testing::deliver_until_idle(sc, w);
  // b = (2, 0) is smaller in (y, x) than d = (1, 1): b is granted, d refused and now pinned
  EXPECT_EQ(algorithms::communicative::removal_answer(sc, w, b), Answer::yes);
  EXPECT_EQ(algorithms::communicative::removal_answer(sc, w, d), Answer::no);
  // the leaf t2 needs nobody; the marker waits for the end; t1 cannot slide out
  EXPECT_EQ(algorithms::communicative::removal_answer(sc, w, w.block_at({4, 1})), Answer::yes);
  EXPECT_EQ(algorithms::communicative::removal_answer(sc, w, w.block_at({0, 0})), Answer::no);
  EXPECT_EQ(algorithms::communicative::removal_answer(sc, w, w.block_at({3, 1})), Answer::no);
}

TEST(CommunicativeRemoval, AGrantLapsesWhenThePinMayHaveEnded) {
  world::Params p;
  p.message_delay = 1;
  world::Scenario sc = sim::shape_scenario(shape::Shape::from_cells(kFig12, Cell{0, 0}), p);
  sc.disassemble = true;
  world::World w = sim::make_world(sc);
  const world::BlockId b = w.block_at({2, 0});
  ASSERT_EQ(algorithms::communicative::removal_answer(sc, w, b), algorithms::communicative::Answer::wait);
  testing::deliver_until_idle(sc, w);
  EXPECT_EQ(algorithms::communicative::removal_answer(sc, w, b), algorithms::communicative::Answer::yes);
  // after the lease the block asks its diagonal again rather than trust an old pin
  w.step += algorithms::communicative::pin_lease(sc) + 1;
  EXPECT_EQ(algorithms::communicative::removal_answer(sc, w, b), algorithms::communicative::Answer::wait);
  EXPECT_FALSE(algorithms::communicative::removal_granted(sc, w, b));
}

}  // namespace
}  // namespace swarmbuild
