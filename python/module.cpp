// The Python module (`import swarmbuild`; docs/python.md): run(), World, sweep() and the View a
// Python controller is given, over the library's own layers. Every name a keyword may have
// comes from the parameter table (world/params.hpp) and the target keys; every value is
// checked by the library's own checks, whose one-line messages become ValueError.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <dlfcn.h>

#include <atomic>
#include <condition_variable>
#include <cstdlib>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "controller.hpp"
#include "instance.hpp"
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

namespace py = pybind11;

namespace swarmbuild::python {

namespace {

// --- JSON to Python -------------------------------------------------------------------------

py::object to_python(const nlohmann::json& j) {
  switch (j.type()) {
    case nlohmann::json::value_t::null:
      return py::none();
    case nlohmann::json::value_t::boolean:
      return py::bool_(j.get<bool>());
    case nlohmann::json::value_t::number_integer:
      return py::int_(j.get<std::int64_t>());
    case nlohmann::json::value_t::number_unsigned:
      return py::int_(j.get<std::uint64_t>());
    case nlohmann::json::value_t::number_float:
      return py::float_(j.get<double>());
    case nlohmann::json::value_t::string:
      return py::str(j.get<std::string>());
    case nlohmann::json::value_t::array: {
      py::list out;
      for (const nlohmann::json& e : j) out.append(to_python(e));
      return out;
    }
    case nlohmann::json::value_t::object: {
      py::dict out;
      for (const auto& [k, v] : j.items()) out[py::str(k)] = to_python(v);
      return out;
    }
    case nlohmann::json::value_t::binary:
    case nlohmann::json::value_t::discarded:
      break;
  }
  return py::none();
}

// --- keywords to a scenario ----------------------------------------------------------------

/// A keyword's value as the library reads parameter values; ValueError for other types.
world::ParamValue param_value(const std::string& name, py::handle v) {
  if (py::isinstance<py::bool_>(v)) return v.cast<bool>();
  if (py::isinstance<py::int_>(v)) {
    // a negative number, or one beyond int64 (a seed up to 2^64 - 1)
    const py::int_ i = py::reinterpret_borrow<py::int_>(v);
    if (i < py::int_(0)) {
      if (i < py::int_(std::numeric_limits<std::int64_t>::min()))
        throw py::value_error(name + ": " + py::str(v).cast<std::string>() + " is out of range");
      return i.cast<std::int64_t>();
    }
    if (i > py::int_(std::numeric_limits<std::uint64_t>::max()))
      throw py::value_error(name + ": " + py::str(v).cast<std::string>() + " is out of range");
    return i.cast<std::uint64_t>();
  }
  if (py::isinstance<py::float_>(v)) return v.cast<double>();
  if (py::isinstance<py::str>(v)) return v.cast<std::string>();
  if (py::hasattr(v, "__fspath__")) return py::module_::import("os").attr("fspath")(v).cast<std::string>();
  throw py::value_error(name + ": expected a number, a boolean or text, not " +
                        py::str(py::type::of(v).attr("__name__")).cast<std::string>());
}

/// The names a run may be given, for messages.
std::string known_keywords(const std::vector<std::string>& extra) {
  std::string out = "square, blocks, shape, params";
  for (const world::ParamInfo& p : world::param_table()) out += ", " + std::string(p.name);
  for (const std::string& e : extra) out += ", " + e;
  return out;
}

struct RunSpec {
  sim::TargetSpec target;
  world::Params params;
  std::vector<std::string> given;  ///< the parameters the keywords set
};

/// Reads the target and parameter keywords; the others (named in `extra`) are left to the
/// caller, and any other name is refused.
RunSpec read_keywords(const py::kwargs& kw, const std::vector<std::string>& extra) {
  RunSpec spec;
  for (const auto& [key, value] : kw) {
    const std::string name = key.cast<std::string>();
    if (std::find(extra.begin(), extra.end(), name) != extra.end()) continue;
    if (value.is_none()) continue;
    // the algorithm's own parameters: params={"hesitant.p": 0.5}
    if (name == "params") {
      if (!py::isinstance<py::dict>(value))
        throw py::value_error("params: expected a dict of algorithm parameters, like {\"hesitant.p\": 0.5}");
      for (const auto& [pk, pv] : value.cast<py::dict>()) {
        if (!py::isinstance<py::str>(pk)) throw py::value_error("params: a key must be text, like \"hesitant.p\"");
        const std::string full = pk.cast<std::string>();
        if (std::string problem = algorithms::set_algorithm_param(spec.params, full, param_value(full, pv));
            !problem.empty())
          throw py::value_error(problem);
        spec.given.push_back(full);
      }
      continue;
    }
    if (name == "square" || name == "blocks" || name == "shape") {
      if (std::string problem = sim::set_target_key(spec.target, name, param_value(name, value)); !problem.empty())
        throw py::value_error(problem);
      continue;
    }
    const world::ParamInfo* info = world::find_param(name);
    if (info == nullptr) throw py::value_error("unknown keyword '" + name + "' (known: " + known_keywords(extra) + ")");
    const world::ParamValue v = param_value(name, value);
    if (std::string problem = world::set_param(spec.params, name, v); !problem.empty()) throw py::value_error(problem);
    if (const auto* text = std::get_if<std::string>(&v); text && name != "algorithm")
      if (std::string problem = world::text_param_problem(name, *text); !problem.empty())
        throw py::value_error(problem);
    spec.given.push_back(name);
  }
  // a run takes its own algorithm's parameters only
  if (std::string problem = algorithms::foreign_param_problem(spec.params); !problem.empty())
    throw py::value_error("params: " + problem);
  return spec;
}

/// The scenario of `spec`, checked as `swarmbuild run` checks it; ValueError with the
/// library's message.
world::Scenario build_scenario(const RunSpec& spec) {
  if (spec.target.given() != 1) throw py::value_error("run: give exactly one of shape=PATH, square=N or blocks=N");
  if (std::string problem = sim::combination_problem(spec.target, spec.params); !problem.empty())
    throw py::value_error(problem);
  // the shapes of then_shape are read by swarmbuild run only (docs/reuse.md)
  if (!spec.params.then_shape.empty())
    throw py::value_error("then_shape: not available from Python yet; use swarmbuild run --then-shape");
  world::Scenario sc;
  if (spec.target.blocks > 0) {
    sc = sim::unbounded_scenario(spec.target.blocks, spec.params);
  } else if (spec.target.square > 0) {
    sc = sim::square_scenario(spec.target.square, spec.params);
  } else {
    shape::Shape target;
    if (std::string error; !io::load_valid_shape(spec.target.shape, target, error)) throw py::value_error(error);
    sc = sim::shape_scenario(std::move(target), spec.params);
  }
  if (std::string problem = sim::workspace_problem(sc); !problem.empty()) throw py::value_error(problem);
  return sc;
}

std::string needs_controller(const std::string& algorithm) {
  return "algorithm " + algorithm + ": a Python robot rule runs in swarmbuild.World(..., controller=f)";
}

// --- run() ------------------------------------------------------------------------------------

py::dict run(const py::kwargs& kw) {
  const RunSpec spec = read_keywords(kw, {});
  if (is_python_algorithm(spec.params.algorithm)) throw py::value_error(needs_controller(spec.params.algorithm));
  const world::Scenario sc = build_scenario(spec);
  nlohmann::json j;
  {
    py::gil_scoped_release release;
    world::World w = sim::make_world(sc);
    const experiments::Summary s = experiments::run(sc, w);
    j = io::summary_to_json(s, spec.target.name(), &spec.target);
  }
  return to_python(j).cast<py::dict>();
}

// --- World ------------------------------------------------------------------------------------

py::dict series_dict(const std::vector<experiments::SeriesRow>& rows) {
  py::dict out;
  std::vector<std::vector<std::int64_t>> columns(experiments::series_columns().size());
  for (const experiments::SeriesRow& row : rows) {
    std::size_t i = 0;
    experiments::for_each_series_column(
        row, [&](const experiments::SeriesColumn&, std::int64_t v) { columns[i++].push_back(v); });
  }
  std::size_t i = 0;
  for (const experiments::SeriesColumn& c : experiments::series_columns()) {
    const std::vector<std::int64_t>& values = columns[i++];
    out[py::str(std::string(c.name))] =
        py::array_t<std::int64_t>(static_cast<py::ssize_t>(values.size()), values.data());
  }
  return out;
}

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

