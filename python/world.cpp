// swarmbuild.World's bindings (world.hpp).

#include "world.hpp"

#include <algorithm>
#include <cstddef>
#include <limits>
#include <stdexcept>
#include <tuple>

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

/// Room for the longest phase and side state names, in numpy's 'U' (UCS4) fields.
constexpr std::size_t kPhaseChars = 9;
constexpr std::size_t kStateChars = 6;

/// One record of robots(), as its dtype lays it out (robot_dtype()).
struct RobotRecord {
  std::int64_t id;
  std::int64_t x;
  std::int64_t y;
  std::int8_t heading;
  bool carrying;
  bool on_grid;
  char32_t phase[kPhaseChars];
};

/// One record of side_states(): a block's cell and its four sides, east, north, west, south.
struct SidesRecord {
  std::int64_t x;
  std::int64_t y;
  char32_t side[4][kStateChars];
};

/// `name` into a numpy 'U' field of `n` characters (zero-padded, as numpy keeps it).
template <std::size_t N>
void put_name(char32_t (&field)[N], const std::string& name) {
  for (std::size_t i = 0; i < N; ++i) field[i] = i < name.size() ? static_cast<char32_t>(name[i]) : U'\0';
}

/// A numpy dtype of named fields at given offsets.
py::object make_dtype(const std::vector<std::tuple<const char*, std::string, std::size_t>>& fields,
                      std::size_t itemsize) {
  py::list names, formats, offsets;
  for (const auto& [name, format, offset] : fields) {
    names.append(name);
    formats.append(format);
    offsets.append(offset);
  }
  py::dict d;
  d["names"] = names;
  d["formats"] = formats;
  d["offsets"] = offsets;
  d["itemsize"] = itemsize;
  return py::module_::import("numpy").attr("dtype")(d);
}

// the dtypes, made once at import (kept for the life of the process: no destructor at exit)
const py::dtype* g_robot_dtype = nullptr;
const py::dtype* g_sides_dtype = nullptr;

void make_dtypes() {
  for (const std::string& n : phase_names())
    if (n.size() > kPhaseChars) throw std::logic_error("a phase name is longer than robots()' phase field");
  for (const std::string& n : side_state_names())
    if (n.size() > kStateChars) throw std::logic_error("a side state name is longer than side_states()' fields");
  const std::string phase = "<U" + std::to_string(kPhaseChars);
  const std::string state = "<U" + std::to_string(kStateChars);
  g_robot_dtype = new py::dtype(make_dtype({{"id", "<i8", offsetof(RobotRecord, id)},
                                            {"x", "<i8", offsetof(RobotRecord, x)},
                                            {"y", "<i8", offsetof(RobotRecord, y)},
                                            {"heading", "i1", offsetof(RobotRecord, heading)},
                                            {"phase", phase, offsetof(RobotRecord, phase)},
                                            {"carrying", "?", offsetof(RobotRecord, carrying)},
                                            {"on_grid", "?", offsetof(RobotRecord, on_grid)}},
                                           sizeof(RobotRecord)));
  std::vector<std::tuple<const char*, std::string, std::size_t>> sides = {{"x", "<i8", offsetof(SidesRecord, x)},
                                                                          {"y", "<i8", offsetof(SidesRecord, y)}};
  for (std::size_t d = 0; d < 4; ++d)
    sides.emplace_back(kHeadings[d].c_str(), state, offsetof(SidesRecord, side) + d * sizeof(SidesRecord::side[0]));
  g_sides_dtype = new py::dtype(make_dtype(sides, sizeof(SidesRecord)));
}

/// The keywords a pickled World is built from again: a run's own.
bool plain_keyword(const std::string& name) {
  return name == "square" || name == "blocks" || name == "shape" || name == "marker" || name == "params" ||
         name == "series_every" || world::find_param(name) != nullptr;
}

/// `records` as a numpy array of `dtype`, which owns a copy of them.
template <class Record>
py::array record_array(const py::dtype& dtype, const std::vector<Record>& records) {
  // numpy copies the records (no base object owns them)
  return py::array(dtype, std::vector<py::ssize_t>{static_cast<py::ssize_t>(records.size())},
                   std::vector<py::ssize_t>{}, records.data());
}

}  // namespace

// The readers copy what they read from the world before they make any Python object: making
// one never runs Python code here (numpy's C API only), so the GIL stays with this thread
// from wait_for_step() to the copy's end, and no step starts meanwhile.

py::array PyWorld::robots(const char* what) const {
  wait_for_step(what);
  std::vector<RobotRecord> out(w_.robots.size());
  for (std::size_t i = 0; i < w_.robots.size(); ++i) {
    const world::Robot& r = w_.robots[i];
    RobotRecord& o = out[i];
    o.id = static_cast<std::int64_t>(i);
    // off the grid a robot has no cell: not the one it last stood on
    o.x = r.on_grid ? r.pos.x : kOffGrid;
    o.y = r.on_grid ? r.pos.y : kOffGrid;
    o.heading = static_cast<std::int8_t>(lattice::index(r.heading));
    o.carrying = r.carrying;
    o.on_grid = r.on_grid;
    put_name(o.phase, world::to_string(r.phase));
  }
  return record_array(*g_robot_dtype, out);
}

py::object PyWorld::target(const char* what) const {
  wait_for_step(what);
  const shape::Shape& t = sim::current(sc_, w_).target;
  if (!t.bounded()) return py::none();
  const std::vector<lattice::Cell> cells = t.cells();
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
  std::vector<SidesRecord> out;
  out.reserve(w_.block_count());
  for (std::uint32_t b = 0; b < w_.block_cells().size(); ++b) {
    if (w_.removed(world::BlockId{b})) continue;
    SidesRecord& o = out.emplace_back();
    o.x = w_.block_cells()[b].x;
    o.y = w_.block_cells()[b].y;
    for (std::size_t d = 0; d < 4; ++d)
      put_name(o.side[d], world::to_string(b < w_.sides.size() ? w_.sides[b][d].state : world::SideState::open));
  }
  return record_array(*g_sides_dtype, out);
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
  if (rule_) {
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
  make_dtypes();
  m.attr("PHASES") = py::tuple(py::cast(phase_names()));
  m.attr("HEADINGS") = py::tuple(py::cast(kHeadings));
  m.attr("SIDE_STATES") = py::tuple(py::cast(side_state_names()));
  m.attr("OFF_GRID") = kOffGrid;
  py::class_<PyWorld>(m, "World",
                      "World(*, square=N | blocks=N | shape=PATH|GRID|CELLS, marker=(x, y), <any run "
                      "parameter>=value, controller=None, batched=False, series_every=1, reporters=None, "
                      "record=True, disassemble=False)\n\nA run stepped from Python.")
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
