#pragma once
/// \file
/// A researcher's own sweep (`swarmbuild sweep CONFIG.toml`): any run parameter over a list of
/// values, times R runs. The TOML format (docs/reproduce.md, examples/sweeps/):
///
///     runs = 20                 # runs per grid point
///     seed = 1                  # base seed: each run's seed is run_seed(seed, "sweep", point, run)
///     series = false            # true: per-step data of every run beside results.csv
///     series_every = 1          # a series row every K steps (and at the last step)
///     pair = ["algorithm"]      # parameters left out of the seeds: their values share seeds
///     [target]                  # exactly one of: square = N, blocks = N, shape = "FILE"
///     square = 21
///     [params]                  # fixed run parameters (world::Params names)
///     algorithm = "hesitant"
///     [params.hesitant]         # an algorithm's own parameters (algorithms/parameters.hpp)
///     p = 0.5
///     [grid]                    # lists of values; the sweep is their Cartesian product
///     robots = [1, 5, 10]
///     "hesitant.p" = [0.1, 1.0] # an algorithm's own parameter, by its full name
///
/// A target key may also be swept in [grid]. A point holds the parameters of its own algorithm
/// only (a grid over algorithm = ["inert", "hesitant"] gives inert none of hesitant's); a
/// parameter of an algorithm no point runs is refused. Every problem is reported with the file, line and
/// column of the value at fault.

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "swarmbuild/experiments/sweep.hpp"
#include "swarmbuild/output/text.hpp"
#include "swarmbuild/world/scenario.hpp"

namespace swarmbuild::experiments {

/// A bad sweep config; what() is "FILE:LINE:COLUMN: message" (or "FILE: message"), one line
/// whatever the file holds (control characters escaped, output/text.hpp).
class ConfigError : public std::runtime_error {
 public:
  explicit ConfigError(const std::string& message) : std::runtime_error(output::one_line(message)) {}
};

/// One point of the grid: its scenario (seed 0; each run sets its own) and its grid values.
struct SweepPoint {
  /// The point's parameters (seed 0; each run sets its own) and target, which points that build
  /// the same target share (a large shape is held once, not once a point).
  world::Params params;
  std::shared_ptr<const shape::Shape> target;
  std::int64_t block_limit = 0;
  /// The point's scenario (a copy of the target: build it for a run, not for every point).
  [[nodiscard]] world::Scenario scenario() const;
  /// The grid's values at this point, in the grid's order, as CSV text.
  std::vector<std::string> values;
  /// Every parameter of the point, "key=value" joined by ';' in a fixed order.
  std::string canonical;
  /// `canonical` without the parameters of SweepConfig::pair: what each run's seed hashes, so
  /// points that differ only in paired parameters run on the same seeds.
  std::string seed_text;
  /// A name for the target ("square 21", "unbounded, 500 blocks", the shape file).
  std::string target_name;
};

struct SweepConfig {
  std::string file;
  int runs = 1;
  std::uint64_t seed = 1;
  /// Write each run's per-step data (experiments/series.hpp) as series-POINT-RUN.csv beside
  /// results.csv, a row every series_every steps.
  bool series = false;
  std::int64_t series_every = 1;
  /// The parameters left out of the seeds (`pair = [...]`, default ["algorithm"]): run
  /// parameters and algorithms' own "NAME.KEY" parameters, each at most once.
  std::vector<std::string> pair{"algorithm"};
  std::vector<std::string> grid_keys;
  std::vector<SweepPoint> points;
  /// The fully resolved config: every parameter at every point, defaults filled in.
  nlohmann::json resolved;
};

/// Reads a shape file for a target; returns false and sets `error` (one or more lines, each a
/// full message naming the file) when the shape cannot be built.
using ShapeLoader = std::function<bool(const std::string& path, shape::Shape& out, std::string& error)>;

/// What load_sweep_config does with the points' targets.
enum class SweepTargets {
  /// Build each target once, shared by every point that builds it: a config to run.
  build,
  /// Check every target as `build` does (a shape file is read and validated once), but keep none:
  /// every SweepPoint::target is null, so the config only lists its points (`sweep --dry-run`)
  /// in the memory of one target at a time, not of all of them.
  check_only,
};

/// Parses and checks a sweep config. Shape paths are relative to the config's folder.
/// `overrides` are `--set KEY=VALUE` texts applied over the file: runs, seed, a target key or a
/// parameter; a list value (`robots=[1,5]`) sweeps it, a single value fixes it. The file must be
/// a regular file of at most 64 MiB. Throws ConfigError.
[[nodiscard]] SweepConfig load_sweep_config(const std::string& path, const ShapeLoader& load_shape,
                                            const std::vector<std::string>& overrides = {},
                                            SweepTargets targets = SweepTargets::build);

/// The names of the parameters a config may set, in their canonical order.
[[nodiscard]] const std::vector<std::string>& sweep_parameter_names();

/// What is wrong with `name` as an entry of a config's `pair` list, or "": it must be a run
/// parameter (not the seed, nor a target) or an algorithm's parameter, "NAME.KEY" (letters,
/// digits, '_' and '-' either side of one dot; the parameter itself is not looked up).
[[nodiscard]] std::string pair_problem(const std::string& name);

}  // namespace swarmbuild::experiments

