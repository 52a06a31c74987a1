// A config sweep: the jobs of a SweepConfig, run through the sweep engine.

#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>

#include <fmt/format.h>

#include "swarmbuild/algorithms/registry.hpp"
#include "swarmbuild/experiments/plugins.hpp"
#include "swarmbuild/experiments/run.hpp"
#include "swarmbuild/experiments/seeds.hpp"
#include "swarmbuild/experiments/series.hpp"
#include "swarmbuild/experiments/sweep.hpp"
#include "swarmbuild/experiments/sweep_config.hpp"
#include "swarmbuild/output/files.hpp"
#include "swarmbuild/sim/step.hpp"
#include "swarmbuild/version.hpp"
#include "text_files.hpp"

namespace swarmbuild::experiments {

std::string sweep_header(const std::vector<std::string>& grid_keys) {
  std::string h = "point";
  for (const std::string& k : grid_keys) h += "," + k;
  return h + ",run,seed,target," + result_csv_header();
}

std::string series_file_name(std::size_t point, int run) { return fmt::format("series-{}-{}.csv", point, run); }

std::string parse_shard(const std::string& text, Shard& out) {
  const std::size_t slash = text.find('/');
  const auto number = [](const std::string& digits, int& value) {
    if (digits.empty() || digits.size() > 9 || digits.find_first_not_of("0123456789") != std::string::npos)
      return false;
    value = std::stoi(digits);
    return true;
  };
  int i = 0;
  int k = 0;
  if (slash == std::string::npos || !number(text.substr(0, slash), i) || !number(text.substr(slash + 1), k))
    return "--shard: '" + text + "' is not I/K (the I-th of K slices, e.g. 2/8)";
  if (k < 1 || k > Shard::kMaxCount)
    return "--shard: '" + text + "': the number of slices K must be 1.." + std::to_string(Shard::kMaxCount);
  if (i < 1 || i > k) return "--shard: '" + text + "': the slice I must be 1.." + std::to_string(k) + " (1-based)";
  out = Shard{i, k, true};
  return {};
}

namespace {

/// Every run's seed, by point and run: the same for a whole sweep and for each of its shards.
nlohmann::json sweep_seeds(const SweepConfig& cfg) {
  nlohmann::json seeds = nlohmann::json::array();
  for (const SweepPoint& point : cfg.points) {
    nlohmann::json point_seeds = nlohmann::json::array();
    for (int r = 0; r < cfg.runs; ++r)
      point_seeds.push_back(run_seed(cfg.seed, "sweep", point.seed_text, static_cast<std::uint64_t>(r)));
    seeds.push_back(point_seeds);
  }
  return seeds;
}

/// Ends a run at the step after a sweep's stop flag is set (SweepOptions::stop).
class StopWhenAsked final : public sim::Observer {
 public:
  explicit StopWhenAsked(const std::atomic<bool>& stop) : stop_(stop) {}
  [[nodiscard]] std::string stop_reason(const Scenario& /*sc*/, const World& /*w*/) override {
    return stop_.load(std::memory_order_relaxed) ? "the sweep was stopped" : std::string();
  }

