#pragma once
/// \file
/// The construction invariants, checkable after every step: every block in the target, every
/// attachment legal by Fig. 2, the structure connected, and within every row segment and
/// column segment of the target the placed blocks contiguous (no gap can ever arise).

#include <string>
#include <vector>

#include "swarmbuild/sim/observer.hpp"

namespace swarmbuild::experiments {

/// Every violation of the invariants in the world as it stands, one sentence each; without
/// `contiguity`, neither the segments' contiguity nor the absence of refused attachments is
/// asked (a rule that does not promise them: Algorithm::keeps_construction_invariants).
[[nodiscard]] std::vector<std::string> check_invariants(const world::Scenario& sc, const world::World& w,
                                                        bool contiguity = true);

/// An observer that checks, at each attachment, the segments through the new block (cheap),
/// and the whole structure every `full_every` steps and at the end. Violations accumulate.
class InvariantChecker final : public sim::Observer {
 public:
  explicit InvariantChecker(std::int64_t full_every = 0, bool contiguity = true)
      : full_every_(full_every), contiguity_(contiguity) {}
  void on_attach(const world::Scenario& sc, const world::World& w, world::RobotId robot, lattice::Cell c) override;
  void on_refused(const world::Scenario& sc, const world::World& w, world::RobotId robot, lattice::Cell c) override;
  void on_step(const world::Scenario& sc, const world::World& w) override;
  void on_finish(const world::Scenario& sc, const world::World& w) override;
  [[nodiscard]] const std::vector<std::string>& violations() const { return violations_; }

 private:
  void add(std::string v);
  std::int64_t full_every_;
  bool contiguity_;
  std::vector<std::string> violations_;
};

/// The disassembly invariants (§7.1): while any block is left the marker's block is one of
/// them, and the structure is one connected piece. Violations, one sentence each.
[[nodiscard]] std::vector<std::string> check_connected(const world::World& w);

/// An observer that checks check_connected() after every step (and every removal) of a run.
class ConnectivityChecker final : public sim::Observer {
 public:
  void on_remove(const world::Scenario& sc, const world::World& w, world::RobotId robot, world::BlockId block,
                 lattice::Cell c) override;
  void on_step(const world::Scenario& sc, const world::World& w) override;
  [[nodiscard]] const std::vector<std::string>& violations() const { return violations_; }

 private:
  std::vector<std::string> violations_;
};

/// The placed blocks of the segment through `c` along `axis` are contiguous.
[[nodiscard]] bool segment_contiguous(const world::Scenario& sc, const world::World& w, lattice::Cell c,
                                      lattice::Axis axis);

}  // namespace swarmbuild::experiments
