// A test plug-in: a built-in algorithm's rules under another name, every hook handed to it, run
// through the engine's virtual interface (the plug-in does not override step()). Compiled once
// a name (tests/CMakeLists.txt): SWARMBUILD_TEST_PLUGIN_NAME, from SWARMBUILD_TEST_PLUGIN_INNER.

#include <memory>
#include <string>

#include "swarmbuild/algorithms/plugin.hpp"
#include "swarmbuild/algorithms/registry.hpp"

namespace {

using namespace swarmbuild::algorithms;

class Forwarding final : public Algorithm {
 public:
  Forwarding(const Algorithm& inner, std::string name) : inner_(inner), name_(std::move(name)) {}
  [[nodiscard]] std::string_view name() const override { return name_; }
  [[nodiscard]] std::string_view description() const override { return "a test plug-in: a built-in rule renamed"; }
  [[nodiscard]] bool senses_target() const override { return inner_.senses_target(); }
  [[nodiscard]] bool builds_shapes() const override { return inner_.builds_shapes(); }
  [[nodiscard]] bool keeps_construction_invariants() const override { return inner_.keeps_construction_invariants(); }
  [[nodiscard]] MemoryLayout robot_memory() const override { return inner_.robot_memory(); }
  [[nodiscard]] std::span<const swarmbuild::world::ParamInfo> parameters() const override {
    return inner_.parameters();
  }
  [[nodiscard]] Action at_perimeter(RobotTurn& turn) const override { return inner_.at_perimeter(turn); }
  void signal_attach(const Scenario& sc, World& w, const Robot& r) const override { inner_.signal_attach(sc, w, r); }
  [[nodiscard]] std::vector<swarmbuild::lattice::Cell> sites(const Scenario& sc, const World& w) const override {
    return inner_.sites(sc, w);
  }
  [[nodiscard]] bool may_progress(const Scenario& sc, const World& w) const override {
    return inner_.may_progress(sc, w);
  }
  // the built-in rule's capabilities, handed out as they are
  [[nodiscard]] const BlockRule* blocks() const override { return inner_.blocks(); }
  [[nodiscard]] const Disassembly* disassembly() const override { return inner_.disassembly(); }
  [[nodiscard]] const Repair* repair() const override { return inner_.repair(); }
  [[nodiscard]] const Reuse* reuse() const override { return inner_.reuse(); }
  [[nodiscard]] const LocalSites* local_sites() const override { return inner_.local_sites(); }

 private:
  const Algorithm& inner_;
  std::string name_;
};

}  // namespace

SWARMBUILD_PLUGIN(registrar) {
  registrar.add(
      std::make_shared<Forwarding>(algorithm_named(SWARMBUILD_TEST_PLUGIN_INNER), SWARMBUILD_TEST_PLUGIN_NAME));
}
