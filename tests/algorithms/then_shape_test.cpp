// Reuse of a structure for another shape (then_shape, docs/reuse.md): at a step the target
// changes, the blocks the new target does not keep are taken away under §7.1's criteria, and
// Algorithm 2 builds the rest. The structure stays connected after every step and every removal,
// no attachment is ever refused, the construction invariants of the target that holds hold
// whenever no clearing is under way, and every run ends with exactly the last target.

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "support/test_support.hpp"
#include "swarmbuild/algorithms/communicative.hpp"
#include "swarmbuild/experiments/invariants.hpp"
#include "swarmbuild/experiments/run.hpp"
#include "swarmbuild/sim/random_shape.hpp"
#include "swarmbuild/sim/scenarios.hpp"
#include "swarmbuild/sim/step.hpp"

namespace swarmbuild {
namespace {

using lattice::Cell;
using world::BlockId;

/// The invariants of a run whose target changes: connected after every step; the construction
/// invariants of the target that holds (every block in it, its segments contiguous) whenever no
/// clearing is under way; no attachment refused.
class ReuseChecker final : public sim::Observer {
 public:
  explicit ReuseChecker(bool every_step) : every_step_(every_step) {}
  void on_refused(const world::Scenario&, const world::World& w, world::RobotId, Cell c) override {
    add("step " + std::to_string(w.step) + ": attachment at (" + std::to_string(c.x) + ", " + std::to_string(c.y) +
        ") refused");
  }
  void on_step(const world::Scenario& sc, const world::World& w) override {
    if (!every_step_ && !w.reuse.clearing && !was_clearing_) return;
    was_clearing_ = w.reuse.clearing;
    for (const std::string& v : experiments::check_connected(w)) add("step " + std::to_string(w.step) + ": " + v);
    if (w.reuse.clearing) return;
    for (const std::string& v : experiments::check_invariants(sc, w)) add("step " + std::to_string(w.step) + ": " + v);
  }
  [[nodiscard]] const std::vector<std::string>& violations() const { return violations_; }

