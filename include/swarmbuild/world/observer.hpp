#pragma once
/// \file
/// Experiment hooks (ARGoS loop functions without the singleton): metrics, traces and checks
/// subscribe to step events. The core knows nothing of files or plots.

#include <string>

#include "swarmbuild/world/world.hpp"

namespace swarmbuild::world {

/// Receives the events of a run. Every method has an empty default.
class Observer {
 public:
  virtual ~Observer() = default;
  /// Once, after the world is built and before the first step.
  virtual void on_start(const Scenario& /*sc*/, const World& /*w*/) {}
  /// A block was just attached at `cell` by robot `robot` (the block is in the world).
  virtual void on_attach(const Scenario& /*sc*/, const World& /*w*/, world::RobotId /*robot*/, lattice::Cell /*cell*/) {
  }
  /// Block `block` was just taken out of `cell` by robot `robot` (§7; the block is gone).
  virtual void on_remove(const Scenario& /*sc*/, const World& /*w*/, world::RobotId /*robot*/, world::BlockId /*block*/,
                         lattice::Cell /*cell*/) {}
  /// An attachment at `cell` broke the rule of Fig. 2 (or the fence) and was refused.
  virtual void on_refused(const Scenario& /*sc*/, const World& /*w*/, world::RobotId /*robot*/,
                          lattice::Cell /*cell*/) {}
  /// The target `next` has just taken over (then_shape, docs/reuse.md), at the start of step
  /// w.step + 1: from that step's frame on, `next` is the run's target.
  virtual void on_target_changed(const Scenario& /*next*/, const World& /*w*/) {}
  /// At the end of every step, after messages were delivered.
  virtual void on_step(const Scenario& /*sc*/, const World& /*w*/) {}
  /// A stop condition (experiments::run asks every observer after every step): a non-empty
  /// reason ends the run there, and the summary reports it as stop_reason.
  [[nodiscard]] virtual std::string stop_reason(const Scenario& /*sc*/, const World& /*w*/) { return {}; }
  /// Once, when the run ends.
  virtual void on_finish(const Scenario& /*sc*/, const World& /*w*/) {}
};

}  // namespace swarmbuild::world