 private:
  const std::atomic<bool>& stop_;
};

}  // namespace

std::string shard_name(const nlohmann::json& shard) {
  if (!shard.is_object()) return "the whole sweep";
  return "shard " + shard.value("index", nlohmann::json()).dump() + "/" + shard.value("count", nlohmann::json()).dump();
}

Table config_sweep_table(const SweepConfig& cfg, const std::string& out, const Shard& shard,
                         const std::atomic<bool>* stop) {
  const std::string csv = (std::filesystem::path(out) / "results.csv").string();
  Table table{csv, sweep_header(cfg.grid_keys), cfg.grid_keys.size() + 2, {}};
  std::size_t place = 0;
  for (std::size_t p = 0; p < cfg.points.size(); ++p) {
    const SweepPoint& point = cfg.points[p];
    for (int r = 0; r < cfg.runs; ++r, ++place) {
      if (!shard.holds(place)) continue;
      std::string key = std::to_string(p);
      for (const std::string& v : point.values) key.append(",").append(csv_field(v));
      key.append(",").append(std::to_string(r));
      const std::uint64_t seed = run_seed(cfg.seed, "sweep", point.seed_text, static_cast<std::uint64_t>(r));
      Job j;
      j.key = key;
      j.expected_rows = 1;
      const std::int64_t goal = point.target && point.target->bounded() ? point.target->size() : point.block_limit;
      j.cost = static_cast<double>(std::max<std::int64_t>(1, goal)) *
               (algorithms::algorithm_named(point.params.algorithm).builds_shapes() ? 1.0 : 2.0);
      const std::string series_path =
          cfg.series ? (std::filesystem::path(out) / series_file_name(p, r)).string() : std::string();
      j.run = [&point, seed, key, series_path, every = cfg.series_every, stop] {
        world::Scenario sc = point.scenario();
        sc.params.seed = seed;
        world::World w = sim::make_world(sc);
        SeriesRecorder series(every);
        std::vector<sim::Observer*> observers;
        if (!series_path.empty()) observers.push_back(&series);
        std::optional<StopWhenAsked> stop_when_asked;
        if (stop != nullptr) observers.push_back(&stop_when_asked.emplace(*stop));
        const Summary s = experiments::run(sc, w, observers);
        // a run cut short by a stop is no result: nothing of it is written
        if (stop != nullptr && stop->load()) throw SweepInterrupted("sweep: stopped");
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
  }
  return table;
}

std::vector<std::string> run_config_sweep(const SweepConfig& cfg, const std::string& out, const SweepOptions& options,
                                          const std::string& version, const Shard& shard) {
  const std::string manifest_path = (std::filesystem::path(out) / "sweep.json").string();
  Table table = config_sweep_table(cfg, out, shard, options.stop);
  const nlohmann::json seeds = sweep_seeds(cfg);
  nlohmann::json manifest;
  manifest["program"] = "swarmbuild";
  manifest["version"] = version;
  // the commit the program was built from, as `run --json` records it (git_commit)
  manifest["git_commit"] = std::string(git_commit());
  manifest["config"] = cfg.resolved;
  manifest["seeds"] = seeds;
  manifest["seed_rule"] =
      "seeds[point][run] = run_seed(seed, \"sweep\", canonical parameters of the point but those in config.pair, "
      "run) (include/swarmbuild/experiments/seeds.hpp)";
  if (shard.given) manifest["shard"] = {{"index", shard.index}, {"count", shard.count}};
  // the plug-ins loaded, whose algorithms the runs may use (none: no key)
  record_plugins(manifest);
  // a resumed sweep must be the same sweep
  std::error_code ec;
  if (options.resume && std::filesystem::exists(manifest_path, ec)) {
    const std::string text = detail::read_bounded_text(manifest_path, detail::kMaxManifestBytes);
    nlohmann::json old;
    try {
      old = nlohmann::json::parse(text);
    } catch (const nlohmann::json::exception& e) {
      throw SweepError(manifest_path + ": not a swarmbuild sweep manifest: " + e.what());
    }
    if (!old.is_object()) throw SweepError(manifest_path + ": not a swarmbuild sweep manifest (not a JSON object)");
    // a sweep from before `pair` hashed the algorithm into its seeds: finished with those seeds
    // (pair = []) or not at all
    const bool before_pair = !old.contains("config") || !old["config"].is_object() || !old["config"].contains("pair");
    if (before_pair && old.value("seeds", nlohmann::json()) != manifest["seeds"])
      throw SweepError("--resume: " + out + " holds a sweep made by swarmbuild " +
                       old.value("version", nlohmann::json("?")).dump() +
                       ", whose seeds hashed every parameter; seeds now leave out the config's pair list (default "
                       "[\"algorithm\"]). Add pair = [] to the config to finish it with its own seeds, or use "
                       "another --out");
    if (old.value("seeds", nlohmann::json()) != manifest["seeds"] || !old.contains("config") ||
        old["config"].value("points", nlohmann::json()) != manifest["config"]["points"])
      throw SweepError("--resume: " + out +
                       " holds another sweep (its sweep.json differs from this config); use "
                       "another --out or run without --resume");
    if (old.value("plugins", nlohmann::json()) != manifest.value("plugins", nlohmann::json()))
      throw SweepError("--resume: " + out + " was run with other plug-ins (sweep.json's plugins: " +
                       old.value("plugins", nlohmann::json::array()).dump() + "; now " +
                       manifest.value("plugins", nlohmann::json::array()).dump() +
                       "); load the same ones, or use another --out");
    if (old.value("shard", nlohmann::json()) != manifest.value("shard", nlohmann::json()))
      throw SweepError("--resume: " + out + " holds " + shard_name(old.value("shard", nlohmann::json())) + ", not " +
                       shard_name(manifest.value("shard", nlohmann::json())) +
                       "; resume it with the same --shard, or use another --out");
  }
  // the manifest and a fresh results.csv together or neither (a resumed one keeps its rows)
  try {
    output::Transaction start;
    output::write_file_atomic(manifest_path, manifest.dump(2) + "\n");
    if (!options.resume || !std::filesystem::exists(table.path, ec))
      output::write_file_atomic(table.path, table.header + "\n");
    start.commit();
  } catch (const output::OutputError& e) {
    throw SweepError(e.what());
  }
  // and the finished results.csv with its manifest again, as one transaction
  SweepOptions with_manifest = options;
  with_manifest.with_tables.emplace_back(manifest_path, manifest.dump(2) + "\n");
  std::vector<Table> tables{std::move(table)};
  std::vector<TableRows> done = run_sweep(tables, with_manifest);
  return std::move(done.front().rows_by_job);
}

}  // namespace swarmbuild::experiments
