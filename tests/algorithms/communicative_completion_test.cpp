// Communicative blocks build every valid target exactly (§5.2), whatever the number of robots
// and the message delay, with the invariants checked at every attachment.

#include <gtest/gtest.h>

#include "support/test_support.hpp"
#include "swarmbuild/sim/random_shape.hpp"

namespace swarmbuild {
namespace {

struct Case {
  int robots;
  int delay;
  int attach = 1;
  int caches = 0;
};

TEST(CommunicativeCompletion, BuildsManyRandomValidShapesExactlyWithAnyRobotsAndDelays) {
  const int shapes = testing::env_int("SWARMBUILD_STRESS_SHAPES", 60);
  world::Rng rng(20261214);
  const Case cases[] = {{1, 0},   {3, 1}, {10, 2},    {30, 1},       {100, 0},
                        {100, 4}, {7, 7}, {20, 3, 3}, {15, 1, 1, 3}, {50, 10, 2}};
  int runs = 0;
  for (int i = 0; i < shapes; ++i) {
    const int size = 10 + static_cast<int>(rng.below(testing::env_int("SWARMBUILD_STRESS_SIZE", 300)));
    const shape::Shape target = sim::random_shape(rng, size);
    for (const Case& c : cases) {
      world::Params p;
      p.robots = c.robots;
      p.message_delay = c.delay;
      p.attach_time = c.attach;
      p.caches = c.caches;
      p.seed = rng.next();
      const world::Scenario sc = sim::shape_scenario(target, p);
      const testing::CheckedRun r = testing::run_checked(sc);
      ++runs;
      ASSERT_TRUE(r.violations.empty()) << r.violations.front() << " robots=" << c.robots << " delay=" << c.delay
                                        << " attach=" << c.attach << " caches=" << c.caches << " seed=" << p.seed
                                        << testing::describe(sc);
      ASSERT_TRUE(r.summary.completed) << "stuck=" << r.summary.stuck << " (" << r.summary.stuck_reason << ") blocks "
                                       << r.summary.structure_blocks << "/" << r.summary.target_blocks
                                       << " robots=" << c.robots << " delay=" << c.delay << " seed=" << p.seed
                                       << testing::describe(sc);
      ASSERT_EQ(r.summary.structure_blocks, target.size());
      ASSERT_EQ(r.summary.refused_attachments, 0);
    }
  }
  EXPECT_EQ(runs, shapes * 10);
}

}  // namespace
}  // namespace swarmbuild
