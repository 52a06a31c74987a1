// The Python module (`import swarmbuild`; docs/python.md): run(), World, sweep() and the View a
// Python controller is given, over the library's own layers. Every name a keyword may have
// comes from the parameter table (world/params.hpp) and the target keys; every value is
// checked by the library's own checks, whose one-line messages become ValueError. The parts:
// convert.cpp (keywords, summaries), world.hpp/.cpp (World), controller.cpp (rules in
// Python), sweep.cpp, plugins.cpp.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cstdlib>
#include <limits>
#include <string>

#include "common.hpp"
#include "controller.hpp"
#include "interrupt.hpp"
#include "swarmbuild/algorithms/plugin_loader.hpp"
#include "swarmbuild/algorithms/registry.hpp"
#include "swarmbuild/experiments/run.hpp"
#include "swarmbuild/io/summary_json.hpp"
#include "swarmbuild/sim/step.hpp"
#include "swarmbuild/version.hpp"

namespace swarmbuild::python {

namespace {

// --- run() ------------------------------------------------------------------------------------

/// Runs the keywords' scenario to its end (built, or with `disassemble` taken apart) and returns
/// the summary `swarmbuild run --json` (`swarmbuild disassemble --json`) writes.
py::dict run_to_end(const RunSpec& spec, bool disassemble) {
  if (is_python_algorithm(spec.params.algorithm)) throw py::value_error(needs_controller(spec.params.algorithm));
  const world::Scenario sc = build_scenario(spec, disassemble);
  nlohmann::json j;
  bool finished = true;
  {
    SignalWatch watch;
    py::gil_scoped_release release;
    world::World w = sim::make_world(sc);
    // experiments::run's loop, asking for Ctrl-C between slices of steps (interrupt.hpp)
    experiments::RunLoop loop(sc, w);
    finished = advance_watched(loop, std::numeric_limits<std::int64_t>::max(), watch);
    if (finished) j = summary_json(loop.summary(), spec.target, spec.inline_name);
  }
  // the handler's exception (KeyboardInterrupt); the run is dropped
  if (!finished) throw py::error_already_set();
  return to_python(j).cast<py::dict>();
}

py::dict run(const py::kwargs& kw) {
  const RunSpec spec = read_keywords(kw, {"disassemble"});
  return run_to_end(spec, flag_keyword(kw, "disassemble", false));
}

py::dict disassemble(const py::kwargs& kw) { return run_to_end(read_keywords(kw, {}), true); }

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
        "run(*, square=N | blocks=N | shape=PATH|GRID|CELLS, marker=(x, y), <any run parameter>=value, "
        "params={\"ALGORITHM.KEY\": value}) -> "
        "dict\n\n"
        "Runs to the end and returns the summary `swarmbuild run --json` writes (same keys, same values); with "
        "disassemble=True, takes the structure apart as `swarmbuild disassemble` does.");

  m.def("disassemble", &disassemble,
        "disassemble(*, square=N | shape=PATH, <any run parameter>=value, params={...}) -> dict\n\n"
        "Takes the whole structure apart (§7.1) and returns the summary `swarmbuild disassemble --json` writes; "
        "the same as run(..., disassemble=True).");

  bind_world(m);
  bind_pictures(m);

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
  m.def("check_shape", &check_shape, py::arg("shape"), py::kw_only(), py::arg("marker") = py::none(),
        "check_shape(shape, *, marker=None) -> list of str\n\n"
        "What `swarmbuild shape check` says of a shape (a file's path, a text grid, (x, y) cells or a (k, 2) array): "
        "one line a problem, [] for a buildable one; ValueError when it does not load.");
  bind_sweep(m);
  bind_plugins(m);
}
