// swarmbuild.World's bindings (world.hpp).

#include "world.hpp"

#include <algorithm>
#include <limits>

namespace swarmbuild::python {

thread_local int PyWorld::t_stepping = 0;
thread_local const PyWorld* PyWorld::t_reporting = nullptr;

namespace {

/// Names by code: a phase (world::RobotPhase), a heading (lattice::Dir) or a side state
/// (world::SideState), as `to_string` gives them, for every code it knows.
template <class Enum>
std::vector<std::string> names_of() {
  std::vector<std::string> out;
  for (int i = 0; i < 256; ++i) {
    const std::string n = world::to_string(static_cast<Enum>(i));
    if (n == "?") break;
    out.push_back(n);
  }
  return out;
}

const std::vector<std::string>& phase_names() {
  static const std::vector<std::string> names = names_of<world::RobotPhase>();
  return names;
}
const std::vector<std::string>& side_state_names() {
  static const std::vector<std::string> names = names_of<world::SideState>();
  return names;
}
const std::vector<std::string> kHeadings = {"east", "north", "west", "south"};

/// The cell of an off-grid robot in robots(): no cell at all (docs/python.md).
constexpr std::int64_t kOffGrid = std::numeric_limits<std::int64_t>::min();

std::size_t longest(const std::vector<std::string>& names) {
  std::size_t n = 1;
  for (const std::string& s : names) n = std::max(n, s.size());
  return n;
}

/// A structured array of `n` records of `fields` (numpy dtype descriptions).
py::array records(const py::list& fields, std::size_t n) {
  const py::module_ np = py::module_::import("numpy");
  return np.attr("zeros")(n, np.attr("dtype")(fields));
}

/// A column of `values` as numpy's array of their names (`names[code]`).
py::object names_column(const std::vector<std::string>& names, const std::vector<std::uint8_t>& codes) {
  const py::module_ np = py::module_::import("numpy");
  const py::object table = np.attr("array")(py::cast(names), "U" + std::to_string(longest(names)));
  return table[py::array_t<std::uint8_t>(static_cast<py::ssize_t>(codes.size()), codes.data())];
}

/// The keywords a pickled World is built from again: a run's own.
bool plain_keyword(const std::string& name) {
  return name == "square" || name == "blocks" || name == "shape" || name == "marker" || name == "params" ||
         name == "series_every" || world::find_param(name) != nullptr;
}

}  // namespace

py::array PyWorld::robots(const char* what) const {
  wait_for_step(what);
  const std::size_t n = w_.robots.size();
  std::vector<std::int64_t> id(n), x(n), y(n);
  std::vector<std::int8_t> heading(n);
  std::vector<std::uint8_t> phase(n), carrying(n), on_grid(n);
  for (std::size_t i = 0; i < n; ++i) {
    const world::Robot& r = w_.robots[i];
    id[i] = static_cast<std::int64_t>(i);
    // off the grid a robot has no cell: not the one it last stood on
    x[i] = r.on_grid ? r.pos.x : kOffGrid;
    y[i] = r.on_grid ? r.pos.y : kOffGrid;
    heading[i] = static_cast<std::int8_t>(lattice::index(r.heading));
    phase[i] = static_cast<std::uint8_t>(r.phase);
    carrying[i] = r.carrying ? 1 : 0;
    on_grid[i] = r.on_grid ? 1 : 0;
  }
  py::list fields;
  fields.append(py::make_tuple("id", "<i8"));
  fields.append(py::make_tuple("x", "<i8"));
  fields.append(py::make_tuple("y", "<i8"));
  fields.append(py::make_tuple("heading", "i1"));
  fields.append(py::make_tuple("phase", "U" + std::to_string(longest(phase_names()))));
  fields.append(py::make_tuple("carrying", "?"));
  fields.append(py::make_tuple("on_grid", "?"));
  py::array a = records(fields, n);
  const auto column = [&](const char* name, const auto& values) {
    using T = typename std::decay_t<decltype(values)>::value_type;
    a[py::str(name)] = py::array_t<T>(static_cast<py::ssize_t>(n), values.data());
  };
  column("id", id);
  column("x", x);
  column("y", y);
  column("heading", heading);
  a[py::str("phase")] = names_column(phase_names(), phase);
  column("carrying", carrying);
  column("on_grid", on_grid);
  return a;
}

py::object PyWorld::target(const char* what) const {
  wait_for_step(what);
  const shape::Shape& t = sim::current(sc_, w_).target;
  if (!t.bounded()) return py::none();
  const std::vector<lattice::Cell>& cells = t.cells();
  py::array_t<std::int64_t> a({static_cast<py::ssize_t>(cells.size()), py::ssize_t{2}});
  auto m = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < cells.size(); ++i) {
    m(static_cast<py::ssize_t>(i), 0) = cells[i].x;
    m(static_cast<py::ssize_t>(i), 1) = cells[i].y;
  }
  return py::object(std::move(a));
}

