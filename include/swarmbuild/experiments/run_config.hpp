#pragma once
/// \file
/// A run's configuration read back from a file (`swarmbuild run --config FILE`): a TOML run
/// config, or the JSON summary a run wrote with --json, which holds every parameter, the target
/// and the program that wrote it, so that the same build re-runs the run exactly.
///
/// TOML run config (the sweep format without runs and [grid]):
///
///     [target]          # exactly one of: square = N, blocks = N, shape = "FILE"
///     square = 21
///     [params]          # any parameter of world/params.hpp
///     robots = 30
///     seed = 7
///     [params.hesitant] # an algorithm's own parameters (algorithms/parameters.hpp)
///     p = 0.5
///
/// A JSON summary holds an algorithm's own parameters as "params": {"hesitant": {"p": 0.5}}.
/// The file may set parameters of an algorithm other than its own `algorithm`; the command that
/// runs it refuses them once the algorithm is settled (algorithms::foreign_param_problem).
///
/// A relative shape path is relative to the file's folder, TOML or JSON. A JSON summary records
/// the shape and then_shape files resolved (absolute) with their SHA-256 (`shape_sha256`,
/// `then_shape_sha256`), and a re-run refuses a file that has changed since (RunConfig::changed_input).

#include <string>
#include <vector>

#include "swarmbuild/experiments/sweep_config.hpp"
#include "swarmbuild/sim/scenarios.hpp"
#include "swarmbuild/world/params.hpp"

namespace swarmbuild::experiments {

struct RunConfig {
  sim::TargetSpec target;
  world::Params params;
  /// The names of the parameters the file sets (the others keep their defaults), an
  /// algorithm's own under their full name ("hesitant.p").
  std::vector<std::string> given;
  /// The file is the JSON summary of a disassembly (its `task` is "disassemble", §7.1), which
  /// `swarmbuild disassemble --config` re-runs and `run --config` refuses.
  bool disassembly = false;
  /// The file is a JSON summary (of a build or a disassembly), not a TOML run config, which
  /// names no task and serves both.
  bool summary = false;
  /// The SHA-256 a JSON summary records of its shape file, and of each then_shape file in the
  /// order of its then_shape list (empty: not recorded, as in a TOML config or an older summary).
  std::string shape_sha256;
  std::vector<std::string> then_shape_sha256;
  /// What differs between the files the summary names and the ones there now ("shape: FILE has
  /// changed since ..."), or the empty string. `shape`: check the shape file (the command line
  /// did not give another target); `then_shape`: check the then_shape files (it did not give
  /// another then_shape).
  [[nodiscard]] std::string changed_input(bool shape, bool then_shape) const;
};

/// Reads a TOML run config or a JSON summary (told apart by the first character that is not
/// blank: '{' is JSON). Throws ConfigError ("FILE:LINE:COLUMN: message", or "FILE: key: message"
/// for a JSON value). The algorithm must be registered; the target need not be given.
[[nodiscard]] RunConfig load_run_config(const std::string& path);

}  // namespace swarmbuild::experiments
