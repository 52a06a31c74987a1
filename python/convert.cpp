// Keyword arguments to a run, and summaries to Python objects (common.hpp).

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <fmt/format.h>

#include <algorithm>
#include <array>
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
#include "swarmbuild/io/targets.hpp"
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

py::object plain(py::handle v) {
  // numpy's scalars (np.int64, np.float32, np.bool_, np.str_) and 0-d arrays hold one Python value
  const py::module_ np = py::module_::import("numpy");
  if (py::isinstance(v, np.attr("generic")) ||
      (py::isinstance<py::array>(v) && py::reinterpret_borrow<py::array>(v).ndim() == 0))
    return v.attr("item")();
  return py::reinterpret_borrow<py::object>(v);
}

namespace {

/// The type of `v` as Python names it ("float", "numpy.ndarray").
std::string type_name(py::handle v) {
  const py::handle t = py::type::of(v);
  const std::string module = py::str(t.attr("__module__")).cast<std::string>();
  const std::string name = py::str(t.attr("__name__")).cast<std::string>();
  return module == "builtins" ? name : module + "." + name;
}

std::string shown(py::handle v) { return py::repr(v).cast<std::string>(); }

/// The kind of the parameter `name` (a run parameter, or an algorithm's as "hesitant.p"), or
/// nullptr when there is none of that name.
const world::ParamInfo* param_info(const std::string& name) {
  if (const world::ParamInfo* p = world::find_param(name)) return p;
  if (const std::size_t dot = name.find('.'); dot != std::string::npos)
    if (const algorithms::Algorithm* a = algorithms::find_algorithm(name.substr(0, dot)))
      return algorithms::find_algorithm_param(*a, name.substr(dot + 1));
  return nullptr;
}

/// An integer parameter takes integers only: a float or a bool is refused, as the CLI refuses
/// `--robots 10.0` (the library itself takes 10.0, as a JSON or TOML writer may put it).
void refuse_non_integer(const std::string& name, const world::ParamInfo* info, const world::ParamValue& v,
                        py::handle given) {
  if (info == nullptr || (info->kind != world::ParamKind::integer && info->kind != world::ParamKind::unsigned_integer))
    return;
  if (std::holds_alternative<bool>(v))
    throw py::value_error(name + ": expected an integer, not " + shown(plain(given)) + " (" + type_name(given) + ")");
  if (std::holds_alternative<double>(v)) {
    // the CLI's option: --robots, or --param hesitant.k=VALUE
    const std::string option = world::find_param(name) ? info->option() + " " : "--param " + name + "=";
    throw py::value_error(name + ": expected an integer, not " + shown(plain(given)) + " (" + type_name(given) +
                          "), as the CLI refuses " + option + shown(plain(given)));
  }
}

}  // namespace

world::ParamValue param_value(const std::string& name, py::handle given) {
  if (py::isinstance<py::array>(given))
    if (const auto a = py::reinterpret_borrow<py::array>(given); a.ndim() > 0)
      throw py::value_error(name + ": expected one value, not a numpy array of " + std::to_string(a.size()) +
                            " values");
  const py::object v = plain(given);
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
  throw py::value_error(name + ": expected a number, a boolean or text, not " + type_name(given));
}

std::int64_t whole_number(const std::string& what, py::handle given, std::int64_t lo, std::int64_t hi) {
  const py::object v = plain(given);
  const auto refuse = [&] {
    return what + ": expected a whole number in " + std::to_string(lo) + ".." + std::to_string(hi) + ", not " +
           shown(v);
  };
  if (py::isinstance<py::bool_>(v) || !py::isinstance<py::int_>(v)) {
    if (py::isinstance<py::float_>(v) || py::isinstance<py::bool_>(v)) throw py::value_error(refuse());
    throw py::type_error(refuse() + " (" + type_name(given) + ")");
  }
  const py::int_ i = py::reinterpret_borrow<py::int_>(v);
  if (i < py::int_(lo) || i > py::int_(hi)) throw py::value_error(refuse());
  return i.cast<std::int64_t>();
}

bool flag(const std::string& what, py::handle given) {
  const py::object v = plain(given);
  if (!py::isinstance<py::bool_>(v))
    throw py::type_error(what + ": expected True or False, not " + shown(v) + " (" + type_name(given) + ")");
  return v.cast<bool>();
}

bool integer_parameter(const std::string& name) {
  if (name == "square" || name == "blocks" || name == "scale") return true;
  const world::ParamInfo* info = param_info(name);
  return info != nullptr &&
         (info->kind == world::ParamKind::integer || info->kind == world::ParamKind::unsigned_integer);
}

