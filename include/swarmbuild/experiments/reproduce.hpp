#pragma once
/// \file
/// Every experiment of §6 in one sweep (`swarmbuild reproduce`): D(n) (Fig. 8), the large-N
/// limit (Fig. 9, Table 1), completion time against the number of robots (Fig. 10) and the
/// available sites over time (Fig. 11), written as tidy CSVs (docs/reproduce.md), a
/// summary.json and a REPORT.md that sets each of the paper's numbers and claims beside the
/// measured one. The figures are drawn from the CSVs by scripts/plot_reproduce.py.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "swarmbuild/experiments/perimeter_distance.hpp"
#include "swarmbuild/experiments/sweep.hpp"
#include "swarmbuild/world/params.hpp"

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
  /// The registered algorithm that plays each role of §6: Algorithm 1's (D(n), Fig. 9's, 10's and
  /// 11's inert curves) and Algorithm 2's. The CSVs, the summary's keys and the run seeds keep the
  /// role's name ("inert", "communicative"), so a substituted rule runs on the role's seeds.
  std::string inert_algorithm = "inert";
  std::string communicative_algorithm = "communicative";
  /// The algorithms' own parameters ("hesitant.p"), each applied to the runs of the algorithm it
  /// names, which must play a role (reproduce_options_problem).
  world::AlgorithmParams algorithm_params;
  // D(n), Fig. 8
  std::int64_t dn_max_blocks = 2000;
  double dn_radius = 1e6;
  Approach dn_approach = Approach::line;
  /// The other approach is measured too (dn_approach.csv), with at most this many runs.
  int dn_approach_runs = 20;
  /// The communicative structure's target (--dn-target; inert structures grow without bound).
  DnTarget dn_target;
  /// The D(n) exponent is fitted over n = dn_fit_min .. dn_fit_max (0: the largest n measured).
  std::int64_t dn_fit_min = 1;
  std::int64_t dn_fit_max = 0;
  /// The n the fit uses: every_n, or log (about 20 n a decade, so each decade weighs the same).
  std::string dn_sampling = "every_n";
  // completion time, Fig. 10, and sites, Fig. 11: the rules the paper leaves unstated, by the
  // run parameters' names (their defaults are the parameter table's)
  std::string approach_path = world::Params{}.approach_path;
  std::string give_up_rule = world::Params{}.give_up_rule;
  std::string inert_fence = world::Params{}.inert_fence;
  std::string reenter = world::Params{}.reenter;
  std::string update_order = world::Params{}.update_order;
  /// Fig. 10's approach cost: counted (false; the walk from the entry circle takes steps) or free.
  bool free_approach = false;
  /// What Fig. 11's claims count as an available site: granted, occupied or segments
  /// (SiteCounts; sites.csv holds all three).
  std::string sites_definition = "granted";
  /// Claim 8 ("more than twice as fast"): every_n (the ratio above 2 at every N) or mean_over_n
  /// (the mean of the ratios over N above 2).
  std::string claim8_reading = "every_n";
  /// Also run the sensitivity study (sensitivity.csv, REPORT.md's section; docs/reproduce.md).
  bool sensitivity = false;
  /// With sensitivity: at most this many runs for the D(n) variants (inert D(n) on the axis
  /// paths is quadratic in n).
  int sensitivity_dn_runs = 20;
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

/// One option of one unstated choice, run against the default (REPORT.md's sensitivity section).
struct SensitivityVariant {
  std::string choice;  ///< e.g. "dn_approach"
  std::string name;    ///< e.g. "dn_approach=axis_first" (the default's own option: "default")
  /// What it changes in the default's options.
  std::function<void(ReproduceOptions&)> apply;
  /// The experiments it reruns: D(n) for inert and/or communicative blocks, Fig. 10 and 11.
  bool dn_inert = false;
  bool dn_communicative = false;
  bool square = false;
};

/// The variants `reproduce --sensitivity` runs, in order: every choice's options one at a time,
/// then the combinations that matter, then the paper model (docs/reproduce.md).
[[nodiscard]] std::vector<SensitivityVariant> sensitivity_variants(const ReproduceOptions& base);

/// Checks the options a user gives beside the defaults; "" or the problem, naming the option
/// ("--dn-fit-range: ..."): each role's algorithm registered and able to do the role's jobs
/// (sim::combination_problem for each target the role builds), and every algorithm parameter one
/// of a role's algorithm.
[[nodiscard]] std::string reproduce_options_problem(const ReproduceOptions& options);

/// Reads --dn-fit-range's "A:B" (whole numbers, 1 <= A < B <= max_n) into a and b; "" or the
/// problem, naming the option.
[[nodiscard]] std::string parse_fit_range(const std::string& text, std::int64_t max_n, std::int64_t& a,
                                          std::int64_t& b);

/// "" or the problem with `name` as the algorithm of option `option` ("--inert-algorithm"): an
/// unregistered name, with the nearest registered one ("did you mean inert?").
[[nodiscard]] std::string role_algorithm_problem(const std::string& option, const std::string& name);

/// The conditions as recorded in manifest.json (the roles' algorithms and their parameters only
/// when not the defaults, so a default reproduction's files stay as they were).
[[nodiscard]] nlohmann::json conditions_json(const ReproduceOptions& options);

}  // namespace swarmbuild::experiments
