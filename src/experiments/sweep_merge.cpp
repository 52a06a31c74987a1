// `swarmbuild merge OUT SHARD_DIR...`: the K shards of one sweep (`sweep --shard I/K`) joined
// into the results.csv and sweep.json one process writes for the whole sweep.

#include <cstdint>
#include <filesystem>
#include <map>
#include <set>
#include <utility>

#include <nlohmann/json.hpp>

#include "swarmbuild/experiments/sweep.hpp"
#include "swarmbuild/experiments/sweep_config.hpp"
#include "swarmbuild/output/files.hpp"
#include "swarmbuild/output/input_file.hpp"
#include "text_files.hpp"

namespace swarmbuild::experiments {

namespace {

namespace fs = std::filesystem;

/// The text of `dir`/`name`: a regular file of at most `max_bytes` (a FIFO or a device is refused,
/// never waited on).
std::string read_text(const std::string& dir, const char* name, std::uint64_t max_bytes) {
  output::InputText in = output::read_input_file((fs::path(dir) / name).string(), max_bytes);
  // "DIR: cannot read NAME: why", or "DIR: NAME: file is larger than ..."
  const std::string cannot = "cannot read: ";
  if (in.problem.rfind(cannot, 0) == 0)
    throw SweepError("merge: " + dir + ": cannot read " + name + ": " + in.problem.substr(cannot.size()));
  if (!in.problem.empty()) throw SweepError("merge: " + dir + ": " + name + ": " + in.problem);
  return std::move(in.text);
}

/// One shard folder: its manifest (without the shard entry), its place and its rows.
struct ShardDir {
  std::string dir;
  nlohmann::json manifest;
  int index = 0;
  int count = 0;
  std::string header;
  std::vector<std::string> rows;
};

/// Reads the shard folder `dir`; its results.csv may hold at most `results_left` bytes, which it
/// takes from.
ShardDir read_shard(const std::string& dir, std::uint64_t& results_left) {
  ShardDir s;
  s.dir = dir;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw SweepError("merge: " + dir + ": not a folder");
  const std::string text = read_text(dir, "sweep.json", detail::kMaxManifestBytes);
  try {
    s.manifest = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception&) {
    throw SweepError("merge: " + dir + ": sweep.json is not a swarmbuild sweep manifest");
  }
  if (!s.manifest.is_object() || !s.manifest.contains("seeds") || !s.manifest["seeds"].is_array())
    throw SweepError("merge: " + dir + ": sweep.json is not a swarmbuild sweep manifest");
  const nlohmann::json shard = s.manifest.value("shard", nlohmann::json());
  if (!shard.is_object())
    throw SweepError("merge: " + dir + " holds a whole sweep, not a shard of one (it was run without --shard)");
  const nlohmann::json index = shard.value("index", nlohmann::json());
  const nlohmann::json count = shard.value("count", nlohmann::json());
  // a count within --shard's bound, before any table is sized by it
  if (!index.is_number_integer() || !count.is_number_integer() || count.get<std::int64_t>() < 1 ||
      count.get<std::int64_t>() > Shard::kMaxCount || index.get<std::int64_t>() < 1 ||
      index.get<std::int64_t>() > count.get<std::int64_t>())
    throw SweepError("merge: " + dir +
                     ": sweep.json's shard is not I/K with 1 <= I <= K <= " + std::to_string(Shard::kMaxCount));
  s.index = static_cast<int>(index.get<std::int64_t>());
  s.count = static_cast<int>(count.get<std::int64_t>());
  s.manifest.erase("shard");
  // each within the bound of one results.csv, and all of them together too (looked at first
  // from its size, then from what was read)
  const auto too_much = [&] {
    return SweepError("merge: " + dir + ": results.csv: the shards' results.csv hold more than " +
                      std::to_string(detail::kMaxResultsBytes) + " bytes together, the limit of one results.csv");
  };
  std::error_code size_ec;
  if (const std::uintmax_t size = fs::file_size(fs::path(dir) / "results.csv", size_ec);
      !size_ec && size <= detail::kMaxResultsBytes && size > results_left)
    throw too_much();
  const std::string csv = read_text(dir, "results.csv", detail::kMaxResultsBytes);
  if (csv.size() > results_left) throw too_much();
  results_left -= csv.size();
  const std::size_t header_end = csv.find('\n');
  if (header_end == std::string::npos)
    throw SweepError("merge: " + dir + " (" + shard_name(shard) + ") has no results yet; run it with --resume");
  s.header = csv.substr(0, header_end);
  s.rows = csv_records(csv, header_end + 1);
  return s;
}

/// A manifest without the name its config was given by (`config.file`): shards of one config
/// named by two paths (cfg.toml and ../sweeps/cfg.toml, from two folders) are of one sweep, as
/// what the config says (its points, every parameter of each, the seeds) is the same.
nlohmann::json without_config_name(nlohmann::json manifest) {
  if (manifest.contains("config") && manifest["config"].is_object()) manifest["config"].erase("file");
  return manifest;
}

/// The first top-level key in which two manifests differ, for the message.
std::string first_difference(const nlohmann::json& a, const nlohmann::json& b) {
  for (auto it = a.begin(); it != a.end(); ++it)
    if (!b.contains(it.key()) || b[it.key()] != it.value()) return it.key();
  for (auto it = b.begin(); it != b.end(); ++it)
    if (!a.contains(it.key())) return it.key();
  return "?";
}

/// The column `name` of `header`, or throws.
std::size_t column(const std::vector<std::string>& header, const std::string& name, const std::string& dir) {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return i;
  throw SweepError("merge: " + dir + ": results.csv has no '" + name + "' column");
}

}  // namespace

void merge_sweep_shards(const std::string& out, const std::vector<std::string>& shard_dirs) {
  if (shard_dirs.empty()) throw SweepError("merge: no shard folders given");
  std::vector<ShardDir> shards;
  shards.reserve(shard_dirs.size());
  // the shards' results become one results.csv: bounded together as one
  std::uint64_t results_left = detail::kMaxResultsBytes;
  nlohmann::json sweep;
  for (const std::string& dir : shard_dirs) {
    shards.push_back(read_shard(dir, results_left));
    // one sweep: the same manifest (config, seeds, version) everywhere; only the first is kept
    ShardDir& s = shards.back();
    if (shards.size() == 1) {
      sweep = without_config_name(s.manifest);
      continue;
    }
    const nlohmann::json b = without_config_name(s.manifest);
    if (b != sweep)
      throw SweepError("merge: " + s.dir + " is a shard of another sweep than " + shards.front().dir +
                       " (their sweep.json differ in '" + first_difference(sweep, b) + "')");
    s.manifest = nullptr;
  }
  // one sweep: the same K everywhere
  const ShardDir& first = shards.front();
  for (const ShardDir& s : shards) {
    if (s.count != first.count)
      throw SweepError("merge: " + s.dir + " is shard " + std::to_string(s.index) + "/" + std::to_string(s.count) +
                       " but " + first.dir + " is shard " + std::to_string(first.index) + "/" +
                       std::to_string(first.count) + ": the shards of one merge are cut the same way");
    if (s.header != first.header)
      throw SweepError("merge: " + s.dir + ": results.csv's header differs from " + first.dir + "'s");
  }
  // each of the K shards once: with fewer folders than K, one is missing (found without a table of K)
  const int k = first.count;
  if (shards.size() < static_cast<std::size_t>(k)) {
    std::set<int> given;
    for (const ShardDir& s : shards) given.insert(s.index);
    int missing = 1;
    while (given.count(missing) != 0) ++missing;
    throw SweepError("merge: shard " + std::to_string(missing) + "/" + std::to_string(k) +
                     " is missing (give the folders of all " + std::to_string(k) + " shards)");
  }
  std::vector<const ShardDir*> by_index(static_cast<std::size_t>(k) + 1, nullptr);
  for (const ShardDir& s : shards) {
    const ShardDir*& slot = by_index[static_cast<std::size_t>(s.index)];
    if (slot != nullptr)
      throw SweepError("merge: " + slot->dir + " and " + s.dir + " are both shard " + std::to_string(s.index) + "/" +
                       std::to_string(k));
    slot = &s;
  }
  for (int i = 1; i <= k; ++i)
    if (by_index[static_cast<std::size_t>(i)] == nullptr)
      throw SweepError("merge: shard " + std::to_string(i) + "/" + std::to_string(k) +
                       " is missing (give the folders of all " + std::to_string(k) + " shards)");
  // every run of the sweep, in sweep order, found in the shard that holds it
  const std::vector<std::string> names = split_csv(first.header);
  const std::size_t point_col = column(names, "point", first.dir);
  const std::size_t run_col = column(names, "run", first.dir);
  const std::size_t seed_col = column(names, "seed", first.dir);
  const nlohmann::json& seeds = first.manifest["seeds"];
  std::vector<std::map<std::pair<std::string, std::string>, const std::string*>> rows_of(by_index.size());
  for (int i = 1; i <= k; ++i) {
    const ShardDir& s = *by_index[static_cast<std::size_t>(i)];
    for (const std::string& row : s.rows) {
      const std::vector<std::string> f = split_csv(row);
      if (f.size() != names.size())
        throw SweepError("merge: " + s.dir + ": results.csv has a row of " + std::to_string(f.size()) +
                         " fields under a header of " + std::to_string(names.size()));
      rows_of[static_cast<std::size_t>(i)][{f[point_col], f[run_col]}] = &row;
    }
  }
  std::string content = first.header + "\n";
  std::size_t place = 0;
  std::vector<std::size_t> found(by_index.size(), 0);
  std::vector<std::size_t> expected(by_index.size(), 0);
  for (std::size_t p = 0; p < seeds.size(); ++p) {
    if (!seeds[p].is_array()) throw SweepError("merge: " + first.dir + ": sweep.json's seeds are not a list of lists");
    for (std::size_t r = 0; r < seeds[p].size(); ++r, ++place) {
      const auto i = static_cast<std::size_t>(place % static_cast<std::size_t>(k)) + 1;
      ++expected[i];
      const auto& rows = rows_of[i];
      const auto it = rows.find({std::to_string(p), std::to_string(r)});
      if (it == rows.end()) continue;
      if (split_csv(*it->second)[seed_col] != seeds[p][r].dump())
        throw SweepError("merge: " + by_index[i]->dir + ": the row of point " + std::to_string(p) + ", run " +
                         std::to_string(r) + " has another seed than its sweep.json");
      ++found[i];
      content += *it->second;
      content += '\n';
    }
  }
  for (std::size_t i = 1; i < by_index.size(); ++i) {
    if (found[i] < expected[i])
      throw SweepError("merge: " + by_index[i]->dir + " (shard " + std::to_string(i) + "/" + std::to_string(k) +
                       ") is unfinished: " + std::to_string(found[i]) + " of its " + std::to_string(expected[i]) +
                       " runs recorded; finish it with sweep --shard " + std::to_string(i) + "/" + std::to_string(k) +
                       " --resume");
    if (rows_of[i].size() != found[i] || by_index[i]->rows.size() != found[i])
      throw SweepError("merge: " + by_index[i]->dir + " (shard " + std::to_string(i) + "/" + std::to_string(k) +
                       ") holds rows that are not runs of its slice");
  }
  // both files or neither
  try {
    output::Transaction outputs;
    output::write_file_atomic((fs::path(out) / "results.csv").string(), content);
    output::write_file_atomic((fs::path(out) / "sweep.json").string(), first.manifest.dump(2) + "\n");
    outputs.commit();
  } catch (const output::OutputError& e) {
    throw SweepError(e.what());
  }
}

}  // namespace swarmbuild::experiments
