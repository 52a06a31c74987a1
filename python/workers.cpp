// A sweep's runs in worker processes (swarmbuild.sweep(..., processes=K); docs/python.md): the
// processes are forked from this one by os.fork, so that each holds the sweep's tables and the
// rule's Python function as they are here, and Python's own state is made whole in each child.
// This process hands out job numbers over pipes and takes the rows back; it alone writes the
// files, in job order, so the results are the same whatever K.

#include <pybind11/pybind11.h>

#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "common.hpp"
#include "swarmbuild/experiments/sweep.hpp"

namespace swarmbuild::python {

namespace {

constexpr std::uint64_t kStop = ~std::uint64_t{0};

bool write_all(int fd, const void* data, std::size_t n) {
  const auto* p = static_cast<const char*>(data);
  while (n > 0) {
    const ssize_t k = ::write(fd, p, n);
    if (k < 0 && errno == EINTR) continue;
    if (k <= 0) return false;
    p += k;
    n -= static_cast<std::size_t>(k);
  }
  return true;
}

bool read_all(int fd, void* data, std::size_t n) {
  auto* p = static_cast<char*>(data);
  while (n > 0) {
    const ssize_t k = ::read(fd, p, n);
    if (k < 0 && errno == EINTR) continue;
    if (k <= 0) return false;
    p += k;
    n -= static_cast<std::size_t>(k);
  }
  return true;
}

/// A worker's reply: its job's place in the order, whether it failed, and its rows (or why).
bool send_reply(int fd, std::uint64_t place, std::uint8_t failed, const std::string& text) {
  const std::uint64_t size = text.size();
  return write_all(fd, &place, sizeof place) && write_all(fd, &failed, 1) && write_all(fd, &size, sizeof size) &&
         write_all(fd, text.data(), text.size());
}

/// The child's life: run the jobs it is sent until told to stop, then leave without unwinding
/// anything of the parent's.
[[noreturn]] void serve(const std::vector<experiments::Table>& tables, const std::vector<experiments::JobRef>& order,
                        int in, int out) {
  // the parent's Ctrl-C is the parent's: it stops the workers itself
  ::signal(SIGINT, SIG_IGN);
  {
    py::gil_scoped_release release;
    for (;;) {
      std::uint64_t place = 0;
      if (!read_all(in, &place, sizeof place) || place == kStop || place >= order.size()) break;
      const experiments::JobRef ref = order[place];
      std::string rows;
      std::uint8_t failed = 0;
      try {
        rows = tables[ref.table].jobs[ref.job].run();
      } catch (const std::exception& e) {
        failed = 1;
        rows = e.what();
        // a Python exception's text, without the traceback pybind11 adds
        if (const auto at = rows.find("\n\nAt:"); at != std::string::npos) rows.erase(at);
      }
      if (!send_reply(out, place, failed, rows)) break;
    }
  }
  ::_exit(0);
}

class ProcessExecutor final : public experiments::JobExecutor {
 public:
  explicit ProcessExecutor(int count) : count_(count) {}

  void execute(const std::vector<experiments::Table>& tables, const std::vector<experiments::JobRef>& order,
               const std::function<void(std::size_t, std::string)>& done) override {
    struct Worker {
      pid_t pid = -1;
      int to = -1;    // job numbers to it
      int from = -1;  // replies from it
      bool busy = false;
    };
    std::vector<Worker> workers;
    const auto stop_all = [&workers](bool kill) {
      for (Worker& w : workers) {
        if (w.to >= 0) {
          (void)write_all(w.to, &kStop, sizeof kStop);
          ::close(w.to);
          w.to = -1;
        }
        if (kill && w.pid > 0) ::kill(w.pid, SIGTERM);
      }
      for (Worker& w : workers) {
        if (w.from >= 0) ::close(w.from);
        w.from = -1;
        if (w.pid > 0) {
          int status = 0;
          while (::waitpid(w.pid, &status, 0) < 0 && errno == EINTR) {
          }
        }
        w.pid = -1;
      }
    };
    const int n = std::min<int>(count_, static_cast<int>(std::max<std::size_t>(order.size(), 1)));
    {
      py::gil_scoped_acquire gil;
      const py::object fork = py::module_::import("os").attr("fork");
      for (int i = 0; i < n; ++i) {
        int down[2];
        int up[2];
        if (::pipe(down) != 0 || ::pipe(up) != 0) {
          stop_all(true);
          throw experiments::SweepError(std::string("processes: cannot make a pipe: ") + std::strerror(errno));
        }
        const int pid = fork().cast<int>();
        if (pid == 0) {
          ::close(down[1]);
          ::close(up[0]);
          for (const Worker& w : workers) {
            ::close(w.to);
            ::close(w.from);
          }
          serve(tables, order, down[0], up[1]);
        }
        ::close(down[0]);
        ::close(up[1]);
        workers.push_back({pid, down[1], up[0], false});
      }
    }
    std::size_t next = 0;
    std::size_t finished = 0;
    std::string failure;
    auto last_check = std::chrono::steady_clock::now();
    try {
      while (finished < order.size() && failure.empty()) {
        for (Worker& w : workers)
          if (!w.busy && next < order.size()) {
            const std::uint64_t place = next++;
            if (!write_all(w.to, &place, sizeof place)) {
              failure = "a worker process ended before its runs were done";
              break;
            }
            w.busy = true;
          }
        std::vector<pollfd> fds;
        for (const Worker& w : workers) fds.push_back({w.from, POLLIN, 0});
        const int ready = ::poll(fds.data(), fds.size(), 20);
        // Ctrl-C: Python's handler runs here, about every 20 ms
        if (std::chrono::steady_clock::now() - last_check > std::chrono::milliseconds(20)) {
          last_check = std::chrono::steady_clock::now();
          py::gil_scoped_acquire gil;
          if (PyErr_CheckSignals() != 0) throw py::error_already_set();
        }
        if (ready <= 0) continue;
        for (std::size_t i = 0; i < workers.size(); ++i) {
          if ((fds[i].revents & (POLLIN | POLLHUP | POLLERR)) == 0) continue;
          std::uint64_t place = 0;
          std::uint8_t failed = 0;
          std::uint64_t size = 0;
          if (!read_all(workers[i].from, &place, sizeof place) || !read_all(workers[i].from, &failed, 1) ||
              !read_all(workers[i].from, &size, sizeof size)) {
            failure = "a worker process ended before its runs were done (it died or was killed)";
            break;
          }
          std::string text(size, '\0');
          if (!read_all(workers[i].from, text.data(), size)) {
            failure = "a worker process ended in the middle of a reply";
            break;
          }
          workers[i].busy = false;
          if (failed != 0) {
            failure = text;
            break;
          }
          ++finished;
          done(static_cast<std::size_t>(place), std::move(text));
        }
      }
    } catch (...) {
      stop_all(true);
      throw;
    }
    stop_all(!failure.empty());
    if (!failure.empty()) throw std::runtime_error("a run in a worker process failed: " + failure);
  }

 private:
  int count_;
};

}  // namespace

std::unique_ptr<experiments::JobExecutor> make_process_executor(int count) {
  return std::make_unique<ProcessExecutor>(count);
}

}  // namespace swarmbuild::python