std::string nearest_name(std::string_view wrong, const std::vector<std::string>& names) {
  std::string best;
  std::size_t best_d = std::min<std::size_t>(4, std::max<std::size_t>(1, (wrong.size() + 1) / 2 + 1));
  for (const std::string& n : names)
    if (const std::size_t d = world::edit_distance(wrong, n); d < best_d) {
      best_d = d;
      best = n;
    }
  return best;
}

namespace {

/// Every keyword a run may be given.
std::vector<std::string> keyword_names(const std::vector<std::string>& extra) {
  std::vector<std::string> out = {"square", "blocks", "shape", "marker", "params"};
  for (const world::ParamInfo& p : world::param_table()) out.emplace_back(p.name);
  out.insert(out.end(), extra.begin(), extra.end());
  return out;
}

}  // namespace

std::string known_keywords(const std::vector<std::string>& extra) {
  std::string out;
  for (const std::string& n : keyword_names(extra)) out += (out.empty() ? "" : ", ") + n;
  return out;
}

// --- targets given in Python ------------------------------------------------------------------

namespace {

using Pair = std::array<std::int64_t, 2>;

/// One cell (x, y): a pair of integers, as a tuple, a list or a numpy array of two.
Pair cell_of(const std::string& what, py::handle v) {
  const py::object c = py::isinstance<py::array>(v) ? py::reinterpret_borrow<py::object>(v).attr("tolist")()
                                                    : py::reinterpret_borrow<py::object>(v);
  if ((!py::isinstance<py::tuple>(c) && !py::isinstance<py::list>(c)) || py::len(c) != 2)
    throw py::type_error(what + ": expected a cell (x, y), not " + shown(v));
  Pair out{};
  for (std::size_t i = 0; i < 2; ++i) {
    const py::object e = plain(c[py::int_(i)]);
    if (py::isinstance<py::bool_>(e) || !py::isinstance<py::int_>(e))
      throw py::type_error(what + ": a cell's x and y are integers, not " + shown(v));
    const py::int_ n = py::reinterpret_borrow<py::int_>(e);
    if (n < py::int_(std::numeric_limits<std::int64_t>::min()) ||
        n > py::int_(std::numeric_limits<std::int64_t>::max()))
      throw py::value_error(what + ": cell " + shown(v) + " is beyond a 64-bit integer");
    out[i] = n.cast<std::int64_t>();
  }
  return out;
}

/// The cells of a list of (x, y) or of a (k, 2) integer array.
std::vector<Pair> cells_of(py::handle v) {
  std::vector<Pair> out;
  if (py::isinstance<py::array>(v)) {
    const auto a = py::reinterpret_borrow<py::array>(v);
    const char kind = a.dtype().kind();
    if (a.ndim() != 2 || a.shape(1) != 2)
      throw py::value_error("shape: a cell array has shape (k, 2), one row (x, y) a cell, not " +
                            py::str(v.attr("shape")).cast<std::string>());
    if (kind != 'i' && kind != 'u')
      throw py::type_error("shape: a cell array holds integers, not " + py::str(a.dtype()).cast<std::string>());
    const auto cells = py::array_t<std::int64_t, py::array::forcecast>::ensure(v);
    if (!cells) throw py::value_error("shape: a cell array's values must fit in a 64-bit integer");
    const auto m = cells.unchecked<2>();
    for (py::ssize_t i = 0; i < m.shape(0); ++i) out.push_back({m(i, 0), m(i, 1)});
  } else {
    for (const py::handle c : v) out.push_back(cell_of("shape", c));
  }
  if (out.empty()) throw py::value_error("shape: no cells (a target holds its marker at least)");
  return out;
}

/// The shape of `cells` with the marker `marker`, loaded as a rectangles file of 1 x 1
/// rectangles would be: the limits checked as each cell comes, positions named "shape:cell X,Y"
/// in the cells' own coordinates.
io::LoadedShape cells_shape(const std::vector<Pair>& cells, Pair marker) {
  if (std::find(cells.begin(), cells.end(), marker) == cells.end())
    throw py::value_error(fmt::format("marker: ({}, {}) is not one of the shape's cells", marker[0], marker[1]));
  Pair lo = cells.front();
  Pair hi = cells.front();
  for (std::size_t i = 0; i < cells.size(); ++i) {
    for (std::size_t a = 0; a < 2; ++a) {
      lo[a] = std::min(lo[a], cells[i][a]);
      hi[a] = std::max(hi[a], cells[i][a]);
    }
    // the span as unsigned, which holds any difference of two 64-bit integers
    const auto span = [&](std::size_t a) {
      return static_cast<std::uint64_t>(hi[a]) - static_cast<std::uint64_t>(lo[a]) + 1U;
    };
    const auto limit = static_cast<std::uint64_t>(shape::kMaxExtent);
    if (span(0) > limit || span(1) > limit || span(0) == 0 || span(1) == 0)
      throw py::value_error(fmt::format(
          "shape:cell {},{}: the cells' bounding box grows to {} by {} cells, more than the limit of {} in width or "
          "height",
          cells[i][0], cells[i][1], span(0), span(1), shape::kMaxExtent));
  }
  if (static_cast<std::int64_t>(cells.size()) > shape::kMaxCells)
    throw py::value_error(fmt::format("shape: more than {} target cells, the limit", shape::kMaxCells));
  // within 4096 of one another, every cell is a small offset from the marker
  std::vector<lattice::Cell> offsets;
  offsets.reserve(cells.size());
  for (const Pair& c : cells)
    offsets.push_back({static_cast<std::int32_t>(c[0] - marker[0]), static_cast<std::int32_t>(c[1] - marker[1])});
  io::LoadedShape out;
  out.shape = shape::Shape::from_cells(offsets, lattice::Cell{0, 0});
  out.path = "shape";
  out.locate = [marker](lattice::Cell c) { return fmt::format("shape:cell {},{}", c.x + marker[0], c.y + marker[1]); };
  return out;
}

/// A text grid (a str holding a newline) or cells given in Python, loaded as a file would be,
/// with the marker given for cells only; ValueError with the loader's message.
io::LoadedShape load_inline(py::handle value, py::handle marker) {
  if (py::isinstance<py::str>(value)) {
    if (!marker.is_none())
      throw py::value_error("marker: a text grid places its marker itself (the one 'M'); drop marker=");
    try {
      return io::parse_text_grid(value.cast<std::string>(), "shape");
    } catch (const io::ShapeFileError& e) {
      throw py::value_error(e.what());
    }
  }
  const std::vector<Pair> cells = cells_of(value);
  return cells_shape(cells, marker.is_none() ? cells.front() : cell_of("marker", marker));
}

/// A shape given in Python, checked as `swarmbuild shape check` checks a file.
void read_inline_shape(RunSpec& spec, py::handle value, py::handle marker) {
  io::LoadedShape loaded = load_inline(value, marker);
  if (const std::vector<std::string> problems = io::check_shape(loaded); !problems.empty())
    throw py::value_error(problems.size() == 1 ? problems.front()
                                               : fmt::format("{} (and {} more problems: swarmbuild.check_shape lists "
                                                             "them)",
                                                             problems.front(), problems.size() - 1));
  spec.inline_name = fmt::format("shape from Python, {} cells", loaded.shape.size());
  spec.inline_shape = std::move(loaded.shape);
}

/// What kind of shape= value `value` is: a path, an inline shape, or neither (TypeError).
bool is_path(py::handle value) {
  if (py::isinstance<py::bytes>(value))
    throw py::type_error("shape: expected text (a path or a text grid), not bytes; decode it first");
  if (py::isinstance<py::str>(value)) return value.cast<std::string>().find('\n') == std::string::npos;
  if (py::hasattr(value, "__fspath__")) return true;
  if (py::isinstance<py::array>(value) || py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value))
    return false;
  throw py::type_error(
      "shape: expected a shape file's path, a text grid (a str holding a newline), a list of (x, y) cells or a (k, "
      "2) integer array, not " +
      type_name(value));
}

