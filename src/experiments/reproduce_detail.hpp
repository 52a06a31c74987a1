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
inline constexpr const char* kSitesHeader = "algorithm,robots,run,step,scaled_time,sites";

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

/// REPORT.md from the summary.
[[nodiscard]] std::string report_markdown(const ReproduceOptions& o, const nlohmann::json& summary);

}  // namespace swarmbuild::experiments::detail
