#include "swarmbuild/world/faults.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "swarmbuild/world/rules.hpp"

namespace swarmbuild::world {

namespace {

constexpr std::int64_t kMaxFaultStep = 1'000'000'000'000;

/// Picks `count` of the working robots uniformly at random (a partial Fisher-Yates shuffle
/// drawn from the robot fault stream) and fails them as `how`.
void fail_fraction(const Scenario& sc, World& w, double fraction, RobotHealth how) {
  std::vector<std::uint32_t> working;
  for (std::size_t i = 0; i < w.robots.size(); ++i)
    if (w.robots[i].health == RobotHealth::working) working.push_back(static_cast<std::uint32_t>(i));
  // a fraction of all the robots, rounded down to whole robots (0.95 of 10 is 9; the small
  // allowance keeps 0.29 of 100 at 29, which binary fractions put a hair below), and never the
  // last working robot unless every robot is to go (F = 1)
  const auto wanted = static_cast<std::size_t>(std::floor(fraction * static_cast<double>(w.robots.size()) + 1e-9));
  std::size_t count = std::min(wanted, working.size());
  if (fraction < 1.0 && count > 0 && count == working.size()) --count;
  for (std::size_t k = 0; k < count; ++k) {
    const std::size_t j = k + w.faults.robot_rng.below(static_cast<std::uint32_t>(working.size() - k));
    std::swap(working[k], working[j]);
    fail_robot(sc, w, working[k], how);
  }
}

}  // namespace

std::string parse_fault_at(std::string_view text, FaultAt* out) {
  if (text.empty()) return {};
  const auto shown = [&] {
    return fmt::format("expected F@T, a fraction of the robots in 0..1 and a step, like 0.5@1000, not '{}'", text);
  };
  const std::size_t at = text.find('@');
  if (at == std::string_view::npos || at == 0 || at + 1 == text.size()) return shown();
  // the fraction: a plain number, no spaces, finite, in 0..1
  const std::string f(text.substr(0, at));
  if (f.find_first_of(" \t\n\r\f\v") != std::string::npos) return shown();
  char* end = nullptr;
  const double fraction = std::strtod(f.c_str(), &end);
  if (end != f.c_str() + f.size()) return shown();
  if (!std::isfinite(fraction)) return fmt::format("the fraction of '{}' is not a finite number", text);
  if (fraction < 0.0 || fraction > 1.0) return fmt::format("the fraction {} of '{}' is out of range 0..1", f, text);
  // the step: decimal digits only
  const std::string_view t = text.substr(at + 1);
  for (const char c : t)
    if (c < '0' || c > '9') return shown();
  std::int64_t step = 0;
  const auto [p, ec] = std::from_chars(t.data(), t.data() + t.size(), step);
  if (ec != std::errc() || p != t.data() + t.size() || step > kMaxFaultStep)
    return fmt::format("the step {} of '{}' is out of range 0..{}", t, text, kMaxFaultStep);
  if (out != nullptr) *out = FaultAt{fraction, step};
  return {};
}

namespace {

/// A whole number in lo..hi, written in decimal (a leading '-' for a negative one).
bool parse_int(std::string_view t, std::int64_t lo, std::int64_t hi, std::int64_t& out) {
  if (t.empty()) return false;
  const std::size_t digits = t.front() == '-' ? 1 : 0;
  if (digits == t.size()) return false;
  for (std::size_t i = digits; i < t.size(); ++i)
    if (t[i] < '0' || t[i] > '9') return false;
  const auto [p, ec] = std::from_chars(t.data(), t.data() + t.size(), out);
  return ec == std::errc() && p == t.data() + t.size() && out >= lo && out <= hi;
}

/// Calls `each` on every ';'-separated item of `text` (none when it is empty), stopping at the
/// first item it finds a problem with, whose description it returns.
template <class Each>
std::string for_each_item(std::string_view text, Each each) {
  if (text.empty()) return {};
  for (std::size_t start = 0; start <= text.size();) {
    const std::size_t end = std::min(text.find(';', start), text.size());
    if (std::string problem = each(text.substr(start, end - start)); !problem.empty()) return problem;
    start = end + 1;
  }
  return {};
}

}  // namespace

std::string parse_replacements(std::string_view text, std::vector<Replacement>* out) {
  constexpr std::int64_t kMaxCoordinate = 1'000'000'000;
  constexpr std::size_t kMaxReplacements = 10'000;
  std::vector<Replacement> list;
  const std::string problem = for_each_item(text, [&](std::string_view one) -> std::string {
    const auto shown = [&] {
      return fmt::format("expected X,Y@T, a lattice cell (marker at 0,0) and a step, like 3,-2@500, not '{}'", one);
    };
    const std::size_t comma = one.find(',');
    const std::size_t at = one.find('@');
    if (comma == std::string_view::npos || at == std::string_view::npos || comma > at) return shown();
    std::int64_t x = 0, y = 0, step = 0;
    if (!parse_int(one.substr(0, comma), -kMaxCoordinate, kMaxCoordinate, x) ||
        !parse_int(one.substr(comma + 1, at - comma - 1), -kMaxCoordinate, kMaxCoordinate, y))
      return shown();
    if (!parse_int(one.substr(at + 1), 0, kMaxFaultStep, step) || one[at + 1] == '-')
      return fmt::format("the step of '{}' is not a whole number in 0..{}", one, kMaxFaultStep);
    if (x == 0 && y == 0)
      return fmt::format("'{}': the marker's block at 0,0 stays in place (§7.1) and cannot be replaced", one);
    if (list.size() == kMaxReplacements) return fmt::format("more than {} replacements", kMaxReplacements);
    list.push_back(Replacement{Cell{static_cast<std::int32_t>(x), static_cast<std::int32_t>(y)}, step});
    return {};
  });
  if (!problem.empty()) return problem;
  if (out != nullptr) *out = std::move(list);
  return {};
}

std::string parse_then_shapes(std::string_view text, std::vector<ThenShapeAt>* out) {
  constexpr std::size_t kMaxThenShapes = 1'000;
  std::vector<ThenShapeAt> list;
  const std::string problem = for_each_item(text, [&](std::string_view one) -> std::string {
    const std::size_t at = one.rfind('@');
    if (at == std::string_view::npos || at == 0)
      return fmt::format("expected FILE@T, a shape file and the step it becomes the target, like b.txt@5000, not '{}'",
                         one);
    std::int64_t step = 0;
    if (!parse_int(one.substr(at + 1), 0, kMaxFaultStep, step) || one[at + 1] == '-')
      return fmt::format("the step of '{}' is not a whole number in 0..{}", one, kMaxFaultStep);
    if (list.size() == kMaxThenShapes) return fmt::format("more than {} shapes", kMaxThenShapes);
    list.push_back(ThenShapeAt{std::string(one.substr(0, at)), step});
    return {};
  });
  if (!problem.empty()) return problem;
  std::stable_sort(list.begin(), list.end(),
                   [](const ThenShapeAt& a, const ThenShapeAt& b) { return a.step < b.step; });
  if (out != nullptr) *out = std::move(list);
  return {};
}

std::string text_param_problem(std::string_view name, std::string_view value) {
  if (name == "replace" || name == "then_shape") {
    const std::string problem = name == "replace" ? parse_replacements(value) : parse_then_shapes(value);
    return problem.empty() ? problem : fmt::format("{}: {}", name, problem);
  }
  // the parameters that name one of a few rules (world/rules.hpp)
  const auto choice = [&](const auto& known) -> std::string {
    std::string list;
    for (const std::string_view k : known) {
      if (value == k) return {};
      list += fmt::format("{}{}", list.empty() ? "" : ", ", k);
    }
    return fmt::format("{}: unknown rule '{}' (known: {})", name, value, list);
  };
  if (name == "approach_path") return choice(kApproachPathNames);
  if (name == "give_up_rule") return choice(kGiveUpRuleNames);
  if (name == "inert_fence") return choice(kInertFenceNames);
  if (name == "reenter") return choice(kReenterNames);
  if (name == "update_order") return choice(kUpdateOrderNames);
  if (name != "lose_robots" && name != "freeze_robots") return {};
  const std::string problem = parse_fault_at(value);
  return problem.empty() ? problem : fmt::format("{}: {}", name, problem);
}

bool any_fault(const Params& p) {
  return !p.lose_robots.empty() || !p.freeze_robots.empty() || p.robot_failure_rate > 0.0 || p.message_loss > 0.0 ||
         p.message_jitter > 0 || p.block_failure_rate > 0.0;
}

std::uint64_t fault_seed(std::uint64_t seed, std::uint64_t stream) {
  // a constant of its own, so the fault streams share nothing with the main one
  return mix_seed(seed ^ 0x6661756c74730000ULL, stream + 1);
}

void init_faults(const Scenario& sc, World& w) {
  const Params& p = sc.params;
  FaultState& f = w.faults;
  f = FaultState{};
  FaultAt lose;
  FaultAt freeze;
  // the parameters were checked when set; text that does not parse means no fault
  const bool has_lose = !p.lose_robots.empty() && parse_fault_at(p.lose_robots, &lose).empty();
  const bool has_freeze = !p.freeze_robots.empty() && parse_fault_at(p.freeze_robots, &freeze).empty();
  if (has_lose) {
    f.lose_fraction = lose.fraction;
    f.lose_step = lose.step;
  }
  if (has_freeze) {
    f.freeze_fraction = freeze.fraction;
    f.freeze_step = freeze.step;
  }
  f.robots = has_lose || has_freeze || p.robot_failure_rate > 0.0;
  f.links = p.message_loss > 0.0 || p.message_jitter > 0;
  f.robot_rng.reseed(fault_seed(p.seed, 0));
  f.link_rng.reseed(fault_seed(p.seed, 1));
  f.blocks = p.block_failure_rate > 0.0;
  f.block_rng.reseed(fault_seed(p.seed, 2));
}

void fail_robot(const Scenario& sc, World& w, std::size_t i, RobotHealth how) {
  Robot& r = w.robots[i];
  if (r.health != RobotHealth::working) return;
  const RobotId id{static_cast<std::uint32_t>(i)};
  // a robot that fails while it pulls a block out lets go of it: the block stays in place, for
  // another robot to take (a grip held for good would pin it, and a repair or a disassembly would
  // never end)
  if (r.phase == RobotPhase::removing)
    if (const BlockId b = w.block_at(r.origin); b.valid() && b.value < w.removal.size())
      w.removal[b.value].gripped = false;
  r.health = how;
  r.phase = RobotPhase::idle;
  r.timer = 0;
  ++w.faults.robots_failed;
  if (how == RobotHealth::lost) {
    // gone for good, with the block it carried
    if (r.on_grid) w.lift_robot(id);
    r.carrying = false;
    return;
  }
  // frozen: it stays where it stands; on a cell the target still needs, nothing can be built (a
  // disassembly needs no cell: a frozen robot is only an obstacle the others go round)
  if (!sc.disassemble && r.on_grid && w.faults.fatal.empty() && sc.target.contains(r.pos) && !w.has_block(r.pos))
    w.faults.fatal = fmt::format("a frozen robot at ({}, {}) stands on a cell still to be built", r.pos.x, r.pos.y);
}

void apply_robot_faults(const Scenario& sc, World& w) {
  FaultState& f = w.faults;
  if (f.lose_step >= 0 && w.step >= f.lose_step) {
    f.lose_step = -1;
    fail_fraction(sc, w, f.lose_fraction, RobotHealth::lost);
  }
  if (f.freeze_step >= 0 && w.step >= f.freeze_step) {
    f.freeze_step = -1;
    fail_fraction(sc, w, f.freeze_fraction, RobotHealth::frozen);
  }
  const double rate = sc.params.robot_failure_rate;
  bool any_working = false;
  for (std::size_t i = 0; i < w.robots.size(); ++i) {
    if (w.robots[i].health != RobotHealth::working) continue;
    if (rate > 0.0 && f.robot_rng.uniform() < rate) {
      fail_robot(sc, w, i, RobotHealth::frozen);
      continue;
    }
    any_working = true;
  }
  if (!any_working && f.fatal.empty()) f.fatal = "every robot has failed";
}

}  // namespace swarmbuild::world

