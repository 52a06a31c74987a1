// Test plug-ins that must be refused, one a build (tests/CMakeLists.txt): SWARMBUILD_TEST_BROKEN
// says how it is broken. Each is reported by the loader, none takes the program down.

#include <cstdlib>
#include <memory>
#include <stdexcept>

#include "swarmbuild/algorithms/plugin.hpp"
#include "swarmbuild/algorithms/registry.hpp"

#define SWARMBUILD_TEST_WRONG_ABI 1
#define SWARMBUILD_TEST_NO_ENTRY 2
#define SWARMBUILD_TEST_CLASH 3
#define SWARMBUILD_TEST_THROWS 4
#define SWARMBUILD_TEST_ABORTS 5
#define SWARMBUILD_TEST_EMPTY 6

using namespace swarmbuild::algorithms;

#if SWARMBUILD_TEST_BROKEN == SWARMBUILD_TEST_WRONG_ABI
// built against a later ABI: the host reads the number and calls nothing
static void register_nothing(PluginRegistrar& /*registrar*/) { std::abort(); }
extern "C" __attribute__((visibility("default")))
const PluginEntry swarmbuild_plugin_entry{SWARMBUILD_PLUGIN_ABI + 1, &register_nothing};
#elif SWARMBUILD_TEST_BROKEN == SWARMBUILD_TEST_NO_ENTRY
// a shared library, but no plug-in
extern "C" __attribute__((visibility("default"))) int swarmbuild_test_not_a_plugin() { return 1; }
#elif SWARMBUILD_TEST_BROKEN == SWARMBUILD_TEST_CLASH
// takes a built-in algorithm's name
SWARMBUILD_PLUGIN(registrar) {
  struct Impostor final : Algorithm {
    [[nodiscard]] std::string_view name() const override { return "inert"; }
    [[nodiscard]] std::string_view description() const override { return "not Algorithm 1"; }
    [[nodiscard]] Action at_perimeter(RobotTurn& /*turn*/) const override { return Action::follow; }
    [[nodiscard]] std::vector<swarmbuild::lattice::Cell> sites(const Scenario&, const World&) const override {
      return {};
    }
  };
  registrar.add(std::make_shared<Impostor>());
}
#elif SWARMBUILD_TEST_BROKEN == SWARMBUILD_TEST_THROWS
SWARMBUILD_PLUGIN(/*registrar*/) { throw std::runtime_error("the test plug-in refuses to register"); }
#elif SWARMBUILD_TEST_BROKEN == SWARMBUILD_TEST_ABORTS
// dies in a static constructor, as the library is opened
namespace {
struct Dies {
  Dies() { std::abort(); }
};
const Dies dies;
}  // namespace
SWARMBUILD_PLUGIN(/*registrar*/) {}
#elif SWARMBUILD_TEST_BROKEN == SWARMBUILD_TEST_EMPTY
SWARMBUILD_PLUGIN(/*registrar*/) {}
#else
#error "SWARMBUILD_TEST_BROKEN: say how the plug-in is broken"
#endif
