#include "swarmbuild/experiments/sweep.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>
#include <thread>
#include <unordered_map>

#include "swarmbuild/output/files.hpp"
#include "text_files.hpp"

namespace swarmbuild::experiments {

namespace {

/// A progress bar on stderr: done/total, a bar, elapsed time and an ETA weighted by job cost.
class Progress {
 public:
  Progress(bool enabled, std::string label, std::size_t total, double total_cost)
      : enabled_(enabled && total > 0),
        label_(std::move(label)),
        total_(total),
        total_cost_(total_cost),
        start_(std::chrono::steady_clock::now()) {
    draw(true);
  }
  /// Called under the writer's lock.
  void advance(double cost) {
    ++done_;
    done_cost_ += cost;
    draw(done_ == total_);
  }
  void finish() {
    if (enabled_) std::fputs("\n", stderr);
  }

 private:
  void draw(bool force) {
    if (!enabled_) return;
    const auto now = std::chrono::steady_clock::now();
    if (!force && now - last_ < std::chrono::milliseconds(100)) return;
    last_ = now;
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const double fraction = total_cost_ > 0.0 ? std::min(1.0, done_cost_ / total_cost_) : 1.0;
    constexpr int kWidth = 30;
    const int filled = static_cast<int>(fraction * kWidth);
    std::string bar(static_cast<std::size_t>(filled), '#');
    bar.append(static_cast<std::size_t>(kWidth - filled), '-');
    char eta[32] = "--:--";
    if (done_cost_ > 0.0) {
      const auto left = static_cast<long>(elapsed * (total_cost_ - done_cost_) / done_cost_ + 0.5);
      std::snprintf(eta, sizeof eta, "%ld:%02ld", left / 60, left % 60);
    }
    std::fprintf(stderr, "\r%s [%s] %3d%% %zu/%zu  %.0fs elapsed  ETA %s   ", label_.c_str(), bar.c_str(),
                 static_cast<int>(fraction * 100.0), done_, total_, elapsed, eta);
    std::fflush(stderr);
  }

  bool enabled_;
  std::string label_;
  std::size_t total_;
  double total_cost_;
  std::size_t done_ = 0;
  double done_cost_ = 0.0;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_{};
};

/// Appends `text` with one write (retrying the rest only if the kernel wrote part of it).
void append_all(int fd, const std::string& path, const std::string& text) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw SweepError(path + ": cannot write: " + std::strerror(errno));
    done += static_cast<std::size_t>(n);
  }
}

/// The newline that ends the CSV record starting at `pos` (a newline inside a quoted field is
/// part of the field), or npos when the record is cut short.
std::size_t record_end(const std::string& text, std::size_t pos) {
  bool quoted = false;
  for (std::size_t i = pos; i < text.size(); ++i) {
    if (text[i] == '"')
      quoted = !quoted;
    else if (text[i] == '\n' && !quoted)
      return i;
  }
  return std::string::npos;
}

/// Loads the jobs already recorded in `t.path` into `rows`, and rewrites the file with only
/// whole jobs. Returns how many jobs were recorded.
std::size_t load_recorded(const Table& t, const std::unordered_map<std::string, std::size_t>& index,
                          std::vector<std::string>& rows, std::vector<bool>& have) {
  const std::string text = detail::read_bounded_text(t.path, detail::kMaxResultsBytes);
  if (text.empty()) return 0;
  const std::size_t header_end = text.find('\n');
  if (header_end == std::string::npos || text.substr(0, header_end) != t.header)
    throw SweepError(t.path +
                     ":1: the header is not this sweep's (written by other options or another version); "
                     "remove the file or run without --resume");
  // whole lines only; a line cut short by a kill belongs to a job that did not finish
  std::string cut_line;
  const std::vector<std::string> lines = csv_records(text, header_end + 1, &cut_line);
  const bool cut = !cut_line.empty();
  // group consecutive rows by key: one group is one job's single write
  struct Group {
    std::string key;
    std::size_t first_line;
    std::string rows;
    std::size_t count = 0;
  };
  std::vector<Group> groups;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string key = csv_prefix(lines[i], t.key_columns);
    if (groups.empty() || groups.back().key != key) groups.push_back(Group{key, i + 2, {}, 0});
    groups.back().rows += lines[i];
    groups.back().rows += '\n';
    ++groups.back().count;
  }
  // the cut line's job did not finish: drop its rows; if the cut fell inside the key itself,
  // the job it belongs to is unknown, and the last whole-looking job goes too, to be safe
  if (cut && !groups.empty()) {
    const std::string key = csv_prefix(cut_line, t.key_columns);
    const bool key_whole = key.size() < cut_line.size();
    if (!key_whole || key == groups.back().key) groups.pop_back();
  }
  std::size_t recorded = 0;
  std::string kept = t.header + "\n";
  for (const Group& g : groups) {
    const auto it = index.find(g.key);
    if (it == index.end())
      throw SweepError(t.path + ":" + std::to_string(g.first_line) + ": a row for '" + g.key +
                       "', which is not a run of this sweep (written by other options?); remove the file or run "
                       "without --resume");
    const Job& job = t.jobs[it->second];
    if (have[it->second] || (job.expected_rows > 0 && g.count != job.expected_rows)) continue;
    have[it->second] = true;
    rows[it->second] = g.rows;
    kept += g.rows;
    ++recorded;
  }
  try {
    output::write_file_atomic(t.path, kept);
  } catch (const output::OutputError& e) {
    throw SweepError(e.what());
  }
  return recorded;
}

}  // namespace

