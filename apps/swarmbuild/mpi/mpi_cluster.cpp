// A sweep over the ranks of an MPI job. Rank 0 owns the files (it streams each row as it
// arrives, so a killed job loses only the runs in flight, and rewrites them in sweep order at
// the end) and hands out job numbers on demand: a rank that finishes a run sends its rows and
// gets the next, so long and short runs balance themselves. Rank 0 runs jobs too, on a thread,
// while its main thread serves the others (docs/decisions/0006-sweeps-over-mpi.md).
//
// The messages (bytes): a worker sends READY (the sweep's fingerprint) once, then RESULT (the
// job's place in the order, then its rows) or FAILED (a message); rank 0 answers JOB (place,
// table, job) or, at the end, STOP (empty). Every message is waited for by polling
// with short sleeps: MPI's blocking receive keeps a core busy, and rank 0 shares its core with
// its own worker thread.

#include "mpi/mpi_cluster.hpp"

#include <mpi.h>

#include <atomic>
#include <chrono>
#include <climits>
#include <cstdint>
#include <cstring>
#include <deque>
#include <exception>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <thread>
#include <utility>
#include <vector>

namespace swarmbuild::app::mpi {

namespace {

using experiments::JobRef;
using experiments::Table;

enum Tag : int { kReady = 1, kResult = 2, kFailed = 3, kJob = 4, kStop = 5 };

void put(std::string& bytes, std::uint64_t v) { bytes.append(reinterpret_cast<const char*>(&v), sizeof v); }

std::uint64_t get(const std::string& bytes, std::size_t at) {
  std::uint64_t v = 0;
  if (bytes.size() < at + sizeof v) throw std::runtime_error("MPI: a message is shorter than its kind");
  std::memcpy(&v, bytes.data() + at, sizeof v);
  return v;
}

void send(int to, int tag, const std::string& bytes) {
  if (bytes.size() > static_cast<std::size_t>(INT_MAX)) throw std::runtime_error("MPI: a job's rows exceed 2 GiB");
  MPI_Send(bytes.data(), static_cast<int>(bytes.size()), MPI_BYTE, to, tag, MPI_COMM_WORLD);
}

/// The next message from `source` (or any rank), received whole; polls, never spins a core.
std::optional<std::pair<MPI_Status, std::string>> poll(int source) {
  int flag = 0;
  MPI_Status st;
  MPI_Iprobe(source, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &st);
  if (flag == 0) return std::nullopt;
  int n = 0;
  MPI_Get_count(&st, MPI_BYTE, &n);
  std::string bytes(static_cast<std::size_t>(n), '\0');
  MPI_Recv(bytes.data(), n, MPI_BYTE, st.MPI_SOURCE, st.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  return std::make_pair(st, std::move(bytes));
}

/// Sleeps a little between polls: a few tens of microseconds at first, then half a millisecond.
void pause(int& idle) {
  ++idle;
  std::this_thread::sleep_for(std::chrono::microseconds(idle < 50 ? 20 : 500));
}

std::pair<MPI_Status, std::string> wait(int source) {
  for (int idle = 0;; pause(idle))
    if (auto m = poll(source)) return std::move(*m);
}

class MpiCluster final : public Cluster, public experiments::JobExecutor {
 public:
  MpiCluster(int rank, int size, bool threads)
      : rank_(rank), size_(size), threads_(threads), state_(static_cast<std::size_t>(size), State::unheard) {}
  MpiCluster(const MpiCluster&) = delete;
  MpiCluster& operator=(const MpiCluster&) = delete;
  ~MpiCluster() override { MPI_Finalize(); }

  [[nodiscard]] int rank() const override { return rank_; }
  [[nodiscard]] int size() const override { return size_; }
  [[nodiscard]] experiments::JobExecutor& executor() override { return *this; }

  void execute(const std::vector<Table>& tables, const std::vector<JobRef>& order,
               const std::function<void(std::size_t, std::string)>& done) override;

  int serve(const std::vector<Table>& tables) override {
    std::string ready;
    put(ready, experiments::sweep_fingerprint(tables));
    send(0, kReady, ready);
    for (;;) {
      auto [st, bytes] = wait(0);
      if (st.MPI_TAG == kStop) return 0;
      if (st.MPI_TAG != kJob) continue;
      const std::uint64_t place = get(bytes, 0);
      const std::uint64_t t = get(bytes, 8);
      const std::uint64_t j = get(bytes, 16);
      try {
        if (t >= tables.size() || j >= tables[t].jobs.size()) throw std::runtime_error("MPI: no such job");
        std::string result;
        put(result, place);
        result += tables[t].jobs[j].run();
        send(0, kResult, result);
      } catch (const std::exception& e) {
        send(0, kFailed, e.what());
      }
    }
  }

  int refuse(const std::string& problem) override {
    send(0, kFailed, problem);
    for (;;) {
      if (wait(0).first.MPI_TAG == kStop) return 0;
    }
  }

  void finish() override {
    for (int w = 1; w < size_; ++w) {
      State& s = state_[static_cast<std::size_t>(w)];
      // a rank not heard from yet is waiting for the answer to its first message
      if (s == State::unheard) (void)wait(w);
      if (s != State::stopped) send(w, kStop, {});
      s = State::stopped;
    }
  }

 private:
  enum class State { unheard, parked, busy, stopped };
  int rank_;
  int size_;
  bool threads_;
  std::vector<State> state_;
};

void MpiCluster::execute(const std::vector<Table>& tables, const std::vector<JobRef>& order,
                         const std::function<void(std::size_t, std::string)>& done) {
  const std::uint64_t fingerprint = experiments::sweep_fingerprint(tables);
  std::mutex lock;
  std::size_t next = 0;
  bool stop = false;
  std::exception_ptr failure;
  std::deque<std::pair<std::size_t, std::string>> finished_here;
  const auto fail = [&](std::exception_ptr e) {
    const std::lock_guard<std::mutex> guard(lock);
    if (!failure) failure = std::move(e);
    stop = true;
  };
  const auto claim = [&]() -> std::optional<std::size_t> {
    const std::lock_guard<std::mutex> guard(lock);
    if (stop || next >= order.size()) return std::nullopt;
    return next++;
  };
  // rank 0's own share: a thread taking jobs from the same counter as the other ranks
  std::atomic<bool> local_done{!threads_};
  std::jthread local;
  if (threads_)
    local = std::jthread([&] {
      while (const std::optional<std::size_t> k = claim()) {
        try {
          const JobRef& r = order[*k];
          std::string rows = tables[r.table].jobs[r.job].run();
          const std::lock_guard<std::mutex> guard(lock);
          finished_here.emplace_back(*k, std::move(rows));
        } catch (...) {
          fail(std::current_exception());
          break;
        }
      }
      local_done.store(true);
    });
  int in_flight = 0;
  const auto hand_out = [&](int w) {
    State& s = state_[static_cast<std::size_t>(w)];
    if (const std::optional<std::size_t> k = claim()) {
      std::string job;
      put(job, *k);
      put(job, order[*k].table);
      put(job, order[*k].job);
      send(w, kJob, job);
      s = State::busy;
      ++in_flight;
    } else {
      s = State::parked;
    }
  };
  const auto record = [&](std::size_t k, std::string rows) {
    try {
      done(k, std::move(rows));
    } catch (...) {
      fail(std::current_exception());
    }
  };
  // parked ranks of an earlier sweep ask again
  for (int w = 1; w < size_; ++w)
    if (state_[static_cast<std::size_t>(w)] == State::parked) hand_out(w);
  for (int idle = 0;;) {
    // the rows rank 0's thread finished
    std::deque<std::pair<std::size_t, std::string>> mine;
    {
      const std::lock_guard<std::mutex> guard(lock);
      mine.swap(finished_here);
    }
    for (auto& [k, rows] : mine) record(k, std::move(rows));
    bool more = false;
    {
      const std::lock_guard<std::mutex> guard(lock);
      more = !stop && next < order.size();
    }
    if (in_flight == 0 && local_done.load() && !more && mine.empty()) {
      const std::lock_guard<std::mutex> guard(lock);
      if (finished_here.empty()) break;
      continue;
    }
    // with no thread of its own, rank 0 must still run the jobs of a one-rank job
    if (size_ == 1 && !threads_) {
      if (const std::optional<std::size_t> k = claim()) {
        try {
          record(*k, tables[order[*k].table].jobs[order[*k].job].run());
        } catch (...) {
          fail(std::current_exception());
        }
      }
      continue;
    }
    auto message = poll(MPI_ANY_SOURCE);
    if (!message) {
      pause(idle);
      continue;
    }
    idle = 0;
    const int w = message->first.MPI_SOURCE;
    const std::string& bytes = message->second;
    State& s = state_[static_cast<std::size_t>(w)];
    switch (message->first.MPI_TAG) {
      case kReady:
        if (get(bytes, 0) != fingerprint) {
          s = State::parked;
          fail(std::make_exception_ptr(std::runtime_error(
              "rank " + std::to_string(w) +
              " built another sweep than rank 0 (do all ranks read the same config and shape files?)")));
        } else {
          hand_out(w);
        }
        break;
      case kResult:
        --in_flight;
        record(static_cast<std::size_t>(get(bytes, 0)), bytes.substr(8));
        hand_out(w);
        break;
      case kFailed:
        if (s == State::busy) --in_flight;
        s = State::parked;
        fail(std::make_exception_ptr(std::runtime_error("rank " + std::to_string(w) + ": " + bytes)));
        break;
      default:
        break;
    }
  }
  if (local.joinable()) local.join();
  if (failure) std::rethrow_exception(failure);
}

}  // namespace

std::unique_ptr<Cluster> start_cluster(std::string& error) {
  int provided = 0;
  if (MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS) {
    error = "MPI: MPI_Init failed";
    return nullptr;
  }
  int rank = 0;
  int size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  // rank 0 runs jobs on a thread of its own only where MPI allows threads beside its calls
  return std::make_unique<MpiCluster>(rank, size, provided >= MPI_THREAD_FUNNELED);
}

}  // namespace swarmbuild::app::mpi
