#include "controller.hpp"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <memory>
#include <stdexcept>
#include <string>

#include "instance.hpp"
#include "swarmbuild/algorithms/baseline.hpp"
#include "swarmbuild/algorithms/communicative.hpp"
#include "swarmbuild/algorithms/registry.hpp"

namespace py = pybind11;

namespace swarmbuild::python {

namespace {

/// The controller of the World stepping on this thread (ControllerScope), or nullptr.
thread_local const py::object* t_controller = nullptr;

using world::Scenario;
using world::World;

/// What a robot at the perimeter, holding a block, senses: the controller's argument.
struct View {
  bool carrying = false;
  bool at_structure = false;
  bool attachable = false;
  py::object blocks;  // 3x3 bool, north row first, west column first
  py::object robots;  // 3x3 bool: other robots (or caches) around it
  py::dict answers;   // side name -> 'yes' | 'no' | 'wait' | 'unasked' (communicative blocks)
};

const char* kSideNames[4] = {"east", "north", "west", "south"};

const char* answer_name(algorithms::communicative::Answer a) {
  using algorithms::communicative::Answer;
  switch (a) {
    case Answer::yes:
      return "yes";
    case Answer::no:
      return "no";
    case Answer::wait:
      return "wait";
    case Answer::consult:
      break;
  }
  return "unasked";
}

/// A 3x3 numpy bool array of `has(ox, oy)`, north row first, west column first.
template <class F>
py::array_t<bool> grid3(F&& has) {
  py::array_t<bool> a({3, 3});
  auto m = a.mutable_unchecked<2>();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m(r, c) = has(c - 1, 1 - r);
  return a;
}

class PythonRule final : public algorithms::Algorithm, public algorithms::BlockRule, public algorithms::LocalSites {
 public:
  explicit PythonRule(bool communicative)
      : communicative_(communicative),
        base_(algorithms::algorithm_named(communicative ? "communicative" : "baseline")) {}

  [[nodiscard]] std::string_view name() const override {
    return communicative_ ? kPythonCommunicativeAlgorithm : kPythonAlgorithm;
  }
  [[nodiscard]] std::string_view description() const override {
    return communicative_ ? "A robot rule in Python (swarmbuild.World(controller=f)) with communicative blocks: the "
                            "blocks run Algorithm 2's messages and answer; the rule decides"
                          : "A robot rule in Python (swarmbuild.World(controller=f)) with blocks that say nothing";
  }
  [[nodiscard]] const algorithms::BlockRule* blocks() const override { return communicative_ ? this : nullptr; }
  [[nodiscard]] const algorithms::LocalSites* local_sites() const override {
    return base_.local_sites() != nullptr ? this : nullptr;
  }
  [[nodiscard]] bool has_side_states() const override { return communicative_; }

  [[nodiscard]] algorithms::Action at_perimeter(algorithms::RobotTurn& turn) const override {
    if (t_controller == nullptr)
      throw std::invalid_argument(std::string("algorithm ") + std::string(name()) +
                                  ": needs a Python controller: use swarmbuild.World(..., controller=f)");
    const algorithms::LocalView& view = turn.view;
    const bool in_target = turn.scenario.target.contains(turn.robot.pos);
    // the blocks' side of the conversation first (no Python is needed for it), as Algorithm 2's
    // robots ask: a block that refuses at once settles it, and the others are not asked
    algorithms::communicative::Answer answers[4];
    bool asked[4] = {false, false, false, false};
    if (communicative_) {
      using algorithms::communicative::Answer;
      bool refused = !in_target;
      for (unsigned m = view.side_blocks(); m != 0; m &= m - 1) {
        const int i = std::countr_zero(m);
        const lattice::Dir d = lattice::dir_from_index(i);
        asked[i] = true;
        answers[i] = in_target
                         ? algorithms::communicative::peek_in_target(turn.world, turn.touching(d), lattice::opposite(d))
                         : Answer::no;
        refused = refused || answers[i] == Answer::no;
      }
      if (!refused)
        for (int i = 0; i < 4; ++i)
          if (asked[i]) {
            const lattice::Dir d = lattice::dir_from_index(i);
            answers[i] =
                algorithms::communicative::answer(turn.scenario, turn.world, turn.touching(d), lattice::opposite(d));
          }
    }
    py::gil_scoped_acquire gil;
    View v;
    v.carrying = turn.robot.carrying;
    v.at_structure = view.touches_structure();
    v.attachable = in_target && algorithms::baseline::attachable(view);
    v.blocks = grid3([&](int ox, int oy) { return view.block(ox, oy); });
    v.robots = grid3([&](int ox, int oy) { return (ox != 0 || oy != 0) && view.robot(ox, oy); });
    for (int i = 0; i < 4; ++i)
      if (asked[i]) v.answers[kSideNames[i]] = answer_name(answers[i]);
    const py::object result = (*t_controller)(py::cast(std::move(v)));
    if (py::isinstance<py::str>(result)) {
      const std::string s = result.cast<std::string>();
      if (s == "attach") return algorithms::Action::attach;
      if (s == "follow") return algorithms::Action::follow;
      if (s == "wait") return algorithms::Action::wait;
      if (s == "leave") return algorithms::Action::leave;
    }
    throw py::value_error("controller: returned " + py::repr(result).cast<std::string>() +
                          "; expected 'attach', 'follow', 'wait' or 'leave'");
  }

