#pragma once
// The experiment commands: `reproduce` (every figure and table of §6), `faults` (§8's
// robustness, docs/faults.md) and `sweep` (a researcher's own grid from a TOML file). Each returns the exit status: 0
// done, 1 the data were written but a figure could not be drawn, 2 bad input.

#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>
#include <vector>

#include "cluster.hpp"
#include "swarmbuild/experiments/fault_sweep.hpp"
#include "swarmbuild/experiments/perimeter_distance.hpp"
#include "swarmbuild/experiments/reproduce.hpp"

namespace swarmbuild::app {

/// `reproduce`'s options: bound straight into the experiment's own options (whose defaults are
/// the only ones), plus what only the command line has.
struct ReproduceCliOptions {
  experiments::ReproduceOptions run;
  std::string dn_approach = experiments::to_string(experiments::Approach::line);
  std::string dn_target = "unbounded";
  std::string dn_fit_range;  ///< empty: the whole range
  std::string approach_cost = "counted";
  /// --param NAME.KEY=VALUE, in the order given: the roles' algorithms' own parameters.
  std::vector<std::string> param_assignments;
  bool quiet = false;
  bool no_plots = false;
  bool mpi = false;
  bool force = false;
};

struct SweepCliOptions {
  std::string config;
  std::string out;
  int threads = 0;
  bool resume = false;
  bool quiet = false;
  std::vector<std::string> set;
  /// --param NAME.KEY=VALUE: an algorithm's own parameter over the file, as --set takes it.
  std::vector<std::string> params;
  bool dry_run = false;
  bool force = false;
  std::string shard;
  bool mpi = false;
};

struct MergeCliOptions {
  std::string out;
  std::vector<std::string> shards;
  bool force = false;
};

/// `faults`' options: the sweep's own, plus what only the command line has.
struct FaultsCliOptions {
  experiments::FaultSweepOptions run;
  /// --param NAME.KEY=VALUE, in the order given: the algorithm's own parameters.
  std::vector<std::string> param_assignments;
  bool quiet = false;
  bool no_plots = false;
  bool force = false;
};

void add_reproduce_options(CLI::App& cmd, ReproduceCliOptions& o);
void add_faults_options(CLI::App& cmd, FaultsCliOptions& o);
int command_faults(const FaultsCliOptions& o);
void add_sweep_options(CLI::App& cmd, SweepCliOptions& o);
/// What `reproduce` refuses in its options before it starts (an unknown --dn-approach), or "".
[[nodiscard]] std::string reproduce_problem(const ReproduceCliOptions& o);
/// `reproduce`; under mpirun (or with --mpi) its runs go over the ranks `start_cluster` starts.
int command_reproduce(const ReproduceCliOptions& o, const ClusterFactory& start_cluster = {});
/// What `sweep` refuses in its options before it reads a file (a bad --shard), or "".
[[nodiscard]] std::string sweep_problem(const SweepCliOptions& o);
/// `sweep`; under mpirun (or with --mpi) its runs go over the ranks `start_cluster` starts.
int command_sweep(const SweepCliOptions& o, const ClusterFactory& start_cluster = {});
void add_merge_options(CLI::App& cmd, MergeCliOptions& o);
int command_merge(const MergeCliOptions& o);

}  // namespace swarmbuild::app
