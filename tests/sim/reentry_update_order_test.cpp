// Two rules the paper leaves unstated (world/rules.hpp, docs/reproduce.md): where a robot that
// gave up comes back in (reenter) and how the robots act within a step (update_order). Each is
// checked move by move against what it promises, with the construction invariants after every
// step, and each is a pure function of the seed.

#include <gtest/gtest.h>

#include <cstdlib>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "support/test_support.hpp"
#include "swarmbuild/experiments/invariants.hpp"
#include "swarmbuild/io/shape_file.hpp"

namespace swarmbuild {
namespace {

using lattice::Cell;

/// Every step: robots on one cell each and never inside a block, every robot that stayed on the
/// grid moved at most one cell, and how many robots stepped (or entered) into a cell that held a
/// robot as the step began (which a synchronous update forbids).
class MoveChecker final : public sim::Observer {
 public:
  void on_start(const world::Scenario& /*sc*/, const world::World& w) override { remember(w); }
  void on_step(const world::Scenario& /*sc*/, const world::World& w) override {
    std::set<Cell> now;
    for (std::size_t i = 0; i < w.robots.size(); ++i) {
      const world::Robot& r = w.robots[i];
      if (!r.on_grid) continue;
      if (!now.insert(r.pos).second) ++shared;
      if (w.has_block(r.pos)) ++inside_block;
      const bool was_on = on_[i] != 0;
      if (was_on && std::abs(r.pos.x - pos_[i].x) + std::abs(r.pos.y - pos_[i].y) > 1) ++jumps;
      const bool moved_in = !was_on || r.pos != pos_[i];
      if (moved_in && cells_.contains(r.pos)) ++into_occupied;
    }
    remember(w);
  }
  int shared = 0;
  int inside_block = 0;
  int jumps = 0;
  int into_occupied = 0;

 private:
  void remember(const world::World& w) {
    pos_.assign(w.robots.size(), Cell{0, 0});
    on_.assign(w.robots.size(), 0);
    cells_.clear();
    for (std::size_t i = 0; i < w.robots.size(); ++i) {
      if (!w.robots[i].on_grid) continue;
      pos_[i] = w.robots[i].pos;
      on_[i] = 1;
      cells_.insert(w.robots[i].pos);
    }
  }
  std::vector<Cell> pos_;
  std::vector<char> on_;
  std::set<Cell> cells_;
};

/// Each robot's entry cell, and whether a robot that gave up (left the grid without attaching)
/// came back at the cell it had last entered from.
class ReentryChecker final : public sim::Observer {
 public:
  void on_start(const world::Scenario& /*sc*/, const world::World& w) override {
    on_.assign(w.robots.size(), 0);
    entry_.assign(w.robots.size(), Cell{0, 0});
    gave_up_.assign(w.robots.size(), 0);
  }
  void on_attach(const world::Scenario& /*sc*/, const world::World& /*w*/, world::RobotId robot,
                 Cell /*cell*/) override {
    attached_.insert(robot.value);
  }
  void on_step(const world::Scenario& /*sc*/, const world::World& w) override {
    for (std::size_t i = 0; i < w.robots.size(); ++i) {
      const world::Robot& r = w.robots[i];
      if (r.on_grid && on_[i] == 0) {
        // entered this step: compare with the last entry if it had given up
        if (gave_up_[i] != 0) {
          ++reentries;
          if (r.pos != entry_[i]) ++moved_point;
        }
        entry_[i] = r.pos;
        gave_up_[i] = 0;
      } else if (!r.on_grid && on_[i] != 0) {
        gave_up_[i] = attached_.contains(static_cast<std::uint32_t>(i)) ? 0 : 1;
      }
      on_[i] = r.on_grid ? 1 : 0;
    }
    attached_.clear();
  }
  int reentries = 0;
  int moved_point = 0;

