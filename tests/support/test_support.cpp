#include "support/test_support.hpp"

#include <cstdlib>

#include "swarmbuild/io/shape_file.hpp"

namespace swarmbuild::testing {

CheckedRun run_checked(const world::Scenario& sc, std::int64_t full_every) {
  CheckedRun out{{}, {}, sim::make_world(sc)};
  experiments::InvariantChecker checker(full_every);
  sim::Observer* observers[] = {&checker};
  out.summary = experiments::run(sc, out.world, observers);
  out.violations = checker.violations();
  return out;
}

std::string describe(const world::Scenario& sc) {
  if (!sc.target.bounded()) return "unbounded target";
  return "\n" + io::to_text_grid(sc.target.cells());
}

int env_int(const char* name, int fallback) {
  const char* v = std::getenv(name);
  return v ? std::atoi(v) : fallback;
}

}  // namespace swarmbuild::testing
