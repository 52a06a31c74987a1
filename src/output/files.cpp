#include "swarmbuild/output/files.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <vector>

namespace swarmbuild::output {

namespace fs = std::filesystem;

namespace {

[[noreturn]] void fail(const std::string& path, const std::string& why) {
  throw OutputError(path + ": cannot write: " + why);
}

fs::path folder_of(const fs::path& path) {
  const fs::path parent = path.parent_path();
  return parent.empty() ? fs::path(".") : parent;
}

/// The file a write to `path` lands in: symbolic links followed (to a file that may not exist yet).
fs::path resolve(const std::string& path) {
  fs::path p(path);
  for (int hops = 0; hops < 40; ++hops) {
    std::error_code ec;
    if (!fs::is_symlink(fs::symlink_status(p, ec))) return p;
    const fs::path target = fs::read_symlink(p, ec);
    if (ec) return p;
    p = target.is_absolute() ? target : folder_of(p) / target;
  }
  fail(path, "too many levels of symbolic links");
}

/// What is at `p` now: nothing, a regular file (and its mode), a stream to write straight to,
/// or something that cannot be replaced.
enum class Kind { none, regular, stream, other };
Kind kind_of(const fs::path& p, mode_t& mode) {
  struct stat st {};
  if (::stat(p.c_str(), &st) != 0) return Kind::none;
  mode = st.st_mode & 07777;
  if (S_ISREG(st.st_mode)) return Kind::regular;
  if (S_ISCHR(st.st_mode) || S_ISFIFO(st.st_mode)) return Kind::stream;
  return Kind::other;
}

void close_checked(int fd, const std::string& path) {
  if (::close(fd) != 0) fail(path, std::strerror(errno));
}

thread_local Journal* current_journal = nullptr;

}  // namespace

Journal::Journal() : outer_(current_journal) { current_journal = this; }
Journal::~Journal() { current_journal = outer_; }

void Journal::note(const std::string& path) {
  if (current_journal != nullptr) current_journal->written_.push_back(path);
}

void Journal::rollback() {
  for (auto it = written_.rbegin(); it != written_.rend(); ++it) {
    mode_t mode = 0;
    const fs::path real = resolve(*it);
    if (kind_of(real, mode) == Kind::regular) ::unlink(real.c_str());
  }
  written_.clear();
}

void write_all(int fd, std::string_view content, const std::string& path) {
  std::size_t done = 0;
  while (done < content.size()) {
    const ssize_t n = ::write(fd, content.data() + done, content.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) fail(path, n < 0 ? std::strerror(errno) : "no space written");
    done += static_cast<std::size_t>(n);
  }
}

void check_distinct(const std::vector<std::pair<std::string, std::string>>& outputs) {
  std::vector<std::pair<std::string, fs::path>> seen;
  for (const auto& [option, path] : outputs) {
    if (path.empty() || path == "-") continue;
    std::error_code ec;
    const fs::path plain = fs::absolute(resolve(path), ec).lexically_normal();
    fs::path real = fs::weakly_canonical(plain, ec);
    if (ec) real = plain;
    for (const auto& [other, other_real] : seen)
      if (other_real == real) throw OutputError(option + ": " + path + " is also where " + other + " writes");
    seen.emplace_back(option, real);
  }
}

void check_writable(const std::string& path) {
  if (path == "-") return;
  if (path.empty()) fail(path, "empty file name");
  const fs::path real = resolve(path);
  mode_t mode = 0;
  const Kind kind = kind_of(real, mode);
  std::error_code ec;
  if (kind == Kind::other)
    fail(path, fs::is_directory(real, ec) ? "is a directory" : "not a regular file, a device or a FIFO");
  if (kind == Kind::stream) {
    if (::access(real.c_str(), W_OK) != 0) fail(path, std::strerror(errno));
    return;
  }
  const fs::path dir = folder_of(real);
  if (!fs::is_directory(dir, ec)) fail(path, "folder " + dir.string() + " does not exist");
  if (::access(dir.c_str(), W_OK) != 0) fail(path, std::strerror(errno));
}

TempFile::TempFile(const std::string& path, const std::string& suffix) : path_(path) {
  // a short name of our own, so that a long target name cannot make it too long
  const fs::path real = resolve(path);
  std::string name = (folder_of(real) / (".swarmbuild-XXXXXX" + suffix)).string();
  std::vector<char> buf(name.begin(), name.end());
  buf.push_back('\0');
  fd_ = ::mkostemps(buf.data(), static_cast<int>(suffix.size()), O_CLOEXEC);
  if (fd_ < 0) fail(path, std::strerror(errno));
  tmp_.assign(buf.data());
}

TempFile::~TempFile() {
  if (fd_ >= 0) ::close(fd_);
  if (!committed_ && !tmp_.empty()) ::unlink(tmp_.c_str());
}

void TempFile::commit() {
  const fs::path real = resolve(path_);
  mode_t mode = 0;
  const Kind kind = kind_of(real, mode);
  if (kind == Kind::other || kind == Kind::stream) fail(path_, "not a regular file");
  if (kind == Kind::none) {
    // what a new file would get: 0666 less the umask
    const mode_t mask = ::umask(0);
    ::umask(mask);
    mode = 0666 & ~mask;
  }
  if (::fchmod(fd_, mode) != 0) fail(path_, std::strerror(errno));
  const int fd = fd_;
  fd_ = -1;
  close_checked(fd, path_);
  if (::rename(tmp_.c_str(), real.c_str()) != 0) fail(path_, std::strerror(errno));
  committed_ = true;
  Journal::note(path_);
}

void write_file_atomic(const std::string& path, std::string_view content) {
  if (path == "-") {
    // after whatever the program printed through stdio, in order
    std::fflush(stdout);
    write_all(STDOUT_FILENO, content, "standard output");
    return;
  }
  if (path.empty()) fail(path, "empty file name");
  const fs::path real = resolve(path);
  mode_t mode = 0;
  switch (kind_of(real, mode)) {
    case Kind::stream: {
      // a device or a FIFO: write to it, never replace it
      const int fd = ::open(real.c_str(), O_WRONLY | O_NOCTTY | O_CLOEXEC);
      if (fd < 0) fail(path, std::strerror(errno));
      try {
        write_all(fd, content, path);
      } catch (...) {
        ::close(fd);
        throw;
      }
      close_checked(fd, path);
      return;
    }
    case Kind::other:
      fail(path, "not a regular file, a device or a FIFO");
    case Kind::none:
    case Kind::regular:
      break;
  }
  TempFile tmp(path, "");
  write_all(tmp.fd(), content, path);
  tmp.commit();
}

}  // namespace swarmbuild::output
