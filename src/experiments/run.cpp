#include "swarmbuild/experiments/run.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>

#include <fmt/format.h>

#include "swarmbuild/algorithms/registry.hpp"
#include "swarmbuild/sim/scenarios.hpp"
#include "swarmbuild/sim/step.hpp"

namespace swarmbuild::experiments {

namespace {

template <class T>
constexpr std::string_view type_name() {
  if constexpr (std::is_same_v<T, bool>)
    return "bool";
  else if constexpr (std::is_floating_point_v<T>)
    return "number";
  else
    return "integer";
}

#define SWARMBUILD_RESULT_ROW(type, member, help) ResultInfo{#member, type_name<type>(), help},
const ResultInfo kResults[] = {SWARMBUILD_RUN_RESULTS(SWARMBUILD_RESULT_ROW)};
#undef SWARMBUILD_RESULT_ROW

}  // namespace

std::span<const ResultInfo> result_table() { return kResults; }

std::string result_csv_header() {
  std::string out;
  for (const ResultInfo& r : kResults) {
    if (!out.empty()) out += ',';
    out.append(r.name);
  }
  return out;
}

std::string result_csv(const Summary& s) {
  std::string out;
  for_each_result(s, [&](const ResultInfo&, const auto& v) {
    using T = std::decay_t<decltype(v)>;
    if (!out.empty()) out += ',';
    if constexpr (std::is_same_v<T, bool>)
      out += v ? '1' : '0';
    else if constexpr (std::is_floating_point_v<T>)
      out += fmt::format("{:.6f}", v);
    else
      out += std::to_string(v);
  });
  return out;
}

std::int64_t stall_window(const Scenario& sc, const World& w) {
  // a robot crosses the workspace and back (entry circle or cache to the structure) in about 4R
  // steps: quiet steps shorter than that may be a walk in, which more steps would end
  const double crossing = 4.0 * std::ceil(world::entry_radius(sc, w));
  return std::max(sc.params.stall_steps, static_cast<std::int64_t>(crossing));
}

bool detect_stuck(const Scenario& root, const World& w, std::string* reason) {
  // the target that holds now (a then_shape's, docs/reuse.md)
  const Scenario& sc = sim::current(root, w);
  if (!w.faults.fatal.empty() && !sim::complete(sc, w)) {
    if (reason) *reason = w.faults.fatal;
    return true;
  }
  const std::int64_t idle = w.step - w.counters.last_attach_step;
  if (sc.params.stall_steps > 0 && w.counters.quiet_steps > sc.params.stall_steps) {
    const std::int64_t window = stall_window(sc, w);
    if (w.counters.quiet_steps > window) {
      if (reason)
        *reason = std::string(sc.disassemble ? "no block removed for " : "no block attached for ") +
                  std::to_string(window) + " steps with no message in flight";
      return true;
    }
  }
  // a disassembly has no sites to grant: only the stall clock can tell
  if (sc.disassemble || idle < 64 || sim::complete(sc, w)) return false;
  if (!w.messages.empty() || !w.immediate.empty()) return false;
  for (const world::Robot& r : w.robots)
    if (r.phase == world::RobotPhase::attaching) return false;
  if (algorithms::algorithm_named(sc.params.algorithm).may_progress(sc, w)) return false;
  if (reason) *reason = "no site can be granted and no message is in flight";
  return true;
}

Summary run(const Scenario& sc, World& w, std::span<sim::Observer* const> observers) {
  RunLoop loop(sc, w, observers);
  (void)loop.advance(std::numeric_limits<std::int64_t>::max());
  return loop.summary();
}

RunLoop::RunLoop(const Scenario& sc, World& w, std::span<sim::Observer* const> observers)
    : sc_(sc),
      w_(w),
      observers_(observers.begin(), observers.end()),
      alg_(algorithms::algorithm_named(sc.params.algorithm)),
      max_steps_(sc.params.max_steps > 0 ? sc.params.max_steps : sim::default_max_steps(sc)),
      blocks_at_start_(static_cast<std::int64_t>(w.block_count())) {
  for (sim::Observer* o : observers_) o->on_start(sc_, w_);
  if (sim::complete(sc_, w_) || w_.step >= max_steps_) end();
}

bool RunLoop::advance(std::int64_t n) {
  for (std::int64_t i = 0; i < n && !ended_; ++i) {
    sim::step(sc_, alg_, w_, observers_);
    // stop conditions are observers too
    for (sim::Observer* o : observers_)
      if (std::string why = o->stop_reason(sc_, w_); !why.empty()) {
        s_.stop_reason = std::move(why);
        break;
      }
    if (!s_.stop_reason.empty()) {
      end();
      break;
    }
    // faults that leave the run unfinishable end it at once
    if (!w_.faults.fatal.empty() && !sim::complete(sc_, w_)) {
      s_.stuck = true;
      s_.stuck_reason = w_.faults.fatal;
      end();
      break;
    }
    // the exact check is cheap next to a step only when done now and then
    if ((w_.step & 63) == 0 && detect_stuck(sc_, w_, &s_.stuck_reason)) {
      s_.stuck = true;
      end();
      break;
    }
    if (sim::complete(sc_, w_) || w_.step >= max_steps_) end();
  }
  return ended_;
}

void RunLoop::end() {
  ended_ = true;
  s_.completed = sim::complete(sc_, w_);
  if (s_.completed)
    for (world::Robot& r : w_.robots) r.phase = world::RobotPhase::idle;
  fill(s_);
  // with the target that holds now (a then_shape's, docs/reuse.md), as every step was
  for (sim::Observer* o : observers_) o->on_finish(sim::current(sc_, w_), w_);
}

Summary RunLoop::summary() const {
  if (ended_) return s_;
  Summary s = s_;
  s.completed = sim::complete(sc_, w_);
  fill(s);
  return s;
}

void RunLoop::fill(Summary& s) const {
  s.steps = w_.step;
  s.structure_blocks = static_cast<std::int64_t>(w_.block_count());
  s.target_blocks = sim::current(sc_, w_).goal_blocks();
  s.refused_attachments = w_.counters.refused_attachments;
  s.messages_sent = w_.counters.messages_sent;
  s.give_ups = w_.counters.give_ups;
  s.robot_moves = w_.counters.robot_moves;
  s.robot_steps = w_.counters.robot_steps;
  s.mean_perimeter_distance = w_.counters.attachments > 0 ? static_cast<double>(w_.counters.perimeter_moves_at_attach) /
                                                                static_cast<double>(w_.counters.attachments)
                                                          : 0.0;
  s.robots_failed = w_.faults.robots_failed;
  s.transmissions = w_.faults.transmissions;
  s.messages_lost = w_.faults.messages_lost;
  s.retransmissions = w_.faults.retransmissions;
  s.blocks_failed = w_.faults.blocks_failed;
  s.params = sc_.params;
  s.block_limit = sc_.block_limit;
  s.disassembly = sc_.disassemble;
  s.initial_blocks = blocks_at_start_;
  s.removed_blocks = w_.counters.removals;
  s.remaining_blocks = static_cast<std::int64_t>(w_.block_count());
  s.refused_removals = w_.counters.refused_removals;
  s.replaced_blocks = w_.repairs.replaced;
  s.rebuilt_blocks = w_.repairs.rebuilt;
  s.then_shape_removed_blocks = w_.reuse.removed;
  s.then_shape_kept_out_blocks = w_.reuse.kept_out;
  s.then_shape_eroded_blocks = w_.reuse.eroded;
}

}  // namespace swarmbuild::experiments
