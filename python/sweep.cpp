// The sweep engine from Python: swarmbuild.sweep (docs/python.md).

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <atomic>
#include <condition_variable>
#include <exception>
#include <filesystem>
#include <mutex>
#include <optional>
#include <thread>

#include "common.hpp"
#include "controller.hpp"
#include "interrupt.hpp"
#include "swarmbuild/algorithms/parameters.hpp"
#include "swarmbuild/algorithms/plugin_loader.hpp"
#include "swarmbuild/algorithms/registry.hpp"
#include "swarmbuild/experiments/run.hpp"
#include "swarmbuild/experiments/series.hpp"
#include "swarmbuild/experiments/sweep.hpp"
#include "swarmbuild/experiments/sweep_config.hpp"
#include "swarmbuild/experiments/sweep_folder.hpp"
#include "swarmbuild/io/shape_file.hpp"
#include "swarmbuild/io/summary_json.hpp"
#include "swarmbuild/sim/scenarios.hpp"
#include "swarmbuild/sim/step.hpp"
#include "swarmbuild/version.hpp"
#include "swarmbuild/world/faults.hpp"

namespace swarmbuild::python {

namespace {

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

/// Sets the points of `cfg` that run the Python rule `rule` (swarmbuild.sweep(..., rule=f)): those
/// whose algorithm is the rule's ("python:NAME"), on the blocks of `base`; or, when none names
/// it, every point, on the blocks of its own algorithm (which the points must share). Returns
/// the rule's context for the sweep's runs.
std::shared_ptr<RuleContext> rule_points(experiments::SweepConfig& cfg, const std::shared_ptr<RuleContext>& named,
                                         py::handle rule, bool batched, bool base_given, const std::string& path) {
  const std::string algorithm = rule_algorithm(*named);
  bool any = false;
  std::vector<std::string> others;
  for (const experiments::SweepPoint& p : cfg.points) {
    if (p.params.algorithm == algorithm) {
      any = true;
    } else {
      if (is_python_algorithm(p.params.algorithm))
        throw py::value_error(path + ": algorithm " + p.params.algorithm + ": not the rule given (" + algorithm + ")");
      if (std::find(others.begin(), others.end(), p.params.algorithm) == others.end())
        others.push_back(p.params.algorithm);
    }
  }
  if (any) return named;
  if (base_given)
    throw py::value_error(path + ": no point runs the rule (algorithm = \"" + algorithm +
                          "\"); without such points every point runs it, on its own algorithm's blocks, and base= "
                          "is not given");
  if (others.size() != 1)
    throw py::value_error(path + ": the points run on several algorithms; name the rule's points (algorithm = \"" +
                          algorithm + "\") and give its blocks' algorithm as base=");
  auto ctx = bind_rule(rule, batched);
  set_rule_base(*ctx, others.front());
  const std::string own = rule_algorithm(*ctx);
  for (experiments::SweepPoint& p : cfg.points) {
    // the rule's parameters, held under the name it was first registered by
    std::vector<std::pair<std::string, world::ParamValue>> moved;
    for (const auto& [k, v] : p.params.algorithm_params)
      if (k.starts_with(algorithm + ".")) moved.emplace_back(own + k.substr(algorithm.size()), v);
    p.params.algorithm_params.erase_if([&](const auto& e) { return e.first.starts_with(algorithm + "."); });
    for (auto& [k, v] : moved) p.params.algorithm_params.set(k, v);
    p.params.algorithm = own;
  }
  return ctx;
}

/// run_config_sweep on a thread of its own, while this one (with the GIL released) asks for
/// Ctrl-C; a signal handler that raises stops the sweep (SweepOptions::stop), waits for its
/// threads, and is raised here. The folder is then as a killed `swarmbuild sweep` leaves it.
std::vector<std::string> run_watched(const experiments::SweepConfig& cfg, const std::string& out,
                                     experiments::SweepOptions options) {
  std::atomic<bool> stop{false};
  options.stop = &stop;
  std::vector<std::string> rows;
  std::exception_ptr failure;
  bool interrupted = false;
  {
    SignalWatch watch;
    py::gil_scoped_release release;
    std::mutex lock;
    std::condition_variable done_cv;
    bool done = false;
    std::thread sweeping([&] {
      try {
        rows = experiments::run_config_sweep(cfg, out, options, std::string(swarmbuild::version()));
      } catch (...) {
        failure = std::current_exception();
      }
      const std::lock_guard guard(lock);
      done = true;
      done_cv.notify_all();
    });
    std::unique_lock wait(lock);
    while (!done) {
      done_cv.wait_for(wait, SignalWatch::kInterval);
      if (done || interrupted) continue;
      wait.unlock();
      if (watch.raised()) {
        interrupted = true;
        stop.store(true);
      }
      wait.lock();
    }
    wait.unlock();
    sweeping.join();
  }
  // the handler's exception (KeyboardInterrupt) before whatever the stop made the runs throw
  if (interrupted) throw py::error_already_set();
  if (failure) {
    try {
      std::rethrow_exception(failure);
    } catch (const experiments::SweepError& e) {
      throw std::runtime_error(e.what());
    }
  }
  return rows;
}

py::list sweep_file(const std::string& path, std::optional<int> threads, const std::string& out, bool resume,
                    bool force, py::handle rule, bool batched, std::optional<std::string> base,
                    std::optional<int> processes) {
  experiments::SweepConfig cfg;
  // a config's plug-ins find the core's symbols too
  export_core_symbols();
  // a rule in Python: registered first, so that a config may name it and its parameters
  std::shared_ptr<RuleContext> named;
  if (!rule.is_none()) {
    named = bind_rule(rule, batched);
    set_rule_base(*named, base.value_or(kPythonAlgorithm));
  } else if (batched || base) {
    throw py::value_error(std::string(batched ? "batched" : "base") + ": goes with rule=f");
  }
  try {
    cfg = experiments::load_sweep_config(path, io::load_valid_shape);
  } catch (const experiments::ConfigError& e) {
    throw py::value_error(e.what());
  }
  std::vector<std::shared_ptr<RuleContext>> rules;
  if (named) {
    rules.push_back(rule_points(cfg, named, rule, batched, base.has_value(), path));
  } else {
    for (const experiments::SweepPoint& p : cfg.points)
      if (is_python_algorithm(p.params.algorithm))
        throw py::value_error(path + ": " + needs_controller(p.params.algorithm) + " (or sweep(config, rule=f))");
  }
  if (threads && *threads < 0)
    throw py::value_error("threads: expected 0 (every core) or more, not " + std::to_string(*threads));
  if (processes && *processes < 1)
    throw py::value_error("processes: expected 1 or more worker processes, not " + std::to_string(*processes));
  // another sweep's results are not replaced without a word, as `swarmbuild sweep` refuses them
  if (const std::string taken =
          experiments::sweep_folder_problem(out, resume, force, {"out", "resume=True", "force=True"});
      !taken.empty())
    throw py::value_error(taken);
  // the series files of the sweep this one replaces, removed once the new results are in place
  const std::vector<std::filesystem::path> old_series =
      resume ? std::vector<std::filesystem::path>{} : experiments::sweep_series_files(out);
  experiments::SweepOptions options;
  // a rule in Python takes the interpreter for each call: its runs go one at a time in a process
  options.threads = named ? 1 : threads.value_or(0);
  options.resume = resume;
  set_process_rules(rules);
  std::vector<std::string> rows;
  try {
    if (processes && *processes > 1) {
      // the workers are forked from this thread, which hands them their runs and asks for Ctrl-C
      const std::unique_ptr<experiments::JobExecutor> workers = make_process_executor(*processes);
      options.executor = workers.get();
      py::gil_scoped_release release;
      try {
        rows = experiments::run_config_sweep(cfg, out, options, std::string(swarmbuild::version()));
      } catch (const experiments::SweepError& e) {
        throw std::runtime_error(e.what());
      }
    } else {
      rows = run_watched(cfg, out, options);
    }
  } catch (...) {
    set_process_rules({});
    throw;
  }
  set_process_rules({});
  experiments::remove_unwritten_series(old_series, cfg, {}, out);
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

void bind_sweep(py::module_& m) {
  m.def("_sweep", &sweep_file, py::arg("path"), py::arg("threads"), py::arg("out"), py::arg("resume") = false,
        py::arg("force") = false, py::arg("rule") = py::none(), py::arg("batched") = false,
        py::arg("base") = py::none(), py::arg("processes") = py::none());
  // for sweep()'s dicts (swarmbuild/__init__.py)
  m.def("_integer_parameter", &integer_parameter, py::arg("name"));
  m.def("_nearest", &nearest_name, py::arg("wrong"), py::arg("names"));
}

}  // namespace swarmbuild::python
