#include "swarmbuild/render/video.hpp"

#include <fmt/format.h>
#include <spawn.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <vector>

#include "swarmbuild/output/files.hpp"

extern char** environ;

namespace swarmbuild::render {

namespace fs = std::filesystem;

namespace {

std::string lower_extension(const std::string& path) {
  std::string e = fs::path(path).extension().string();
  for (char& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return e;
}

/// Ignores SIGPIPE while it lives, so a dying ffmpeg shows up as EPIPE, not as our death.
class IgnoreSigpipe {
 public:
  IgnoreSigpipe() {
    struct sigaction ignore {};
    ignore.sa_handler = SIG_IGN;
    sigemptyset(&ignore.sa_mask);
    sigaction(SIGPIPE, &ignore, &old_);
  }
  ~IgnoreSigpipe() { sigaction(SIGPIPE, &old_, nullptr); }
  IgnoreSigpipe(const IgnoreSigpipe&) = delete;
  IgnoreSigpipe& operator=(const IgnoreSigpipe&) = delete;

 private:
  struct sigaction old_ {};
};

}  // namespace

std::string find_program(const std::string& program) {
  const char* path = std::getenv("PATH");
  if (path == nullptr) return {};
  const std::string all(path);
  std::size_t start = 0;
  while (start <= all.size()) {
    const std::size_t end = std::min(all.find(':', start), all.size());
    const std::string dir = end > start ? all.substr(start, end - start) : ".";
    const std::string candidate = dir + "/" + program;
    struct stat st {};
    if (::stat(candidate.c_str(), &st) == 0 && S_ISREG(st.st_mode) && ::access(candidate.c_str(), X_OK) == 0)
      return candidate;
    start = end + 1;
  }
  return {};
}

bool video_extension_supported(const std::string& path) {
  const std::string e = lower_extension(path);
  return e == ".mp4" || e == ".mkv" || e == ".mov" || e == ".webm";
}

VideoWriter::VideoWriter(const std::string& path, int width, int height, double fps)
    : path_(path), width_(width), height_(height) {
  const std::string ffmpeg = find_program("ffmpeg");
  if (ffmpeg.empty()) throw output::OutputError("--video needs ffmpeg, which is not installed");
  // ffmpeg writes a hidden file beside the target (same extension, so the same container),
  // created exclusively first so that nothing planted under its name is followed
  const std::string ext = lower_extension(path);
  tmp_ = std::make_unique<output::TempFile>(path, ext);
  std::vector<std::string> args = {"ffmpeg",
                                   "-hide_banner",
                                   "-loglevel",
                                   "error",
                                   "-y",
                                   "-f",
                                   "rawvideo",
                                   "-pix_fmt",
                                   "rgb24",
                                   "-s",
                                   fmt::format("{}x{}", width, height),
                                   "-r",
                                   fmt::format("{}", fps),
                                   "-i",
                                   "-"};
  if (ext == ".webm") {
    args.insert(args.end(), {"-c:v", "libvpx-vp9", "-b:v", "0", "-crf", "32", "-pix_fmt", "yuv420p"});
  } else {
    args.insert(args.end(), {"-c:v", "libx264", "-preset", "medium", "-crf", "18", "-pix_fmt", "yuv420p"});
    if (ext == ".mp4" || ext == ".mov") args.insert(args.end(), {"-movflags", "+faststart"});
  }
  args.push_back(tmp_->name());
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  // a pipe into ffmpeg's standard input; its messages into a file in memory, reported as one line
  int fds[2];
  if (::pipe(fds) != 0) throw output::OutputError(path + ": cannot write: " + std::strerror(errno));
  err_fd_ = ::memfd_create("swarmbuild-ffmpeg-stderr", MFD_CLOEXEC);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[0], STDIN_FILENO);
  posix_spawn_file_actions_addclose(&actions, fds[0]);
  posix_spawn_file_actions_addclose(&actions, fds[1]);
  if (err_fd_ >= 0) posix_spawn_file_actions_adddup2(&actions, err_fd_, STDERR_FILENO);
  const int rc = posix_spawn(&pid_, ffmpeg.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(fds[0]);
  if (rc != 0) {
    ::close(fds[1]);
    pid_ = -1;
    throw output::OutputError(path + ": cannot write: cannot start ffmpeg: " + std::strerror(rc));
  }
  fd_ = fds[1];
}

VideoWriter::~VideoWriter() {
  if (!closed_) abandon();
  if (err_fd_ >= 0) ::close(err_fd_);
}

std::string VideoWriter::ffmpeg_said() const {
  if (err_fd_ < 0) return {};
  std::string text;
  char buf[4096];
  ssize_t n = 0;
  off_t at = 0;
  while ((n = ::pread(err_fd_, buf, sizeof buf, at)) > 0 && text.size() < 65536) {
    text.append(buf, static_cast<std::size_t>(n));
    at += n;
  }
  // its last line that says something
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r' || text.back() == ' ')) text.pop_back();
  const std::size_t start = text.find_last_of("\r\n");
  std::string line = start == std::string::npos ? text : text.substr(start + 1);
  return line.empty() ? line : ": " + line;
}

void VideoWriter::abandon() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  if (pid_ > 0) {
    ::kill(pid_, SIGTERM);
    int status = 0;
    ::waitpid(pid_, &status, 0);
  }
  pid_ = -1;
  tmp_.reset();
  closed_ = true;
}

void VideoWriter::write(const Raster& frame) {
  if (frame.width != width_ || frame.height != height_)
    throw output::OutputError(path_ + ": cannot write: frames of different sizes");
  const IgnoreSigpipe guard;
  const auto* data = reinterpret_cast<const char*>(frame.rgb.data());
  std::size_t left = frame.rgb.size();
  while (left > 0) {
    const ssize_t n = ::write(fd_, data, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const std::string why = n < 0 ? std::strerror(errno) : "short write";
      abandon();
      throw output::OutputError(path_ + ": cannot write: ffmpeg stopped reading frames (" + why + ")" + ffmpeg_said());
    }
    data += n;
    left -= static_cast<std::size_t>(n);
  }
}

void VideoWriter::close() {
  ::close(fd_);
  fd_ = -1;
  int status = 0;
  while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
  pid_ = -1;
  closed_ = true;
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    tmp_.reset();
    throw output::OutputError(path_ + ": cannot write: ffmpeg failed (" +
                              (WIFEXITED(status) ? "exit status " + std::to_string(WEXITSTATUS(status)) : "killed") +
                              ")" + ffmpeg_said());
  }
  tmp_->commit();
  tmp_.reset();
}

}  // namespace swarmbuild::render
