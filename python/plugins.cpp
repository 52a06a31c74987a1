// Plug-ins loaded from Python: swarmbuild.load_plugin (docs/plugins.md).

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <dlfcn.h>

#include "common.hpp"
#include "swarmbuild/algorithms/plugin_loader.hpp"

namespace swarmbuild::python {

void export_core_symbols() {
  Dl_info self{};
  if (::dladdr(reinterpret_cast<void*>(&export_core_symbols), &self) != 0 && self.dli_fname != nullptr)
    (void)::dlopen(self.dli_fname, RTLD_NOW | RTLD_NOLOAD | RTLD_GLOBAL);
}

namespace {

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

}  // namespace

void bind_plugins(py::module_& m) { m.def("_load_plugin", &load_plugin, py::arg("path")); }

}  // namespace swarmbuild::python
