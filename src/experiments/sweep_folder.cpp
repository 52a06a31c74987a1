// The folder a sweep writes to (experiments/sweep_folder.hpp).

#include "swarmbuild/experiments/sweep_folder.hpp"

#include <cstdio>
#include <set>
#include <system_error>

namespace swarmbuild::experiments {

namespace fs = std::filesystem;

OutFile out_file(const fs::path& file) {
  std::error_code ec;
  const fs::file_status st = fs::status(file, ec);
  if (ec || !fs::exists(st)) return OutFile::free;
  if (!fs::is_regular_file(st)) return OutFile::strange;
  const std::uintmax_t size = fs::file_size(file, ec);
  return !ec && size > 0 ? OutFile::results : OutFile::free;
}

std::string sweep_folder_problem(const std::string& out, bool resume, bool force, const FolderOptionNames& names) {
  const fs::path csv = fs::path(out) / "results.csv";
  const OutFile there = out_file(csv);
  // (a resumed sweep reads it, and its reader says so)
  if (there == OutFile::strange && !resume)
    return names.out + ": " + csv.string() + ": cannot write: not a regular file";
  if (!resume && !force && there == OutFile::results)
    return names.out + ": " + out + " already holds a sweep's results (results.csv); " + names.resume +
           " finishes that sweep (same config), " + names.force + " replaces it";
  return {};
}

std::vector<fs::path> sweep_series_files(const std::string& out) {
  std::vector<fs::path> files;
  std::error_code ec;
  for (fs::directory_iterator it(out, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    int point = 0;
    int run = 0;
    char tail = 0;
    // exactly the names series_file_name gives, nothing that merely starts like one
    if (std::sscanf(name.c_str(), "series-%d-%d.cs%c", &point, &run, &tail) == 3 && tail == 'v' &&
        name == series_file_name(static_cast<std::size_t>(point), run) && it->is_regular_file(ec))
      files.push_back(it->path());
  }
  return files;
}

void remove_unwritten_series(const std::vector<fs::path>& old, const SweepConfig& cfg, const Shard& shard,
                             const std::string& out) {
  std::set<fs::path> written;
  if (cfg.series) {
    std::size_t place = 0;
    for (std::size_t p = 0; p < cfg.points.size(); ++p)
      for (int r = 0; r < cfg.runs; ++r, ++place)
        if (shard.holds(place)) written.insert(fs::path(out) / series_file_name(p, r));
  }
  std::error_code ec;
  for (const fs::path& f : old)
    if (written.count(f) == 0) fs::remove(f, ec);
}

}  // namespace swarmbuild::experiments
