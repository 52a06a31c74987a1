#pragma once
/// \file
/// A run's targets read from their files as `swarmbuild run` reads them, for the CLI and the
/// Python module alike: a --shape file (magnified --scale times) and the later targets of
/// --then-shape (docs/reuse.md), each checked as `swarmbuild shape check` checks it.

#include <string>
#include <vector>

#include "swarmbuild/shape/shape.hpp"
#include "swarmbuild/sim/scenarios.hpp"
#include "swarmbuild/world/scenario.hpp"

namespace swarmbuild::io {

/// A target read from a file, with every problem that keeps it from being built.
struct LoadedTarget {
  shape::Shape shape;
  std::vector<std::string> problems;  ///< empty when it can be built
};

/// The shape in `file`: the file's own problems first, at its own lines; then, magnified `scale`
/// times, the magnified shape's.
[[nodiscard]] LoadedTarget load_target(const std::string& file, int scale);

/// How messages name the options of add_then_shapes: the CLI's ("--then-shape", "--max-steps")
/// or Python's keywords ("then_shape", "max_steps").
struct TargetOptionNames {
  std::string then_shape = "--then-shape";
  std::string max_steps = "--max-steps";
};

/// Adds the targets of sc.params.then_shape to `sc`, each read at `target`'s scale: refused, in
/// one line naming the option, when the list does not parse, a step is one the run never reaches
/// (checked before its file is read), a file cannot be built, or all the run's targets hold more
/// than sim::kMaxRunTargetCells cells together. Returns "" or that line.
[[nodiscard]] std::string add_then_shapes(const sim::TargetSpec& target, world::Scenario& sc,
                                          const TargetOptionNames& names = {});

}  // namespace swarmbuild::io