py::array PyWorld::side_states(const char* what) const {
  wait_for_step(what);
  const world::Scenario& sc = sim::current(sc_, w_);
  if (!algorithms::has_side_states(algorithms::algorithm_named(sc.params.algorithm)) || sc.disassemble)
    throw py::value_error(std::string("World.") + what + ": algorithm " + sc.params.algorithm +
                          "'s blocks keep no side states (only communicative blocks do, Algorithm 2)");
  // the blocks of the structure, in blocks()'s order (id order), and the four sides of each
  std::vector<std::int64_t> x, y;
  std::array<std::vector<std::uint8_t>, 4> sides;
  for (std::uint32_t b = 0; b < w_.block_cells().size(); ++b) {
    if (w_.removed(world::BlockId{b})) continue;
    x.push_back(w_.block_cells()[b].x);
    y.push_back(w_.block_cells()[b].y);
    for (std::size_t d = 0; d < 4; ++d)
      sides[d].push_back(b < w_.sides.size() ? static_cast<std::uint8_t>(w_.sides[b][d].state) : 0);
  }
  const std::string state = "U" + std::to_string(longest(side_state_names()));
  py::list fields;
  fields.append(py::make_tuple("x", "<i8"));
  fields.append(py::make_tuple("y", "<i8"));
  for (const std::string& d : kHeadings) fields.append(py::make_tuple(d, state));
  py::array a = records(fields, x.size());
  a[py::str("x")] = py::array_t<std::int64_t>(static_cast<py::ssize_t>(x.size()), x.data());
  a[py::str("y")] = py::array_t<std::int64_t>(static_cast<py::ssize_t>(y.size()), y.data());
  for (std::size_t d = 0; d < 4; ++d) a[py::str(kHeadings[d])] = names_column(side_state_names(), sides[d]);
  return a;
}

void PyWorld::read_reporters(py::handle reporters) {
  if (!py::isinstance<py::dict>(reporters))
    throw py::value_error("reporters: expected a dict {\"name\": f} of functions of the World, not " +
                          py::str(py::type::of(reporters).attr("__name__")).cast<std::string>());
  for (const auto& [key, f] : reporters.cast<py::dict>()) {
    if (!py::isinstance<py::str>(key) || key.cast<std::string>().empty())
      throw py::value_error("reporters: a name must be a non-empty str, not " + py::repr(key).cast<std::string>());
    const std::string name = key.cast<std::string>();
    for (const experiments::SeriesColumn& c : experiments::series_columns())
      if (c.name == name) throw py::value_error("reporters: '" + name + "' is a column of series() already");
    if (!PyCallable_Check(f.ptr()))
      throw py::value_error("reporters: '" + name + "' must be a function of the World, not " +
                            py::str(py::type::of(f).attr("__name__")).cast<std::string>());
    reporters_.emplace_back(name, py::reinterpret_borrow<py::object>(f));
    values_.emplace_back();
  }
}

void PyWorld::report_rows(bool finishing) {
  if (reporters_.empty()) return;
  const std::vector<experiments::SeriesRow>& rows = series_->rows();
  // the series samples its last row again at the run's end: so do the reporters
  if (finishing && !reported_.empty() && reported_.back() == w_.step) {
    reported_.pop_back();
    for (py::list& v : values_) PyList_SetSlice(v.ptr(), PyList_Size(v.ptr()) - 1, PyList_Size(v.ptr()), nullptr);
  }
  if (reported_.size() >= rows.size()) return;
  const py::object self = py::cast(this, py::return_value_policy::reference);
  const PyWorld* outer = t_reporting;
  t_reporting = this;
  reporting_ = true;
  try {
    while (reported_.size() < rows.size()) {
      // a row is reported once every reporter has given its value
      std::vector<py::object> row;
      row.reserve(reporters_.size());
      for (const auto& r : reporters_) row.push_back(r.second(self));
      for (std::size_t i = 0; i < row.size(); ++i) values_[i].append(row[i]);
      reported_.push_back(rows[reported_.size()].step);
    }
  } catch (...) {
    t_reporting = outer;
    reporting_ = false;
    throw;
  }
  t_reporting = outer;
  reporting_ = false;
}