  /// Advances by up to n steps (fewer when the run ends); returns whether it has ended.
  bool step(std::int64_t n) {
    if (n < 0) throw py::value_error("step: n must be 0 or more, not " + std::to_string(n));
    if (broken_)
      throw std::runtime_error("World: a step failed half-way (an exception in the controller); build a new World");
    // checked and set while holding the GIL: one thread steps a world at a time
    if (stepping_)
      throw std::runtime_error("World: step() is already running (on another thread, or from its controller)");
    set_stepping(true);
    try {
      bool ended = false;
      {
        py::gil_scoped_release release;
        const Stepping on_this_thread;
        ControllerScope scope(controller_ ? &controller_ : nullptr);
        ended = loop_->advance(n);
      }
      set_stepping(false);
      return ended;
    } catch (...) {
      broken_ = true;
      set_stepping(false);
      throw;
    }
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

thread_local int PyWorld::t_stepping = 0;

/// The World behind `self` (TypeError when World.__new__ made it without __init__).
PyWorld& world_of(py::handle self) { return initialised<PyWorld>(self, "World"); }

// --- sweep() ----------------------------------------------------------------------------------

/// A results.csv field as Python sees it: its column's type.
py::object typed_field(const std::string& column, const std::string& text) {
  if (column == "point" || column == "run" || column == "square" || column == "blocks")
    return py::int_(std::stoll(text));
  if (column == "seed") return py::int_(std::stoull(text));
  if (column == "target" || column == "shape") return py::str(text);
  for (const experiments::ResultInfo& r : experiments::result_table())
    if (r.name == column) {
      if (r.type == "bool") return py::bool_(text == "1");
      if (r.type == "integer") return py::int_(std::stoll(text));
      return py::float_(std::stod(text));
    }
  // an algorithm's own parameter, by its full name ("hesitant.p")
  const world::ParamInfo* p = world::find_param(column);
  if (const std::size_t dot = column.find('.'); p == nullptr && dot != std::string::npos)
    if (const algorithms::Algorithm* a = algorithms::find_algorithm(column.substr(0, dot)))
      p = algorithms::find_algorithm_param(*a, column.substr(dot + 1));
  if (p != nullptr) switch (p->kind) {
      case world::ParamKind::integer:
        return py::int_(std::stoll(text));
      case world::ParamKind::unsigned_integer:
        return py::int_(std::stoull(text));
      case world::ParamKind::real:
        return py::float_(std::stod(text));
      case world::ParamKind::boolean:
        return py::bool_(text == "true");
      case world::ParamKind::text:
        break;
    }
  return py::str(text);
}

// --- plug-ins ---------------------------------------------------------------------------------

/// Python loads this module RTLD_LOCAL, so a library it loads later would not find the core's
/// symbols: the module makes itself global (once; a second time changes nothing) first.
void export_core_symbols() {
  Dl_info self{};
  if (::dladdr(reinterpret_cast<void*>(&export_core_symbols), &self) != 0 && self.dli_fname != nullptr)
    (void)::dlopen(self.dli_fname, RTLD_NOW | RTLD_NOLOAD | RTLD_GLOBAL);
}

/// swarmbuild.load_plugin(path): the plug-in's record; ValueError with the loader's one line.
py::dict load_plugin(const std::string& path) {
  export_core_symbols();
  if (const std::string problem = algorithms::load_plugin(path); !problem.empty()) throw py::value_error(problem);
  algorithms::LoadedPlugin loaded;
  (void)algorithms::find_loaded_plugin(path, loaded);
  py::dict d;
  d["path"] = loaded.path;
  d["sha256"] = loaded.sha256;
  py::list names;
  for (const std::string& n : loaded.algorithms) names.append(n);
  d["algorithms"] = names;
  return d;
}

py::list sweep_file(const std::string& path, std::optional<int> threads, const std::string& out) {
  experiments::SweepConfig cfg;
  // a config's plug-ins find the core's symbols too
  export_core_symbols();
  try {
    cfg = experiments::load_sweep_config(path, io::load_valid_shape);
  } catch (const experiments::ConfigError& e) {
    throw py::value_error(e.what());
  }
  for (const experiments::SweepPoint& p : cfg.points)
    if (is_python_algorithm(p.params.algorithm))
      throw py::value_error(path + ": " + needs_controller(p.params.algorithm));
  if (threads && *threads < 0)
    throw py::value_error("threads: expected 0 (every core) or more, not " + std::to_string(*threads));
  experiments::SweepOptions options;
  options.threads = threads.value_or(0);
  std::vector<std::string> rows;
  {
    py::gil_scoped_release release;
    try {
      rows = experiments::run_config_sweep(cfg, out, options, std::string(swarmbuild::version()));
    } catch (const experiments::SweepError& e) {
      throw std::runtime_error(e.what());
    }
  }
  const std::vector<std::string> header = experiments::split_csv(experiments::sweep_header(cfg.grid_keys));
  py::list out_rows;
  for (std::string& row : rows) {
    if (!row.empty() && row.back() == '\n') row.pop_back();
    const std::vector<std::string> fields = experiments::split_csv(row);
    py::dict d;
    for (std::size_t i = 0; i < header.size() && i < fields.size(); ++i)
      d[py::str(header[i])] = typed_field(header[i], fields[i]);
    out_rows.append(d);
  }
  return out_rows;
}

}  // namespace

}  // namespace swarmbuild::python

PYBIND11_MODULE(_core, m) {
  using namespace swarmbuild;
  using namespace swarmbuild::python;
  m.doc() = "swarmbuild: robot swarms building structures (Werfel, Bar-Yam & Nagpal 2005); docs/python.md";
  prepare_numpy();
  register_python_algorithms();
  // the plug-ins of SWARMBUILD_PLUGIN_PATH, as every swarmbuild tool loads them
  if (std::getenv("SWARMBUILD_PLUGIN_PATH") != nullptr && *std::getenv("SWARMBUILD_PLUGIN_PATH") != '\0') {
    export_core_symbols();
    if (const std::string problem = algorithms::load_plugin_path_from_environment(); !problem.empty())
      throw py::import_error(problem);
  }
  bind_view(m);
  m.attr("__version__") = std::string(swarmbuild::version());

  m.def("run", &run,
        "run(*, square=N | blocks=N | shape=PATH, <any run parameter>=value, params={\"ALGORITHM.KEY\": value}) -> "
        "dict\n\n"
        "Runs to the end and returns the summary `swarmbuild run --json` writes (same keys, same values).");

  py::class_<PyWorld>(m, "World",
                      "World(*, square=N | blocks=N | shape=PATH, <any run parameter>=value, controller=None, "
                      "series_every=1)\n\nA run stepped from Python.")
      .def(py::init([](const py::kwargs& kw) { return std::make_unique<PyWorld>(kw); }))
      .def(
          "step", [](py::handle self, std::int64_t n) { return world_of(self).step(n); }, py::arg("n") = 1,
          "Advances by up to n steps (fewer when the run ends); returns True once it has ended")
      .def_property_readonly(
          "steps", [](py::handle self) { return world_of(self).steps("steps"); }, "steps simulated")
      .def_property_readonly(
          "completed", [](py::handle self) { return world_of(self).completed("completed"); },
          "the structure holds every block of the target")
      .def_property_readonly(
          "stuck", [](py::handle self) { return world_of(self).stuck("stuck"); },
          "the run ended because it could no longer progress")
      .def_property_readonly(
          "ended", [](py::handle self) { return world_of(self).ended("ended"); },
          "completed, stuck, at max_steps, or stopped")
      .def(
          "blocks", [](py::handle self) { return world_of(self).blocks("blocks"); },
          "the structure's cells, numpy int64 array (k, 2): x east, y north, the marker at (0, 0), in placement order")
      .def(
          "robots", [](py::handle self) { return world_of(self).robots("robots"); },
          "numpy int64 array (n, 3), one row per robot: x, y, carrying (1/0); a robot off the grid keeps its last "
          "cell")
      .def(
          "summary", [](py::handle self) { return world_of(self).summary("summary"); },
          "the summary so far, as run() returns it (the final one once ended)")
      .def(
          "series", [](py::handle self) { return world_of(self).series("series"); },
          "per-step data so far: {column: numpy int64 array}, a row at step 0, every series_every steps and at the "
          "last step");

  m.def(
      "parameters",
      [] {
        py::list out;
        for (const world::ParamInfo& p : world::param_table()) {
          py::dict d;
          d["name"] = std::string(p.name);
          d["default"] = std::string(p.default_text);
          d["range"] = p.range_text();
          d["unit"] = std::string(p.unit);
          d["help"] = std::string(p.help);
          out.append(d);
        }
        return out;
      },
      "the run parameters (world/params.hpp's table): name, default, range, unit, help");
  m.def(
      "algorithms",
      [] {
        py::list out;
        for (const algorithms::Algorithm* a : algorithms::all_algorithms()) out.append(std::string(a->name()));
        return out;
      },
      "the registered algorithm names");
  m.def("_sweep", &sweep_file, py::arg("path"), py::arg("threads"), py::arg("out"));
  m.def("_load_plugin", &load_plugin, py::arg("path"));
}
