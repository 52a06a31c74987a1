#pragma once
/// \file
/// The parameters an algorithm declares itself (Algorithm::parameters()), in the form of the run
/// parameter table (world::ParamInfo): a short key ("p"), its kind, its default as text ("0.5"),
/// its range, unit and help. Its full name is "ALGORITHM.KEY" ("hesitant.p"): `--param
/// hesitant.p=0.5` on the command line, `[params.hesitant]` in run and sweep configs,
/// `"hesitant.p"` in a sweep's [grid], `params={"hesitant.p": 0.5}` in Python, and
/// `"params": {"hesitant": {"p": 0.5}}` in a JSON summary. Values live in
/// world::Params::algorithm_params, which holds only those that differ from their default.
///
/// A rule reads its values with the typed accessors below, which return the value held or the
/// declared default and allocate nothing (a rule may call them every turn):
///
///     const double p = real_param(*this, turn.scenario.params, "p");

#include <cstdint>
#include <span>
#include <string>
#include <string_view>

#include "swarmbuild/algorithms/algorithm.hpp"
#include "swarmbuild/world/params.hpp"

namespace swarmbuild::algorithms {

/// The parameter `key` that `a` declares, or nullptr.
[[nodiscard]] const world::ParamInfo* find_algorithm_param(const Algorithm& a, std::string_view key);

/// What is wrong with the parameters `a` declares (a key empty, holding '.', '=' or a blank,
/// given twice; a range on a boolean or text; a default that does not read as its kind or lies
/// outside its range), or the empty string. register_algorithm refuses an algorithm with a
/// problem.
[[nodiscard]] std::string declaration_problem(const Algorithm& a);

/// Checks `v` as the value of the algorithm parameter named `name` ("hesitant.p") and sets
/// `out` to it as its kind's own alternative (world::check_param_value). Returns the empty
/// string, or the problem in one line: a name not of the form ALGORITHM.KEY, an unknown
/// algorithm or key (with the nearest known one: "inert.nope: unknown parameter 'nope' of
/// inert (it declares none)"), a value of the wrong kind or out of range.
[[nodiscard]] std::string check_algorithm_param(std::string_view name, const world::ParamValue& v,
                                                world::ParamValue& out);

/// Sets the algorithm parameter `name` ("hesitant.p") of `p` to `v`, checked as
/// check_algorithm_param does; a value equal to the declared default is not held (it is dropped
/// if it was). Returns the empty string, or the problem; `p` is unchanged on a problem.
[[nodiscard]] std::string set_algorithm_param(world::Params& p, std::string_view name, const world::ParamValue& v);

/// Sets the algorithm parameter of `assignment`, "NAME.KEY=VALUE" as `--param` takes it, the
/// value read as the parameter's kind (world::param_value_from_text). Returns "" or the problem
/// ("x: expected ALGORITHM.KEY=VALUE, like hesitant.p=0.5").
[[nodiscard]] std::string set_algorithm_param_text(world::Params& p, std::string_view assignment);

/// A value held in `p` for an algorithm other than `p.algorithm` ("hesitant.p: a parameter of
/// hesitant, but the algorithm is inert"), or the empty string: a run takes only its own
/// algorithm's parameters.
[[nodiscard]] std::string foreign_param_problem(const world::Params& p);

/// Drops the values `p` holds for algorithms other than `p.algorithm` (a sweep's point whose
/// algorithm is not the one a parameter belongs to).
void keep_own_algorithm_params(world::Params& p);

/// The value of `a`'s parameter `info` in `p`: the one held, or the declared default.
/// Precondition: `info` is one of a.parameters().
[[nodiscard]] world::ParamValue algorithm_param_value(const Algorithm& a, const world::Params& p,
                                                      const world::ParamInfo& info);

/// The value of `a`'s real parameter `key` in `p` (held or default). Throws std::invalid_argument
/// when `a` declares no such key of that kind (a rule's own mistake). Allocates nothing.
[[nodiscard]] double real_param(const Algorithm& a, const world::Params& p, std::string_view key);
/// As real_param, for a parameter of kind integer.
[[nodiscard]] std::int64_t integer_param(const Algorithm& a, const world::Params& p, std::string_view key);
/// As real_param, for a parameter of kind unsigned_integer.
[[nodiscard]] std::uint64_t unsigned_param(const Algorithm& a, const world::Params& p, std::string_view key);
/// As real_param, for a parameter of kind boolean.
[[nodiscard]] bool boolean_param(const Algorithm& a, const world::Params& p, std::string_view key);
/// As real_param, for a parameter of kind text; the view lives as long as `p` and `a`.
[[nodiscard]] std::string_view text_param(const Algorithm& a, const world::Params& p, std::string_view key);

}  // namespace swarmbuild::algorithms
