#pragma once
// Private to experiments/: the path of a file in an output folder, and a file's whole text within
// a bound, for the commands that read a folder of results back (sweep, merge, reproduce, faults).

#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>

#include "swarmbuild/experiments/sweep.hpp"
#include "swarmbuild/output/input_file.hpp"
#include "swarmbuild/output/text.hpp"

namespace swarmbuild::experiments::detail {

/// The most bytes of a results table read back (results.csv by `sweep --resume` and `merge`, the
/// tables of `reproduce --resume` and `faults --resume`; `merge` bounds its shards' tables
/// together by it, as their rows become one results.csv): a sweep's most runs (10,000,000) at
/// some 200 bytes a row. The rows are held a few times over (the text, the rows, the output), so
/// this keeps a command under some 8 GiB on the project's 24 GiB machine.
inline constexpr std::uint64_t kMaxResultsBytes = std::uint64_t{2} << 30;
/// The most bytes of a manifest read back (sweep.json by `sweep --resume` and `merge`,
/// manifest.json): the seeds of a sweep's most runs take some 300 MB and its most points some
/// 100 MB more; parsed JSON takes several times its text.
inline constexpr std::uint64_t kMaxManifestBytes = std::uint64_t{512} << 20;

/// `dir`/`name` as a string.
inline std::string path_in(const std::string& dir, const char* name) {
  return (std::filesystem::path(dir) / name).string();
}

/// The whole text of the regular file at `path`, at most `max_bytes` (output::read_input_file: a
/// FIFO or a device is refused, never waited on). Throws SweepError "PATH: what is wrong".
inline std::string read_bounded_text(const std::string& path, std::uint64_t max_bytes) {
  output::InputText in = output::read_input_file(path, max_bytes);
  if (!in.problem.empty()) throw SweepError(output::one_line(path) + ": " + in.problem);
  return std::move(in.text);
}

}  // namespace swarmbuild::experiments::detail
