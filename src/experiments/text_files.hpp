#pragma once
// Private to experiments/: the path of a file in an output folder, and a file's whole text, for
// the commands that write a folder of results and read their own manifest back (reproduce, faults).

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace swarmbuild::experiments::detail {

/// `dir`/`name` as a string.
inline std::string path_in(const std::string& dir, const char* name) {
  return (std::filesystem::path(dir) / name).string();
}

/// The whole content of the file at `path` ("" when it cannot be read).
inline std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace swarmbuild::experiments::detail
