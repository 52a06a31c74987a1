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
/// * every write and the final close is checked ("-" is standard output, checked the same way);
/// * a path that names the process's own standard output or error (/dev/stdout, /dev/fd/1,
///   /proc/self/fd/2, the file `>>` sends stdout to) is written to that descriptor, not replaced;
/// * the outputs of one command go through one Transaction: all of them or none.

#include <cstddef>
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
/// resolved), or two that go to the same one of the process's own descriptors ("-" and
/// /dev/stdout are both standard output, and would interleave): `outputs` are (option, path)
/// pairs; empty paths are skipped. Throws OutputError "OPTION: PATH is also where OTHER writes".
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
  /// Closes the file and renames it over the target, keeping an existing file's mode (and
  /// owner and group, as root); under a Transaction, hands the finished file to it instead.
  void commit();

 private:
  std::string path_;
  std::string tmp_;
  int fd_ = -1;
  int slot_ = -1;
  bool committed_ = false;
};

/// The outputs of one command, written together or not at all (docs/decisions/0007-output-transactions.md).
/// While a transaction lives, write_file_atomic and TempFile::commit on its thread do not touch
/// the targets: each file is staged, whole, in an exclusive temporary beside its target (with the
/// target's mode, and its owner and group when running as root), and devices, FIFOs and the
/// process's own descriptors are held back. commit() then writes the held-back streams and
/// renames every temporary over its target, with SIGHUP, SIGINT, SIGTERM and SIGPIPE held off
/// until the group is done. A transaction destroyed without commit() removes its temporaries
/// and nothing else: every existing file is left exactly as it was. Transactions nest: the
/// innermost one stages.
class Transaction {
 public:
  Transaction();
  ~Transaction();
  Transaction(const Transaction&) = delete;
  Transaction& operator=(const Transaction&) = delete;
  /// Makes every staged output the target's (throws OutputError; what failed is not written,
  /// and what is not yet renamed is removed). A no-op the second time. (For tests: with
  /// SWARMBUILD_TEST_PAUSE_BEFORE_COMMIT=S in the environment it says so on stderr and sleeps S
  /// seconds first, everything staged.)
  void commit();
  /// How many outputs are staged or held back.
  [[nodiscard]] std::size_t size() const { return files_.size() + streams_.size(); }

  /// Stages `content` for `path` (write_file_atomic does it when a transaction is current).
  void stage(const std::string& path, std::string_view content);
  /// The transaction of this thread that stages, or null.
  [[nodiscard]] static Transaction* current();
  /// Records a folder created for this transaction's outputs (a --snapshots DIR): removed, if
  /// empty, when the transaction ends without committing, so a failed command leaves none behind.
  void made_folder(const std::string& path) { folders_.push_back(path); }

 private:
  friend class TempFile;
  struct Staged {
    std::string path;    // as given, for messages
    std::string target;  // the file it becomes (links followed)
    std::string tmp;     // the staged temporary
    int slot = -1;       // its place in the list the signal handler cleans
  };
  struct Held {
    std::string path;
    std::string target;  // opened at commit, unless fd >= 0
    int fd = -1;         // one of the process's own descriptors
    std::string content;
  };
  void adopt(Staged staged) { files_.push_back(std::move(staged)); }
  std::vector<Staged> files_;
  std::vector<Held> streams_;
  std::vector<std::string> folders_;
  bool committed_ = false;
  Transaction* outer_ = nullptr;
};

/// Installs handlers for SIGHUP, SIGINT, SIGTERM and SIGPIPE (those not ignored) that remove
/// every temporary this process has open or staged, then die of the signal as before (status
/// 128 + the signal's number). For the program's main(); a library embedding swarmbuild keeps
/// its own handlers.
void install_signal_cleanup();

/// The descriptor a write to `path` goes to when it names one of this process's own open
/// descriptors ("-", /dev/stdout, /dev/stderr, /dev/fd/N, /proc/self/fd/N, or a file that is
/// where standard output or standard error already goes), else -1. Such outputs are written
/// to that descriptor (appending where it appends), never truncated or replaced.
[[nodiscard]] int own_descriptor(const std::string& path);

/// check_writable, and refuses what is not a regular file or a place for one (a device, a
/// FIFO, standard output): for writers that need to seek (ffmpeg's mp4).
void check_seekable_writable(const std::string& path);

/// Flushes standard output (stdio and std::cout) and says whether everything written to it
/// arrived; `why` gets the reason when not.
[[nodiscard]] bool flush_stdout(std::string& why);

}  // namespace swarmbuild::output
