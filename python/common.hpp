#pragma once
// What the module's parts share (docs/python.md): the JSON of summaries as Python objects,
// keyword arguments read into a run's target and parameters by the library's own checks, and
// the functions that add each part's names to the module.

#include <pybind11/pybind11.h>

#include <nlohmann/json.hpp>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "swarmbuild/experiments/run.hpp"
#include "swarmbuild/experiments/series.hpp"
#include "swarmbuild/shape/shape.hpp"
#include "swarmbuild/sim/scenarios.hpp"
#include "swarmbuild/world/params.hpp"
#include "swarmbuild/world/scenario.hpp"

namespace swarmbuild::python {

namespace py = pybind11;

/// A JSON value as the Python object json.loads would make.
[[nodiscard]] py::object to_python(const nlohmann::json& j);

/// `v` as a plain Python value: a numpy scalar or 0-d array as the Python int, float, bool or
/// str it holds (`np.int64(3)` as 3); anything else as it is.
[[nodiscard]] py::object plain(py::handle v);

/// A keyword's value as the library reads parameter values (numpy scalars as their Python
/// values); ValueError for other types, naming `name`.
[[nodiscard]] world::ParamValue param_value(const std::string& name, py::handle v);

/// A whole number in lo..hi (a Python or numpy integer, not a bool or a float); TypeError or
/// ValueError naming `what` otherwise.
[[nodiscard]] std::int64_t whole_number(const std::string& what, py::handle v, std::int64_t lo, std::int64_t hi);

/// True or False (a Python or numpy bool); TypeError naming `what` otherwise.
[[nodiscard]] bool flag(const std::string& what, py::handle v);

/// Whether `name` is a parameter of integer kind (a run parameter, an algorithm's as
/// "hesitant.p", or a target's square, blocks or scale).
[[nodiscard]] bool integer_parameter(const std::string& name);

/// The name of `names` nearest `wrong` when it is close (fewer edits than half its length, at
/// most three, as the CLI suggests options), else "".
[[nodiscard]] std::string nearest_name(std::string_view wrong, const std::vector<std::string>& names);

/// The names a run may be given, for messages.
[[nodiscard]] std::string known_keywords(const std::vector<std::string>& extra);

/// Keyword `name` of `kw` when True or False (absent or None: `otherwise`); ValueError otherwise.
[[nodiscard]] bool flag_keyword(const py::kwargs& kw, const char* name, bool otherwise);

struct RunSpec {
  sim::TargetSpec target;
  /// A shape given in Python (a text grid, a list of cells or an array), checked as a shape
  /// file is; target.shape is then empty and `inline_name` names it in summaries.
  std::optional<shape::Shape> inline_shape;
  std::string inline_name;
  world::Params params;
  std::vector<std::string> given;  ///< the parameters the keywords set
};

class RuleContext;

/// Reads the target and parameter keywords; the others (named in `extra`) are left to the
/// caller, and any other name is refused. With a Python `rule`, the run's algorithm becomes the
/// rule's ("python:NAME") on the blocks of the algorithm named (its base), and its parameters may
/// be named "NAME.KEY".
[[nodiscard]] RunSpec read_keywords(const py::kwargs& kw, const std::vector<std::string>& extra,
                                    RuleContext* rule = nullptr);

/// The scenario of `spec`, checked and built as `swarmbuild run` builds it (then_shape's files
/// read as its --then-shape reads them), or with `disassemble` as `swarmbuild disassemble` builds
/// it (the whole structure to take apart, §7.1); ValueError with the library's message.
[[nodiscard]] world::Scenario build_scenario(const RunSpec& spec, bool disassemble = false);

/// What `swarmbuild shape check` says of a shape= value (a path, a text grid, cells or an array,
/// with `marker` for cells), one line a problem; ValueError when it does not load.
[[nodiscard]] std::vector<std::string> check_shape(py::handle shape, py::handle marker);

/// The summary of a run of `target` as `run --json` writes it; a shape given in Python is named
/// `inline_name` (no file, so no "shape" or "shape_sha256").
[[nodiscard]] nlohmann::json summary_json(const experiments::Summary& s, const sim::TargetSpec& target,
                                          const std::string& inline_name);

/// "algorithm NAME: a Python robot rule runs in swarmbuild.World(..., controller=f)".
[[nodiscard]] std::string needs_controller(const std::string& algorithm);

/// `data` (a dict of columns, or a list of row dicts) as a pandas DataFrame; ImportError naming
/// `what` and Debian's python3-pandas when pandas cannot be imported.
[[nodiscard]] py::object data_frame(const std::string& what, py::handle data);

/// Per-step rows as {column: numpy int64 array}.
[[nodiscard]] py::dict series_dict(const std::vector<experiments::SeriesRow>& rows);

/// Python loads this module RTLD_LOCAL, so a library it loads later would not find the core's
/// symbols: the module makes itself global (once; a second time changes nothing) first.
void export_core_symbols();

}  // namespace swarmbuild::python
namespace swarmbuild::experiments {
class JobExecutor;
}
namespace swarmbuild::python {

/// Runs a sweep's jobs in `count` worker processes forked from this one (workers.cpp).
[[nodiscard]] std::unique_ptr<experiments::JobExecutor> make_process_executor(int count);

// each part adds its names to the module
void bind_world(py::module_& m);
/// World's pictures (save_*, _repr_html_, show) and Replay; after bind_world (recording.cpp).
void bind_pictures(py::module_& m);
void bind_sweep(py::module_& m);
void bind_plugins(py::module_& m);

}  // namespace swarmbuild::python
