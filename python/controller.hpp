#pragma once
// A robot rule written in Python (swarmbuild.World(..., controller=f)), registered as two
// algorithms behind algorithms::Algorithm: "python" (the blocks say nothing, like inert ones)
// and "python-communicative" (the blocks run Algorithm 2's side states and messages; the
// Python rule replaces Algorithm 2's robot rule, part B). docs/python.md.

#include <pybind11/pybind11.h>

namespace swarmbuild::python {

/// The algorithm names a Python controller runs under.
inline constexpr const char* kPythonAlgorithm = "python";
inline constexpr const char* kPythonCommunicativeAlgorithm = "python-communicative";
[[nodiscard]] bool is_python_algorithm(std::string_view name);

/// Registers both algorithms (once, when the module is imported).
void register_python_algorithms();

/// Makes `controller` the rule of the robots of every step run on this thread while it lives
/// (a World's step() sets it around its steps; the GIL may be released meanwhile: the rule
/// takes it back for each call).
class ControllerScope {
 public:
  explicit ControllerScope(const pybind11::object* controller);
  ~ControllerScope();
  ControllerScope(const ControllerScope&) = delete;
  ControllerScope& operator=(const ControllerScope&) = delete;

 private:
  const pybind11::object* outer_;
};

/// Looks numpy's C API up (pybind11 keeps it in a function-local static), at import with the
/// GIL held, so that no array made later, on any thread, runs that static's initialiser.
void prepare_numpy();

/// Adds the View class (what a controller is given) to the module.
void bind_view(pybind11::module_& m);

}  // namespace swarmbuild::python
