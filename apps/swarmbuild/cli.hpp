#pragma once
// The whole command line: every command and its options, bound to the values they fill, the
// parse error in the house style, and the dispatch to the command chosen. main.cpp runs it;
// fuzz/cli_fuzz.cpp parses and checks arbitrary command lines with it, in the process.

#include <CLI/CLI.hpp>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cluster.hpp"
#include "commands.hpp"
#include "commands_experiments.hpp"
#include "commands_render.hpp"

namespace swarmbuild::app {

/// Loads the plug-ins of SWARMBUILD_PLUGIN_PATH, then those that `--plugin FILE` (or
/// `--plugin=FILE`) names anywhere on the command line, before or after the command, and takes
/// those options out of `argv` (shortening `argc`), so that the parse sees the algorithms they
/// register. Returns "" or the first problem as one line naming the file. Call it before any
/// thread starts (algorithms/plugin_loader.hpp).
[[nodiscard]] std::string load_command_line_plugins(int& argc, char** argv);

class Cli {
 public:
  /// Registers every command and option (nothing is read or written).
  Cli();
  Cli(const Cli&) = delete;
  Cli& operator=(const Cli&) = delete;

  /// Parses `argv`. Returns the exit status when the process is done without a command: --help
  /// and --version print to standard output (0), a parse error is one line on stderr (2).
  /// Returns nothing when a command is to run.
  [[nodiscard]] std::optional<int> parse(int argc, char** argv);

  /// Runs the command parsed; returns its exit status (the usage and 2 when none was named).
  [[nodiscard]] int run();

  /// The parse error `e` of `argv` as one line: CLI11's message, or for an unknown option its
  /// name, the command it is not an option of, and the nearest known option.
  [[nodiscard]] std::string error_line(const CLI::ParseError& e, int argc, char** argv) const;

  /// The checks the command parsed makes of its options before it reads or writes any file
  /// (the target, the combinations, the outputs' names); the first problem, or "" for none.
  [[nodiscard]] std::string check_without_files() const;

  [[nodiscard]] CLI::App& app() { return app_; }

  /// How `sweep` and `reproduce` start MPI under mpirun or with --mpi (main.cpp sets it when
  /// the program was built with MPI); without one they refuse and say how to get it.
  void set_cluster_factory(ClusterFactory factory) { cluster_factory_ = std::move(factory); }

 private:
  CLI::App app_;
  RunOptions run_opts_;
  RunOptions disassemble_opts_;
  FaultsCliOptions faults_opts_;
  DemoOptions demo_opts_;
  std::string check_file_;
  std::vector<std::string> plugin_files_;
  bool params_markdown_ = false;
  bool params_results_ = false;
  std::string params_algorithm_;
  ReproduceCliOptions reproduce_opts_;
  SweepCliOptions sweep_opts_;
  MergeCliOptions merge_opts_;
  ClusterFactory cluster_factory_;
  CLI::App* run_ = nullptr;
  CLI::App* disassemble_ = nullptr;
  CLI::App* faults_ = nullptr;
  CLI::App* demo_ = nullptr;
  CLI::App* check_ = nullptr;
  CLI::App* algorithms_ = nullptr;
  CLI::App* params_ = nullptr;
  CLI::App* reproduce_ = nullptr;
  CLI::App* sweep_ = nullptr;
  CLI::App* merge_ = nullptr;
  std::unique_ptr<RenderCommands> render_commands_;
};

}  // namespace swarmbuild::app
