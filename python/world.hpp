#pragma once
// A run stepped from Python: swarmbuild.World (docs/python.md).

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <atomic>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "common.hpp"
#include "controller.hpp"
#include "instance.hpp"
#include "interrupt.hpp"
#include "swarmbuild/algorithms/parameters.hpp"
#include "swarmbuild/algorithms/plugin_loader.hpp"
#include "swarmbuild/algorithms/registry.hpp"
#include "swarmbuild/experiments/run.hpp"
#include "swarmbuild/experiments/series.hpp"
#include "swarmbuild/experiments/sweep.hpp"
#include "swarmbuild/experiments/sweep_config.hpp"
#include "swarmbuild/io/shape_file.hpp"
#include "swarmbuild/io/summary_json.hpp"
#include "swarmbuild/sim/scenarios.hpp"
#include "swarmbuild/sim/step.hpp"
#include "swarmbuild/version.hpp"
#include "swarmbuild/world/faults.hpp"

namespace swarmbuild::python {

class PyWorld {
 public:
  explicit PyWorld(const py::kwargs& kw) {
    RunSpec spec = read_keywords(kw, {"controller", "series_every"});
    if (kw.contains("series_every") && !kw["series_every"].is_none()) {
      const py::object every = kw["series_every"];
      if (!py::isinstance<py::int_>(every) || py::isinstance<py::bool_>(every) ||
          every.cast<py::int_>() < py::int_(1) || every.cast<py::int_>() > py::int_(1'000'000'000'000))
        throw py::value_error("series_every: expected a whole number of steps in 1..1000000000000, not " +
                              py::repr(every).cast<std::string>());
      series_every_ = every.cast<std::int64_t>();
    }
    if (kw.contains("controller") && !kw["controller"].is_none()) {
      controller_ = kw["controller"];
      if (!PyCallable_Check(controller_.ptr())) throw py::value_error("controller: expected a function of a View");
      const bool chose = std::find(spec.given.begin(), spec.given.end(), "algorithm") != spec.given.end();
      if (!chose) spec.params.algorithm = kPythonAlgorithm;
      if (!is_python_algorithm(spec.params.algorithm))
        throw py::value_error("controller: runs as algorithm " + std::string(kPythonAlgorithm) + " or " +
                              kPythonCommunicativeAlgorithm + ", not " + spec.params.algorithm);
    } else if (is_python_algorithm(spec.params.algorithm)) {
      throw py::value_error("algorithm " + spec.params.algorithm + ": needs controller=f");
    }
    target_ = spec.target;
    sc_ = build_scenario(spec);
    w_ = sim::make_world(sc_);
    series_ = std::make_unique<experiments::SeriesRecorder>(series_every_);
    observers_.push_back(series_.get());
    loop_ = std::make_unique<experiments::RunLoop>(sc_, w_, observers_);
  }

  /// Advances by up to n steps (fewer when the run ends); returns whether it has ended. Ctrl-C
  /// (a signal handler that raises) stops it at a step boundary and raises there: the world
  /// is then whole, and steps on from where it stopped (interrupt.hpp).
  bool step(std::int64_t n) {
    if (n < 0) throw py::value_error("step: n must be 0 or more, not " + std::to_string(n));
    if (broken_)
      throw std::runtime_error("World: a step failed half-way (an exception in the controller); build a new World");
    // checked and set while holding the GIL: one thread steps a world at a time
    if (stepping_)
      throw std::runtime_error("World: step() is already running (on another thread, or from its controller)");
    set_stepping(true);
    bool finished = true;
    try {
      SignalWatch watch;
      {
        py::gil_scoped_release release;
        const Stepping on_this_thread;
        ControllerScope scope(controller_ ? &controller_ : nullptr);
        finished = advance_watched(*loop_, n, watch);
      }
      set_stepping(false);
    } catch (...) {
      broken_ = true;
      set_stepping(false);
      throw;
    }
    // the handler's exception (KeyboardInterrupt), raised between two steps
    if (!finished) throw py::error_already_set();
    return loop_->ended();
  }

  // the readers: each waits for a step() running on another thread to end (wait_for_step)

