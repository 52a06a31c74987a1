#include "swarmbuild/output/files.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>

namespace swarmbuild::output {

namespace fs = std::filesystem;

namespace {
fs::path folder_of(const std::string& path) {
  const fs::path parent = fs::path(path).parent_path();
  return parent.empty() ? fs::path(".") : parent;
}
}  // namespace

void check_writable(const std::string& path) {
  if (path == "-") return;
  if (path.empty()) throw OutputError("error: empty output file name");
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw OutputError(path + ": cannot write: is a directory");
  const fs::path dir = folder_of(path);
  if (!fs::is_directory(dir, ec))
    throw OutputError(path + ": cannot write: folder " + dir.string() + " does not exist");
  if (::access(dir.c_str(), W_OK) != 0) throw OutputError(path + ": cannot write: " + std::strerror(errno));
}

void write_file_atomic(const std::string& path, std::string_view content) {
  if (path == "-") {
    std::cout << content;
    std::cout.flush();
    return;
  }
  const std::string tmp = path + ".tmp-" + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw OutputError(path + ": cannot write: " + std::strerror(errno));
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.flush();
    if (!out) {
      std::remove(tmp.c_str());
      throw OutputError(path + ": cannot write: " + std::strerror(errno));
    }
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    std::remove(tmp.c_str());
    throw OutputError(path + ": cannot write: " + ec.message());
  }
}

}  // namespace swarmbuild::output
