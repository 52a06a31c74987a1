// Same seed, same run: the final structure (in placement order) and the step count are a
// function of the scenario alone. Golden hashes pin the exact behaviour, so an optimisation
// that changes what a run does (not just how fast) fails here.

#include <gtest/gtest.h>

#include <cstdint>

#include "golden_values.hpp"
#include "support/test_support.hpp"
#include "swarmbuild/algorithms/registry.hpp"
#include "swarmbuild/io/shape_file.hpp"

namespace swarmbuild {
namespace {

/// FNV-1a over the blocks in placement order, the step count and the counters.
std::uint64_t world_hash(const world::World& w) {
  std::uint64_t h = 1469598103934665603ULL;
  const auto mix = [&h](std::int64_t v) {
    for (int i = 0; i < 8; ++i) {
      h ^= static_cast<std::uint64_t>(v >> (8 * i)) & 0xffU;
      h *= 1099511628211ULL;
    }
  };
  for (const lattice::Cell c : w.block_cells()) {
    mix(c.x);
    mix(c.y);
  }
  mix(w.step);
  mix(w.counters.messages_sent);
  mix(w.counters.robot_moves);
  mix(w.counters.give_ups);
  return h;
}

world::Scenario scenario(const std::string& a, int robots, int delay) {
  world::Params p;
  p.algorithm = a;
  p.robots = robots;
  p.seed = 42;
  p.message_delay = delay;
  return sim::square_scenario(21, p);
}

TEST(Determinism, SameSeedGivesTheSameStructureStepsAndCounters) {
  for (const auto a : {"communicative", "inert"}) {
    const world::Scenario sc = scenario(a, 20, 1);
    world::World w1 = sim::make_world(sc);
    world::World w2 = sim::make_world(sc);
    const auto s1 = experiments::run(sc, w1);
    const auto s2 = experiments::run(sc, w2);
    EXPECT_EQ(s1.steps, s2.steps);
    EXPECT_EQ(w1.block_cells(), w2.block_cells());
    EXPECT_EQ(world_hash(w1), world_hash(w2));
  }
}

TEST(Determinism, DifferentSeedsGiveDifferentRuns) {
  world::Scenario a = scenario("communicative", 10, 1);
  world::Scenario b = a;
  b.params.seed = 43;
  world::World wa = sim::make_world(a);
  world::World wb = sim::make_world(b);
  (void)experiments::run(a, wa);
  (void)experiments::run(b, wb);
  EXPECT_NE(world_hash(wa), world_hash(wb));
}

// The golden values below were recorded from this implementation; they change only when the
// simulated behaviour changes, which must then be a deliberate, documented decision.
TEST(Determinism, GoldenHashesOfReferenceRunsAreUnchanged) {
  struct Golden {
    const char* algorithm;
    int robots;
    int delay;
    std::int64_t steps;
    std::uint64_t hash;
  };
  const Golden golden[] = {
      {"communicative", 1, 0, GOLDEN_C1_STEPS, GOLDEN_C1_HASH},
      {"communicative", 30, 2, GOLDEN_C30_STEPS, GOLDEN_C30_HASH},
      {"inert", 10, 1, GOLDEN_I10_STEPS, GOLDEN_I10_HASH},
  };
  for (const Golden& g : golden) {
    const world::Scenario sc = scenario(g.algorithm, g.robots, g.delay);
    world::World w = sim::make_world(sc);
    const auto s = experiments::run(sc, w);
    EXPECT_TRUE(s.completed);
    EXPECT_EQ(s.steps, g.steps) << g.algorithm << " robots=" << g.robots;
    EXPECT_EQ(world_hash(w), g.hash) << g.algorithm << " robots=" << g.robots;
  }
}

TEST(Determinism, RobotsKeptOffTheLayersMakeTheSameRun) {
  // where the layers stop (World::layers_budget_cells) is storage, not simulation: with the floor
  // at 0 the layers cover 16 x the target's box only, and robots walking in from an entry circle
  // of radius 60 spend most of their walk off them; every step must be the same as with the
  // layers covering the whole disc
  struct Case {
    const char* algorithm;
    int robots;
    int caches;
  };
  for (const Case& c : {Case{"communicative", 12, 0}, Case{"inert", 6, 0}, Case{"communicative", 8, 3}}) {
    world::Params p;
    p.algorithm = c.algorithm;
    p.robots = c.robots;
    p.caches = c.caches;
    p.seed = 7;
    p.entry_radius = 60.0;
    p.message_delay = 1;
    const world::Scenario sc = sim::square_scenario(5, p);
    const algorithms::Algorithm& alg = algorithms::algorithm_named(c.algorithm);
    world::World dense = sim::make_world(sc, alg);
    world::World sparse = sim::make_world(sc, alg, 0);
    std::size_t far_steps = 0;
    while (!sim::complete(sc, dense) && dense.step < 200000) {
      sim::step(sc, alg, dense);
      sim::step(sc, alg, sparse);
      ASSERT_EQ(dense.robots.size(), sparse.robots.size());
      for (std::size_t i = 0; i < dense.robots.size(); ++i) {
        ASSERT_EQ(dense.robots[i].pos, sparse.robots[i].pos) << c.algorithm << " step " << dense.step;
        ASSERT_EQ(dense.robots[i].phase, sparse.robots[i].phase) << c.algorithm << " step " << dense.step;
      }
      if (sparse.far_cells() > 0) ++far_steps;
    }
    EXPECT_TRUE(sim::complete(sc, sparse)) << c.algorithm;
    EXPECT_EQ(world_hash(dense), world_hash(sparse)) << c.algorithm;
    EXPECT_GT(far_steps, 100U) << c.algorithm;
    EXPECT_EQ(dense.far_cells(), 0U);
    const lattice::Box a = sparse.occupancy().allocated();
    EXPECT_LE(a.width() * a.height(), world::World::kLayersPerCoreCell * 13 * 13) << c.algorithm;
  }
}

}  // namespace
}  // namespace swarmbuild
