#pragma once
// What the module's parts share (docs/python.md): the JSON of summaries as Python objects,
// keyword arguments read into a run's target and parameters by the library's own checks, and
// the functions that add each part's names to the module.

#include <pybind11/pybind11.h>

#include <nlohmann/json.hpp>

#include <memory>
#include <string>
#include <vector>

#include "swarmbuild/experiments/series.hpp"
#include "swarmbuild/sim/scenarios.hpp"
#include "swarmbuild/world/params.hpp"
#include "swarmbuild/world/scenario.hpp"

namespace swarmbuild::python {

namespace py = pybind11;

/// A JSON value as the Python object json.loads would make.
[[nodiscard]] py::object to_python(const nlohmann::json& j);

/// A keyword's value as the library reads parameter values; ValueError for other types.
[[nodiscard]] world::ParamValue param_value(const std::string& name, py::handle v);

/// The names a run may be given, for messages.
[[nodiscard]] std::string known_keywords(const std::vector<std::string>& extra);

/// Keyword `name` of `kw` when True or False (absent or None: `otherwise`); ValueError otherwise.
[[nodiscard]] bool flag_keyword(const py::kwargs& kw, const char* name, bool otherwise);

struct RunSpec {
  sim::TargetSpec target;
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

/// "algorithm NAME: a Python robot rule runs in swarmbuild.World(..., controller=f)".
[[nodiscard]] std::string needs_controller(const std::string& algorithm);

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