namespace swarmbuild::experiments {

/// The slice of a sweep one task of a job array runs (`sweep --shard I/K`, docs/cluster.md):
/// the runs whose place in sweep order (point * runs + run, from 0) is I - 1 modulo K, so that
/// every slice gets runs of every point.
struct Shard {
  /// The most slices (`--shard I/K`, a sweep.json's shard count): far more tasks than a job array
  /// needs; `merge` sizes its tables by K, so it refuses a larger count before sizing them.
  static constexpr int kMaxCount = 100'000;
  int index = 1;  ///< I, 1-based
  int count = 1;  ///< K
  /// False for a whole sweep (no --shard): its sweep.json records no shard.
  bool given = false;
  [[nodiscard]] bool holds(std::size_t place) const {
    return static_cast<int>(place % static_cast<std::size_t>(count)) == index - 1;
  }
};

/// Reads "I/K" (1 <= I <= K <= 100000) into `out`; returns "" or what is wrong with it.
[[nodiscard]] std::string parse_shard(const std::string& text, Shard& out);

/// The table of `cfg`'s runs (of `shard`'s slice) writing to `out`/results.csv: what
/// run_config_sweep runs, and what every rank of an MPI job builds alike. With `stop` (not
/// owned), a run ends at the step after it is set and its job throws SweepInterrupted, writing
/// nothing (SweepOptions::stop).
[[nodiscard]] Table config_sweep_table(const SweepConfig& cfg, const std::string& out, const Shard& shard = {},
                                       const std::atomic<bool>* stop = nullptr);

/// Runs every point of `cfg` `cfg.runs` times (or `shard`'s slice of those runs) into `out` (a
/// folder that exists): results.csv (one row a run, in sweep order; docs/reproduce.md), and
/// sweep.json beside it with the program's version, the fully resolved config, every run's
/// seed and the shard; with cfg.series, series-POINT-RUN.csv for every run too. Returns
/// results.csv's rows in job order, each ending in '\n' (the header is
/// sweep_header(cfg.grid_keys)). Throws SweepError.
std::vector<std::string> run_config_sweep(const SweepConfig& cfg, const std::string& out, const SweepOptions& options,
                                          const std::string& version, const Shard& shard = {});

/// "shard I/K" for a sweep.json's shard entry, "the whole sweep" for none.
[[nodiscard]] std::string shard_name(const nlohmann::json& shard);

/// Joins the folders of the K shards of one sweep into `out` (a folder that exists):
/// results.csv byte for byte what one process writes for the whole sweep, and its sweep.json.
/// Throws SweepError naming the shard folder at fault: one missing, duplicated, unfinished or
/// of another sweep (another config, seed or version), or an unreadable folder.
void merge_sweep_shards(const std::string& out, const std::vector<std::string>& shard_dirs);

/// The name of a run's series file in a sweep's folder: "series-POINT-RUN.csv" (both from 0, as
/// results.csv's point and run columns count them).
[[nodiscard]] std::string series_file_name(std::size_t point, int run);
/// The header of results.csv for a grid over `grid_keys`.
[[nodiscard]] std::string sweep_header(const std::vector<std::string>& grid_keys);

}  // namespace swarmbuild::experiments
