#pragma once
/// \file
/// The parallel sweep engine: runs many independent jobs across threads, streams each job's
/// CSV rows to its table's file as it finishes, and can resume a killed sweep.
///
/// Determinism: a job must compute its rows from its own inputs only (its seed comes from
/// experiments::run_seed), so the rows are the same whatever the thread count. When the sweep
/// ends, each file is rewritten atomically in job order, so its bytes are too.
///
/// The streamed file (docs/reproduce.md, "Partial files and --resume"): the header line, then
/// each finished job's rows, in the order the jobs finished, every job's rows appended with one
/// write. Every row begins with the job's key (its first `key_columns` fields). A file that
/// does not end in a newline lost its last job mid-write: resuming drops that job's rows (and,
/// when the cut fell inside the key, the job before it too), also any job with fewer rows than
/// its Job::expected_rows, rewrites the file with the whole jobs and runs the missing ones.

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace swarmbuild::experiments {

/// A sweep cannot start or go on: bad resume file, unwritable output. what() names the file.
class SweepError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A sweep stopped because SweepOptions::stop was set before every job had run. The files are
/// left as a killed sweep leaves them: the rows of the jobs that finished streamed, whole, for
/// --resume; no temporary file.
class SweepInterrupted : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// One unit of work, producing one or more CSV rows.
struct Job {
  /// The job's key columns joined by commas; every row it returns begins with key + ",".
  std::string key;
  /// Relative expected cost: jobs start longest first, which balances the threads.
  double cost = 1.0;
  /// Rows the job always produces (0: it varies); a recorded job with fewer is run again.
  std::size_t expected_rows = 0;
  /// Computes the rows, each ending in '\n'. Called once, on any thread.
  std::function<std::string()> run;
};

/// One output CSV and the jobs that fill it.
struct Table {
  std::string path;
  /// The header row, without the newline.
  std::string header;
  /// How many leading columns make a job's key.
  std::size_t key_columns = 1;
  std::vector<Job> jobs;
};

/// A job of a sweep's tables: tables[table].jobs[job].
struct JobRef {
  std::size_t table = 0;
  std::size_t job = 0;
};

/// Where a sweep's jobs run when not on this process's threads: the ranks of an MPI job
/// (apps/swarmbuild/mpi/, docs/cluster.md). Every process builds the same tables; the
/// executor only moves job numbers one way and rows the other.
class JobExecutor {
 public:
  virtual ~JobExecutor() = default;
  /// Runs the jobs `order` names (start them in that order), calling `done(i, rows)` on the
  /// calling thread, one at a time, as order[i] finishes. When a job fails it starts no more,
  /// waits for the jobs in flight (their rows still go to `done`) and throws.
  virtual void execute(const std::vector<Table>& tables, const std::vector<JobRef>& order,
                       const std::function<void(std::size_t, std::string)>& done) = 0;
};

struct SweepOptions {
  /// Worker threads; 0 uses every core.
  int threads = 0;
  /// Keep the rows already in the files and run only the missing jobs.
  bool resume = false;
  /// Draw a progress bar with an ETA on stderr (callers pass isatty(stderr) && !quiet).
  bool progress = false;
  /// A label for the progress bar.
  std::string label = "runs";
  /// Runs the jobs elsewhere (not owned; null: `threads` threads here). The files are still
  /// read, streamed and rewritten by this process alone.
  JobExecutor* executor = nullptr;
  /// Files (path, content) written with the finished tables, in one output::Transaction: all of
  /// them or none (a sweep's sweep.json beside its results.csv).
  std::vector<std::pair<std::string, std::string>> with_tables;
  /// Set by another thread to stop the sweep (not owned; null: never stopped). No job starts
  /// once it is set; a config sweep's runs in flight end at their next step (their rows are not
  /// written); then run_sweep throws SweepInterrupted. Python's sweep() sets it on Ctrl-C.
  const std::atomic<bool>* stop = nullptr;
};

/// What a sweep did, per table: the rows of every job, in job order.
struct TableRows {
  std::vector<std::string> rows_by_job;
  std::size_t resumed = 0;  ///< jobs found already recorded
  std::size_t ran = 0;      ///< jobs run now
};

/// Runs every job of every table not already recorded, streaming rows, then rewrites each
/// file in job order. Throws SweepError for a file problem, or rethrows the first exception a
/// job threw (after the other threads stop; the rows streamed so far stay, for --resume), or
/// SweepInterrupted once options.stop is set.
[[nodiscard]] std::vector<TableRows> run_sweep(std::vector<Table>& tables, const SweepOptions& options);

/// A hash of the tables' files, headers and job keys: processes that build the same sweep agree on it.
[[nodiscard]] std::uint64_t sweep_fingerprint(const std::vector<Table>& tables);

/// The CSV records of `text` (a newline inside a quoted field belongs to its record), without
/// their newlines. A last record cut short (no newline) is not returned; it goes to `cut` when given.
[[nodiscard]] std::vector<std::string> csv_records(const std::string& text, std::size_t from = 0,
                                                   std::string* cut = nullptr);

/// The number of threads `requested` stands for (0: every core, at least 1).
[[nodiscard]] int resolve_threads(int requested);

/// Splits one CSV line into fields (RFC 4180 quoting: a quoted field may hold commas, and
/// a doubled quote inside it stands for one quote).
[[nodiscard]] std::vector<std::string> split_csv(const std::string& line);

/// A field as CSV writes it: quoted when it holds a comma, a quote or a line break.
[[nodiscard]] std::string csv_field(const std::string& text);

/// The raw text of the first `columns` fields of `line` (quotes kept), or the whole line when
/// it has fewer fields.
[[nodiscard]] std::string csv_prefix(const std::string& line, std::size_t columns);

}  // namespace swarmbuild::experiments
