#include "swarmbuild/io/targets.hpp"

#include <fmt/format.h>

#include "swarmbuild/io/shape_file.hpp"
#include "swarmbuild/output/text.hpp"
#include "swarmbuild/world/faults.hpp"
#include "swarmbuild/world/reuse.hpp"

namespace swarmbuild::io {

LoadedTarget load_target(const std::string& file, int scale) {
  LoadedTarget t;
  try {
    LoadedShape loaded = load_shape_file(file);
    if (scale > 1) {
      // the file's own problems first, at its own lines; then the magnified shape's
      if (std::vector<std::string> problems = check_shape(loaded); !problems.empty()) {
        t.problems = std::move(problems);
        return t;
      }
      loaded = scale_shape(loaded, scale);
    }
    t.problems = check_shape(loaded);
    t.shape = std::move(loaded.shape);
  } catch (const ShapeFileError& e) {
    t.problems.emplace_back(e.what());
  }
  return t;
}

std::string add_then_shapes(const sim::TargetSpec& target, world::Scenario& sc, const TargetOptionNames& names) {
  if (sc.params.then_shape.empty()) return {};
  std::vector<world::ThenShapeAt> list;
  if (const std::string problem = world::parse_then_shapes(sc.params.then_shape, &list); !problem.empty())
    return names.then_shape + ": " + problem;
  std::int64_t cells = sc.target.size();
  for (const world::ThenShapeAt& at : list) {
    // a step the run stops before is refused before its shape is read (docs/reuse.md)
    if (const std::int64_t bound = sim::step_bound(sc); at.step >= bound)
      return fmt::format(
          "{}: {}@{} is never reached: the run stops at step {} ({}); give a step below it{}", names.then_shape,
          output::one_line(at.file), at.step, bound,
          sc.params.max_steps > 0 ? names.max_steps
                                  : names.max_steps + " 0: the automatic bound of the targets before it",
          sc.params.max_steps > 0 ? " or a larger " + names.max_steps : ", or " + names.max_steps + " above it");
    LoadedTarget t = load_target(at.file, target.scale);
    if (!t.problems.empty()) return names.then_shape + ": " + one_line(t.problems, at.file);
    // every target is held for the whole run: a bound on all of them together
    cells += t.shape.size();
    if (cells > sim::kMaxRunTargetCells)
      return fmt::format(
          "{}: {}: the run's targets hold more than {} cells together (sim::kMaxRunTargetCells, four of the largest "
          "shape); use fewer or smaller targets",
          names.then_shape, output::one_line(at.file), sim::kMaxRunTargetCells);
    sc = sim::then_shape_scenario(std::move(sc), std::move(t.shape), at.step);
  }
  return {};
}

}  // namespace swarmbuild::io
