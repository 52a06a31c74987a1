// Keyword arguments to a run, and summaries to Python objects (common.hpp).

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <fmt/format.h>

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
#include "swarmbuild/output/text.hpp"
#include "swarmbuild/sim/scenarios.hpp"
#include "swarmbuild/sim/step.hpp"
#include "swarmbuild/version.hpp"
#include "swarmbuild/world/faults.hpp"
#include "swarmbuild/world/reuse.hpp"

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

bool flag_keyword(const py::kwargs& kw, const char* name, bool otherwise) {
  if (!kw.contains(name) || kw[name].is_none()) return otherwise;
  const py::object v = kw[name];
  if (!py::isinstance<py::bool_>(v))
    throw py::value_error(std::string(name) + ": expected True or False, not " + py::repr(v).cast<std::string>());
  return v.cast<bool>();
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

namespace {

/// The shape in `file`, read and checked as `swarmbuild run` reads a --shape or --then-shape file
/// (apps/swarmbuild/commands.cpp's load_target): the file's own problems first, then, magnified
/// `scale` times, the magnified shape's. Problems as one line, or empty.
std::string load_target(const std::string& file, int scale, shape::Shape& out) {
  std::vector<std::string> problems;
  try {
    io::LoadedShape loaded = io::load_shape_file(file);
    if (scale > 1) {
      if (problems = io::check_shape(loaded); !problems.empty()) return io::one_line(problems, file);
      loaded = io::scale_shape(loaded, scale);
    }
    problems = io::check_shape(loaded);
    out = std::move(loaded.shape);
  } catch (const io::ShapeFileError& e) {
    problems.emplace_back(e.what());
  }
  return problems.empty() ? std::string() : io::one_line(problems, file);
}

/// The targets of then_shape (docs/reuse.md) added to `sc`, read and refused as `swarmbuild run
/// --then-shape` reads and refuses them (its add_then_shapes), named by the keyword.
void add_then_shapes(const sim::TargetSpec& target, world::Scenario& sc) {
  if (sc.params.then_shape.empty()) return;
  std::vector<world::ThenShapeAt> list;
  if (const std::string problem = world::parse_then_shapes(sc.params.then_shape, &list); !problem.empty())
    throw py::value_error("then_shape: " + problem);
  std::int64_t cells = sc.target.size();
  for (const world::ThenShapeAt& at : list) {
    // a step the run stops before is refused before its shape is read
    if (const std::int64_t bound = sim::step_bound(sc); at.step >= bound)
      throw py::value_error(fmt::format(
          "then_shape: {}@{} is never reached: the run stops at step {} ({}); give a step below it{}",
          output::one_line(at.file), at.step, bound,
          sc.params.max_steps > 0 ? "max_steps" : "max_steps 0: the automatic bound of the targets before it",
          sc.params.max_steps > 0 ? " or a larger max_steps" : ", or max_steps above it"));
    shape::Shape next;
    if (const std::string problem = load_target(at.file, target.scale, next); !problem.empty())
      throw py::value_error("then_shape: " + problem);
    // every target is held for the whole run: a bound on all of them together
    cells += next.size();
    if (cells > sim::kMaxRunTargetCells)
      throw py::value_error(fmt::format(
          "then_shape: {}: the run's targets hold more than {} cells together (sim::kMaxRunTargetCells, four of "
          "the largest shape); use fewer or smaller targets",
          output::one_line(at.file), sim::kMaxRunTargetCells));
    sc = sim::then_shape_scenario(std::move(sc), std::move(next), at.step);
  }
}

}  // namespace

world::Scenario build_scenario(const RunSpec& spec, bool disassemble) {
  // a structure to take apart (§7.1, `swarmbuild disassemble`), or a target to build
  if (disassemble) {
    if (spec.target.given() != 1) throw py::value_error("disassemble: give exactly one of shape=PATH or square=N");
    if (std::string problem = sim::disassembly_problem(spec.target, spec.params); !problem.empty())
      throw py::value_error(problem);
  } else {
    if (spec.target.given() != 1) throw py::value_error("run: give exactly one of shape=PATH, square=N or blocks=N");
    if (std::string problem = sim::combination_problem(spec.target, spec.params); !problem.empty())
      throw py::value_error(problem);
  }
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
  // the targets that take over, read as the CLI reads them (a finite first target only)
  if (spec.target.blocks == 0) add_then_shapes(spec.target, sc);
  if (std::string problem = sim::workspace_problem(sc); !problem.empty()) throw py::value_error(problem);
  sc.disassemble = disassemble;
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
