#include "swarmbuild/algorithms/registry.hpp"

#include <mutex>
#include <stdexcept>

#include "swarmbuild/algorithms/parameters.hpp"

namespace swarmbuild::algorithms {

#define SWARMBUILD_ALGORITHM(ns) \
  namespace ns {                 \
  const Algorithm& algorithm();  \
  }
#include "builtin.inc"
#undef SWARMBUILD_ALGORITHM

namespace {

const Algorithm* const kBuiltin[] = {
#define SWARMBUILD_ALGORITHM(ns) &ns::algorithm(),
#include "builtin.inc"
#undef SWARMBUILD_ALGORITHM
};

/// The algorithms a program registered itself, after the built-in ones.
struct Added {
  std::mutex mutex;
  std::vector<std::shared_ptr<const Algorithm>> list;
};
Added& added() {
  static Added a;
  return a;
}

}  // namespace

const char* to_string(Action a) {
  switch (a) {
    case Action::follow:
      return "follow";
    case Action::attach:
      return "attach";
    case Action::wait:
      return "wait";
    case Action::leave:
      return "leave";
    case Action::remove:
      return "remove";
    case Action::leave_to_remove:
      return "leave_to_remove";
  }
  return "?";
}

const Algorithm* find_algorithm(std::string_view name) {
  for (const Algorithm* a : kBuiltin)
    if (a->name() == name) return a;
  Added& more = added();
  const std::lock_guard lock(more.mutex);
  for (const auto& a : more.list)
    if (a->name() == name) return a.get();
  return nullptr;
}

std::string algorithm_problem(std::string_view name) {
  if (find_algorithm(name) != nullptr) return {};
  // a summary of a run whose robots a Python function drove (swarmbuild.World(controller=f))
  if (name.starts_with("python:"))
    return "algorithm: " + std::string(name) +
           " is a robot rule written in Python: it runs from Python only (swarmbuild.World(..., controller=f)); a "
           "trace of its run replays with swarmbuild replay";
  return "algorithm: unknown algorithm '" + std::string(name) + "' (known: " + algorithm_names() + ")";
}

const Algorithm& algorithm_named(std::string_view name) {
  if (const Algorithm* a = find_algorithm(name)) return *a;
  throw std::invalid_argument(algorithm_problem(name));
}

std::vector<const Algorithm*> all_algorithms() {
  std::vector<const Algorithm*> out(std::begin(kBuiltin), std::end(kBuiltin));
  Added& more = added();
  const std::lock_guard lock(more.mutex);
  for (const auto& a : more.list) out.push_back(a.get());
  return out;
}

std::string algorithm_names() {
  std::string out;
  for (const Algorithm* a : all_algorithms()) {
    if (!out.empty()) out += ", ";
    out.append(a->name());
  }
  return out;
}

void register_algorithm(std::shared_ptr<const Algorithm> algorithm) {
  if (!algorithm || algorithm->name().empty()) throw std::invalid_argument("register_algorithm: no name");
  if (find_algorithm(algorithm->name()) != nullptr)
    throw std::invalid_argument("register_algorithm: '" + std::string(algorithm->name()) + "' is already registered");
  // the parameters it declares must read as the table's do
  if (const std::string problem = declaration_problem(*algorithm); !problem.empty())
    throw std::invalid_argument("register_algorithm: " + problem);
  Added& more = added();
  const std::lock_guard lock(more.mutex);
  more.list.push_back(std::move(algorithm));
}

}  // namespace swarmbuild::algorithms