constexpr const char* kFileMarker =
    "marker: a shape file places its marker itself ('M', a 'marker' line or the chromatic pixel); drop marker=";

/// The shape keyword: a file's path (str or os.PathLike), a text grid, cells or an array.
void read_shape(RunSpec& spec, py::handle value, py::handle marker) {
  if (!is_path(value)) return read_inline_shape(spec, value, marker);
  if (!marker.is_none()) throw py::value_error(kFileMarker);
  if (std::string problem = sim::set_target_key(spec.target, "shape", param_value("shape", value)); !problem.empty())
    throw py::value_error(problem);
}

}  // namespace

bool flag_keyword(const py::kwargs& kw, const char* name, bool otherwise) {
  if (!kw.contains(name) || kw[name].is_none()) return otherwise;
  // numpy's bool counts as the bool it holds
  const py::object v = plain(kw[name]);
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
  py::object shape = py::none();
  py::object marker = py::none();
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
        const world::ParamValue v = param_value(full, pv);
        refuse_non_integer(full, param_info(full), v, pv);
        if (std::string problem = algorithms::set_algorithm_param(spec.params, full, v); !problem.empty())
          throw py::value_error(problem);
        spec.given.push_back(full);
      }
      continue;
    }
    // the shape and its marker, read together once every keyword is seen
    if (name == "shape" || name == "marker") {
      (name == "shape" ? shape : marker) = py::reinterpret_borrow<py::object>(value);
      continue;
    }
    if (name == "square" || name == "blocks") {
      if (std::string problem = sim::set_target_key(spec.target, name, param_value(name, value)); !problem.empty())
        throw py::value_error(problem);
      continue;
    }
    const world::ParamInfo* info = world::find_param(name);
    if (info == nullptr) {
      const std::string near = nearest_name(name, keyword_names(extra));
      throw py::value_error("unknown keyword '" + name + "'" + (near.empty() ? "" : "; did you mean '" + near + "'?") +
                            " (known: " + known_keywords(extra) + ")");
    }
    const world::ParamValue v = param_value(name, value);
    refuse_non_integer(name, info, v, value);
    if (std::string problem = world::set_param(spec.params, name, v); !problem.empty()) throw py::value_error(problem);
    if (const auto* text = std::get_if<std::string>(&v); text && name != "algorithm")
      if (std::string problem = world::text_param_problem(name, *text); !problem.empty())
        throw py::value_error(problem);
    spec.given.push_back(name);
  }
  if (!shape.is_none()) {
    read_shape(spec, shape, marker);
  } else if (!marker.is_none()) {
    throw py::value_error("marker: places the marker of shape= cells; give shape= too");
  }
  // a Python rule runs as "python:NAME" with the blocks of the algorithm named
  if (rule != nullptr) spec.params.algorithm = rule_algorithm(*rule);
  // a run takes its own algorithm's parameters only
  if (std::string problem = algorithms::foreign_param_problem(spec.params); !problem.empty())
    throw py::value_error("params: " + problem);
  return spec;
}

