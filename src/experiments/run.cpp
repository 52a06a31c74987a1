#include "swarmbuild/experiments/run.hpp"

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

bool detect_stuck(const Scenario& sc, const World& w, std::string* reason) {
  if (!w.faults.fatal.empty() && !sim::complete(sc, w)) {
    if (reason) *reason = w.faults.fatal;
    return true;
  }
  const std::int64_t idle = w.step - w.counters.last_attach_step;
  if (sc.params.stall_steps > 0 && w.counters.quiet_steps > sc.params.stall_steps) {
    if (reason)
      *reason = std::string(sc.disassemble ? "no block removed for " : "no block attached for ") +
                std::to_string(sc.params.stall_steps) + " steps with no message in flight";
    return true;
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
  for (sim::Observer* o : observers) o->on_start(sc, w);
  const std::int64_t max_steps = sc.params.max_steps > 0 ? sc.params.max_steps : sim::default_max_steps(sc);
  const algorithms::Algorithm& alg = algorithms::algorithm_named(sc.params.algorithm);
  Summary s;
  const auto blocks_at_start = static_cast<std::int64_t>(w.block_count());
  while (!sim::complete(sc, w) && w.step < max_steps) {
    sim::step(sc, alg, w, observers);
    // stop conditions are observers too
    for (sim::Observer* o : observers)
      if (std::string why = o->stop_reason(sc, w); !why.empty()) {
        s.stop_reason = std::move(why);
        break;
      }
    if (!s.stop_reason.empty()) break;
    // faults that leave the run unfinishable end it at once
    if (!w.faults.fatal.empty() && !sim::complete(sc, w)) {
      s.stuck = true;
      s.stuck_reason = w.faults.fatal;
      break;
    }
    // the exact check is cheap next to a step only when done now and then
    if ((w.step & 63) == 0 && detect_stuck(sc, w, &s.stuck_reason)) {
      s.stuck = true;
      break;
    }
  }
  s.completed = sim::complete(sc, w);
  if (s.completed)
    for (world::Robot& r : w.robots) r.phase = world::RobotPhase::idle;
  s.steps = w.step;
  s.structure_blocks = static_cast<std::int64_t>(w.block_count());
  s.target_blocks = sc.goal_blocks();
  s.refused_attachments = w.counters.refused_attachments;
  s.messages_sent = w.counters.messages_sent;
  s.give_ups = w.counters.give_ups;
  s.robot_moves = w.counters.robot_moves;
  s.robot_steps = w.counters.robot_steps;
  s.mean_perimeter_distance = w.counters.attachments > 0 ? static_cast<double>(w.counters.perimeter_moves_at_attach) /
                                                               static_cast<double>(w.counters.attachments)
                                                         : 0.0;
  s.robots_failed = w.faults.robots_failed;
  s.transmissions = w.faults.transmissions;
  s.messages_lost = w.faults.messages_lost;
  s.retransmissions = w.faults.retransmissions;
  s.params = sc.params;
  s.block_limit = sc.block_limit;
  s.disassembly = sc.disassemble;
  s.initial_blocks = blocks_at_start;
  s.removed_blocks = w.counters.removals;
  s.remaining_blocks = static_cast<std::int64_t>(w.block_count());
  s.refused_removals = w.counters.refused_removals;
  s.replaced_blocks = w.repairs.replaced;
  s.rebuilt_blocks = w.repairs.rebuilt;
  for (sim::Observer* o : observers) o->on_finish(sc, w);
  return s;
}

}  // namespace swarmbuild::experiments
