#pragma once
// A test algorithm that declares parameters of every kind: "hesitant", Algorithm 1's robots that
// attach only while hesitant.p is at least hesitant.threshold (else they follow on for ever),
// registered once a process. The built-in algorithms declare none, so the tests of
// algorithm parameters use it.

#include <array>
#include <memory>

#include "swarmbuild/algorithms/parameters.hpp"
#include "swarmbuild/algorithms/registry.hpp"

namespace swarmbuild::testing {

class HesitantRule final : public algorithms::Algorithm {
 public:
  static constexpr std::array<world::ParamInfo, 5> kParams{{
      {"p", world::ParamKind::real, "1", 0, 1, "", "Willingness to attach at an allowed site"},
      {"threshold", world::ParamKind::real, "0.5", 0, 1, "", "p below this never attaches"},
      {"tries", world::ParamKind::integer, "3", 1, 10, "tries", "An integer parameter"},
      {"label", world::ParamKind::text, "plain", 0, 0, "", "A text parameter"},
      {"loud", world::ParamKind::boolean, "false", 0, 0, "", "A boolean parameter"},
  }};
  [[nodiscard]] std::string_view name() const override { return "hesitant"; }
  [[nodiscard]] std::string_view description() const override { return "Algorithm 1, attaching only if p is high"; }
  [[nodiscard]] std::span<const world::ParamInfo> parameters() const override { return kParams; }
  [[nodiscard]] bool senses_target() const override { return inert().senses_target(); }
  [[nodiscard]] bool builds_shapes() const override { return inert().builds_shapes(); }
  [[nodiscard]] algorithms::Action at_perimeter(algorithms::RobotTurn& turn) const override {
    const world::Params& p = turn.scenario.params;
    if (algorithms::real_param(*this, p, "p") < algorithms::real_param(*this, p, "threshold"))
      return algorithms::Action::follow;
    return inert().at_perimeter(turn);
  }
  void signal_attach(const world::Scenario& sc, world::World& w, const world::Robot& r) const override {
    inert().signal_attach(sc, w, r);
  }
  [[nodiscard]] algorithms::MemoryLayout robot_memory() const override { return inert().robot_memory(); }
  [[nodiscard]] const algorithms::Disassembly* disassembly() const override { return inert().disassembly(); }
  [[nodiscard]] std::vector<lattice::Cell> sites(const world::Scenario& sc, const world::World& w) const override {
    return inert().sites(sc, w);
  }
  [[nodiscard]] bool may_progress(const world::Scenario& sc, const world::World& w) const override {
    return inert().may_progress(sc, w);
  }

 private:
  static const algorithms::Algorithm& inert() { return algorithms::algorithm_named("inert"); }
};

/// Registers HesitantRule as "hesitant" unless it is already.
inline void register_hesitant() {
  if (algorithms::find_algorithm("hesitant") == nullptr)
    algorithms::register_algorithm(std::make_shared<const HesitantRule>());
}

}  // namespace swarmbuild::testing
