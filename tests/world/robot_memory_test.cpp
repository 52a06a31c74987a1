// The store of what an algorithm's robots remember: sized from a layout, zeroed when made and
// when cleared, copied whole, and refusing a struct larger than declared.

#include "swarmbuild/world/robot_memory.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <stdexcept>

namespace swarmbuild::world {
namespace {

struct Small {
  std::int32_t a;
  bool flag;
};
struct alignas(32) Wide {
  double x[4];
};

TEST(RobotMemory, IsZeroedWhenMadeAndKeptWhileTheLayoutStays) {
  RobotMemory m;
  m.fit(3, sizeof(Small), alignof(Small));
  EXPECT_EQ(m.robots(), 3U);
  EXPECT_EQ(m.stride(), 8U);
  for (std::uint32_t r = 0; r < 3; ++r) EXPECT_EQ(m.as<Small>(r).a, 0);
  m.as<Small>(1).a = 7;
  m.as<Small>(2).flag = true;
  m.fit(3, sizeof(Small), alignof(Small));  // same layout: kept
  EXPECT_EQ(m.as<Small>(1).a, 7);
  m.clear(1);
  EXPECT_EQ(m.as<Small>(1).a, 0);
  EXPECT_TRUE(m.as<Small>(2).flag) << "clearing one robot's memory touches no other";
  m.fit(4, sizeof(Small), alignof(Small));  // another count: made afresh
  EXPECT_FALSE(m.as<Small>(2).flag);
}

TEST(RobotMemory, HonoursTheDeclaredAlignment) {
  RobotMemory m;
  m.fit(5, sizeof(Wide), alignof(Wide));
  EXPECT_EQ(m.stride(), 32U);
  for (std::uint32_t r = 0; r < 5; ++r)
    EXPECT_EQ(reinterpret_cast<std::uintptr_t>(m.of(r)) % alignof(Wide), 0U) << "robot " << r;
  EXPECT_THROW(m.fit(1, 8, 3), std::invalid_argument);
}

TEST(RobotMemory, CopiesEveryRobotsMemory) {
  RobotMemory m;
  m.fit(2, sizeof(Small), alignof(Small));
  m.as<Small>(0).a = 3;
  const RobotMemory copy = m;
  m.as<Small>(0).a = 4;
  RobotMemory c2 = copy;
  EXPECT_EQ(c2.as<Small>(0).a, 3);
  EXPECT_EQ(c2.stride(), m.stride());
}

TEST(RobotMemory, RefusesAStructLargerThanDeclared) {
  RobotMemory none;
  none.fit(2, 0, 1);
  EXPECT_THROW((void)none.as<Small>(0), std::logic_error) << "an algorithm that declared no memory";
  RobotMemory small;
  small.fit(2, sizeof(Small), alignof(Small));
  EXPECT_THROW((void)small.as<Wide>(0), std::logic_error);
}

}  // namespace
}  // namespace swarmbuild::world