std::vector<std::string> csv_records(const std::string& text, std::size_t from, std::string* cut) {
  std::vector<std::string> records;
  std::size_t pos = from;
  while (pos < text.size()) {
    const std::size_t end = record_end(text, pos);
    if (end == std::string::npos) {
      if (cut != nullptr) *cut = text.substr(pos);
      break;
    }
    records.push_back(text.substr(pos, end - pos));
    pos = end + 1;
  }
  return records;
}

std::uint64_t sweep_fingerprint(const std::vector<Table>& tables) {
  // FNV-1a over every field, each ended by a zero byte
  std::uint64_t h = 14695981039346656037ULL;
  const auto mix = [&h](const std::string& text) {
    for (const char c : text) {
      h ^= static_cast<unsigned char>(c);
      h *= 1099511628211ULL;
    }
    h *= 1099511628211ULL;
  };
  for (const Table& t : tables) {
    mix(t.path);
    mix(t.header);
    mix(std::to_string(t.key_columns));
    for (const Job& j : t.jobs) mix(j.key + "/" + std::to_string(j.expected_rows));
  }
  return h;
}

int resolve_threads(int requested) {
  if (requested > 0) return requested;
  const unsigned hw = std::thread::hardware_concurrency();
  return hw == 0 ? 1 : static_cast<int>(hw);
}

std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        out.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        out.back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      out.emplace_back();
    } else {
      out.back() += c;
    }
  }
  return out;
}

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

std::string csv_prefix(const std::string& line, std::size_t columns) {
  bool quoted = false;
  std::size_t seen = 0;
  for (std::size_t i = 0; i < line.size(); ++i) {
    if (line[i] == '"') quoted = !quoted;
    if (!quoted && line[i] == ',' && ++seen == columns) return line.substr(0, i);
  }
  return line;
}

