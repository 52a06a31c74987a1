#pragma once
// The CLI's commands. Each returns the process exit status: 0 done, 2 bad input.

#include <CLI/CLI.hpp>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "commands_render.hpp"
#include "swarmbuild/algorithms/algorithm.hpp"
#include "swarmbuild/sim/scenarios.hpp"
#include "swarmbuild/world/scenario.hpp"

namespace swarmbuild::app {

struct RunOptions {
  sim::TargetSpec target;
  /// The run parameters, bound to their options directly (made from world/params.hpp's table).
  world::Params params;
  /// Each parameter's option, by parameter name (to tell what the command line gave).
  std::map<std::string, CLI::Option*> param_options;
  /// --param NAME.KEY=VALUE, in the order given: an algorithm's own parameters
  /// (algorithms/parameters.hpp), applied over the --config file's.
  std::vector<std::string> param_assignments;
  std::string config;
  bool timing = false;
  std::string json_file;
  std::string final_file;
  /// --series: per-step data as CSV (experiments/series.hpp), a row every series_every steps.
  std::string series_file;
  std::int64_t series_every = 1;
  bool watch = false;
  double watch_fps = 30.0;
  bool quiet = false;
  render::RenderOptions render;
  /// `swarmbuild disassemble`: start from the completed target and take it apart (§7.1).
  bool disassemble = false;
};

struct DemoOptions {
  std::string out = "swarmbuild-demo";
  std::uint64_t seed = 1;
};

/// One option per parameter of the table, bound to `params`: `--message-delay` for
/// message_delay, with its range, default and help; booleans are flags.
void add_param_options(CLI::App& cmd, world::Params& params, std::map<std::string, CLI::Option*>& options);
/// `--param NAME.KEY=VALUE` (repeatable), an algorithm's own parameter, into `assignments`.
void add_algorithm_param_option(CLI::App& cmd, std::vector<std::string>& assignments);
void add_run_options(CLI::App& run, RunOptions& o);
/// The options of `swarmbuild disassemble`: those of run but --blocks and --config.
void add_disassemble_options(CLI::App& cmd, RunOptions& o);
int command_run(const RunOptions& o);
/// The checks `run` makes of its options that read and write no file (every one, when no
/// --config is given, but the shape file's and the outputs' writability): the first problem's
/// message, or "" (fuzz/cli_fuzz.cpp).
[[nodiscard]] std::string run_problem_without_files(const RunOptions& o);
int command_demo(const DemoOptions& o);
int command_shape_check(const std::string& file);
/// `swarmbuild algorithms`: name and description of every registered algorithm, and under it
/// each parameter it declares (algorithms/parameters.hpp), one line each.
int command_algorithms();
/// `swarmbuild params [--markdown] [--results] [--algorithm NAME]`: the parameter table, the
/// results a summary holds, or the parameters algorithm NAME declares (a registered one).
int command_params(bool markdown, bool results, const std::string& algorithm = {});
/// The parameters `a` declares as a Markdown table in the form of docs/cli.md's.
[[nodiscard]] std::string algorithm_params_markdown(const algorithms::Algorithm& a);
/// The parameter and result tables as docs/cli.md holds them (a test compares them).
[[nodiscard]] std::string params_markdown();
[[nodiscard]] std::string results_markdown();

}  // namespace swarmbuild::app
