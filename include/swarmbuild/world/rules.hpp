#pragma once
/// \file
/// The rules the paper leaves unstated, each a text run parameter of the one table (params.hpp)
/// read here once: how a robot moves toward the marker (approach_path), how a blocked robot gives
/// up (give_up_rule, §4.1), what Algorithm 1 makes of a left corner outside the fence
/// (inert_fence), where a robot that gave up comes back in (reenter) and how robots act within
/// a step (update_order). docs/reproduce.md says what the paper says, or does not, about each.

#include <array>
#include <cstdint>
#include <string_view>

#include "swarmbuild/world/params.hpp"

namespace swarmbuild::world {

/// How a robot moves toward the marker's signal through empty space.
enum class ApproachPath : std::uint8_t {
  /// A digital straight line from where it entered (the simulator's default).
  line,
  /// Along the x axis until level with the marker, then along y.
  axis_first,
  /// The larger coordinate difference first; on a tie the x move (a staircase once they are equal).
  larger_first,
  /// Each move a random axis that reduces the distance (x or y with probability 1/2 each while both do).
  random_manhattan,
};
inline constexpr std::array<std::string_view, 4> kApproachPathNames = {"line", "axis_first", "larger_first",
                                                                       "random_manhattan"};

/// How a blocked robot gives up and leaves (§4.1's remedy for gridlock).
enum class GiveUpRule : std::uint8_t {
  /// After k steps blocked it leaves with probability min(1, k / give_up_steps) a step.
  linear,
  /// It leaves once it has been blocked give_up_steps steps in a row.
  fixed,
  /// As linear, but a step counts only when the robot in its way is blocked too.
  ahead_blocked,
};
inline constexpr std::array<std::string_view, 3> kGiveUpRuleNames = {"linear", "fixed", "ahead_blocked"};

/// Algorithm 1 on a fenced target: what a left corner outside the fence does to the memory.
enum class InertFence : std::uint8_t {
  /// It counts as a left corner passed, so the next left corner is a site.
  passed,
  /// It is ignored: the robot remembers nothing.
  ignored,
};
inline constexpr std::array<std::string_view, 2> kInertFenceNames = {"passed", "ignored"};

/// Where a robot that gave up (§4.1) comes back in from the entry circle.
enum class Reenter : std::uint8_t {
  /// A fresh uniformly random point of the circle, as every entry (the simulator's default).
  new_point,
  /// The point of the circle it last entered from (the same angle; the same cell while the circle's radius stays).
  same_point,
};
inline constexpr std::array<std::string_view, 2> kReenterNames = {"new_point", "same_point"};

/// How the robots act within one step (docs/decisions/0001-update-rule.md).
enum class UpdateOrder : std::uint8_t {
  /// One at a time in a fresh random order, each sensing what those before it did (the default).
  sequential_random,
  /// Every robot decides from the state at the start of the step: it moves only into a cell that was free then,
  /// and of robots that want the same cell a random one (the first in the step's random order) gets it while the
  /// others wait; blocks attached or removed this step appear or go at the step's end, in the random order, and an
  /// attachment that was legal at the start but is not after those before it is not made (the robot stays and
  /// looks again next step).
  synchronous,
};
inline constexpr std::array<std::string_view, 2> kUpdateOrderNames = {"sequential_random", "synchronous"};

/// Reads `text` as one of `names` into `out` (the enum with those names in order); false if none.
template <class E, std::size_t N>
[[nodiscard]] constexpr bool parse_rule(std::string_view text, const std::array<std::string_view, N>& names, E& out) {
  for (std::size_t i = 0; i < N; ++i)
    if (names[i] == text) {
      out = static_cast<E>(i);
      return true;
    }
  return false;
}

/// The rule's name.
template <class E, std::size_t N>
[[nodiscard]] constexpr std::string_view rule_name(E rule, const std::array<std::string_view, N>& names) {
  return names[static_cast<std::size_t>(rule)];
}

/// The rule named by a valid parameter value (set_param has checked it; anything else: the first).
template <class E, std::size_t N>
[[nodiscard]] constexpr E rule_of(std::string_view text, const std::array<std::string_view, N>& names) {
  E out{};
  return parse_rule(text, names, out) ? out : E{};
}

/// Every rule of a run, read once from its parameters (the engine asks for them every step).
struct Rules {
  ApproachPath approach_path{};
  GiveUpRule give_up_rule{};
  InertFence inert_fence{};
  Reenter reenter{};
  UpdateOrder update_order{};
};

/// The rules named by text parameters `approach_path`, `give_up_rule`, `inert_fence`, `reenter`
/// and `update_order` (the members of world::Params of those names).
[[nodiscard]] inline Rules rules_of(const Params& params) {
  return {rule_of<ApproachPath>(params.approach_path, kApproachPathNames),
          rule_of<GiveUpRule>(params.give_up_rule, kGiveUpRuleNames),
          rule_of<InertFence>(params.inert_fence, kInertFenceNames), rule_of<Reenter>(params.reenter, kReenterNames),
          rule_of<UpdateOrder>(params.update_order, kUpdateOrderNames)};
}

}  // namespace swarmbuild::world