  [[nodiscard]] std::int64_t steps(const char* what) const {
    wait_for_step(what);
    return w_.step;
  }
  [[nodiscard]] bool completed(const char* what) const {
    wait_for_step(what);
    return sim::complete(sc_, w_);
  }
  [[nodiscard]] bool stuck(const char* what) const {
    wait_for_step(what);
    return loop_->ended() && loop_->summary().stuck;
  }
  [[nodiscard]] bool ended(const char* what) const {
    wait_for_step(what);
    return loop_->ended();
  }

  [[nodiscard]] py::array_t<std::int64_t> blocks(const char* what) const {
    wait_for_step(what);
    const std::vector<lattice::Cell> cells = w_.structure_cells();
    py::array_t<std::int64_t> a({static_cast<py::ssize_t>(cells.size()), py::ssize_t{2}});
    auto m = a.mutable_unchecked<2>();
    for (std::size_t i = 0; i < cells.size(); ++i) {
      m(static_cast<py::ssize_t>(i), 0) = cells[i].x;
      m(static_cast<py::ssize_t>(i), 1) = cells[i].y;
    }
    return a;
  }

  [[nodiscard]] py::array_t<std::int64_t> robots(const char* what) const {
    wait_for_step(what);
    py::array_t<std::int64_t> a({static_cast<py::ssize_t>(w_.robots.size()), py::ssize_t{3}});
    auto m = a.mutable_unchecked<2>();
    for (std::size_t i = 0; i < w_.robots.size(); ++i) {
      const world::Robot& r = w_.robots[i];
      m(static_cast<py::ssize_t>(i), 0) = r.pos.x;
      m(static_cast<py::ssize_t>(i), 1) = r.pos.y;
      m(static_cast<py::ssize_t>(i), 2) = r.carrying ? 1 : 0;
    }
    return a;
  }

  [[nodiscard]] py::dict summary(const char* what) const {
    wait_for_step(what);
    return to_python(io::summary_to_json(loop_->summary(), target_.name(), &target_)).cast<py::dict>();
  }
  [[nodiscard]] py::dict series(const char* what) const {
    wait_for_step(what);
    return series_dict(series_->rows());
  }

 private:
  /// Marks the thread it lives on as inside a World's step(), where Python runs only as a
  /// controller (thread_local: a controller may read or step other worlds).
  struct Stepping {
    Stepping() { ++t_stepping; }
    ~Stepping() { --t_stepping; }
    Stepping(const Stepping&) = delete;
    Stepping& operator=(const Stepping&) = delete;
  };
  static thread_local int t_stepping;

  /// Sets stepping_, with the GIL held, and wakes the readers waiting for it to clear.
  void set_stepping(bool on) {
    {
      const std::lock_guard lock(step_mutex_);
      stepping_ = on;
    }
    if (!on) step_done_.notify_all();
  }

  /// Returns, with the GIL held, once no step() runs: the world is then the world between two
  /// steps, and stays so while this thread holds the GIL (step() sets stepping_ with the GIL
  /// held before it touches the world, and clears it with the GIL held after). Waits with the
  /// GIL released; inside a controller, where waiting could deadlock (the step it waits for
  /// may wait for this one), raises RuntimeError instead.
  void wait_for_step(const char* what) const {
    while (stepping_) {
      if (t_stepping > 0)
        throw std::runtime_error(std::string("World.") + what +
                                 ": the world's step() is running (this is a controller, on its thread or another); "
                                 "a controller may not read a world that is stepping");
      py::gil_scoped_release release;
      std::unique_lock lock(step_mutex_);
      step_done_.wait(lock, [this] { return !stepping_.load(); });
    }
  }

  sim::TargetSpec target_;
  world::Scenario sc_;
  world::World w_;
  std::int64_t series_every_ = 1;
  std::unique_ptr<experiments::SeriesRecorder> series_;
  std::vector<sim::Observer*> observers_;
  std::unique_ptr<experiments::RunLoop> loop_;
  py::object controller_;
  bool broken_ = false;
  std::atomic<bool> stepping_ = false;  ///< written with the GIL and step_mutex_ held
  mutable std::mutex step_mutex_;
  mutable std::condition_variable step_done_;
};

/// The World behind `self` (TypeError when World.__new__ made it without __init__).
inline PyWorld& world_of(py::handle self) { return initialised<PyWorld>(self, "World"); }

}  // namespace swarmbuild::python