std::vector<TableRows> run_sweep(std::vector<Table>& tables, const SweepOptions& options) {
  std::vector<TableRows> out(tables.size());
  std::vector<int> fds(tables.size(), -1);
  const auto close_all = [&] {
    for (int& fd : fds)
      if (fd >= 0) {
        ::close(fd);
        fd = -1;
      }
  };
  struct Pending {
    std::size_t table;
    std::size_t job;
    double cost;
  };
  std::vector<Pending> pending;
  try {
    for (std::size_t t = 0; t < tables.size(); ++t) {
      const Table& table = tables[t];
      std::unordered_map<std::string, std::size_t> index;
      for (std::size_t j = 0; j < table.jobs.size(); ++j)
        if (!index.emplace(table.jobs[j].key, j).second)
          throw std::logic_error("run_sweep: two jobs share the key '" + table.jobs[j].key + "'");
      out[t].rows_by_job.assign(table.jobs.size(), {});
      std::vector<bool> have(table.jobs.size(), false);
      std::error_code ec;
      if (options.resume && std::filesystem::exists(table.path, ec)) {
        out[t].resumed = load_recorded(table, index, out[t].rows_by_job, have);
      } else {
        try {
          output::write_file_atomic(table.path, table.header + "\n");
        } catch (const output::OutputError& e) {
          throw SweepError(e.what());
        }
      }
      // an empty file (killed before its header) is started afresh
      if (std::filesystem::file_size(table.path, ec) == 0) output::write_file_atomic(table.path, table.header + "\n");
      fds[t] = ::open(table.path.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
      if (fds[t] < 0) throw SweepError(table.path + ": cannot write: " + std::strerror(errno));
      for (std::size_t j = 0; j < table.jobs.size(); ++j)
        if (!have[j]) pending.push_back(Pending{t, j, table.jobs[j].cost});
    }
  } catch (...) {
    close_all();
    throw;
  }
  // longest first, so the last jobs to finish are short ones
  std::stable_sort(pending.begin(), pending.end(), [](const Pending& a, const Pending& b) { return a.cost > b.cost; });
  double total_cost = 0.0;
  for (const Pending& p : pending) total_cost += p.cost;
  Progress progress(options.progress, options.label, pending.size(), total_cost);

  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};
  std::mutex lock;
  std::exception_ptr failure;
  const auto stopped = [&] { return options.stop != nullptr && options.stop->load(); };
  const auto worker = [&] {
    for (;;) {
      if (stop.load() || stopped()) return;
      const std::size_t k = next.fetch_add(1);
      if (k >= pending.size()) return;
      const Pending& p = pending[k];
      const Job& job = tables[p.table].jobs[p.job];
      try {
        std::string rows = job.run();
        const std::lock_guard<std::mutex> guard(lock);
        append_all(fds[p.table], tables[p.table].path, rows);
        out[p.table].rows_by_job[p.job] = std::move(rows);
        ++out[p.table].ran;
        progress.advance(p.cost);
      } catch (...) {
        const std::lock_guard<std::mutex> guard(lock);
        if (!failure) failure = std::current_exception();
        stop.store(true);
        return;
      }
    }
  };
  const int threads = std::max(1, std::min<int>(resolve_threads(options.threads), static_cast<int>(pending.size())));
  if (pending.empty()) {
    // nothing to run
  } else if (options.executor != nullptr) {
    // other processes run the jobs; their rows are streamed here as they come
    std::vector<JobRef> order;
    order.reserve(pending.size());
    for (const Pending& p : pending) order.push_back(JobRef{p.table, p.job});
    try {
      options.executor->execute(tables, order, [&](std::size_t k, std::string rows) {
        const Pending& p = pending[k];
        append_all(fds[p.table], tables[p.table].path, rows);
        out[p.table].rows_by_job[p.job] = std::move(rows);
        ++out[p.table].ran;
        progress.advance(p.cost);
      });
    } catch (...) {
      if (!failure) failure = std::current_exception();
    }
  } else if (threads == 1) {
    worker();
  } else {
    std::vector<std::jthread> pool;
    pool.reserve(static_cast<std::size_t>(threads));
    for (int i = 0; i < threads; ++i) pool.emplace_back(worker);
  }
  progress.finish();
  close_all();
  // a stop asked for while jobs remained wins over the runs it cut short
  bool all_ran = true;
  for (std::size_t t = 0; t < tables.size(); ++t)
    all_ran = all_ran && out[t].resumed + out[t].ran == tables[t].jobs.size();
  if (stopped() && !all_ran) throw SweepInterrupted("sweep: stopped before every run was done");
  if (failure) std::rethrow_exception(failure);
  // the finished files, rewritten whole in job order: into a temporary file beside each, a job's
  // rows at a time (no second copy of every row in memory), renamed into place together with the
  // files that go with them
  try {
    output::Transaction finished;
    for (std::size_t t = 0; t < tables.size(); ++t) {
      output::TempFile tmp(tables[t].path, ".csv");
      output::write_all(tmp.fd(), tables[t].header + "\n", tables[t].path);
      for (const std::string& rows : out[t].rows_by_job) output::write_all(tmp.fd(), rows, tables[t].path);
      tmp.commit();
    }
    for (const auto& [path, content] : options.with_tables) output::write_file_atomic(path, content);
    finished.commit();
  } catch (const output::OutputError& e) {
    throw SweepError(e.what());
  }
  return out;
}

}  // namespace swarmbuild::experiments