void PyWorld::keep_pickle_state(const py::kwargs& kw) {
  pickle_kwargs_ = py::none();
  if (controller_) {
    pickle_refusal_ = "World: a World with a controller cannot be pickled (its rule's state is Python's own)";
    return;
  }
  if (!reporters_.empty()) {
    pickle_refusal_ = "World: a World with reporters cannot be pickled (they are Python functions of the World)";
    return;
  }
  py::dict kept;
  for (const auto& [key, value] : kw) {
    const std::string name = key.cast<std::string>();
    if (value.is_none()) continue;
    if (!plain_keyword(name)) {
      pickle_refusal_ = "World: a World made with " + name + "= cannot be pickled (only run parameters are)";
      return;
    }
    if (name == "marker") continue;
    kept[key] = py::isinstance<py::dict>(value) ? py::dict(py::reinterpret_borrow<py::dict>(value))
                                                : py::reinterpret_borrow<py::object>(value);
  }
  // a shape given in Python as its text grid, marker at 'M' (the world's own coordinates)
  if (!inline_name_.empty()) kept["shape"] = py::str(io::to_text_grid(sc_.target.cells()));
  pickle_kwargs_ = std::move(kept);
}

py::tuple PyWorld::pickle_state(const char* what) const {
  wait_for_step(what);
  if (pickle_kwargs_.is_none()) throw py::type_error(pickle_refusal_);
  if (broken_) throw py::type_error("World: a World whose step failed half-way cannot be pickled");
  return py::make_tuple(1, pickle_kwargs_, w_.step);
}

std::unique_ptr<PyWorld> PyWorld::from_pickle_state(const py::tuple& state) {
  if (state.size() != 3 || !py::isinstance<py::int_>(state[0]) || state[0].cast<int>() != 1 ||
      !py::isinstance<py::dict>(state[1]) || !py::isinstance<py::int_>(state[2]))
    throw py::type_error("World: not the pickled state of a World of this swarmbuild");
  auto w = std::make_unique<PyWorld>(py::reinterpret_borrow<py::kwargs>(state[1]));
  // the run is deterministic: the same steps again give the same world
  w->step(state[2].cast<std::int64_t>());
  return w;
}

void bind_world(py::module_& m) {
  m.attr("PHASES") = py::tuple(py::cast(phase_names()));
  m.attr("HEADINGS") = py::tuple(py::cast(kHeadings));
  m.attr("SIDE_STATES") = py::tuple(py::cast(side_state_names()));
  m.attr("OFF_GRID") = kOffGrid;
  py::class_<PyWorld>(m, "World",
                      "World(*, square=N | blocks=N | shape=PATH|GRID|CELLS, marker=(x, y), <any run "
                      "parameter>=value, controller=None, series_every=1, reporters=None)\n\nA run stepped from "
                      "Python.")
      .def(py::init([](const py::kwargs& kw) { return std::make_unique<PyWorld>(kw); }))
      .def(
          "step",
          [](py::handle self, py::handle n) {
            return world_of(self).step(whole_number("step(n)", n, 0, std::numeric_limits<std::int64_t>::max()));
          },
          py::arg("n") = 1, "Advances by up to n steps (fewer when the run ends); returns True once it has ended")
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
          "numpy structured array, one record per robot: id, x, y (OFF_GRID off the grid), heading (int8, "
          "HEADINGS[code]), phase (a name of PHASES), carrying, on_grid")
      .def(
          "target", [](py::handle self) { return world_of(self).target("target"); },
          "the current target's cells, numpy int64 array (k, 2) sorted by (y, x); None for unbounded growth")
      .def(
          "side_states", [](py::handle self) { return world_of(self).side_states("side_states"); },
          "communicative blocks: numpy structured array x, y, east, north, west, south (names of SIDE_STATES), "
          "in blocks()'s order; ValueError for blocks that keep none")
      .def(
          "summary", [](py::handle self) { return world_of(self).summary("summary"); },
          "the summary so far, as run() returns it (the final one once ended)")
      .def(
          "series",
          [](py::handle self, py::handle as_frame) {
            py::dict d = world_of(self).series("series");
            if (!flag("as_frame", as_frame)) return py::object(d);
            return data_frame("World.series", d);
          },
          py::kw_only(), py::arg("as_frame") = false,
          "per-step data so far: {column: numpy array}, a row at step 0, every series_every steps and at the "
          "last step, a column per reporter; as_frame=True: a pandas DataFrame")
      .def(py::pickle([](py::handle self) { return world_of(self).pickle_state("__getstate__"); },
                      [](const py::tuple& state) { return PyWorld::from_pickle_state(state); }));
}

}  // namespace swarmbuild::python
