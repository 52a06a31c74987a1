// swarmbuild.World's bindings (world.hpp).

#include "world.hpp"

namespace swarmbuild::python {

thread_local int PyWorld::t_stepping = 0;

void bind_world(py::module_& m) {
  py::class_<PyWorld>(m, "World",
                      "World(*, square=N | blocks=N | shape=PATH, <any run parameter>=value, controller=None, "
                      "series_every=1, record=True, disassemble=False)\n\nA run stepped from Python.")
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
}

}  // namespace swarmbuild::python
