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

py::dict run(const py::kwargs& kw) {
  const RunSpec spec = read_keywords(kw, {});
  if (is_python_algorithm(spec.params.algorithm)) throw py::value_error(needs_controller(spec.params.algorithm));
  const world::Scenario sc = build_scenario(spec);
  nlohmann::json j;
  bool finished = true;
  {
    SignalWatch watch;
    py::gil_scoped_release release;
    world::World w = sim::make_world(sc);
    // experiments::run's loop, asking for Ctrl-C between slices of steps (interrupt.hpp)
    experiments::RunLoop loop(sc, w);
    finished = advance_watched(loop, std::numeric_limits<std::int64_t>::max(), watch);
    if (finished) j = io::summary_to_json(loop.summary(), spec.target.name(), &spec.target);
  }
  // the handler's exception (KeyboardInterrupt); the run is dropped
  if (!finished) throw py::error_already_set();
  return to_python(j).cast<py::dict>();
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

  bind_world(m);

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
  bind_sweep(m);
  bind_plugins(m);
}
