// A config sweep: the jobs of a SweepConfig, run through the sweep engine.

#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "swarmbuild/algorithms/registry.hpp"
#include "swarmbuild/experiments/run.hpp"
#include "swarmbuild/experiments/seeds.hpp"
#include "swarmbuild/experiments/series.hpp"
#include "swarmbuild/experiments/sweep.hpp"
#include "swarmbuild/experiments/sweep_config.hpp"
#include "swarmbuild/output/files.hpp"
#include "swarmbuild/sim/step.hpp"

namespace swarmbuild::experiments {

std::string sweep_header(const std::vector<std::string>& grid_keys) {
  std::string h = "point";
  for (const std::string& k : grid_keys) h += "," + k;
  return h + ",run,seed,target," + result_csv_header();
}

std::string series_file_name(std::size_t point, int run) { return fmt::format("series-{}-{}.csv", point, run); }

std::vector<std::string> run_config_sweep(const SweepConfig& cfg, const std::string& out, const SweepOptions& options,
                                          const std::string& version) {
  const std::string csv = (std::filesystem::path(out) / "results.csv").string();
  const std::string manifest_path = (std::filesystem::path(out) / "sweep.json").string();
  Table table{csv, sweep_header(cfg.grid_keys), cfg.grid_keys.size() + 2, {}};
  nlohmann::json seeds = nlohmann::json::array();
  for (std::size_t p = 0; p < cfg.points.size(); ++p) {
    const SweepPoint& point = cfg.points[p];
    nlohmann::json point_seeds = nlohmann::json::array();
    for (int r = 0; r < cfg.runs; ++r) {
      std::string key = std::to_string(p);
      for (const std::string& v : point.values) key.append(",").append(csv_field(v));
      key.append(",").append(std::to_string(r));
      const std::uint64_t seed = run_seed(cfg.seed, "sweep", point.canonical, static_cast<std::uint64_t>(r));
      point_seeds.push_back(seed);
      Job j;
      j.key = key;
      j.expected_rows = 1;
      const std::int64_t goal = point.target && point.target->bounded() ? point.target->size() : point.block_limit;
      j.cost = static_cast<double>(std::max<std::int64_t>(1, goal)) *
               (algorithms::algorithm_named(point.params.algorithm).builds_shapes() ? 1.0 : 2.0);
      const std::string series_path =
          cfg.series ? (std::filesystem::path(out) / series_file_name(p, r)).string() : std::string();
      j.run = [&point, seed, key, series_path, every = cfg.series_every] {
        world::Scenario sc = point.scenario();
        sc.params.seed = seed;
        world::World w = sim::make_world(sc);
        SeriesRecorder series(every);
        std::vector<sim::Observer*> observers;
        if (!series_path.empty()) observers.push_back(&series);
        const Summary s = experiments::run(sc, w, observers);
        if (!series_path.empty()) {
          try {
            output::write_file_atomic(series_path, series_csv(series.rows()));
          } catch (const output::OutputError& e) {
            throw SweepError(e.what());
          }
        }
        return fmt::format("{},{},{},{}\n", key, seed, csv_field(point.target_name), result_csv(s));
      };
      table.jobs.push_back(std::move(j));
    }
    seeds.push_back(point_seeds);
  }
  nlohmann::json manifest;
  manifest["program"] = "swarmbuild";
  manifest["version"] = version;
  manifest["config"] = cfg.resolved;
  manifest["seeds"] = seeds;
  manifest["seed_rule"] =
      "seeds[point][run] = run_seed(seed, \"sweep\", canonical parameters of the point, run) "
      "(include/swarmbuild/experiments/seeds.hpp)";
  // a resumed sweep must be the same sweep
  std::error_code ec;
  if (options.resume && std::filesystem::exists(manifest_path, ec)) {
    std::ifstream in(manifest_path);
    std::ostringstream ss;
    ss << in.rdbuf();
    nlohmann::json old;
    try {
      old = nlohmann::json::parse(ss.str());
    } catch (const nlohmann::json::exception& e) {
      throw SweepError(manifest_path + ": not a swarmbuild sweep manifest: " + e.what());
    }
    if (old.value("seeds", nlohmann::json()) != manifest["seeds"] ||
        old["config"].value("points", nlohmann::json()) != manifest["config"]["points"])
      throw SweepError("--resume: " + out +
                       " holds another sweep (its sweep.json differs from this config); use "
                       "another --out or run without --resume");
  }
  try {
    output::write_file_atomic(manifest_path, manifest.dump(2) + "\n");
  } catch (const output::OutputError& e) {
    throw SweepError(e.what());
  }
  std::vector<Table> tables{std::move(table)};
  std::vector<TableRows> done = run_sweep(tables, options);
  return std::move(done.front().rows_by_job);
}

}  // namespace swarmbuild::experiments
