// `reproduce`'s roles: the registered algorithm that plays Algorithm 1's and Algorithm 2's part in
// §6's figures, checked against what each role's runs build, and its own parameters.

#include <fmt/format.h>

#include "reproduce_detail.hpp"
#include "swarmbuild/algorithms/parameters.hpp"
#include "swarmbuild/algorithms/registry.hpp"
#include "swarmbuild/sim/scenarios.hpp"

namespace swarmbuild::experiments {

namespace {

/// The algorithm half of a parameter's full name ("hesitant" of "hesitant.p").
std::string owner_of(const std::string& full) { return full.substr(0, full.find('.')); }

/// A D(n) target the communicative role builds, and where it comes from for messages.
struct RoleTarget {
  std::string text;
  std::string source;
};

/// What is wrong with `algorithm` playing role `role` (the option naming it `option`), given the
/// communicative D(n) target `dn` (none for the inert role, which grows without bound).
std::string role_jobs_problem(const ReproduceOptions& o, const std::string& option, const std::string& role,
                              const std::string& algorithm, const RoleTarget& dn) {
  const algorithms::Algorithm& alg = algorithms::algorithm_named(algorithm);
  // D(n) and the large-N growth build without bound; Fig. 10 and 11 the fenced square
  world::Params p;
  p.algorithm = algorithm;
  p.algorithm_params = detail::role_algorithm_params(o, algorithm);
  sim::TargetSpec unbounded;
  unbounded.blocks = o.dn_max_blocks;
  sim::TargetSpec square;
  square.square = o.side;
  for (const sim::TargetSpec& t : {unbounded, square})
    if (const std::string problem = sim::combination_problem(t, p); !problem.empty())
      return fmt::format("{} {}: cannot play the {} role ({}: {})", option, algorithm, role, t.name(), problem);
  // a bounded D(n) target is a shape the role's structure must stop at
  if (!dn.text.empty() && dn.text != "unbounded" && !alg.builds_shapes())
    return fmt::format(
        "{} {}: cannot play the {} role with {} {}: its blocks cannot build a given shape (paper §4.1; the {} "
        "role's D(n) structure stops at the target)",
        option, algorithm, role, dn.source, dn.text, role);
  return {};
}

}  // namespace

namespace detail {

const std::string& role_algorithm(const ReproduceOptions& o, const std::string& role) {
  return role == kInertRole ? o.inert_algorithm : o.communicative_algorithm;
}

world::AlgorithmParams role_algorithm_params(const ReproduceOptions& o, const std::string& algorithm) {
  world::AlgorithmParams own = o.algorithm_params;
  own.erase_if([&](const world::AlgorithmParams::Entry& e) { return owner_of(e.first) != algorithm; });
  return own;
}

std::string roles_problem(const ReproduceOptions& o) {
  // each role's algorithm is registered
  if (std::string problem = role_algorithm_problem("--inert-algorithm", o.inert_algorithm); !problem.empty())
    return problem;
  if (std::string problem = role_algorithm_problem("--communicative-algorithm", o.communicative_algorithm);
      !problem.empty())
    return problem;
  // every parameter belongs to an algorithm that plays a role
  for (const auto& [name, value] : o.algorithm_params) {
    const std::string owner = owner_of(name);
    if (owner != o.inert_algorithm && owner != o.communicative_algorithm)
      return fmt::format(
          "--param {}: a parameter of {}, which plays no role (--inert-algorithm {}, --communicative-algorithm {})",
          name, owner, o.inert_algorithm, o.communicative_algorithm);
  }
  // each can do what its role's runs build: the sensitivity study's D(n) targets too
  std::vector<RoleTarget> targets = {{o.dn_target.text, "--dn-target"}};
  if (o.sensitivity)
    for (const SensitivityVariant& v : sensitivity_variants(o))
      if (v.dn_communicative) targets.push_back({variant_options(o, v).dn_target.text, "--sensitivity's D(n) target"});
  if (std::string problem = role_jobs_problem(o, "--inert-algorithm", kInertRole, o.inert_algorithm, {});
      !problem.empty())
    return problem;
  for (const RoleTarget& t : targets)
    if (std::string problem =
            role_jobs_problem(o, "--communicative-algorithm", kCommunicativeRole, o.communicative_algorithm, t);
        !problem.empty())
      return problem;
  return {};
}

void roles_to_json(const ReproduceOptions& o, nlohmann::json& c) {
  if (o.inert_algorithm != kInertRole) c["inert_algorithm"] = o.inert_algorithm;
  if (o.communicative_algorithm != kCommunicativeRole) c["communicative_algorithm"] = o.communicative_algorithm;
  // the values given, under their algorithm's name as a run's summary holds them
  for (const auto& [name, value] : o.algorithm_params)
    c["params"][owner_of(name)][name.substr(name.find('.') + 1)] =
        std::visit([](const auto& v) { return nlohmann::json(v); }, value);
}

std::string roles_markdown(const ReproduceOptions& o) {
  std::string md;
  for (const std::string& role : {std::string(kInertRole), std::string(kCommunicativeRole)}) {
    const std::string& alg = role_algorithm(o, role);
    if (alg == role) continue;
    std::string params;
    for (const auto& [name, value] : role_algorithm_params(o, alg))
      params += fmt::format("{}{} = {}", params.empty() ? "" : ", ", name, world::value_text(value));
    md += fmt::format(
        "The {} role ({}'s part in every figure and claim) is played by `{}`{}, on the {} role's seeds (paired "
        "with the default's runs); columns and claims keep the role's name.\n\n",
        role, role == kInertRole ? "Algorithm 1" : "Algorithm 2", alg, params.empty() ? "" : " (" + params + ")", role);
  }
  return md;
}

}  // namespace detail

std::string role_algorithm_problem(const std::string& option, const std::string& name) {
  if (algorithms::find_algorithm(name) != nullptr) return {};
  // the nearest registered name, when it is close
  std::string best;
  std::size_t best_d = 4;
  for (const algorithms::Algorithm* a : algorithms::all_algorithms()) {
    const std::size_t d = world::edit_distance(name, a->name());
    if (d < best_d) {
      best_d = d;
      best = std::string(a->name());
    }
  }
  const std::string line = fmt::format("{}: unknown algorithm '{}'", option, name);
  return best.empty() ? line + " (known: " + algorithms::algorithm_names() + ")"
                      : line + "; did you mean " + best + "?";
}

}  // namespace swarmbuild::experiments
