#pragma once
/// \file
/// The folder a sweep writes to (`swarmbuild sweep --out DIR`, Python's `sweep(config, out=D)`):
/// another sweep's results there are not replaced without a word. Without resume or force, a
/// folder whose results.csv holds rows is refused; resume finishes that sweep (the same config,
/// checked against its sweep.json by run_config_sweep); force replaces it, and the series files of
/// the replaced sweep that the new one does not write go too.

#include <filesystem>
#include <string>
#include <vector>

#include "swarmbuild/experiments/sweep_config.hpp"

namespace swarmbuild::experiments {

/// What stands at a results file of an output folder: nothing (or an empty file), results, or
/// something that is not a regular file (a FIFO, a device, a folder), which neither resume nor
/// force may use (reading or writing it could wait for ever).
enum class OutFile { free, results, strange };
[[nodiscard]] OutFile out_file(const std::filesystem::path& file);

/// How the caller spells the folder and its two choices in messages: the CLI's options
/// (`--out`, `--resume`, `--force`) or Python's keywords (`out`, `resume=True`, `force=True`).
struct FolderOptionNames {
  std::string out = "--out";
  std::string resume = "--resume";
  std::string force = "--force";
};

/// What is wrong with sweeping into `out` with these choices, or "": its results.csv is not a
/// regular file (unless resuming, whose reader says so), or holds another sweep's results and
/// neither `resume` nor `force` is given. One line, naming the folder and both ways out.
[[nodiscard]] std::string sweep_folder_problem(const std::string& out, bool resume, bool force,
                                               const FolderOptionNames& names = {});

/// The per-run series files (series-P-R.csv, series_file_name) in `out`.
[[nodiscard]] std::vector<std::filesystem::path> sweep_series_files(const std::string& out);

/// Removes those of `old` (the series files of the sweep this one replaced, listed before it
/// ran) that `cfg`'s sweep (`shard`'s slice) did not write into `out`.
void remove_unwritten_series(const std::vector<std::filesystem::path>& old, const SweepConfig& cfg, const Shard& shard,
                             const std::string& out);

}  // namespace swarmbuild::experiments
