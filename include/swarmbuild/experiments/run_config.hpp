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
///
/// A relative shape path is relative to the TOML file's folder; in a JSON summary it is as the
/// run that wrote it was given it (relative to the current folder).

#include <string>
#include <vector>

#include "swarmbuild/experiments/sweep_config.hpp"
#include "swarmbuild/sim/scenarios.hpp"
#include "swarmbuild/world/params.hpp"

namespace swarmbuild::experiments {

struct RunConfig {
  sim::TargetSpec target;
  world::Params params;
  /// The names of the parameters the file sets (the others keep their defaults).
  std::vector<std::string> given;
  /// The file is the JSON summary of a disassembly (its `task` is "disassemble", §7.1), which
  /// `swarmbuild disassemble --config` re-runs and `run --config` refuses.
  bool disassembly = false;
  /// The file is a JSON summary (of a build or a disassembly), not a TOML run config, which
  /// names no task and serves both.
  bool summary = false;
};

/// Reads a TOML run config or a JSON summary (told apart by the first character that is not
/// blank: '{' is JSON). Throws ConfigError ("FILE:LINE:COLUMN: message", or "FILE: key: message"
/// for a JSON value). The algorithm must be registered; the target need not be given.
[[nodiscard]] RunConfig load_run_config(const std::string& path);

}  // namespace swarmbuild::experiments
