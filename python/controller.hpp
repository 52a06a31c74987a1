#pragma once
// Robot rules written in Python (swarmbuild.World(..., controller=f); docs/python.md, "A robot
// rule in Python", and docs/decisions/0010-python-rules.md). A rule is registered as the
// algorithm "python:NAME" behind algorithms::Algorithm: its robots decide at the perimeter by
// calling the Python function, and everything else (the blocks, the sites, disassembly, repair,
// reuse) is the base algorithm's, the one the World names (`algorithm="inert"`). A rule keeps
// per-robot memory (a dict, or numpy fields it declares) in the engine's robot memory, declares
// parameters as C++ rules do, and may take every robot that decides in a step at once
// (batched=True): the step then costs one Python call, with the same results as the
// per-robot form.

#include <pybind11/pybind11.h>

#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace swarmbuild::python {

namespace py = pybind11;

/// The names of the two algorithms a controller ran under before rules had names of their own;
/// still taken as `algorithm=` beside a controller: "python" runs it with blocks that say
/// nothing (the baseline's), "python-communicative" with Algorithm 2's blocks.
inline constexpr const char* kPythonAlgorithm = "python";
inline constexpr const char* kPythonCommunicativeAlgorithm = "python-communicative";
/// The prefix of a Python rule's algorithm name ("python:NAME").
inline constexpr std::string_view kRulePrefix = "python:";

/// Whether `name` is run by a Python rule ("python", "python-communicative", "python:NAME").
[[nodiscard]] bool is_python_algorithm(std::string_view name);

/// Registers "python" and "python-communicative" (once, when the module is imported), so that
/// their names are known to the parameter checks.
void register_python_algorithms();

/// A rule bound to a World (or to a sweep's runs): the function, its form, its algorithm, and
/// what it keeps between turns. Opaque outside controller.cpp.
class RuleContext;

/// Binds `controller` (a function of a View, or with `batched` of a Views; its declaration from
/// swarmbuild.rule, if any) and registers its algorithm "python:NAME" or updates it. ValueError
/// for a function that is not callable or a declaration that is malformed, and for a name in use
/// with other declarations by a live World.
[[nodiscard]] std::shared_ptr<RuleContext> bind_rule(py::handle controller, bool batched);

/// The rule's NAME (its parameters are "NAME.KEY", also "python:NAME.KEY").
[[nodiscard]] const std::string& rule_name(const RuleContext& rule);
/// The algorithm it runs as, "python:NAME".
[[nodiscard]] std::string rule_algorithm(const RuleContext& rule);
/// Sets the algorithm whose blocks, sites and other capabilities the rule runs with (`base`, as
/// `algorithm=` names it: "python" is the baseline's, "python-communicative" Algorithm 2's).
/// ValueError for a base that is unknown or a Python rule itself.
void set_rule_base(RuleContext& rule, const std::string& base);
/// The base's name ("inert").
[[nodiscard]] std::string rule_base(const RuleContext& rule);
/// What the summary records of the rule: {"name", "base", "batched"}.
[[nodiscard]] py::dict rule_record(const RuleContext& rule);

/// Makes `rule` the rule of the robots of every step run on this thread while it lives
/// (a World's step() sets it around its steps; the GIL may be released meanwhile: the rule
/// takes it back for each call). Null: no rule.
class ControllerScope {
 public:
  explicit ControllerScope(RuleContext* rule);
  ~ControllerScope();
  ControllerScope(const ControllerScope&) = delete;
  ControllerScope& operator=(const ControllerScope&) = delete;

 private:
  RuleContext* outer_;
};

/// The rules of every thread that has none of its own (a sweep's runs, in this process or in
/// its worker processes); empty to clear them.
void set_process_rules(std::vector<std::shared_ptr<RuleContext>> rules);

/// Whether a Ctrl-C was felt inside a rule's code on this thread since last asked (the rule was
/// called again and the step went on); clears it. SignalWatch raises it between two steps.
[[nodiscard]] bool take_rule_interrupt();

/// Looks numpy's C API up (pybind11 keeps it in a function-local static), at import with the
/// GIL held, so that no array made later, on any thread, runs that static's initialiser.
void prepare_numpy();

/// Adds the View and Views classes (what a controller is given) to the module.
void bind_view(py::module_& m);

}  // namespace swarmbuild::python
