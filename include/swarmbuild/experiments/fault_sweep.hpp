#pragma once
/// \file
/// How much of §8's robustness claim holds (`swarmbuild faults`): each fault of world/faults.hpp
/// swept over its rate on the 21 x 21 square and on a compound shape (§5.2), R runs a point,
/// through the sweep engine. Writes faults.csv (one row a run), summary.json (each point's
/// completion rate and mean completion time, with standard errors), manifest.json (conditions
/// and seeds, for --resume) and REPORT.md, which states the measured numbers beside §8's words.
/// The figures (one per fault) are drawn from faults.csv by scripts/plot_faults.py.

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "swarmbuild/shape/shape.hpp"
#include "swarmbuild/world/params.hpp"

namespace swarmbuild::experiments {

/// The conditions of a fault sweep (all but out, threads, resume and progress are recorded in
/// manifest.json, and --resume insists on the same).
struct FaultSweepOptions {
  std::string out;
  int runs = 200;
  int threads = 0;
  bool resume = false;
  bool progress = false;
  std::uint64_t seed = 1;
  std::string version;
  int robots = 10;
  int square = 21;
  /// The registered algorithm every run uses (Algorithm 2 by default). The run seeds do not
  /// depend on it, so another rule runs on the same seeds (paired with the default's runs).
  std::string algorithm = world::Params{}.algorithm;
  /// Its own parameters ("hesitant.p"; algorithms/parameters.hpp).
  world::AlgorithmParams algorithm_params;
};

/// One fault swept: its parameter, the rates and what a rate means.
struct FaultAxis {
  std::string name;   ///< the fault's name in faults.csv and the figure's file name
  std::string param;  ///< the run parameter it sets
  std::vector<double> rates;
};

/// The faults swept and their rates, in report order.
[[nodiscard]] const std::vector<FaultAxis>& fault_axes();

/// The compound shape of the sweep: the U of examples/shapes/u.txt (15 x 12, two arms, so its
/// upper rows hold two row segments each, §5.2), marker in its base.
[[nodiscard]] shape::Shape fault_sweep_compound();

/// Checks the algorithm and its parameters against every fault and target of the sweep: "" or the
/// problem in one line, naming the option ("--algorithm inert: cannot run the block_failure_rate
/// fault (...cannot replace a silent block...)"): a registered algorithm (the nearest named when
/// it is not), parameters of that algorithm only, and the capabilities the faults need
/// (sim::combination_problem: a rule that builds shapes for the compound target, one that repairs
/// for silent blocks).
[[nodiscard]] std::string fault_sweep_problem(const FaultSweepOptions& options);

/// The outcome: summary.json's content and the files written.
struct FaultSweepResult {
  nlohmann::json summary;
  std::vector<std::string> files;
};

/// Runs (or with resume completes) the sweep into options.out, which must exist. Throws
/// SweepError for a file problem or a resume under other conditions.
[[nodiscard]] FaultSweepResult run_fault_sweep(const FaultSweepOptions& options);

/// REPORT.md from a summary as run_fault_sweep makes it.
[[nodiscard]] std::string fault_report_markdown(const nlohmann::json& summary);

}  // namespace swarmbuild::experiments
