#include "swarmbuild/output/files.hpp"

#include <fcntl.h>
#include <pthread.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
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

/// N when `p` names this process's descriptor N (/dev/stdout, /dev/fd/N, /proc/self/fd/N, ...),
/// else -1: such a name is a link the kernel makes, and what it points to is not a file to replace.
int descriptor_named(const fs::path& p) {
  std::error_code ec;
  const std::string s = fs::absolute(p, ec).lexically_normal().string();
  if (s == "/dev/stdin") return 0;
  if (s == "/dev/stdout") return 1;
  if (s == "/dev/stderr") return 2;
  const std::string pid = std::to_string(::getpid());
  for (const std::string& prefix :
       std::vector<std::string>{"/dev/fd/", "/proc/self/fd/", "/proc/thread-self/fd/", "/proc/" + pid + "/fd/"}) {
    if (s.size() <= prefix.size() || s.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string digits = s.substr(prefix.size());
    if (digits.size() > 9 || digits.find_first_not_of("0123456789") != std::string::npos) return -1;
    return std::stoi(digits);
  }
  return -1;
}

/// Where a write to `path` lands: the file (symbolic links followed, to a file that may not
/// exist yet), or one of the process's own descriptors.
struct Resolved {
  fs::path real;
  int fd = -1;
};

Resolved resolve(const std::string& path) {
  fs::path p(path);
  for (int hops = 0; hops < 40; ++hops) {
    if (const int fd = descriptor_named(p); fd >= 0) return {p, fd};
    std::error_code ec;
    if (!fs::is_symlink(fs::symlink_status(p, ec))) {
      // a file standard output or standard error already goes to (`>> log.txt`) is theirs
      struct stat st {};
      if (::stat(p.c_str(), &st) == 0 && S_ISREG(st.st_mode))
        for (const int fd : {STDOUT_FILENO, STDERR_FILENO}) {
          struct stat own {};
          if (::fstat(fd, &own) == 0 && own.st_dev == st.st_dev && own.st_ino == st.st_ino) return {p, fd};
        }
      return {p, -1};
    }
    const fs::path target = fs::read_symlink(p, ec);
    if (ec) return {p, -1};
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

/// An output at `real` is a stream to write straight to (a device, a FIFO); false for a regular
/// file or none yet, which is replaced; anything else cannot be written (throws, naming `path`).
bool is_stream(const fs::path& real, const std::string& path) {
  mode_t mode = 0;
  const Kind kind = kind_of(real, mode);
  if (kind == Kind::other) fail(path, "not a regular file, a device or a FIFO");
  return kind == Kind::stream;
}

void close_checked(int fd, const std::string& path) {
  if (::close(fd) != 0) fail(path, std::strerror(errno));
}

/// Writes `content` to the process's own descriptor `fd`, after what stdio holds for it.
void write_descriptor(int fd, std::string_view content, const std::string& path) {
  if (::fcntl(fd, F_GETFD) < 0) fail(path, "descriptor " + std::to_string(fd) + " is not open");
  if (fd == STDOUT_FILENO) std::fflush(stdout);
  if (fd == STDERR_FILENO) std::fflush(stderr);
  write_all(fd, content, path == "-" ? "standard output" : path);
}

/// Writes `content` to the device or FIFO `real`, never replacing it.
void write_stream(const fs::path& real, std::string_view content, const std::string& path) {
  const int fd = ::open(real.c_str(), O_WRONLY | O_NOCTTY | O_CLOEXEC);
  if (fd < 0) fail(path, std::strerror(errno));
  try {
    write_all(fd, content, path);
  } catch (...) {
    ::close(fd);
    throw;
  }
  close_checked(fd, path);
}

// --- the temporaries a signal handler removes -------------------------------------------------
// A fixed table of names, so that the handler reads it without locks or allocation; a name is
// freed only while no handler runs (a dying process leaks it instead).
constexpr std::size_t kSlots = 4096;
std::atomic<char*> temp_names[kSlots];
std::atomic<bool> dying{false};
std::atomic<bool> committing{false};
std::atomic<int> pending_signal{0};
constexpr int kCleanupSignals[] = {SIGHUP, SIGINT, SIGTERM, SIGPIPE};

int register_temp(const std::string& name) {
  char* copy = ::strdup(name.c_str());
  if (copy == nullptr) return -1;
  for (std::size_t i = 0; i < kSlots; ++i) {
    char* expected = nullptr;
    if (temp_names[i].compare_exchange_strong(expected, copy)) return static_cast<int>(i);
  }
  std::free(copy);
  return -1;
}

void unregister_temp(int slot) {
  if (slot < 0) return;
  char* name = temp_names[static_cast<std::size_t>(slot)].exchange(nullptr);
  if (!dying.load()) std::free(name);
}

[[noreturn]] void die_of(int signo) {
  dying.store(true);
  for (std::atomic<char*>& slot : temp_names)
    if (const char* name = slot.load()) ::unlink(name);
  struct sigaction dfl {};
  dfl.sa_handler = SIG_DFL;
  sigemptyset(&dfl.sa_mask);
  ::sigaction(signo, &dfl, nullptr);
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, signo);
  ::pthread_sigmask(SIG_UNBLOCK, &set, nullptr);
  ::raise(signo);
  ::_exit(128 + signo);
}

extern "C" void cleanup_on_signal(int signo) {
  if (committing.load()) {
    // the renames finish as a group; the committing thread raises it again when done
    pending_signal.store(signo);
    if (committing.load() || pending_signal.exchange(0) == 0) return;
  }
  die_of(signo);
}

/// Holds the cleanup signals off this thread (and defers them on others) while it lives, then
/// raises the one that came meanwhile.
class CommitGuard {
 public:
  CommitGuard() {
    sigset_t set;
    sigemptyset(&set);
    for (const int s : kCleanupSignals) sigaddset(&set, s);
    ::pthread_sigmask(SIG_BLOCK, &set, &old_);
    committing.store(true);
  }
  ~CommitGuard() {
    committing.store(false);
    if (const int signo = pending_signal.exchange(0); signo != 0) ::raise(signo);
    ::pthread_sigmask(SIG_SETMASK, &old_, nullptr);
  }
  CommitGuard(const CommitGuard&) = delete;
  CommitGuard& operator=(const CommitGuard&) = delete;

 private:
  sigset_t old_{};
};

/// Creates an exclusive temporary beside `real` (a short name of our own, so that a long target
/// name cannot make it too long); returns its descriptor and fills `name` and `slot`.
int make_temp(const fs::path& real, const std::string& suffix, const std::string& path, std::string& name, int& slot) {
  const std::string pattern = (folder_of(real) / (".swarmbuild-XXXXXX" + suffix)).string();
  std::vector<char> buf(pattern.begin(), pattern.end());
  buf.push_back('\0');
  // no signal between the file's creation and its entry in the table
  sigset_t set;
  sigset_t old;
  sigemptyset(&set);
  for (const int s : kCleanupSignals) sigaddset(&set, s);
  ::pthread_sigmask(SIG_BLOCK, &set, &old);
  const int fd = ::mkostemps(buf.data(), static_cast<int>(suffix.size()), O_CLOEXEC);
  const int err = errno;
  if (fd >= 0) {
    name.assign(buf.data());
    slot = register_temp(name);
  }
  ::pthread_sigmask(SIG_SETMASK, &old, nullptr);
  if (fd < 0) fail(path, std::strerror(err));
  return fd;
}

/// Gives the finished temporary `fd` what the target has (its mode; its owner and group when
/// running as root, its group when we may) or what a new file gets, and closes it.
void finish_temp(int fd, const fs::path& real, const std::string& path) {
  struct stat st {};
  mode_t mode = 0;
  if (::stat(real.c_str(), &st) == 0) {
    if (!S_ISREG(st.st_mode)) fail(path, "not a regular file");
    mode = st.st_mode & 07777;
    if (::geteuid() == 0) {
      if ((st.st_uid != ::geteuid() || st.st_gid != ::getegid()) && ::fchown(fd, st.st_uid, st.st_gid) != 0)
        fail(path, std::strerror(errno));
    } else if (st.st_gid != ::getegid()) {
      // a group we belong to is kept; another cannot be, and the file becomes ours
      (void)::fchown(fd, static_cast<uid_t>(-1), st.st_gid);
    }
  } else {
    // what a new file would get: 0666 less the umask
    const mode_t mask = ::umask(0);
    ::umask(mask);
    mode = 0666 & ~mask;
  }
  // after fchown, which clears set-id bits
  if (::fchmod(fd, mode) != 0) fail(path, std::strerror(errno));
  close_checked(fd, path);
}

thread_local Transaction* current_transaction = nullptr;

}  // namespace

void install_signal_cleanup() {
  for (const int signo : kCleanupSignals) {
    struct sigaction old {};
    ::sigaction(signo, nullptr, &old);
    // a signal the user ignores (nohup) stays ignored
    if (old.sa_handler == SIG_IGN) continue;
    struct sigaction sa {};
    sa.sa_handler = cleanup_on_signal;
    sigemptyset(&sa.sa_mask);
    for (const int s : kCleanupSignals) sigaddset(&sa.sa_mask, s);
    ::sigaction(signo, &sa, nullptr);
  }
}

int own_descriptor(const std::string& path) {
  if (path == "-") return STDOUT_FILENO;
  if (path.empty()) return -1;
  return resolve(path).fd;
}

bool flush_stdout(std::string& why) {
  // errno is left as the failed write set it (stdio may have met the error before this flush)
  std::cout.flush();
  if (std::fflush(stdout) != 0 || std::ferror(stdout) != 0 || std::cout.fail()) {
    // errno is the write's only when it is an error a write gives
    const bool from_write = errno == ENOSPC || errno == EPIPE || errno == EIO || errno == EBADF || errno == EFBIG ||
                            errno == EDQUOT || errno == EAGAIN || errno == EINVAL;
    why = from_write ? std::strerror(errno) : "write error";
    return false;
  }
  return true;
}

Transaction::Transaction() : outer_(current_transaction) { current_transaction = this; }

Transaction::~Transaction() {
  current_transaction = outer_;
  // not committed: our own temporaries go, and nothing else
  for (Staged& f : files_) {
    if (!f.tmp.empty()) ::unlink(f.tmp.c_str());
    unregister_temp(f.slot);
  }
  // and the folders made for them, innermost first, if nothing else went into them
  if (!committed_)
    for (auto it = folders_.rbegin(); it != folders_.rend(); ++it) {
      std::error_code ec;
      if (fs::is_empty(*it, ec) && !ec) fs::remove(*it, ec);
    }
}

Transaction* Transaction::current() { return current_transaction; }

void Transaction::stage(const std::string& path, std::string_view content) {
  if (path.empty()) fail(path, "empty file name");
  const Resolved r = path == "-" ? Resolved{fs::path(), STDOUT_FILENO} : resolve(path);
  if (r.fd >= 0) {
    // a descriptor of ours: written to at commit
    streams_.push_back(Held{path, {}, r.fd, std::string(content)});
    return;
  }
  if (is_stream(r.real, path)) {
    streams_.push_back(Held{path, r.real.string(), -1, std::string(content)});
    return;
  }
  Staged f{path, r.real.string(), {}, -1};
  const int fd = make_temp(r.real, "", path, f.tmp, f.slot);
  // from here the transaction owns the temporary
  files_.push_back(f);
  try {
    write_all(fd, content, path);
  } catch (...) {
    ::close(fd);
    throw;
  }
  finish_temp(fd, r.real, path);
}

void Transaction::commit() {
  if (committed_) return;
  // a test hook: a pause with everything staged, for a test to send a signal into
  if (const char* pause = std::getenv("SWARMBUILD_TEST_PAUSE_BEFORE_COMMIT"); pause != nullptr && !files_.empty()) {
    std::fprintf(stderr, "swarmbuild: test hook: %zu outputs staged; pausing before the commit\n", size());
    ::sleep(static_cast<unsigned>(std::strtoul(pause, nullptr, 10)));
  }
  const CommitGuard guard;
  // the streams first: a full device or a closed pipe fails before any file is replaced
  for (const Held& h : streams_) {
    if (h.fd >= 0)
      write_descriptor(h.fd, h.content, h.path);
    else
      write_stream(h.target, h.content, h.path);
  }
  for (Staged& f : files_) {
    if (::rename(f.tmp.c_str(), f.target.c_str()) != 0) fail(f.path, std::strerror(errno));
    f.tmp.clear();
    unregister_temp(f.slot);
    f.slot = -1;
  }
  committed_ = true;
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
    if (path.empty()) continue;
    fs::path real;
    if (const int fd = own_descriptor(path); fd >= 0) {
      // one descriptor, however it is named
      real = "/dev/fd/" + std::to_string(fd);
    } else {
      std::error_code ec;
      const fs::path plain = fs::absolute(resolve(path).real, ec).lexically_normal();
      real = fs::weakly_canonical(plain, ec);
      if (ec) real = plain;
    }
    for (const auto& [other, other_real] : seen)
      if (other_real == real) throw OutputError(option + ": " + path + " is also where " + other + " writes");
    seen.emplace_back(option, real);
  }
}