 private:
  void add(std::string v) {
    if (violations_.size() < 20) violations_.push_back(std::move(v));
  }
  bool every_step_;
  bool was_clearing_ = false;
  std::vector<std::string> violations_;
};

struct Outcome {
  experiments::Summary summary;
  std::vector<std::string> violations;
  std::vector<Cell> final_cells;
  std::string state;  // for failure messages: the clearing's state at the end
};

Outcome run_reuse(const world::Scenario& sc, bool checked = true) {
  world::World w = sim::make_world(sc);
  ReuseChecker reuse(checked);
  experiments::ConnectivityChecker connected;
  std::vector<sim::Observer*> obs{&reuse};
  if (checked) obs.push_back(&connected);
  Outcome o{experiments::run(sc, w, obs), reuse.violations(), w.structure_cells(), {}};
  o.state = "stage " + std::to_string(w.reuse.stage) + (w.reuse.clearing ? ", clearing, " : ", ") +
            std::to_string(w.reuse.to_go.size()) + " blocks to go";
  for (const world::Robot& r : w.robots)
    o.state += " " + std::to_string(static_cast<int>(r.phase)) + (r.carrying ? "c" : "");
  o.violations.insert(o.violations.end(), connected.violations().begin(), connected.violations().end());
  return o;
}

std::set<std::pair<int, int>> as_set(const std::vector<Cell>& cells) {
  std::set<std::pair<int, int>> out;
  for (const Cell c : cells) out.emplace(c.x, c.y);
  return out;
}

/// The run ended with exactly `last`, legally all the way.
void expect_exactly(const Outcome& o, const shape::Shape& last) {
  ASSERT_TRUE(o.violations.empty()) << o.violations.front();
  ASSERT_TRUE(o.summary.completed) << o.summary.stuck_reason << " after " << o.summary.steps << " steps; " << o.state;
  EXPECT_EQ(as_set(o.final_cells), as_set(last.cells()));
  EXPECT_EQ(o.summary.target_blocks, last.size());
  EXPECT_EQ(o.summary.refused_attachments, 0);
  EXPECT_EQ(o.summary.then_shape_removed_blocks, o.summary.removed_blocks);
}

world::Params params(int robots, int delay, int attach, std::uint64_t seed) {
  world::Params p;
  p.robots = robots;
  p.message_delay = delay;
  p.attach_time = attach;
  p.seed = seed;
  p.then_shape = "B@T";  // what the CLI would hold; the scenario carries the shapes themselves
  return p;
}

/// The cells of the rectangle x0..x1, y0..y1.
std::vector<Cell> rect(int x0, int y0, int x1, int y1) {
  std::vector<Cell> out;
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) out.push_back(Cell{x, y});
  return out;
}

std::vector<Cell> joined(std::vector<Cell> a, const std::vector<Cell>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

/// A U: a bottom bar 0..8 x 0..1 and two arms two cells wide up to y = 6; the marker at (4, 0).
shape::Shape u_shape() {
  return shape::Shape::from_cells(joined(joined(rect(0, 0, 8, 1), rect(0, 2, 1, 6)), rect(7, 2, 8, 6)), Cell{4, 0});
}

/// The U with its bowl filled: the 9 x 7 rectangle, same marker.
shape::Shape closed_u() { return shape::Shape::from_cells(rect(0, 0, 8, 6), Cell{4, 0}); }

/// A world holding every cell of `s` as a block, no robots.
world::World full_world(const shape::Shape& s) {
  world::Params p;
  p.robots = 1;
  world::World w = sim::make_world(sim::shape_scenario(s, p));
  for (const Cell c : s.cells())
    if (c != Cell{0, 0}) (void)w.add_block(c);
  return w;
}

TEST(ThenShape, ASquareShrinksToASmallerSquareByRemovalAlone) {
  const shape::Shape b = shape::Shape::square(5);
  for (const std::int64_t t : {0, 150, 5000}) {
    SCOPED_TRACE(::testing::Message() << "T " << t);
    const world::Scenario sc = sim::then_shape_scenario(sim::square_scenario(9, params(10, 1, 1, 7)), b, t);
    const Outcome o = run_reuse(sc);
    expect_exactly(o, b);
    if (t == 5000) {
      EXPECT_EQ(o.summary.then_shape_removed_blocks, 81 - 25);  // A was complete
    }
    EXPECT_EQ(o.summary.then_shape_kept_out_blocks, 0);
    EXPECT_GE(o.summary.steps, t);
  }
}

TEST(ThenShape, ASupersetOnlyGrows) {
  const shape::Shape b = shape::Shape::square(13);
  for (const std::int64_t t : {0, 100, 3000}) {
    const world::Scenario sc = sim::then_shape_scenario(sim::square_scenario(7, params(10, 2, 2, 3)), b, t);
    const Outcome o = run_reuse(sc);
    expect_exactly(o, b);
    EXPECT_EQ(o.summary.then_shape_removed_blocks, 0);
  }
}

TEST(ThenShape, ACellOfTheNewTargetFlankedByKeptBlocksMakesOneSideGo) {
  // the complete U, then the closed U: every row 2..6 of the rectangle holds two pieces of the
  // U (its arms); the cells between them could never all be filled (the last would have blocks
  // east and west), so one arm's blocks in those rows go (ties go to the west arm, smaller in x)
  world::World w = full_world(u_shape());
  world::Params p;
  const world::Scenario b = sim::shape_scenario(closed_u(), p);
  const std::unordered_set<std::uint32_t> going = algorithms::communicative::blocks_to_go(b, w);
  std::set<std::pair<int, int>> cells;
  for (const std::uint32_t id : going) cells.emplace(w.block_cell(BlockId{id}).x, w.block_cell(BlockId{id}).y);
  // in lattice coordinates (marker at (4, 0) -> (0, 0)) the east arm is x = 3..4, y = 2..6
  std::set<std::pair<int, int>> east_arm;
  for (const Cell c : rect(3, 2, 4, 6)) east_arm.emplace(c.x, c.y);
  EXPECT_EQ(cells, east_arm);

  // and the run: the U is built, then closed, for several T
  for (const std::int64_t t : {0, 60, 4000}) {
    SCOPED_TRACE(::testing::Message() << "T " << t);
    const world::Scenario sc =
        sim::then_shape_scenario(sim::shape_scenario(u_shape(), params(8, 1, 1, 11)), closed_u(), t);
    const Outcome o = run_reuse(sc);
    expect_exactly(o, closed_u());
    if (t == 4000) {
      EXPECT_EQ(o.summary.then_shape_kept_out_blocks, 10);
    }
  }
}

TEST(ThenShape, AShapeSharingOnlyAFewCellsIsReachedThroughThem) {
  // a 15 x 3 bar, then a 3 x 15 bar across it: they share the 3 x 3 round the marker
  const shape::Shape a = shape::Shape::rectangle(15, 3);
  const shape::Shape b = shape::Shape::rectangle(3, 15);
  for (const std::int64_t t : {40, 3000}) {
    const world::Scenario sc = sim::then_shape_scenario(sim::shape_scenario(a, params(12, 1, 1, 5)), b, t);
    const Outcome o = run_reuse(sc);
    expect_exactly(o, b);
    if (t == 3000) {
      EXPECT_EQ(o.summary.then_shape_removed_blocks, 45 - 9);
    }
  }
}

TEST(ThenShape, AChainOfTargetsEndsWithTheLast) {
  const shape::Shape b = closed_u();
  const shape::Shape c = shape::Shape::rectangle(3, 15);
  world::Scenario sc = sim::then_shape_scenario(sim::shape_scenario(u_shape(), params(10, 1, 2, 2)), b, 200);
  sc = sim::then_shape_scenario(std::move(sc), c, 600);
  const Outcome o = run_reuse(sc);
  expect_exactly(o, c);
}

TEST(ThenShape, ABlockNoRemovalCanFreeTakesTheNearestKeptBlocksWithIt) {
  // the 9 x 9 square, then the same square less the middle cell of its north edge: that cell's
  // block has three neighbours and cannot slide out, so the kept blocks along the edge go, one
  // at a time from the corner, until it can; they are built again
  std::vector<Cell> notched;
  for (const Cell c : rect(-4, -4, 4, 4))
    if (c != Cell{0, 4}) notched.push_back(c);
  const shape::Shape b = shape::Shape::from_cells(notched, Cell{0, 0});
  const world::Scenario sc = sim::then_shape_scenario(sim::square_scenario(9, params(10, 1, 1, 9)), b, 4000);
  const Outcome o = run_reuse(sc);
  expect_exactly(o, b);
  EXPECT_GT(o.summary.then_shape_eroded_blocks, 0);
  EXPECT_LE(o.summary.then_shape_eroded_blocks, 8);
}

TEST(ThenShape, RandomPairsOfShapesEndWithExactlyTheSecond) {
  constexpr int kAllShapes = 40;  // enough pairs to need every part of the rule
#if defined(__SANITIZE_ADDRESS__)
  constexpr int kDefaultShapes = 12;  // the sanitizers run it 10 times slower
#else
  constexpr int kDefaultShapes = kAllShapes;
#endif
  const int pairs = testing::env_int("SWARMBUILD_STRESS_SHAPES", kDefaultShapes);
  world::Rng rng(20261217);
  std::int64_t removed = 0, kept_out = 0, eroded = 0;
  for (int i = 0; i < pairs; ++i) {
    const shape::Shape a = sim::random_shape(rng, 10 + static_cast<int>(rng.below(90)));
    const shape::Shape b = sim::random_shape(rng, 10 + static_cast<int>(rng.below(90)));
    const int robots = 1 + static_cast<int>(rng.below(30));
    const int delay = static_cast<int>(rng.below(4));
    const int attach = 1 + static_cast<int>(rng.below(2));
    // before A is started, while it is built, and (most likely) after it is complete
    const std::int64_t built = 40 * a.size() / robots + 20 * a.size();
    const std::int64_t t = i % 3 == 0 ? 0
                           : i % 3 == 1
                               ? static_cast<std::int64_t>(rng.below(static_cast<std::uint32_t>(built / 4 + 1)))
                               : 4 * built;
    const world::Scenario sc =
        sim::then_shape_scenario(sim::shape_scenario(a, params(robots, delay, attach, rng.next())), b, t);
    SCOPED_TRACE(::testing::Message() << "pair " << i << " robots " << robots << " delay " << delay << " attach "
                                      << attach << " T " << t << " A" << testing::describe(sim::shape_scenario(a, {}))
                                      << " B" << testing::describe(sim::shape_scenario(b, {})));
    const Outcome o = run_reuse(sc);
    expect_exactly(o, b);
    removed += o.summary.then_shape_removed_blocks;
    kept_out += o.summary.then_shape_kept_out_blocks;
    eroded += o.summary.then_shape_eroded_blocks;
  }
  // the default pairs exercise every part of the rule (fewer, as under the sanitizers, may not
  // need an erosion: ABlockNoRemovalCanFreeTakesTheNearestKeptBlocksWithIt always does)
  EXPECT_GT(removed, pairs);
  if (pairs >= kAllShapes) {
    EXPECT_GT(kept_out, 0);
    EXPECT_GT(eroded, 0);
  }
}

TEST(ThenShape, RandomPairsWithCachesLossyLinksOrTheSynchronousUpdateEndExactly) {
#if defined(__SANITIZE_ADDRESS__)
  constexpr int kDefaultShapes = 6;
#else
  constexpr int kDefaultShapes = 15;
#endif
  const int pairs = testing::env_int("SWARMBUILD_STRESS_SHAPES", kDefaultShapes);
  world::Rng rng(20261219);
  for (int i = 0; i < pairs; ++i) {
    const shape::Shape a = sim::random_shape(rng, 10 + static_cast<int>(rng.below(90)));
    const shape::Shape b = sim::random_shape(rng, 10 + static_cast<int>(rng.below(90)));
    for (int variant = 0; variant < 3; ++variant) {
      world::Params p = params(5 + static_cast<int>(rng.below(25)), 1 + static_cast<int>(rng.below(2)),
                               1 + static_cast<int>(rng.below(3)), rng.next());
      if (variant == 0) p.caches = 2;
      if (variant == 1) {
        p.message_loss = 0.2;
        p.message_jitter = 2;
      }
      if (variant == 2) p.update_order = "synchronous";
      const std::int64_t t = static_cast<std::int64_t>(rng.below(static_cast<std::uint32_t>(30 * a.size())));
      const world::Scenario sc = sim::then_shape_scenario(sim::shape_scenario(a, p), b, t);
      SCOPED_TRACE(::testing::Message() << "pair " << i << " variant " << variant << " robots " << p.robots << " delay "
                                        << p.message_delay << " attach " << p.attach_time << " T " << t << " A"
                                        << testing::describe(sim::shape_scenario(a, {})) << " B"
                                        << testing::describe(sim::shape_scenario(b, {})));
      expect_exactly(run_reuse(sc), b);
    }
  }
}

TEST(ThenShape, TheSameSeedGivesTheSameRun) {
  const world::Scenario sc =
      sim::then_shape_scenario(sim::shape_scenario(u_shape(), params(15, 2, 2, 42)), closed_u(), 150);
  const Outcome a = run_reuse(sc, false);
  const Outcome b = run_reuse(sc, false);
  ASSERT_TRUE(a.summary.completed);
  EXPECT_EQ(a.summary.steps, b.summary.steps);
  EXPECT_EQ(a.summary.messages_sent, b.summary.messages_sent);
  EXPECT_EQ(a.summary.robot_moves, b.summary.robot_moves);
  EXPECT_EQ(a.summary.then_shape_removed_blocks, b.summary.then_shape_removed_blocks);
  EXPECT_EQ(a.final_cells, b.final_cells);
}

}  // namespace
}  // namespace swarmbuild
