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
#include "swarmbuild/render/trace_recorder.hpp"
#include "swarmbuild/sim/scenarios.hpp"
#include "swarmbuild/sim/step.hpp"
#include "swarmbuild/version.hpp"
#include "swarmbuild/world/faults.hpp"

namespace swarmbuild::python {

class PyWorld {
 public:
  explicit PyWorld(const py::kwargs& kw) {
    // a rule in Python: bound first, so that its parameters and name are known to the keywords
    const bool batched = flag_keyword(kw, "batched", false);
    if (kw.contains("controller") && !kw["controller"].is_none()) {
      rule_ = bind_rule(kw["controller"], batched);
    } else if (batched) {
      throw py::value_error("batched: a batched rule is a controller: World(..., controller=f, batched=True)");
    }
    RunSpec spec =
        read_keywords(kw, {"controller", "series_every", "batched", "record", "disassemble", "reporters"}, rule_.get());
    record_ = flag_keyword(kw, "record", true);
    const bool disassemble = flag_keyword(kw, "disassemble", false);
    if (kw.contains("series_every") && !kw["series_every"].is_none())
      series_every_ = whole_number("series_every", kw["series_every"], 1, 1'000'000'000'000);
    if (kw.contains("reporters") && !kw["reporters"].is_none()) read_reporters(kw["reporters"]);
    if (!rule_ && is_python_algorithm(spec.params.algorithm))
      throw py::value_error("algorithm " + spec.params.algorithm + ": needs controller=f");
    target_ = spec.target;
    inline_name_ = spec.inline_name;
    sc_ = build_scenario(spec, disassemble);
    w_ = sim::make_world(sc_);
    series_ = std::make_unique<experiments::SeriesRecorder>(series_every_);
    observers_.push_back(series_.get());
    // the reporters after the series, so that each of its rows is there when they are called
    if (!reporters_.empty()) {
      reporter_observer_ = std::make_unique<ReporterObserver>(*this);
      observers_.push_back(reporter_observer_.get());
    }
    // the run's recording, from step 0, for its pictures (recording.cpp)
    if (record_) {
      recorder_ = std::make_unique<render::TraceRecorder>();
      observers_.push_back(recorder_.get());
    }
    loop_ = std::make_unique<experiments::RunLoop>(sc_, w_, observers_);
    keep_pickle_state(kw);
  }

