#pragma once
// Private to reproduce*.cpp: the tables' row formats, and the summary and report built from
// the rows (which may have been read back from a resumed sweep, so everything is parsed from
// the CSV text).

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "swarmbuild/experiments/reproduce.hpp"
#include "swarmbuild/experiments/sweep.hpp"

namespace swarmbuild::experiments::detail {

inline constexpr const char* kDnHeader = "algorithm,run,n,d,width,height";
inline constexpr const char* kLargeNHeader = "algorithm,run,step,sites,attached,blocks";
inline constexpr const char* kRobotsHeader =
    "algorithm,robots,run,seed,steps,completed,gridlocked,blocks,robot_steps,give_ups,mean_d";
inline constexpr const char* kSitesHeader = "algorithm,robots,run,step,scaled_time,sites,sites_occupied,sites_segments";
inline constexpr const char* kSensitivityHeader = "variant,choice,claim,measured,paper,verdict,detail";

/// The roles of §6's comparison, by the names the CSVs, the summary and the seeds use.
inline constexpr const char* kInertRole = "inert";
inline constexpr const char* kCommunicativeRole = "communicative";

/// The algorithm that plays `role` (kInertRole or kCommunicativeRole).
[[nodiscard]] const std::string& role_algorithm(const ReproduceOptions& o, const std::string& role);
/// The values of o.algorithm_params that belong to `algorithm`.
[[nodiscard]] world::AlgorithmParams role_algorithm_params(const ReproduceOptions& o, const std::string& algorithm);
/// What is wrong with the roles' algorithms and parameters (reproduce_options_problem), or "".
[[nodiscard]] std::string roles_problem(const ReproduceOptions& o);
/// Adds the roles' algorithms and parameters that are not the defaults to the conditions `c`.
void roles_to_json(const ReproduceOptions& o, nlohmann::json& c);
/// REPORT.md's sentence on each role played by another algorithm (nothing for the defaults).
[[nodiscard]] std::string roles_markdown(const ReproduceOptions& o);

/// The rows of each table, in job order: dn, large_n, robots, sites, dn_approach (each job's
/// rows one string).
struct Rows {
  const std::vector<std::string>& dn;
  const std::vector<std::string>& large_n;
  const std::vector<std::string>& robots;
  const std::vector<std::string>& sites;
  const std::vector<std::string>& dn_approach;
};

/// Calls `f(fields)` for every row of `jobs`, the fields split by split_csv.
template <typename F>
void for_each_row(const std::vector<std::string>& jobs, F f) {
  std::string line;
  for (const std::string& rows : jobs) {
    std::size_t pos = 0;
    while (pos < rows.size()) {
      const std::size_t end = rows.find('\n', pos);
      line.assign(rows, pos, (end == std::string::npos ? rows.size() : end) - pos);
      f(split_csv(line));
      pos = end == std::string::npos ? rows.size() : end + 1;
    }
  }
}

/// Everything summary.json holds, computed from the rows.
[[nodiscard]] nlohmann::json summarise(const ReproduceOptions& o, const Rows& rows);

/// A sensitivity variant's summary: the default's `base`, with D(n) (without the bootstrap) and/or
/// Fig. 10 and 11 recomputed from `rows` under the variant's options `o`.
[[nodiscard]] nlohmann::json summarise_variant(const ReproduceOptions& o, const Rows& rows, const nlohmann::json& base,
                                               bool dn, bool square);

/// One claim of §6 with the measured value and the verdict by the rule stated beside it.
struct Claim {
  std::string what;
  std::string paper;
  std::string measured;
  bool reproduced = false;
  std::string why;
  /// The one number the verdict turns on most (sensitivity.csv's `measured`), and the paper's.
  double value = 0.0;
  std::string paper_value;
};

/// The 16 claims of §6, judged from the summary.
[[nodiscard]] std::vector<Claim> claims(const ReproduceOptions& o, const nlohmann::json& summary);

/// Fig. 10's trip as a table: mean D per algorithm and N, (D_inert + A)/(D_comm + A) and the
/// measured time ratio.
[[nodiscard]] std::string trip_table(const ReproduceOptions& o, const nlohmann::json& summary);

/// REPORT.md from the summary; `sensitivity` (markdown) is appended as its own section.
[[nodiscard]] std::string report_markdown(const ReproduceOptions& o, const nlohmann::json& summary,
                                          const std::string& sensitivity = {});

/// One variant's claims, for the sensitivity section.
struct VariantClaims {
  std::string choice;
  std::string name;
  std::vector<Claim> claims;
};

/// A variant's options: the default's with the variant applied.
[[nodiscard]] ReproduceOptions variant_options(const ReproduceOptions& o, const SensitivityVariant& v);
/// The folder of a variant's CSVs: OUT/sensitivity/NAME ('=' and ':' as '-', '+' as '.').
[[nodiscard]] std::string variant_dir(const ReproduceOptions& o, const SensitivityVariant& v);
/// Runs of each D(n) variant.
[[nodiscard]] int sensitivity_dn_runs(const ReproduceOptions& o);
/// sensitivity.csv: one row per variant and claim.
[[nodiscard]] std::string sensitivity_csv(const std::vector<VariantClaims>& variants);

/// REPORT.md's sensitivity section, from every variant's claims (the default's first).
[[nodiscard]] std::string sensitivity_markdown(const ReproduceOptions& o, const std::vector<VariantClaims>& variants,
                                               double wall_seconds, const std::string& free_trip = {});

}  // namespace swarmbuild::experiments::detail