  // the blocks: Algorithm 2's, or none
  void on_attached(const Scenario& sc, World& w, world::BlockId b) const override {
    if (communicative_) base_.blocks()->on_attached(sc, w, b);
  }
  void deliver(const Scenario& sc, World& w) const override {
    if (communicative_) base_.blocks()->deliver(sc, w);
  }

  // Fig. 11's sites: where the blocks would grant an attachment, or (blocks that say nothing)
  // every target cell where Fig. 2 allows one
  [[nodiscard]] std::vector<lattice::Cell> sites(const Scenario& sc, const World& w) const override {
    return base_.sites(sc, w);
  }
  [[nodiscard]] bool is_site(const Scenario& sc, const World& w, lattice::Cell c) const override {
    return base_.local_sites()->is_site(sc, w, c);
  }
  [[nodiscard]] bool confirm_site(const Scenario& sc, World& w, lattice::Cell site) const override {
    return communicative_ ? base_.blocks()->confirm_site(sc, w, site) : true;
  }
  [[nodiscard]] bool may_progress(const Scenario& sc, const World& w) const override {
    return base_.may_progress(sc, w);
  }

 private:
  bool communicative_;
  const algorithms::Algorithm& base_;
};

}  // namespace

bool is_python_algorithm(std::string_view name) {
  return name == kPythonAlgorithm || name == kPythonCommunicativeAlgorithm;
}

void register_python_algorithms() {
  for (const bool communicative : {false, true})
    if (algorithms::find_algorithm(communicative ? kPythonCommunicativeAlgorithm : kPythonAlgorithm) == nullptr)
      algorithms::register_algorithm(std::make_shared<const PythonRule>(communicative));
}

ControllerScope::ControllerScope(const py::object* controller) : outer_(t_controller) { t_controller = controller; }
ControllerScope::~ControllerScope() { t_controller = outer_; }

void prepare_numpy() {
  // pybind11 looks numpy's C API up once, in a function-local static (npy_api::get()) whose
  // initialiser imports numpy.core.multiarray: Python code, which may hand the GIL to another
  // thread. Left to the first array a controller's View makes, on a thread that took the GIL
  // back inside step(), a second thread holding the GIL would wait on that static's guard
  // while its first user waits for the GIL. Made here, at import, with the GIL held, no array
  // made later starts an initialiser.
  (void)py::array_t<bool>(py::ssize_t{0});
  (void)py::array_t<std::int64_t>(py::ssize_t{0});
}

void bind_view(py::module_& m) {
  // every attribute takes `self` as an object: View.__new__(View) makes one never built
  const auto view = [](py::handle self) -> const View& { return initialised<View>(self, "View"); };
  py::class_<View>(m, "View",
                   "What a robot at the perimeter, holding a block, senses: the argument of a World's controller")
      .def_property_readonly(
          "carrying", [view](py::handle self) { return view(self).carrying; }, "it holds a block")
      .def_property_readonly(
          "at_structure", [view](py::handle self) { return view(self).at_structure; },
          "a block lies on one of its four sides")
      .def_property_readonly(
          "attachable", [view](py::handle self) { return view(self).attachable; },
          "its cell is to be built and Fig. 2 allows a block there now (two adjacent sides free)")
      .def_property_readonly(
          "blocks", [view](py::handle self) { return view(self).blocks; },
          "3x3 numpy bool array of blocks around it, north row first")
      .def_property_readonly(
          "robots", [view](py::handle self) { return view(self).robots; },
          "3x3 numpy bool array of other robots (and caches) around it")
      .def_property_readonly(
          "answers", [view](py::handle self) { return view(self).answers; },
          "communicative blocks only: {side: 'yes' | 'no' | 'wait' | 'unasked'} for each block it touches "
          "(east, north, west, south); empty for blocks that say nothing")
      .def("__repr__", [view](py::handle self) {
        const View& v = view(self);
        return "View(carrying=" + std::string(v.carrying ? "True" : "False") +
               ", at_structure=" + (v.at_structure ? "True" : "False") +
               ", attachable=" + (v.attachable ? "True" : "False") +
               ", answers=" + py::repr(v.answers).cast<std::string>() + ")";
      });
}

}  // namespace swarmbuild::python
