#include "swarmbuild/experiments/sweep_config.hpp"

#include <algorithm>
#include <filesystem>
#include <map>
#include <optional>

#include <fmt/format.h>

#include <toml++/toml.h>

#include "swarmbuild/sim/scenarios.hpp"

namespace swarmbuild::experiments {

namespace {

enum class Kind : std::uint8_t { integer, real, boolean, text };

struct Spec {
  const char* name;
  Kind kind;
  double lo;
  double hi;
  bool target;
};

// the parameters a config may set: targets first, then world::Params, in canonical order
const Spec kSpecs[] = {
    {"square", Kind::integer, 1, 4096, true},
    {"blocks", Kind::integer, 1, 10'000'000, true},
    {"shape", Kind::text, 0, 0, true},
    {"algorithm", Kind::text, 0, 0, false},
    {"robots", Kind::integer, 1, 100'000, false},
    {"max_steps", Kind::integer, 1, 1e12, false},
    {"message_delay", Kind::integer, 0, 100'000, false},
    {"attach_time", Kind::integer, 1, 100'000, false},
    {"pickup_time", Kind::integer, 0, 100'000, false},
    {"entry_radius", Kind::real, 0, 100'000, false},
    {"entry_margin", Kind::integer, 0, 100'000, false},
    {"caches", Kind::integer, 0, 10'000, false},
    {"give_up_steps", Kind::real, 0, 1e12, false},
    {"stall_steps", Kind::integer, 1, 1e12, false},
    {"literal_rules", Kind::boolean, 0, 0, false},
};

const Spec* find_spec(std::string_view name) {
  for (const Spec& s : kSpecs)
    if (name == s.name) return &s;
  return nullptr;
}

std::string known_names() {
  std::string out;
  for (const Spec& s : kSpecs) out += (out.empty() ? "" : ", ") + std::string(s.name);
  return out;
}

/// One value from the file, with where it was written.
struct Value {
  Kind kind = Kind::integer;
  std::int64_t i = 0;
  double r = 0.0;
  bool b = false;
  std::string s;
  std::string where;  // "FILE:LINE:COLUMN"
};

std::string where(const std::string& file, const toml::source_region& src) {
  if (src.begin.line == 0) return file;
  return fmt::format("{}:{}:{}", file, src.begin.line, src.begin.column);
}

[[noreturn]] void fail(const std::string& at, const std::string& message) { throw ConfigError(at + ": " + message); }

const char* kind_name(Kind k) {
  switch (k) {
    case Kind::integer: return "an integer";
    case Kind::real: return "a number";
    case Kind::boolean: return "true or false";
    case Kind::text: return "a string";
  }
  return "?";
}

/// Reads `node` as a value of `spec`, checking type and range.
Value read_value(const std::string& file, const Spec& spec, const toml::node& node) {
  Value v;
  v.kind = spec.kind;
  v.where = where(file, node.source());
  switch (spec.kind) {
    case Kind::integer:
      if (!node.is_integer()) fail(v.where, fmt::format("{}: expected {}", spec.name, kind_name(spec.kind)));
      v.i = node.as_integer()->get();
      if (static_cast<double>(v.i) < spec.lo || static_cast<double>(v.i) > spec.hi)
        fail(v.where, fmt::format("{}: {} is out of range {:g}..{:g}", spec.name, v.i, spec.lo, spec.hi));
      break;
    case Kind::real:
      if (node.is_integer()) {
        v.r = static_cast<double>(node.as_integer()->get());
      } else if (node.is_floating_point()) {
        v.r = node.as_floating_point()->get();
      } else {
        fail(v.where, fmt::format("{}: expected {}", spec.name, kind_name(spec.kind)));
      }
      if (!(v.r >= spec.lo && v.r <= spec.hi))
        fail(v.where, fmt::format("{}: {:g} is out of range {:g}..{:g}", spec.name, v.r, spec.lo, spec.hi));
      break;
    case Kind::boolean:
      if (!node.is_boolean()) fail(v.where, fmt::format("{}: expected {}", spec.name, kind_name(spec.kind)));
      v.b = node.as_boolean()->get();
      break;
    case Kind::text:
      if (!node.is_string()) fail(v.where, fmt::format("{}: expected {}", spec.name, kind_name(spec.kind)));
      v.s = node.as_string()->get();
      if (std::string_view(spec.name) == "algorithm") {
        world::Algorithm a{};
        if (!world::parse_algorithm(v.s, a))
          fail(v.where, "algorithm: must be 'communicative' or 'inert', not '" + v.s + "'");
      }
      if (std::string_view(spec.name) == "shape" && v.s.empty()) fail(v.where, "shape: empty file name");
      break;
  }
  return v;
}

std::string text_of(const Value& v) {
  switch (v.kind) {
    case Kind::integer: return std::to_string(v.i);
    case Kind::real: return fmt::format("{}", v.r);
    case Kind::boolean: return v.b ? "true" : "false";
    case Kind::text: return v.s;
  }
  return "";
}

nlohmann::json json_of(const Value& v) {
  switch (v.kind) {
    case Kind::integer: return v.i;
    case Kind::real: return v.r;
    case Kind::boolean: return v.b;
    case Kind::text: return v.s;
  }
  return nullptr;
}

/// Applies a parameter value to `p`.
void apply(world::Params& p, std::string_view name, const Value& v) {
  if (name == "algorithm") (void)world::parse_algorithm(v.s, p.algorithm);
  else if (name == "robots") p.robots = static_cast<int>(v.i);
  else if (name == "max_steps") p.max_steps = v.i;
  else if (name == "message_delay") p.message_delay = static_cast<int>(v.i);
  else if (name == "attach_time") p.attach_time = static_cast<int>(v.i);
  else if (name == "pickup_time") p.pickup_time = static_cast<int>(v.i);
  else if (name == "entry_radius") p.entry_radius = v.r;
  else if (name == "entry_margin") p.entry_margin = static_cast<int>(v.i);
  else if (name == "caches") p.caches = static_cast<int>(v.i);
  else if (name == "give_up_steps") p.give_up_steps = v.r;
  else if (name == "stall_steps") p.stall_steps = v.i;
  else if (name == "literal_rules") p.literal_rules = v.b;
}

/// The value of every parameter of `p`, as config values (for the resolved config).
std::vector<std::pair<std::string, Value>> params_values(const world::Params& p) {
  const auto integer = [](std::int64_t i) {
    Value v;
    v.kind = Kind::integer;
    v.i = i;
    return v;
  };
  const auto real = [](double r) {
    Value v;
    v.kind = Kind::real;
    v.r = r;
    return v;
  };
  Value alg;
  alg.kind = Kind::text;
  alg.s = world::to_string(p.algorithm);
  Value lit;
  lit.kind = Kind::boolean;
  lit.b = p.literal_rules;
  return {{"algorithm", alg},
          {"robots", integer(p.robots)},
          {"max_steps", integer(p.max_steps)},
          {"message_delay", integer(p.message_delay)},
          {"attach_time", integer(p.attach_time)},
          {"pickup_time", integer(p.pickup_time)},
          {"entry_radius", real(p.entry_radius)},
          {"entry_margin", integer(p.entry_margin)},
          {"caches", integer(p.caches)},
          {"give_up_steps", real(p.give_up_steps)},
          {"stall_steps", integer(p.stall_steps)},
          {"literal_rules", lit}};
}

}  // namespace

const std::vector<std::string>& sweep_parameter_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const Spec& s : kSpecs) n.emplace_back(s.name);
    return n;
  }();
  return names;
}

SweepConfig load_sweep_config(const std::string& path, const ShapeLoader& load_shape) {
  toml::table root;
  try {
    root = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    const auto& src = e.source();
    if (src.begin.line == 0) throw ConfigError(path + ": cannot read: " + std::string(e.description()));
    throw ConfigError(fmt::format("{}:{}:{}: {}", path, src.begin.line, src.begin.column, e.description()));
  }
  SweepConfig cfg;
  cfg.file = path;
  std::map<std::string, Value> fixed;
  std::vector<std::pair<std::string, std::vector<Value>>> grid;
  const auto add_fixed = [&](const std::string& key, const toml::node& node, const std::string& at, bool target_table) {
    const Spec* spec = find_spec(key);
    if (!spec) fail(at, "unknown parameter '" + key + "' (known: " + known_names() + ")");
    if (target_table && !spec->target) fail(at, "'" + key + "' is a run parameter: put it in [params], not [target]");
    if (!target_table && spec->target) fail(at, "'" + key + "' is a target: put it in [target], not [params]");
    if (fixed.count(key)) fail(at, "'" + key + "' is given twice");
    fixed[key] = read_value(path, *spec, node);
  };
  for (auto&& [k, node] : root) {
    const std::string key(k.str());
    const std::string at = where(path, k.source());
    if (key == "runs") {
      if (!node.is_integer()) fail(where(path, node.source()), "runs: expected an integer");
      const std::int64_t r = node.as_integer()->get();
      if (r < 1 || r > 1'000'000) fail(where(path, node.source()), fmt::format("runs: {} is out of range 1..1000000", r));
      cfg.runs = static_cast<int>(r);
    } else if (key == "seed") {
      if (!node.is_integer() || node.as_integer()->get() < 0)
        fail(where(path, node.source()), "seed: expected a non-negative integer");
      cfg.seed = static_cast<std::uint64_t>(node.as_integer()->get());
    } else if (key == "target" || key == "params") {
      if (!node.is_table()) fail(at, "[" + key + "] must be a table");
      for (auto&& [pk, pnode] : *node.as_table()) add_fixed(std::string(pk.str()), pnode, where(path, pk.source()), key == "target");
    } else if (key == "grid") {
      if (!node.is_table()) fail(at, "[grid] must be a table");
      // in the order the file lists them (toml++ keeps a table's keys sorted)
      std::vector<std::pair<const toml::key*, const toml::node*>> entries;
      for (auto&& [gk, gnode] : *node.as_table()) entries.emplace_back(&gk, &gnode);
      std::sort(entries.begin(), entries.end(), [](const auto& a, const auto& b) {
        const auto& x = a.first->source().begin;
        const auto& y = b.first->source().begin;
        return x.line != y.line ? x.line < y.line : x.column < y.column;
      });
      for (const auto& [gkp, gnodep] : entries) {
        const toml::key& gk = *gkp;
        const toml::node& gnode = *gnodep;
        const std::string name(gk.str());
        const std::string gat = where(path, gk.source());
        const Spec* spec = find_spec(name);
        if (!spec) fail(gat, "unknown parameter '" + name + "' (known: " + known_names() + ")");
        if (!gnode.is_array() || gnode.as_array()->empty())
          fail(where(path, gnode.source()), "grid." + name + ": expected a non-empty list of values, like [1, 2, 3]");
        std::vector<Value> values;
        for (const toml::node& e : *gnode.as_array()) values.push_back(read_value(path, *spec, e));
        grid.emplace_back(name, std::move(values));
      }
    } else {
      fail(at, "unknown key '" + key + "' (a sweep config has runs, seed, [target], [params] and [grid])");
    }
  }
  // a parameter is either fixed or swept, and there is exactly one kind of target
  int target_kinds = 0;
  std::string target_at;
  for (const auto& [name, values] : grid) {
    if (fixed.count(name)) fail(values.front().where, "'" + name + "' is both fixed and in [grid]");
    cfg.grid_keys.push_back(name);
  }
  for (const char* t : {"square", "blocks", "shape"}) {
    bool here = fixed.count(t) > 0;
    for (const auto& [name, values] : grid)
      if (name == t) {
        here = true;
        target_at = values.front().where;
      }
    if (here) {
      ++target_kinds;
      if (fixed.count(t)) target_at = fixed[t].where;
    }
  }
  if (target_kinds == 0) fail(path, "no target: give one of square = N, blocks = N or shape = \"FILE\" under [target]");
  if (target_kinds > 1) fail(target_at, "give exactly one kind of target (square, blocks or shape)");

  // the grid's points: the Cartesian product, the first key varying slowest
  std::size_t count = 1;
  for (const auto& [name, values] : grid) {
    count *= values.size();
    if (count > 1'000'000) fail(values.front().where, "the grid has more than a million points");
  }
  std::map<std::string, shape::Shape> shapes;
  const std::filesystem::path base = std::filesystem::path(path).parent_path();
  nlohmann::json points = nlohmann::json::array();
  for (std::size_t index = 0; index < count; ++index) {
    std::map<std::string, Value> at = fixed;
    SweepPoint point;
    std::size_t rest = index;
    for (std::size_t g = grid.size(); g-- > 0;) {
      const auto& values = grid[g].second;
      at[grid[g].first] = values[rest % values.size()];
      rest /= values.size();
    }
    for (const auto& [name, values] : grid) point.values.push_back(text_of(at[name]));
    world::Params p;
    for (const auto& [name, v] : at) apply(p, name, v);
    // the target, and the combinations the CLI refuses too
    if (at.count("square")) {
      point.scenario = sim::square_scenario(static_cast<int>(at["square"].i), p);
      point.target_name = "square " + std::to_string(at["square"].i);
    } else if (at.count("blocks")) {
      if (p.caches > 0)
        fail(at.count("caches") ? at["caches"].where : at["blocks"].where,
             "caches: caches need a finite target (square or shape); unbounded growth (blocks) would engulf them");
      point.scenario = sim::unbounded_scenario(at["blocks"].i, p);
      point.target_name = "unbounded, " + std::to_string(at["blocks"].i) + " blocks";
    } else {
      const Value& sv = at["shape"];
      if (p.algorithm == world::Algorithm::inert)
        fail(at.count("algorithm") ? at["algorithm"].where : sv.where,
             "algorithm inert: inert blocks cannot build a user-specified shape (paper §4.1); use square or blocks, or "
             "algorithm = \"communicative\"");
      const std::string file = std::filesystem::path(sv.s).is_absolute() ? sv.s : (base / sv.s).string();
      if (!shapes.count(file)) {
        shape::Shape s;
        std::string error;
        if (!load_shape(file, s, error)) throw ConfigError(sv.where + ": shape: " + error);
        shapes[file] = std::move(s);
      }
      point.scenario = sim::shape_scenario(shapes[file], p);
      point.target_name = sv.s;
    }
    // every parameter, for the seed and the resolved config
    nlohmann::json all = nlohmann::json::object();
    for (const char* t : {"square", "blocks", "shape"})
      if (at.count(t)) {
        point.canonical += std::string(t) + "=" + text_of(at[t]) + ";";
        all[t] = json_of(at[t]);
      }
    for (const auto& [name, v] : params_values(p)) {
      point.canonical += name + "=" + text_of(v) + ";";
      all[name] = json_of(v);
    }
    points.push_back({{"index", index}, {"parameters", all}});
    cfg.points.push_back(std::move(point));
  }
  cfg.resolved["file"] = path;
  cfg.resolved["runs"] = cfg.runs;
  cfg.resolved["seed"] = cfg.seed;
  nlohmann::json fixed_json = nlohmann::json::object();
  for (const auto& [name, v] : fixed) fixed_json[name] = json_of(v);
  cfg.resolved["fixed"] = fixed_json;
  nlohmann::json grid_json = nlohmann::json::array();
  for (const auto& [name, values] : grid) {
    nlohmann::json list = nlohmann::json::array();
    for (const Value& v : values) list.push_back(json_of(v));
    grid_json.push_back({{"parameter", name}, {"values", list}});
  }
  cfg.resolved["grid"] = grid_json;
  cfg.resolved["points"] = points;
  return cfg;
}

}  // namespace swarmbuild::experiments
