// Silent blocks (block_failure_rate; docs/faults.md, "Silent blocks"): an attached block stops
// answering, its neighbours find out after the time-out and it is replaced through error
// correction (§7.2) while construction goes on. The structure stays legal, gap-free and
// connected after every step, every silent block comes out, and the run ends with the exact
// target.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "support/test_support.hpp"
#include "swarmbuild/algorithms/communicative.hpp"
#include "swarmbuild/experiments/invariants.hpp"
#include "swarmbuild/experiments/run.hpp"
#include "swarmbuild/sim/random_shape.hpp"
#include "swarmbuild/sim/scenarios.hpp"
#include "swarmbuild/sim/step.hpp"
#include "swarmbuild/world/faults.hpp"

namespace swarmbuild {
namespace {

using lattice::Cell;
using lattice::Dir;
using world::BlockId;

struct Outcome {
  experiments::Summary summary;
  std::vector<std::string> violations;
  std::vector<Cell> final_cells;
  std::int64_t silent_left = 0;
  std::int64_t silent_still_in = 0;  // blocks that fell silent and are still in the structure
};

/// Runs `w` on to the end with the whole structure checked after every step and every removal.
Outcome finish(const world::Scenario& sc, world::World& w) {
  experiments::InvariantChecker invariants(1);
  experiments::ConnectivityChecker connected;
  sim::Observer* obs[] = {&invariants, &connected};
  Outcome o{experiments::run(sc, w, obs), invariants.violations(), w.structure_cells(), w.faults.silent_left, 0};
  o.violations.insert(o.violations.end(), connected.violations().begin(), connected.violations().end());
  for (std::size_t i = 0; i < w.faults.silent_since.size(); ++i)
    if (w.faults.silent_since[i] >= 0 && !w.removed(BlockId{static_cast<std::uint32_t>(i)})) ++o.silent_still_in;
  return o;
}

Outcome run_failing(const world::Scenario& sc) {
  world::World w = sim::make_world(sc);
  return finish(sc, w);
}

void expect_exact(const Outcome& o, const world::Scenario& sc) {
  ASSERT_TRUE(o.violations.empty()) << o.violations.front();
  ASSERT_TRUE(o.summary.completed) << o.summary.stuck_reason << " after " << o.summary.steps << " steps, "
                                   << o.summary.blocks_failed << " failed";
  EXPECT_EQ(o.summary.structure_blocks, sc.target.size());
  for (const Cell c : o.final_cells) EXPECT_TRUE(sc.target.contains(c));
  // every silent block came out: as the faulty block of its repair or with another's quadrant
  EXPECT_EQ(o.silent_still_in, 0);
  EXPECT_EQ(o.silent_left, 0);
  EXPECT_LE(o.summary.replaced_blocks, o.summary.blocks_failed);
  EXPECT_GE(o.summary.removed_blocks, o.summary.blocks_failed);
  EXPECT_EQ(o.summary.rebuilt_blocks, o.summary.removed_blocks);  // every cell taken out is built again
  EXPECT_EQ(o.summary.refused_attachments, 0);
}

/// Makes block `b` fall silent now, as apply_block_faults would.
void silence(world::World& w, BlockId b) {
  world::FaultState& f = w.faults;
  if (f.silent_since.size() <= b.value) f.silent_since.resize(w.block_cells().size(), -1);
  f.silent_since[b.value] = w.step;
  f.undetected.push_back(b);
  ++f.silent_left;
  ++f.blocks_failed;
}

TEST(BlockFailure, ASquareReplacesItsSilentBlocksWithAnyRobotsAndDelays) {
  std::int64_t failed = 0;
  for (const int robots : {3, 10, 30})
    for (const int delay : {0, 1, 3})
      for (const int attach : {1, 2}) {
        world::Params p;
        p.robots = robots;
        p.message_delay = delay;
        p.attach_time = attach;
        p.block_failure_rate = 3e-5;
        p.seed = static_cast<std::uint64_t>(robots * 100 + delay * 10 + attach);
        const world::Scenario sc = sim::square_scenario(11, p);
        SCOPED_TRACE(::testing::Message() << "robots " << robots << " delay " << delay << " attach " << attach);
        const Outcome o = run_failing(sc);
        expect_exact(o, sc);
        failed += o.summary.blocks_failed;
      }
  EXPECT_GT(failed, 9);  // a silent block or more a run on average, so the test means something
}

TEST(BlockFailure, RandomShapesWithLossyLinksAndCachesEndExactly) {
#if defined(__SANITIZE_ADDRESS__)
  constexpr int kDefaultShapes = 15;  // the sanitizers run it 10 times slower: a quarter of the shapes there
#else
  constexpr int kDefaultShapes = 60;
#endif
  const int shapes = testing::env_int("SWARMBUILD_STRESS_SHAPES", kDefaultShapes) / 3;
  world::Rng rng(20261218);
  struct Case {
    int robots, delay, attach, caches;
    double loss;
    int jitter;
    double rate;
  };
  const Case cases[] = {{10, 1, 1, 0, 0.0, 0, 3e-5},
                        {5, 0, 2, 0, 0.0, 0, 1e-5},
                        {30, 2, 1, 0, 0.2, 2, 1e-5},
                        {10, 1, 3, 2, 0.0, 0, 2e-5}};
  std::int64_t failed = 0;
  for (int i = 0; i < shapes; ++i) {
    const shape::Shape target = sim::random_shape(rng, 10 + static_cast<int>(rng.below(150)));
    for (const Case& c : cases) {
      world::Params p;
      p.robots = c.robots;
      p.message_delay = c.delay;
      p.attach_time = c.attach;
      p.caches = c.caches;
      p.message_loss = c.loss;
      p.message_jitter = c.jitter;
      p.block_failure_rate = c.rate;
      p.seed = rng.next();
      const world::Scenario sc = sim::shape_scenario(target, p);
      SCOPED_TRACE(::testing::Message() << "shape " << i << " robots " << c.robots << " delay " << c.delay << " attach "
                                        << c.attach << " caches " << c.caches << " loss " << c.loss << " seed "
                                        << p.seed << testing::describe(sc));
      const Outcome o = run_failing(sc);
      expect_exact(o, sc);
      failed += o.summary.blocks_failed;
    }
  }
  EXPECT_GT(failed, shapes);
}

/// Steps `w` until `done(w)` holds (at most `limit` steps); false if it never did.
template <class Done>
bool step_until(const world::Scenario& sc, world::World& w, Done done, int limit = 20'000) {
  for (int k = 0; k < limit; ++k) {
    if (done(w)) return true;
    sim::step(sc, w);
  }
  return done(w);
}

TEST(BlockFailure, ABlockFallingSilentOnTheSurveyPathOrInTheQuadrantDoesNotHangTheRepair) {
  // a replacement's survey under way (or its quadrant coming out); then a block it has reached
  // falls silent: the survey's messages to it wait for the time-out and go to its proxy
  for (const world::Survey::Stage stage :
       {world::Survey::Stage::arms, world::Survey::Stage::floods, world::Survey::Stage::decided})
    for (const int delay : {1, 3})
      for (std::uint64_t seed = 1; seed <= 4; ++seed) {
        world::Params p;
        p.robots = 12;
        p.message_delay = delay;
        p.seed = seed;
        p.replace = "1,2@120";
        p.block_failure_rate = 1e-12;  // the machinery on; the silences below are placed by hand
        const world::Scenario sc = sim::square_scenario(11, p);
        SCOPED_TRACE(::testing::Message()
                     << "stage " << static_cast<int>(stage) << " delay " << delay << " seed " << seed);
        world::World w = sim::make_world(sc);
        ASSERT_TRUE(step_until(sc, w, [&](const world::World& x) { return x.survey.stage == stage; }));
        // silence a neighbour of the faulty block (the survey runs through it; not the marker)
        BlockId victim;
        for (const Dir d : lattice::kAllDirs) {
          const Cell c = lattice::neighbour(w.block_cell(w.survey.faulty), d);
          if (w.has_block(c) && c != Cell{0, 0}) {
            victim = w.block_at(c);
            break;
          }
        }
        ASSERT_TRUE(victim.valid());
        silence(w, victim);
        // and the faulty block itself: its proxy goes on leading its survey
        silence(w, w.survey.faulty);
        const Outcome o = finish(sc, w);
        expect_exact(o, sc);
        EXPECT_GE(o.summary.replaced_blocks, 1);
      }
}

TEST(BlockFailure, ASilentBlockRefusesEveryRobotAndItsQuadrantStillComesOut) {
  world::Params p;
  p.robots = 10;
  p.seed = 9;
  p.block_failure_rate = 1e-12;
  const world::Scenario sc = sim::square_scenario(11, p);
  world::World w = sim::make_world(sc);
  ASSERT_TRUE(step_until(sc, w, [](const world::World& x) { return x.block_count() >= 40; }));
  // a block with an empty target cell beside it
  BlockId b;
  Dir open = Dir::east;
  for (std::size_t i = 1; i < w.block_cells().size() && !b.valid(); ++i)
    for (const Dir d : lattice::kAllDirs) {
      const Cell site = lattice::neighbour(w.block_cells()[i], d);
      if (sc.target.contains(site) && !w.has_block(site) && w.block_cells()[i] != Cell{0, 0}) {
        b = BlockId{static_cast<std::uint32_t>(i)};
        open = d;
        break;
      }
    }
  ASSERT_TRUE(b.valid());
  silence(w, b);
  EXPECT_EQ(algorithms::communicative::peek(sc, w, b, open), algorithms::communicative::Answer::no);
  EXPECT_EQ(algorithms::communicative::answer(sc, w, b, open), algorithms::communicative::Answer::no);
  // found out only after the time-out, 2 x delay + 1 steps
  const std::int64_t silent_at = w.step;
  ASSERT_TRUE(step_until(sc, w, [](const world::World& x) {
    return !x.faults.to_replace.empty() || x.survey.stage != world::Survey::Stage::idle;
  }));
  // found out, and its repair begun, during step silent_at + time-out (w.step is the next step)
  EXPECT_EQ(w.step - 1, silent_at + world::silence_timeout(sc));
  const Outcome o = finish(sc, w);
  expect_exact(o, sc);
  EXPECT_EQ(o.summary.replaced_blocks, 1);
  EXPECT_EQ(o.summary.blocks_failed, 1);
}

TEST(BlockFailure, TheMarkerNeverFallsSilentAndNoFaultMeansNoSilence) {
  world::Params p;
  p.robots = 10;
  p.seed = 3;
  p.block_failure_rate = 0.05;  // far too many to ever finish: only who fails is looked at
  p.max_steps = 200;
  const world::Scenario sc = sim::square_scenario(11, p);
  world::World w = sim::make_world(sc);
  for (int k = 0; k < 200; ++k) sim::step(sc, w);
  ASSERT_GT(w.faults.blocks_failed, 5);
  EXPECT_LT(w.faults.silent_since[0], 0);  // block 0 is the marker's
  EXPECT_EQ(w.block_cell(BlockId{0}), (Cell{0, 0}));
  world::Params none;
  none.seed = 3;
  world::World plain = sim::make_world(sim::square_scenario(11, none));
  EXPECT_FALSE(plain.faults.blocks);
}

TEST(BlockFailure, IsDeterministic) {
  world::Params p;
  p.robots = 12;
  p.message_delay = 2;
  p.seed = 77;
  p.block_failure_rate = 5e-5;
  const world::Scenario sc = sim::square_scenario(13, p);
  // the same run twice, without the checkers (the other tests check every step)
  world::World wa = sim::make_world(sc);
  world::World wb = sim::make_world(sc);
  const Outcome a{experiments::run(sc, wa), {}, wa.structure_cells(), 0, 0};
  const Outcome b{experiments::run(sc, wb), {}, wb.structure_cells(), 0, 0};
  EXPECT_TRUE(a.summary.completed);
  EXPECT_EQ(a.final_cells, b.final_cells);
  EXPECT_GT(a.summary.blocks_failed, 0);
  EXPECT_EQ(a.summary.steps, b.summary.steps);
  EXPECT_EQ(a.summary.blocks_failed, b.summary.blocks_failed);
  EXPECT_EQ(a.summary.messages_sent, b.summary.messages_sent);
  EXPECT_EQ(a.summary.removed_blocks, b.summary.removed_blocks);
  EXPECT_EQ(a.summary.robot_moves, b.summary.robot_moves);
}

TEST(BlockFailure, BadCombinationsAreRefusedWithAReason) {
  world::Params p;
  p.block_failure_rate = 1e-3;
  EXPECT_EQ(testing::repair_combination_mistake(p), "");
  for (const double bad : {-1.0, 2.0, std::nan("")}) {
    world::Params q;
    EXPECT_FALSE(world::set_param(q, "block_failure_rate", bad).empty()) << bad;
  }
}

}  // namespace
}  // namespace swarmbuild
