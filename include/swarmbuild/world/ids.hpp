#pragma once
/// \file
/// Typed indices into the world's flat arrays (Box2D-style ids, not pointers).

#include <cstdint>

namespace swarmbuild::world {

struct RobotId {
  std::uint32_t value = kNone;
  static constexpr std::uint32_t kNone = 0xffffffffU;
  [[nodiscard]] bool valid() const { return value != kNone; }
  friend bool operator==(RobotId, RobotId) = default;
};

struct BlockId {
  std::uint32_t value = kNone;
  static constexpr std::uint32_t kNone = 0xffffffffU;
  [[nodiscard]] bool valid() const { return value != kNone; }
  friend bool operator==(BlockId, BlockId) = default;
};

}  // namespace swarmbuild::world
