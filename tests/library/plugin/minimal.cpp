// The smallest plug-in: Algorithm 1's rules under the name "minimal-inert", each rule handed to
// the built-in one (docs/plugins.md).

#include <memory>

#include "swarmbuild/algorithms/plugin.hpp"
#include "swarmbuild/algorithms/registry.hpp"

namespace {

using namespace swarmbuild::algorithms;

class MinimalInert final : public Algorithm {
 public:
  [[nodiscard]] std::string_view name() const override { return "minimal-inert"; }
  [[nodiscard]] std::string_view description() const override { return "Algorithm 1, from a plug-in"; }
  [[nodiscard]] bool senses_target() const override { return inert_.senses_target(); }
  [[nodiscard]] bool builds_shapes() const override { return inert_.builds_shapes(); }
  // Algorithm 1's robots remember a corner passed: the memory is the built-in rule's
  [[nodiscard]] MemoryLayout robot_memory() const override { return inert_.robot_memory(); }
  [[nodiscard]] Action at_perimeter(RobotTurn& turn) const override { return inert_.at_perimeter(turn); }
  void signal_attach(const Scenario& sc, World& w, const Robot& r) const override { inert_.signal_attach(sc, w, r); }
  [[nodiscard]] std::vector<swarmbuild::lattice::Cell> sites(const Scenario& sc, const World& w) const override {
    return inert_.sites(sc, w);
  }

 private:
  const Algorithm& inert_ = algorithm_named("inert");
};

}  // namespace

SWARMBUILD_PLUGIN(registrar) { registrar.add(std::make_shared<MinimalInert>()); }
