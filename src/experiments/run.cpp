#include "swarmbuild/experiments/run.hpp"

#include "swarmbuild/algorithms/communicative.hpp"
#include "swarmbuild/sim/scenarios.hpp"
#include "swarmbuild/sim/step.hpp"

namespace swarmbuild::experiments {

bool detect_stuck(const Scenario& sc, const World& w, std::string* reason) {
  const std::int64_t idle = w.step - w.counters.last_attach_step;
  if (sc.params.stall_steps > 0 && idle > sc.params.stall_steps) {
    if (reason) *reason = "no block attached for " + std::to_string(sc.params.stall_steps) + " steps";
    return true;
  }
  if (sc.params.algorithm != world::Algorithm::communicative || idle < 64 || sim::complete(sc, w)) return false;
  if (!w.messages.empty() || !w.immediate.empty()) return false;
  for (const world::Robot& r : w.robots)
    if (r.phase == world::RobotPhase::attaching) return false;
  if (algorithms::communicative::any_grantable_site(sc, w)) return false;
  if (reason) *reason = "no site can be granted and no message is in flight";
  return true;
}

Summary run(const Scenario& sc, World& w, std::span<sim::Observer* const> observers) {
  for (sim::Observer* o : observers) o->on_start(sc, w);
  const std::int64_t max_steps = sc.params.max_steps > 0 ? sc.params.max_steps : sim::default_max_steps(sc);
  Summary s;
  while (!sim::complete(sc, w) && w.step < max_steps) {
    sim::step(sc, w, observers);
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
  s.mean_perimeter_distance = w.counters.attachments > 0
                                  ? static_cast<double>(w.counters.perimeter_moves_at_attach) /
                                        static_cast<double>(w.counters.attachments)
                                  : 0.0;
  s.params = sc.params;
  for (sim::Observer* o : observers) o->on_finish(sc, w);
  return s;
}

}  // namespace swarmbuild::experiments
