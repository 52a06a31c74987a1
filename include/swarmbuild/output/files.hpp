#pragma once
/// \file
/// Writing output files whole or not at all, safely, for every writer of the program (JSON,
/// grids, pictures, traces, CSVs, the video ffmpeg encodes):
/// * content goes to a temporary file created exclusively (a random name, O_EXCL, so nothing
///   planted there is followed) in the target's folder, and is renamed into place, so a failed
///   run never leaves a partial file behind;
/// * a symbolic link is followed to the file it names, which is replaced; an existing file keeps
///   its permission bits;
/// * a character device or a FIFO (/dev/stdout, /dev/null, a pipe) is written straight to, and
///   anything else that is not a regular file (a folder, a socket) is refused;
/// * every write and the final close is checked ("-" is standard output, checked the same way).

#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace swarmbuild::output {

/// Thrown when an output file cannot be written; what() is "FILE: cannot write: <reason>".
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Writes `content` to `path` as the file comment says ("-" writes to standard output).
void write_file_atomic(const std::string& path, std::string_view content);

/// Checks up front that `path` could be written (its folder exists and is writable; it is not a
/// folder or another kind of file that cannot be replaced), so a long run does not end in a
/// write error. "-" always passes.
void check_writable(const std::string& path);

/// Refuses two outputs of one command that name the same file (after links and `..` are
/// resolved): `outputs` are (option, path) pairs; empty paths and "-" are skipped. Throws
/// OutputError "OPTION: PATH is also where OTHER writes".
void check_distinct(const std::vector<std::pair<std::string, std::string>>& outputs);

/// Writes all of `content` to the open file descriptor `fd` (retrying short writes); throws
/// OutputError naming `path` on any error.
void write_all(int fd, std::string_view content, const std::string& path);

/// A temporary file created exclusively beside `path` (same folder, a random name ending in
/// `suffix`), for a writer that fills it itself (ffmpeg); removed on destruction unless
/// commit() renamed it into place.
class TempFile {
 public:
  TempFile(const std::string& path, const std::string& suffix);
  ~TempFile();
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;
  [[nodiscard]] const std::string& name() const { return tmp_; }
  /// The descriptor of the open temporary file (closed by commit()).
  [[nodiscard]] int fd() const { return fd_; }
  /// Closes the file and renames it over the target, keeping an existing file's mode.
  void commit();

 private:
  std::string path_;
  std::string tmp_;
  int fd_ = -1;
  bool committed_ = false;
};

/// Records every file this thread writes while it lives (write_file_atomic, TempFile::commit),
/// so that a command that fails half-way can take back what it wrote: rollback() removes them.
/// Journals nest: the innermost one records.
class Journal {
 public:
  Journal();
  ~Journal();
  Journal(const Journal&) = delete;
  Journal& operator=(const Journal&) = delete;
  /// Removes every regular file recorded (devices and standard output are left alone).
  void rollback();
  /// Records `path` (done by the writers themselves).
  static void note(const std::string& path);

 private:
  std::vector<std::string> written_;
  Journal* outer_ = nullptr;
};

}  // namespace swarmbuild::output