  /// Advances by up to n steps (fewer when the run ends); returns whether it has ended. Ctrl-C
  /// (a signal handler that raises) stops it at a step boundary and raises there: the world
  /// is then whole, and steps on from where it stopped (interrupt.hpp).
  bool step(std::int64_t n) {
    if (n < 0) throw py::value_error("step: n must be 0 or more, not " + std::to_string(n));
    if (broken_)
      throw std::runtime_error(
          "World: a step failed half-way (an exception in the controller or a reporter); build a new World");
    if (reporting_) throw std::runtime_error("World: step() called from one of its own reporters");
    // checked and set while holding the GIL: one thread steps a world at a time
    if (stepping_)
      throw std::runtime_error("World: step() is already running (on another thread, or from its controller)");
    set_stepping(true);
    bool finished = true;
    try {
      // step 0's row, before the world moves (the World was no Python object yet when it was
      // made), with the world claimed: no other thread steps it meanwhile
      report_rows(false);
      SignalWatch watch;
      {
        py::gil_scoped_release release;
        const Stepping on_this_thread;
        ControllerScope scope(rule_.get());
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

  /// One record a robot (world.cpp): id, x, y, heading, phase, carrying, on_grid.
  [[nodiscard]] py::array robots(const char* what) const;
  /// The current target's cells (k, 2), or None for unbounded growth (world.cpp).
  [[nodiscard]] py::object target(const char* what) const;
  /// Each block's four side states (world.cpp); ValueError for blocks that keep none.
  [[nodiscard]] py::array side_states(const char* what) const;

  [[nodiscard]] py::dict summary(const char* what) const {
    wait_for_step(what);
    py::dict d = to_python(summary_json(loop_->summary(), target_, inline_name_)).cast<py::dict>();
    // a rule in Python: its name, the algorithm whose blocks it ran with, its form
    if (rule_) d["controller"] = rule_record(*rule_);
    return d;
  }
  /// The series, with a column per reporter (numpy.asarray of its values); step 0's row of the
  /// reporters is made here when no step() has made it yet.
  [[nodiscard]] py::dict series(const char* what) {
    wait_for_step(what);
    if (!reporting_ && reported_.size() < series_->rows().size()) {
      // claimed as a step claims it, so that no other thread steps it while the reporters run
      set_stepping(true);
      try {
        report_rows(false);
      } catch (...) {
        set_stepping(false);
        throw;
      }
      set_stepping(false);
    }
    // the rows copied before any Python object is made (making one may collect garbage, whose
    // finalisers are Python code, during which another thread may step the world), then as
    // many of each reporter's values
    const std::vector<experiments::SeriesRow> rows = series_->rows();
    py::dict out = series_dict(rows);
    std::vector<py::list> values;
    for (const py::list& v : values_)
      values.emplace_back(
          py::reinterpret_steal<py::list>(PyList_GetSlice(v.ptr(), 0, static_cast<py::ssize_t>(rows.size()))));
    const py::module_ np = py::module_::import("numpy");
    for (std::size_t i = 0; i < reporters_.size(); ++i)
      out[py::str(reporters_[i].first)] = np.attr("asarray")(values[i]);
    return out;
  }

  // the run's pictures (recording.cpp)

  /// The run so far as `swarmbuild run --trace` records it (once ended, the same trace byte for
  /// byte). ValueError for World(record=False), which keeps no recording.
  [[nodiscard]] render::Trace recorded_trace(const char* what) const;
  /// The current state as a small self-contained HTML picture (an inline PNG; with record=False,
  /// the text view of `swarmbuild run --watch`).
  [[nodiscard]] std::string picture_html(const char* what) const;
  /// The files the World read (its shape file, then_shape's), which no output may overwrite.
  [[nodiscard]] std::vector<std::string> input_files() const;
  /// The state pickle keeps: (1, the keywords, steps); TypeError when the World is not one of
  /// run parameters only (world.cpp).
  [[nodiscard]] py::tuple pickle_state(const char* what) const;
  /// The World a pickle_state() describes: built from its keywords and stepped as far.
  [[nodiscard]] static std::unique_ptr<PyWorld> from_pickle_state(const py::tuple& state);

 private:
  /// Calls the reporters at the series' rows they have not seen (the SeriesRecorder's, this
  /// observer after it): on the stepping thread, with the GIL, while the world is between steps.
  class ReporterObserver final : public sim::Observer {
   public:
    explicit ReporterObserver(PyWorld& owner) : owner_(owner) {}
    void on_step(const world::Scenario&, const world::World&) override { report(false); }
    void on_finish(const world::Scenario&, const world::World&) override { report(true); }

   private:
    void report(bool finishing) {
      py::gil_scoped_acquire gil;
      owner_.report_rows(finishing);
    }
    PyWorld& owner_;
  };

  /// reporters={"name": f}: checked and kept in order (world.cpp).
  void read_reporters(py::handle reporters);
  /// Calls every reporter for each series row not yet reported; at the run's end, again for a
  /// last row the series has sampled again. Precondition: the GIL is held.
  void report_rows(bool finishing);
  /// Keeps what pickle_state() needs, or why it cannot be given (world.cpp).
  void keep_pickle_state(const py::kwargs& kw);

  /// Marks the thread it lives on as inside a World's step(), where Python runs only as a
  /// controller (thread_local: a controller may read or step other worlds).
  struct Stepping {
    Stepping() { ++t_stepping; }
    ~Stepping() { --t_stepping; }
    Stepping(const Stepping&) = delete;
    Stepping& operator=(const Stepping&) = delete;
  };
  static thread_local int t_stepping;
  /// The world whose reporters run on this thread, if any.
  static thread_local const PyWorld* t_reporting;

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
    // a reporter of this world reads it between two steps, on the thread stepping it
    if (t_reporting == this) return;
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
  std::string inline_name_;
  world::Scenario sc_;
  world::World w_;
  std::int64_t series_every_ = 1;
  std::unique_ptr<experiments::SeriesRecorder> series_;
  bool record_ = true;
  std::unique_ptr<render::TraceRecorder> recorder_;  ///< null with record=False
  std::vector<sim::Observer*> observers_;
  std::unique_ptr<experiments::RunLoop> loop_;
  std::shared_ptr<RuleContext> rule_;  ///< the Python rule, if any
  std::vector<std::pair<std::string, py::object>> reporters_;
  std::vector<py::list> values_;        ///< per reporter, a value a reported row
  std::vector<std::int64_t> reported_;  ///< the step of each reported row
  std::unique_ptr<ReporterObserver> reporter_observer_;
  bool reporting_ = false;      ///< a reporter of this world is running
  py::object pickle_kwargs_;    ///< the keywords pickle_state() gives, or None
  std::string pickle_refusal_;  ///< why it cannot, when it cannot
  bool broken_ = false;
  std::atomic<bool> stepping_ = false;  ///< written with the GIL and step_mutex_ held
  mutable std::mutex step_mutex_;
  mutable std::condition_variable step_done_;
};

/// The World behind `self` (TypeError when World.__new__ made it without __init__).
inline PyWorld& world_of(py::handle self) { return initialised<PyWorld>(self, "World"); }

}  // namespace swarmbuild::python