world::Scenario build_scenario(const RunSpec& spec, bool disassemble) {
  // a shape given in Python counts as the shape file it stands for
  sim::TargetSpec checked = spec.target;
  if (spec.inline_shape && checked.shape.empty()) checked.shape = spec.inline_name;
  // a structure to take apart (§7.1, `swarmbuild disassemble`), or a target to build
  if (disassemble) {
    if (checked.given() != 1) throw py::value_error("disassemble: give exactly one of shape= or square=N");
    if (std::string problem = sim::disassembly_problem(checked, spec.params); !problem.empty())
      throw py::value_error(problem);
  } else {
    if (checked.given() != 1) throw py::value_error("run: give exactly one of shape=, square=N or blocks=N");
    if (std::string problem = sim::combination_problem(checked, spec.params); !problem.empty())
      throw py::value_error(problem);
  }
  world::Scenario sc;
  if (spec.target.blocks > 0) {
    sc = sim::unbounded_scenario(spec.target.blocks, spec.params);
  } else if (spec.target.square > 0) {
    sc = sim::square_scenario(spec.target.square, spec.params);
  } else if (spec.inline_shape) {
    sc = sim::shape_scenario(*spec.inline_shape, spec.params);
  } else {
    shape::Shape target;
    if (std::string error; !io::load_valid_shape(spec.target.shape, target, error)) throw py::value_error(error);
    sc = sim::shape_scenario(std::move(target), spec.params);
  }
  // the targets that take over, read as the CLI reads them (a finite first target only)
  if (spec.target.blocks == 0)
    if (std::string problem = io::add_then_shapes(spec.target, sc, {"then_shape", "max_steps"}); !problem.empty())
      throw py::value_error(problem);
  if (std::string problem = sim::workspace_problem(sc); !problem.empty()) throw py::value_error(problem);
  sc.disassemble = disassemble;
  return sc;
}

std::vector<std::string> check_shape(py::handle value, py::handle marker) {
  if (!is_path(value)) return io::check_shape(load_inline(value, marker));
  if (!marker.is_none()) throw py::value_error(kFileMarker);
  const std::string path = std::get<std::string>(param_value("shape", value));
  try {
    return io::check_shape(io::load_shape_file(path));
  } catch (const io::ShapeFileError& e) {
    throw py::value_error(e.what());
  }
}

nlohmann::json summary_json(const experiments::Summary& s, const sim::TargetSpec& target,
                            const std::string& inline_name) {
  return io::summary_to_json(s, inline_name.empty() ? target.name() : inline_name, &target);
}

std::string needs_controller(const std::string& algorithm) {
  return "algorithm " + algorithm + ": a Python robot rule runs in swarmbuild.World(..., controller=f)";
}

py::object data_frame(const std::string& what, py::handle data) {
  py::module_ pandas;
  try {
    pandas = py::module_::import("pandas");
  } catch (py::error_already_set& e) {
    if (!e.matches(PyExc_ImportError)) throw;
    throw py::import_error(what +
                           "(as_frame=True): needs pandas, which cannot be imported (Debian: apt install "
                           "python3-pandas)");
  }
  return pandas.attr("DataFrame")(data);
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
