// Keyword arguments to a run, and summaries to Python objects (common.hpp).

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <limits>

#include "common.hpp"
#include "controller.hpp"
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

std::string known_keywords(const std::vector<std::string>& extra) {
  std::string out = "square, blocks, shape, params";
  for (const world::ParamInfo& p : world::param_table()) out += ", " + std::string(p.name);
  for (const std::string& e : extra) out += ", " + e;
  return out;
}

RunSpec read_keywords(const py::kwargs& kw, const std::vector<std::string>& extra, RuleContext* rule) {
  RunSpec spec;
  // a Python rule runs on the blocks of the algorithm named (the baseline's by default): known
  // before its parameters are read
  if (rule != nullptr) {
    std::string base = kPythonAlgorithm;
    if (kw.contains("algorithm") && !kw["algorithm"].is_none()) {
      const world::ParamValue v = param_value("algorithm", kw["algorithm"]);
      const auto* text = std::get_if<std::string>(&v);
      if (text == nullptr) throw py::value_error("algorithm: expected an algorithm's name");
      base = *text;
    }
    set_rule_base(*rule, base);
  }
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
        std::string full = pk.cast<std::string>();
        // a Python rule's own: "NAME.KEY" (or "python:NAME.KEY") is its algorithm's
        if (rule != nullptr) {
          for (const std::string& own : {rule_name(*rule) + ".", std::string(kRulePrefix) + rule_name(*rule) + "."})
            if (full.starts_with(own)) {
              full = rule_algorithm(*rule) + "." + full.substr(own.size());
              break;
            }
        }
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
  // a Python rule runs as "python:NAME" with the blocks of the algorithm named
  if (rule != nullptr) spec.params.algorithm = rule_algorithm(*rule);
  // a run takes its own algorithm's parameters only
  if (std::string problem = algorithms::foreign_param_problem(spec.params); !problem.empty())
    throw py::value_error("params: " + problem);
  return spec;
}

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
}  // namespace swarmbuild::python