void check_writable(const std::string& path) {
  if (path.empty()) fail(path, "empty file name");
  const Resolved r = path == "-" ? Resolved{fs::path(), STDOUT_FILENO} : resolve(path);
  if (r.fd >= 0) {
    const int flags = ::fcntl(r.fd, F_GETFL);
    if (flags < 0) fail(path, "descriptor " + std::to_string(r.fd) + " is not open");
    if ((flags & O_ACCMODE) == O_RDONLY) fail(path, "descriptor " + std::to_string(r.fd) + " is open for reading only");
    return;
  }
  const fs::path& real = r.real;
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

void check_seekable_writable(const std::string& path) {
  const std::string why = "not a regular file (this output must be a file it can seek in; give a file name)";
  if (path.empty()) fail(path, "empty file name");
  if (own_descriptor(path) >= 0) fail(path, why);
  mode_t mode = 0;
  if (kind_of(resolve(path).real, mode) == Kind::stream) fail(path, why);
  check_writable(path);
}

TempFile::TempFile(const std::string& path, const std::string& suffix) : path_(path) {
  fd_ = make_temp(resolve(path).real, suffix, path, tmp_, slot_);
}

TempFile::~TempFile() {
  if (fd_ >= 0) ::close(fd_);
  if (!committed_ && !tmp_.empty()) ::unlink(tmp_.c_str());
  if (!committed_) unregister_temp(slot_);
}

void TempFile::commit() {
  const Resolved r = resolve(path_);
  if (r.fd >= 0) fail(path_, "not a regular file");
  const int fd = fd_;
  fd_ = -1;
  finish_temp(fd, r.real, path_);
  if (Transaction* t = Transaction::current()) {
    // the transaction renames it, with the others
    t->adopt(Transaction::Staged{path_, r.real.string(), tmp_, slot_});
    committed_ = true;
    return;
  }
  if (::rename(tmp_.c_str(), r.real.c_str()) != 0) fail(path_, std::strerror(errno));
  committed_ = true;
  unregister_temp(slot_);
}

void write_file_atomic(const std::string& path, std::string_view content) {
  if (Transaction* t = Transaction::current()) {
    t->stage(path, content);
    return;
  }
  if (path.empty()) fail(path, "empty file name");
  const Resolved r = path == "-" ? Resolved{fs::path(), STDOUT_FILENO} : resolve(path);
  if (r.fd >= 0) {
    // one of our own descriptors: written to where it stands, never truncated
    write_descriptor(r.fd, content, path);
    return;
  }
  if (is_stream(r.real, path)) {
    // a device or a FIFO: write to it, never replace it
    write_stream(r.real, content, path);
    return;
  }
  TempFile tmp(path, "");
  write_all(tmp.fd(), content, path);
  tmp.commit();
}

}  // namespace swarmbuild::output
