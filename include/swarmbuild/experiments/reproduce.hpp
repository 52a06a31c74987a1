#pragma once
/// \file
/// Every experiment of §6 in one sweep (`swarmbuild reproduce`): D(n) (Fig. 8), the large-N
/// limit (Fig. 9, Table 1), completion time against the number of robots (Fig. 10) and the
/// available sites over time (Fig. 11), written as tidy CSVs (docs/reproduce.md), a
/// summary.json and a REPORT.md that sets each of the paper's numbers and claims beside the
/// measured one. The figures are drawn from the CSVs by scripts/plot_reproduce.py.

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "swarmbuild/experiments/perimeter_distance.hpp"
#include "swarmbuild/experiments/sweep.hpp"

namespace swarmbuild::experiments {

/// The conditions of a reproduction. Everything but out, threads, resume, progress and executor is
/// recorded in manifest.json, and --resume insists on the same.
struct ReproduceOptions {
  std::string out;
  int runs = 100;
  int threads = 0;
  bool resume = false;
  bool progress = false;
  std::uint64_t seed = 1;
  /// The program's version, recorded beside the results.
  std::string version;
  // D(n), Fig. 8
  std::int64_t dn_max_blocks = 2000;
  double dn_radius = 1e6;
  Approach dn_approach = Approach::line;
  /// The other approach is measured too (dn_approach.csv), with at most this many runs.
  int dn_approach_runs = 20;
  // the large-N limit, Fig. 9: communicative growth up to large_n_max_blocks, inert growth (a
  // perimeter tour a step, so quadratic in size) up to large_n_inert_max_blocks; at most
  // large_n_runs runs, since the growth hardly depends on the seed (inert: not at all)
  std::int64_t large_n_max_blocks = 20000;
  std::int64_t large_n_inert_max_blocks = 4000;
  int large_n_runs = 10;
  // completion time, Fig. 10, and sites, Fig. 11
  int side = 21;
  std::vector<int> robot_counts = {1, 2, 3, 5, 7, 10, 15, 20, 30, 50, 70, 84, 100};
  std::vector<int> sites_robots = {5, 50};
  double give_up_steps = 50.0;
  std::int64_t stall_steps = 12000;
  /// Fig. 11 samples the sites every max(1, sites_scaled_every / N) steps (time scaled by N).
  std::int64_t sites_scaled_every = 50;
  /// Runs the jobs elsewhere: the ranks of an MPI job (not owned; null: threads here).
  JobExecutor* executor = nullptr;
};

/// The outcome: the summary written to summary.json, and the paths written.
struct ReproduceResult {
  nlohmann::json summary;
  std::vector<std::string> files;
};

/// Runs (or, with resume, completes) the reproduction into options.out, which must exist,
/// and writes the CSVs, manifest.json, summary.json and REPORT.md (not the figures).
/// Throws SweepError for a file problem or a resume that does not match.
[[nodiscard]] ReproduceResult reproduce(const ReproduceOptions& options);

/// The tables (files and runs) of a reproduction: what reproduce() runs, and what every rank
/// of an MPI job builds alike.
[[nodiscard]] std::vector<Table> reproduce_tables(const ReproduceOptions& options);

/// The conditions as recorded in manifest.json.
[[nodiscard]] nlohmann::json conditions_json(const ReproduceOptions& options);

}  // namespace swarmbuild::experiments
