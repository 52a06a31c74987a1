#pragma once
// Ctrl-C inside the module's long calls (docs/python.md, "Interrupts"): World.step, run() and
// sweep() run with the GIL released, where Python cannot run its signal handlers; they call
// SignalWatch::raised() between pieces of work, which now and then takes the GIL and runs them.

#include <pybind11/pybind11.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>

#include "controller.hpp"
#include "swarmbuild/experiments/run.hpp"

namespace swarmbuild::python {

/// Python's pending signal handlers, run from a call that has released the GIL.
class SignalWatch {
 public:
  /// How often the handlers run: often enough that Ctrl-C is felt at once, seldom enough that
  /// taking the GIL costs nothing measurable.
  static constexpr std::chrono::milliseconds kInterval{25};

  /// Made with the GIL held. Python runs signal handlers on its main thread only: on another
  /// thread the watch never takes the GIL, and raised() is always false.
  SignalWatch() : main_(PyThread_get_thread_ident() == main_thread_ident()) {}

  /// With the GIL released: true when a handler raised (KeyboardInterrupt for SIGINT). Python's
  /// error is then set on this thread, to be thrown as py::error_already_set once the GIL is
  /// held again. Reads the clock, and takes the GIL every kInterval at most.
  [[nodiscard]] bool raised() {
    if (!main_ || raised_) return raised_;
    // a Ctrl-C a Python rule's code felt during the steps just made (controller.hpp)
    if (take_rule_interrupt()) {
      const pybind11::gil_scoped_acquire gil;
      PyErr_SetNone(PyExc_KeyboardInterrupt);
      raised_ = true;
      return true;
    }
    const auto now = std::chrono::steady_clock::now();
    if (now < next_) return false;
    next_ = now + kInterval;
    const pybind11::gil_scoped_acquire gil;
    raised_ = PyErr_CheckSignals() != 0;
    return raised_;
  }

 private:
  static unsigned long main_thread_ident() {
    // the main thread's ident never changes: asked once, with the GIL held (two threads that
    // both ask first store the same number)
    static std::atomic<unsigned long> ident{0};
    if (ident.load() == 0)
      ident.store(pybind11::module_::import("threading").attr("main_thread")().attr("ident").cast<unsigned long>());
    return ident.load();
  }
  bool main_;
  bool raised_ = false;
  std::chrono::steady_clock::time_point next_ = std::chrono::steady_clock::now() + kInterval;
};

/// RunLoop::advance(n) in slices of about a millisecond, with `watch` asked between them: the
/// same steps however they are sliced (RunLoop's promise), stopped at a step boundary when a
/// signal handler raises. Returns false then (the world is between two steps, steppable again).
/// Called with the GIL released.
[[nodiscard]] inline bool advance_watched(experiments::RunLoop& loop, std::int64_t n, SignalWatch& watch) {
  using clock = std::chrono::steady_clock;
  std::int64_t slice = 1;
  for (std::int64_t done = 0; done < n && !loop.ended();) {
    const std::int64_t k = std::min(slice, n - done);
    const clock::time_point start = clock::now();
    (void)loop.advance(k);
    done += k;
    // a slice grows while it is quick and shrinks when slow, so a world of any size is asked
    // about every millisecond, and the clock is read seldom next to the steps
    const clock::duration took = clock::now() - start;
    if (took < std::chrono::microseconds(250) && slice < (std::int64_t{1} << 20))
      slice *= 2;
    else if (took > std::chrono::milliseconds(2) && slice > 1)
      slice /= 2;
    if (watch.raised()) return false;
  }
  return true;
}

}  // namespace swarmbuild::python
