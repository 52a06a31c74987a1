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
  [[nodiscard]] bool has_side_states() const override { return inner_.has_side_states(); }
  [[nodiscard]] Action at_perimeter(RobotTurn& turn) const override { return inner_.at_perimeter(turn); }
  void signal_attach(const Scenario& sc, World& w, const Robot& r) const override { inner_.signal_attach(sc, w, r); }
  [[nodiscard]] bool still_accepts(const Scenario& sc, const World& w, swarmbuild::lattice::Cell c) const override {
    return inner_.still_accepts(sc, w, c);
  }
  [[nodiscard]] bool repairs() const override { return inner_.repairs(); }
  [[nodiscard]] bool wants_removers(const World& w) const override { return inner_.wants_removers(w); }
  void on_removed(const Scenario& sc, World& w, BlockId b) const override { inner_.on_removed(sc, w, b); }
  [[nodiscard]] bool reuses() const override { return inner_.reuses(); }
  void on_target_changed(const Scenario& next, World& w) const override { inner_.on_target_changed(next, w); }
  [[nodiscard]] bool disassembles() const override { return inner_.disassembles(); }
  [[nodiscard]] Action at_perimeter_empty(RobotTurn& turn) const override { return inner_.at_perimeter_empty(turn); }
  [[nodiscard]] bool confirm_removal(const Scenario& sc, World& w, BlockId b) const override {
    return inner_.confirm_removal(sc, w, b);
  }
  void on_attached(const Scenario& sc, World& w, BlockId b) const override { inner_.on_attached(sc, w, b); }
  void deliver(const Scenario& sc, World& w) const override { inner_.deliver(sc, w); }
  [[nodiscard]] std::vector<swarmbuild::lattice::Cell> sites(const Scenario& sc, const World& w) const override {
    return inner_.sites(sc, w);
  }
  [[nodiscard]] bool sites_are_local() const override { return inner_.sites_are_local(); }
  [[nodiscard]] bool is_site(const Scenario& sc, const World& w, swarmbuild::lattice::Cell c) const override {
    return inner_.is_site(sc, w, c);
  }
  [[nodiscard]] bool confirm_site(const Scenario& sc, World& w, swarmbuild::lattice::Cell c) const override {
    return inner_.confirm_site(sc, w, c);
  }
  [[nodiscard]] bool may_progress(const Scenario& sc, const World& w) const override {
    return inner_.may_progress(sc, w);
  }

 private:
  const Algorithm& inner_;
  std::string name_;
};

}  // namespace

SWARMBUILD_PLUGIN(registrar) {
  registrar.add(
      std::make_shared<Forwarding>(algorithm_named(SWARMBUILD_TEST_PLUGIN_INNER), SWARMBUILD_TEST_PLUGIN_NAME));
}
