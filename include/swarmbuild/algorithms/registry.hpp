#pragma once
/// \file
/// Algorithms by name (ARGoS's controller registration). The built-in ones are listed once, in
/// src/algorithms/builtin.inc; a program that links swarmbuild may add its own. Everything that
/// needs to know which algorithm runs (the engine, rendering, experiments, the CLI) asks here.

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "swarmbuild/algorithms/algorithm.hpp"

namespace swarmbuild::algorithms {

/// The algorithm registered as `name`, or nullptr.
[[nodiscard]] const Algorithm* find_algorithm(std::string_view name);

/// The algorithm registered as `name`. Throws std::invalid_argument naming the known ones.
[[nodiscard]] const Algorithm& algorithm_named(std::string_view name);

/// "algorithm: unknown algorithm 'NAME' (known: ...)" when `name` is not registered, else empty.
[[nodiscard]] std::string algorithm_problem(std::string_view name);

/// Every registered algorithm: the built-in ones first, in their listed order.
[[nodiscard]] std::vector<const Algorithm*> all_algorithms();

/// "communicative, inert, baseline": the registered names, for messages.
[[nodiscard]] std::string algorithm_names();

/// Registers a program's own algorithm under its name(). Throws std::invalid_argument when the
/// name is taken or empty, or its parameters are ill-declared (algorithms/parameters.hpp's
/// declaration_problem). Thread-safe; registered algorithms live until the program ends.
void register_algorithm(std::shared_ptr<const Algorithm> algorithm);

}  // namespace swarmbuild::algorithms