namespace swarmbuild::world {

std::int64_t silence_timeout(const Scenario& sc) {
  return 2 * (std::int64_t{sc.params.message_delay} + sc.params.message_jitter) + 1;
}

bool silent_unnoticed(const Scenario& sc, const World& w, BlockId b) {
  return is_silent(w, b) && w.step < w.faults.silent_since[b.value] + silence_timeout(sc);
}

void apply_block_faults(const Scenario& sc, World& w) {
  FaultState& f = w.faults;
  const std::size_t placed = w.block_cells().size();
  if (f.silent_since.size() < placed) f.silent_since.resize(placed, -1);
  // the neighbours of a block silent for the time-out find out; it is queued for its repair,
  // unless it is the very block a repair is replacing now
  const std::int64_t timeout = silence_timeout(sc);
  std::size_t kept = 0;
  for (const BlockId b : f.undetected) {
    if (w.step < f.silent_since[b.value] + timeout) {
      f.undetected[kept++] = b;
      continue;
    }
    if (w.removed(b)) continue;
    if (w.survey.stage != Survey::Stage::idle && w.survey.faulty == b) continue;
    f.to_replace.push_back(b);
  }
  f.undetected.resize(kept);
  // each attached block that still answers falls silent with probability P (the marker never:
  // its block cannot be replaced, §7.1's criterion 3)
  const double rate = sc.params.block_failure_rate;
  for (std::size_t i = 0; i < placed; ++i) {
    const BlockId b{static_cast<std::uint32_t>(i)};
    if (w.removed(b) || f.silent_since[i] >= 0) continue;
    if (f.block_rng.uniform() >= rate) continue;
    if (w.block_cell(b) == Cell{0, 0}) continue;
    f.silent_since[i] = w.step;
    f.undetected.push_back(b);
    ++f.silent_left;
    ++f.blocks_failed;
  }
}

void on_block_removed(World& w, BlockId b) {
  FaultState& f = w.faults;
  if (b.value < f.silent_since.size() && f.silent_since[b.value] >= 0) --f.silent_left;
}

}  // namespace swarmbuild::world
