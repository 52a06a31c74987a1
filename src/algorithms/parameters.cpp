#include "swarmbuild/algorithms/parameters.hpp"

#include <algorithm>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>

#include "swarmbuild/algorithms/registry.hpp"

namespace swarmbuild::algorithms {

namespace {

/// The name of `names` nearest `wrong`, if it is close (fewer edits than half its length, at
/// most three), else "".
std::string nearest(std::string_view wrong, const std::vector<std::string_view>& names) {
  std::string best;
  std::size_t best_d = std::min<std::size_t>(4, std::max<std::size_t>(1, (wrong.size() + 1) / 2 + 1));
  for (const std::string_view n : names)
    if (const std::size_t d = world::edit_distance(wrong, n); d < best_d) {
      best_d = d;
      best = std::string(n);
    }
  return best;
}

/// "hesitant" and "p" of "hesitant.p"; false when `name` is not of that form.
bool split_name(std::string_view name, std::string_view& algorithm, std::string_view& key) {
  const std::size_t dot = name.find('.');
  if (dot == std::string_view::npos || dot == 0 || dot + 1 == name.size()) return false;
  algorithm = name.substr(0, dot);
  key = name.substr(dot + 1);
  return true;
}

/// Whether `full` is "ALGORITHM.KEY" for `algorithm` and `key` (compared without building it).
bool names(std::string_view full, std::string_view algorithm, std::string_view key) {
  return full.size() == algorithm.size() + 1 + key.size() && full.substr(0, algorithm.size()) == algorithm &&
         full[algorithm.size()] == '.' && full.substr(algorithm.size() + 1) == key;
}

/// The algorithm of a full name, or nullptr with the problem in `problem`.
const Algorithm* algorithm_of(std::string_view name, std::string_view& key, std::string& problem) {
  std::string_view algorithm;
  if (!split_name(name, algorithm, key)) {
    problem = world::find_param(name) != nullptr
                  ? fmt::format("{}: a run parameter, not an algorithm's (give it as {})", name,
                                world::find_param(name)->option())
                  : fmt::format("{}: an algorithm's parameter is named ALGORITHM.KEY, like hesitant.p", name);
    return nullptr;
  }
  if (const Algorithm* a = find_algorithm(algorithm)) return a;
  std::vector<std::string_view> known;
  const std::vector<const Algorithm*> all = all_algorithms();
  for (const Algorithm* a : all) known.push_back(a->name());
  const std::string near = nearest(algorithm, known);
  problem = near.empty() ? fmt::format("{}: unknown algorithm '{}' (known: {})", name, algorithm, algorithm_names())
                         : fmt::format("{}: unknown algorithm '{}'; did you mean {}.{}?", name, algorithm, near, key);
  return nullptr;
}

/// The parameter `key` of `a`, or nullptr with the problem in `problem`.
const world::ParamInfo* param_of(const Algorithm& a, std::string_view name, std::string_view key,
                                 std::string& problem) {
  if (const world::ParamInfo* info = find_algorithm_param(a, key)) return info;
  std::vector<std::string_view> keys;
  std::string list;
  for (const world::ParamInfo& info : a.parameters()) {
    keys.push_back(info.name);
    list += fmt::format("{}{}", list.empty() ? "" : ", ", info.name);
  }
  const std::string near = nearest(key, keys);
  if (keys.empty())
    problem = fmt::format("{}: unknown parameter '{}' of {} (it declares none)", name, key, a.name());
  else if (near.empty())
    problem = fmt::format("{}: unknown parameter '{}' of {} (known: {})", name, key, a.name(), list);
  else
    problem = fmt::format("{}: unknown parameter '{}' of {}; did you mean {}.{}?", name, key, a.name(), a.name(), near);
  return nullptr;
}

/// The declared default of `info` as its kind's value (declaration_problem has checked it).
world::ParamValue default_of(const world::ParamInfo& info) {
  world::ParamValue v;
  (void)world::param_value_from_text(info, info.name, info.default_text, v);
  return v;
}

/// `a`'s parameter `key` of kind `kind`, or a std::invalid_argument naming the rule's mistake.
const world::ParamInfo& declared(const Algorithm& a, std::string_view key, world::ParamKind kind) {
  const world::ParamInfo* info = find_algorithm_param(a, key);
  if (info == nullptr || info->kind != kind)
    throw std::invalid_argument(fmt::format("algorithm {} reads parameter '{}', which it does not declare{}", a.name(),
                                            key, info == nullptr ? "" : " of that kind"));
  return *info;
}

/// The value held for `a`'s `key` in `p`, or nullptr (found without building the full name).
const world::ParamValue* held(const Algorithm& a, const world::Params& p, std::string_view key) {
  for (const auto& [name, v] : p.algorithm_params)
    if (names(name, a.name(), key)) return &v;
  return nullptr;
}

/// A declared default as its kind's value, read in place: a number's text is read without a
/// string being made.
template <class T>
T default_number(const world::ParamInfo& info) {
  world::ParamValue v;
  (void)world::param_value_from_text(info, info.name, info.default_text, v);
  return std::get<T>(v);
}

}  // namespace

const world::ParamInfo* find_algorithm_param(const Algorithm& a, std::string_view key) {
  for (const world::ParamInfo& info : a.parameters())
    if (info.name == key) return &info;
  return nullptr;
}

std::string declaration_problem(const Algorithm& a) {
  const std::span<const world::ParamInfo> params = a.parameters();
  for (std::size_t i = 0; i < params.size(); ++i) {
    const world::ParamInfo& info = params[i];
    const std::string full = fmt::format("{}.{}", a.name(), info.name);
    if (info.name.empty() || info.name.find_first_of(".= \t\n") != std::string_view::npos)
      return fmt::format("algorithm {}: parameter '{}': a key is a non-empty name without '.', '=' or blanks", a.name(),
                         info.name);
    for (std::size_t j = 0; j < i; ++j)
      if (params[j].name == info.name) return fmt::format("{}: declared twice", full);
    const bool number = info.kind != world::ParamKind::boolean && info.kind != world::ParamKind::text;
    if (!number && info.ranged()) return fmt::format("{}: a boolean or text parameter has no range", full);
    if (number && info.ranged() && !(info.lowest <= info.highest))
      return fmt::format("{}: its range {}..{} is empty", full, info.lowest, info.highest);
    world::ParamValue v;
    if (std::string problem = world::param_value_from_text(info, full, info.default_text, v); !problem.empty())
      return fmt::format("{} (its declared default)", problem);
  }
  return {};
}

namespace {

/// The declared parameter that the full name `name` ("hesitant.p") names, or nullptr with the
/// problem in `problem`.
const world::ParamInfo* declared_param(std::string_view name, std::string& problem) {
  std::string_view key;
  const Algorithm* a = algorithm_of(name, key, problem);
  return a == nullptr ? nullptr : param_of(*a, name, key, problem);
}

}  // namespace

std::string check_algorithm_param(std::string_view name, const world::ParamValue& v, world::ParamValue& out) {
  std::string problem;
  const world::ParamInfo* info = declared_param(name, problem);
  if (info == nullptr) return problem;
  return world::check_param_value(*info, name, v, out);
}

std::string set_algorithm_param(world::Params& p, std::string_view name, const world::ParamValue& v) {
  std::string problem;
  const world::ParamInfo* info = declared_param(name, problem);
  if (info == nullptr) return problem;
  world::ParamValue checked;
  if (problem = world::check_param_value(*info, name, v, checked); !problem.empty()) return problem;
  // a default is never held, so that setting it changes no seed
  if (checked == default_of(*info))
    p.algorithm_params.erase(name);
  else
    p.algorithm_params.set(name, std::move(checked));
  return {};
}

std::string set_algorithm_param_text(world::Params& p, std::string_view assignment) {
  const std::size_t eq = assignment.find('=');
  if (eq == std::string_view::npos || eq == 0)
    return fmt::format("{}: expected ALGORITHM.KEY=VALUE, like hesitant.p=0.5", assignment);
  const std::string_view name = assignment.substr(0, eq);
  std::string problem;
  const world::ParamInfo* info = declared_param(name, problem);
  if (info == nullptr) return problem;
  world::ParamValue v;
  if (problem = world::param_value_from_text(*info, name, assignment.substr(eq + 1), v); !problem.empty())
    return problem;
  return set_algorithm_param(p, name, v);
}

std::string foreign_param_problem(const world::Params& p) {
  for (const auto& [name, v] : p.algorithm_params) {
    const std::string_view algorithm = std::string_view(name).substr(0, name.find('.'));
    if (algorithm != p.algorithm)
      return fmt::format("{}: a parameter of {}, but the algorithm is {}", name, algorithm, p.algorithm);
  }
  return {};
}

void keep_own_algorithm_params(world::Params& p) {
  p.algorithm_params.erase_if([&](const world::AlgorithmParams::Entry& e) {
    return std::string_view(e.first).substr(0, e.first.find('.')) != p.algorithm;
  });
}

world::ParamValue algorithm_param_value(const Algorithm& a, const world::Params& p, const world::ParamInfo& info) {
  if (const world::ParamValue* v = held(a, p, info.name)) return *v;
  return default_of(info);
}

double real_param(const Algorithm& a, const world::Params& p, std::string_view key) {
  const world::ParamInfo& info = declared(a, key, world::ParamKind::real);
  if (const world::ParamValue* v = held(a, p, key)) return std::get<double>(*v);
  return default_number<double>(info);
}

std::int64_t integer_param(const Algorithm& a, const world::Params& p, std::string_view key) {
  const world::ParamInfo& info = declared(a, key, world::ParamKind::integer);
  if (const world::ParamValue* v = held(a, p, key)) return std::get<std::int64_t>(*v);
  return default_number<std::int64_t>(info);
}

std::uint64_t unsigned_param(const Algorithm& a, const world::Params& p, std::string_view key) {
  const world::ParamInfo& info = declared(a, key, world::ParamKind::unsigned_integer);
  if (const world::ParamValue* v = held(a, p, key)) return std::get<std::uint64_t>(*v);
  return default_number<std::uint64_t>(info);
}

bool boolean_param(const Algorithm& a, const world::Params& p, std::string_view key) {
  const world::ParamInfo& info = declared(a, key, world::ParamKind::boolean);
  if (const world::ParamValue* v = held(a, p, key)) return std::get<bool>(*v);
  return info.default_text == "true";
}

std::string_view text_param(const Algorithm& a, const world::Params& p, std::string_view key) {
  const world::ParamInfo& info = declared(a, key, world::ParamKind::text);
  if (const world::ParamValue* v = held(a, p, key)) return std::get<std::string>(*v);
  return info.default_text;
}

}  // namespace swarmbuild::algorithms
