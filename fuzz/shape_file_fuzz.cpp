// libFuzzer entry point for the shape-file loaders (docs/shape-files.md). Every input must either
// load or throw io::ShapeFileError; anything else (a crash, a sanitizer report, another exception)
// is a bug. Built by CMake with -DSWARMBUILD_FUZZ=ON (clang); run as docs/testing.md says:
//   build-fuzz/bin/shape_file_fuzz -max_total_time=60 -rss_limit_mb=4096 -malloc_limit_mb=4096 \
//     build-fuzz/corpus/shape examples/shapes

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "swarmbuild/io/shape_file.hpp"

namespace {

/// One temporary file per fuzzing process, rewritten for every input, removed when it exits.
struct TempFile {
  std::string path = "/tmp/swarmbuild_shape_file_fuzz_XXXXXX";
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

void check(const swarmbuild::io::LoadedShape& s) {
  // the loaded shape is always within the limits, so validation and rendering must succeed
  const std::vector<std::string> lines = swarmbuild::io::check_shape(s);
  if (!s.shape.contains(swarmbuild::lattice::Cell{0, 0})) std::abort();
  if (s.shape.size() < 1 || s.shape.size() > swarmbuild::shape::kMaxCells) std::abort();
  if (s.shape.size() <= 4096) (void)swarmbuild::io::to_text_grid(s.shape.cells());
  for (const std::string& line : lines)
    if (line.find('\n') != std::string::npos) std::abort();
}

template <typename F>
void run(F f) {
  try {
    check(f());
  } catch (const swarmbuild::io::ShapeFileError& e) {
    // the documented failure: one line, starting with the path
    if (std::string_view(e.what()).find('\n') != std::string_view::npos) std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);

  // through the file: format chosen by content, as a user's file would be
  std::FILE* f = std::fopen(temp_path().c_str(), "wb");
  if (f == nullptr) std::abort();
  if (size > 0 && std::fwrite(data, 1, size, f) != size) std::abort();
  std::fclose(f);
  run([] { return swarmbuild::io::load_shape_file(temp_path()); });

  // and each parser directly, whatever the content looks like
  run([&] { return swarmbuild::io::parse_text_grid(bytes, "fuzz.txt"); });
  run([&] { return swarmbuild::io::parse_rectangles(bytes, "fuzz.rects"); });
  run([&] { return swarmbuild::io::parse_png(bytes, "fuzz.png"); });
  return 0;
}