 private:
  std::vector<char> on_;
  std::vector<Cell> entry_;
  std::vector<char> gave_up_;
  std::set<std::uint32_t> attached_;
};

world::Params params(const char* algorithm, int robots, std::uint64_t seed) {
  world::Params p;
  p.algorithm = algorithm;
  p.robots = robots;
  p.seed = seed;
  return p;
}

struct Checked {
  experiments::Summary summary;
  std::vector<std::string> violations;
  MoveChecker moves;
};

Checked run_checked(const world::Scenario& sc) {
  world::World w = sim::make_world(sc);
  Checked c;
  experiments::InvariantChecker invariants(1);
  sim::Observer* obs[] = {&invariants, &c.moves};
  c.summary = experiments::run(sc, w, obs);
  c.violations = invariants.violations();
  return c;
}

TEST(UpdateOrder, SynchronousRobotsNeverStepIntoACellHeldAsTheStepBeganAndTheInvariantsHoldEveryStep) {
  const io::LoadedShape u = io::load_shape_file(std::string(SWARMBUILD_SOURCE_DIR) + "/examples/shapes/u.txt");
  for (const auto a : {"inert", "communicative"})
    for (const int robots : {5, 30, 80})
      for (std::uint64_t seed = 1; seed <= 3; ++seed) {
        world::Params p = params(a, robots, seed);
        p.update_order = "synchronous";
        const bool shape = std::string_view(a) == "communicative" && seed == 3;
        const world::Scenario sc = shape ? sim::shape_scenario(u.shape, p) : sim::square_scenario(13, p);
        const Checked c = run_checked(sc);
        const std::string what = testing::describe(sc);
        EXPECT_TRUE(c.summary.completed) << what;
        EXPECT_TRUE(c.violations.empty()) << what << ": " << c.violations.front();
        EXPECT_EQ(c.moves.shared, 0) << what;
        EXPECT_EQ(c.moves.inside_block, 0) << what;
        EXPECT_EQ(c.moves.jumps, 0) << what;
        EXPECT_EQ(c.moves.into_occupied, 0) << what;
        EXPECT_EQ(c.summary.refused_attachments, 0) << what;
      }
}

TEST(UpdateOrder, SequentialRobotsDoStepIntoCellsVacatedEarlierInTheSameStep) {
  // the check above can fail: under the default order a robot follows one that moved before it
  const Checked c = run_checked(sim::square_scenario(13, params("inert", 30, 1)));
  EXPECT_TRUE(c.violations.empty());
  EXPECT_EQ(c.moves.shared, 0);
  EXPECT_GT(c.moves.into_occupied, 0);
}

TEST(UpdateOrder, SynchronousHoldsWithLongAttachmentsInstantMessagesCachesAndDisassembly) {
  for (const int caches : {0, 2})
    for (const int attach : {1, 3})
      for (const int delay : {0, 2}) {
        world::Params p = params("communicative", 25, 7);
        p.update_order = "synchronous";
        p.caches = caches;
        p.attach_time = attach;
        p.message_delay = delay;
        const world::Scenario sc = sim::square_scenario(11, p);
        const Checked c = run_checked(sc);
        const std::string what = testing::describe(sc);
        EXPECT_TRUE(c.summary.completed) << what;
        EXPECT_TRUE(c.violations.empty()) << what << ": " << c.violations.front();
        EXPECT_EQ(c.moves.shared, 0) << what;
        EXPECT_EQ(c.moves.into_occupied, 0) << what;
      }
  for (const auto a : {"inert", "communicative"}) {
    world::Params p = params(a, 20, 3);
    p.update_order = "synchronous";
    world::Scenario sc = sim::square_scenario(9, p);
    sc.disassemble = true;
    world::World w = sim::make_world(sc);
    experiments::ConnectivityChecker connected;
    MoveChecker moves;
    sim::Observer* obs[] = {&connected, &moves};
    const auto s = experiments::run(sc, w, obs);
    EXPECT_TRUE(s.completed) << a;
    EXPECT_EQ(w.block_count(), 0U) << a;
    EXPECT_TRUE(connected.violations().empty()) << a << ": " << connected.violations().front();
    EXPECT_EQ(moves.shared, 0) << a;
    EXPECT_EQ(moves.into_occupied, 0) << a;
  }
}

ReentryChecker run_reentry(const char* reenter, const char* order) {
  world::Params p = params("inert", 100, 2);
  p.reenter = reenter;
  p.update_order = order;
  p.max_steps = 3000;
  const world::Scenario sc = sim::square_scenario(21, p);
  world::World w = sim::make_world(sc);
  ReentryChecker reentry;
  experiments::InvariantChecker invariants(1);
  sim::Observer* obs[] = {&reentry, &invariants};
  (void)experiments::run(sc, w, obs);
  EXPECT_TRUE(invariants.violations().empty()) << reenter << " " << order;
  return reentry;
}

TEST(Reentry, ARobotThatGaveUpComesBackAtTheSamePointWithSamePointAndElsewhereByDefault) {
  for (const auto order : {"sequential_random", "synchronous"}) {
    const ReentryChecker same = run_reentry("same_point", order);
    EXPECT_GT(same.reentries, 20) << order << ": crowded inert robots give up and come back";
    EXPECT_EQ(same.moved_point, 0) << order;
    const ReentryChecker fresh = run_reentry("new_point", order);
    EXPECT_GT(fresh.reentries, 20) << order;
    EXPECT_GT(fresh.moved_point, fresh.reentries / 2) << order << ": a fresh random point is rarely the same cell";
  }
}

TEST(Reentry, BothRulesBuildTheSquareWithTheInvariantsHeldEveryStep) {
  for (const auto a : {"inert", "communicative"})
    for (std::uint64_t seed = 1; seed <= 2; ++seed) {
      world::Params p = params(a, 60, seed);
      p.reenter = "same_point";
      const world::Scenario sc = sim::square_scenario(15, p);
      const Checked c = run_checked(sc);
      EXPECT_TRUE(c.summary.completed) << testing::describe(sc);
      EXPECT_TRUE(c.violations.empty()) << testing::describe(sc) << ": " << c.violations.front();
      EXPECT_EQ(c.moves.shared, 0);
      EXPECT_EQ(c.moves.jumps, 0);
    }
}

TEST(ReentryAndUpdateOrder, SameSeedSameRunAndEachOptionChangesTheRun) {
  struct Option {
    const char* reenter;
    const char* order;
  };
  const auto fingerprint = [](const Option& o) {
    world::Params p = params("inert", 84, 5);
    p.reenter = o.reenter;
    p.update_order = o.order;
    const world::Scenario sc = sim::square_scenario(21, p);
    world::World w = sim::make_world(sc);
    const auto s = experiments::run(sc, w);
    return std::make_tuple(w.block_cells(), s.steps, w.counters.robot_moves, w.counters.give_ups);
  };
  const auto base = fingerprint({"new_point", "sequential_random"});
  for (const Option o : {Option{"same_point", "sequential_random"}, Option{"new_point", "synchronous"},
                         Option{"same_point", "synchronous"}}) {
    const auto first = fingerprint(o);
    EXPECT_EQ(first, fingerprint(o)) << o.reenter << " " << o.order;
    EXPECT_NE(first, base) << o.reenter << " " << o.order;
  }
}

}  // namespace
}  // namespace swarmbuild
