// libFuzzer entry point for the sweep-config reader (`swarmbuild sweep CONFIG`, docs/reproduce.md)
// and the run-config reader (`swarmbuild run --config FILE`). The input up to its first NUL byte
// is the file; each NUL-separated piece after it is one `--set KEY=VALUE` override. Every input
// must either load or throw experiments::ConfigError, one line; anything else is a bug. Shape
// targets are not read from disk: any path loads as a small square, but one named *bad* fails.
//   build-fuzz/bin/sweep_config_fuzz -max_total_time=60 -rss_limit_mb=4096 -malloc_limit_mb=4096 \
//     build-fuzz/corpus/sweep_config examples/sweeps

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include "swarmbuild/experiments/run_config.hpp"
#include "swarmbuild/experiments/sweep_config.hpp"

namespace {

namespace ex = swarmbuild::experiments;

/// One temporary file per fuzzing process, rewritten for every input, removed when it exits.
struct TempFile {
  std::string path = "/tmp/swarmbuild_sweep_config_fuzz_XXXXXX";
  TempFile() {
    const int fd = ::mkstemp(path.data());
    if (fd < 0) std::abort();
    ::close(fd);
  }
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;
  ~TempFile() { ::unlink(path.c_str()); }
};

const std::string& temp_path() {
  static const TempFile file;
  return file.path;
}

bool load_shape(const std::string& path, swarmbuild::shape::Shape& out, std::string& error) {
  if (path.find("bad") != std::string::npos) {
    error = path + ": not a shape";
    return false;
  }
  out = swarmbuild::shape::Shape::square(3);
  return true;
}

/// The message is one line, unless it quotes a --set text that holds a newline itself (the CLI
/// escapes control characters when it prints).
void one_line(const std::exception& e, const std::vector<std::string>& overrides = {}) {
  for (const std::string& o : overrides)
    if (o.find('\n') != std::string::npos) return;
  if (std::string_view(e.what()).find('\n') != std::string_view::npos) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  const std::string_view file = bytes.substr(0, bytes.find('\0'));
  std::vector<std::string> overrides;
  for (std::size_t at = file.size(); at < bytes.size();) {
    const std::size_t next = std::min(bytes.find('\0', at + 1), bytes.size());
    overrides.emplace_back(bytes.substr(at + 1, next - at - 1));
    at = next;
  }

  std::FILE* f = std::fopen(temp_path().c_str(), "wb");
  if (f == nullptr) std::abort();
  if (!file.empty() && std::fwrite(file.data(), 1, file.size(), f) != file.size()) std::abort();
  std::fclose(f);

  // a sweep: the grid is within its bounds, and the resolved config is what sweep.json holds
  try {
    const ex::SweepConfig cfg = ex::load_sweep_config(temp_path(), load_shape, overrides);
    if (cfg.points.empty() || cfg.runs < 1) std::abort();
    if (static_cast<double>(cfg.points.size()) * cfg.runs > 10'000'000.0) std::abort();
    for (const ex::SweepPoint& p : cfg.points) {
      if (p.values.size() != cfg.grid_keys.size() || !p.target) std::abort();
      if (p.target_name.empty() || p.canonical.empty()) std::abort();
    }
    (void)cfg.resolved.dump();
  } catch (const ex::ConfigError& e) {
    one_line(e, overrides);
  }

  // the same file as a run config (TOML, or JSON when it starts with '{')
  try {
    const ex::RunConfig c = ex::load_run_config(temp_path());
    if (c.target.given() > 1) std::abort();
  } catch (const ex::ConfigError& e) {
    one_line(e);
  }
  return 0;
}
