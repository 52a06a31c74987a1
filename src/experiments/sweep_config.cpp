#include "swarmbuild/experiments/sweep_config.hpp"

#include <algorithm>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <set>

#include "config_plugins.hpp"
#include "config_values.hpp"
#include "swarmbuild/algorithms/parameters.hpp"
#include "swarmbuild/algorithms/registry.hpp"
#include "swarmbuild/output/input_file.hpp"
#include "swarmbuild/output/text.hpp"
#include "swarmbuild/sim/scenarios.hpp"
#include "swarmbuild/sim/step.hpp"

namespace swarmbuild::experiments {

namespace {

/// The most points a grid may have.
constexpr std::size_t kMaxGridPoints = 100'000;
/// A sweep config is read whole: as large as a run config may be.
constexpr std::uint64_t kMaxSweepConfigBytes = std::uint64_t{64} << 20;

using world::ParamValue;

/// The target keys, then every parameter of the table but the seed (a sweep's base seed is its
/// own top-level key, and each run's seed is derived from it).
struct Key {
  std::string name;
  bool target = false;
  const world::ParamInfo* param = nullptr;
  /// An algorithm's own parameter ("hesitant.p"; algorithms/parameters.hpp).
  bool algorithm_param = false;
};

const std::vector<Key>& keys() {
  static const std::vector<Key> k = [] {
    std::vector<Key> out{{"square", true, nullptr}, {"blocks", true, nullptr}, {"shape", true, nullptr}};
    for (const world::ParamInfo& p : world::param_table())
      if (p.name != "seed") out.push_back({std::string(p.name), false, &p});
    return out;
  }();
  return k;
}

const Key* find_key(std::string_view name) {
  for (const Key& k : keys())
    if (k.name == name) return &k;
  return nullptr;
}

/// The key `name` names: a target, a run parameter, or (with a '.') an algorithm's own
/// parameter, whose name read_value checks; nothing for another name.
std::optional<Key> key_named(std::string_view name) {
  if (const Key* k = find_key(name)) return *k;
  if (name.find('.') != std::string_view::npos) return Key{std::string(name), false, nullptr, true};
  return std::nullopt;
}

std::string known_names() {
  std::string out;
  for (const Key& k : keys()) out += (out.empty() ? "" : ", ") + k.name;
  return out;
}

/// One value from the file, with where it was written.
struct Value {
  ParamValue v;
  std::string where;  // "FILE:LINE:COLUMN"
};

using detail::fail;
using detail::where;

/// Reads `node` as a value of `key`, checking type and range (the table's, for parameters).
/// `at`, when given, names the place instead of the node's position (a --set value).
Value read_value(const std::string& file, const Key& key, const toml::node& node, const std::string* at = nullptr) {
  Value v;
  v.where = at != nullptr ? *at : where(file, node.source());
  const std::optional<ParamValue> raw = detail::toml_value(node);
  if (!raw) fail(v.where, key.name + ": expected a single value");
  if (key.target) {
    sim::TargetSpec scratch;
    if (const std::string problem = sim::set_target_key(scratch, key.name, *raw); !problem.empty())
      fail(v.where, problem);
    v.v = *raw;
    return v;
  }
  if (key.algorithm_param) {
    if (const std::string problem = algorithms::check_algorithm_param(key.name, *raw, v.v); !problem.empty())
      fail(v.where, problem);
    return v;
  }
  world::Params scratch;
  const std::string problem = world::set_param(scratch, key.name, *raw);
  if (!problem.empty()) fail(v.where, problem);
  if (key.name == "algorithm")
    if (const std::string unknown = algorithms::algorithm_problem(scratch.algorithm); !unknown.empty())
      fail(v.where, unknown);
  v.v = world::get_param(scratch, key.name);
  return v;
}

std::string text_of(const Value& v) { return world::value_text(v.v); }

nlohmann::json json_of(const ParamValue& v) {
  return std::visit([](const auto& x) { return nlohmann::json(x); }, v);
}
nlohmann::json json_of(const Value& v) { return json_of(v.v); }

std::int64_t integer_of(const Value& v) { return std::get<std::int64_t>(v.v); }

/// Reads a `pair` list (the file's, or a --set's) into `out`: each entry a name pair_problem
/// accepts, at most once. `at`, when given, names the place instead of each node's position.
void read_pair(const std::string& file, const toml::node& node, std::vector<std::string>& out,
               const std::string* at = nullptr) {
  const auto place = [&](const toml::node& n) { return at != nullptr ? *at : where(file, n.source()); };
  out.clear();
  const auto add = [&](const toml::node& e) {
    if (!e.is_string())
      fail(place(e), "pair: expected a list of parameter names, like [\"algorithm\", \"hesitant.p\"]");
    const std::string name = e.as_string()->get();
    if (const std::string problem = pair_problem(name); !problem.empty()) fail(place(e), problem);
    if (std::find(out.begin(), out.end(), name) != out.end()) fail(place(e), "pair: '" + name + "' is listed twice");
    out.push_back(name);
  };
  if (const toml::array* list = node.as_array()) {
    for (const toml::node& e : *list) add(e);
  } else if (at != nullptr && node.is_string()) {
    // --set pair=algorithm: a list of one
    add(node);
  } else {
    fail(place(node), "pair: expected a list of parameter names, like [\"algorithm\", \"hesitant.p\"]");
  }
}

}  // namespace

std::string pair_problem(const std::string& name) {
  if (name == "seed") return "pair: 'seed' is the sweep's base seed, never part of a point; pair names run parameters";
  if (const Key* k = find_key(name)) {
    if (k->target) return "pair: '" + name + "' is a target, not a run parameter: runs on two targets do not pair";
    return {};
  }
  // an algorithm's own parameter: NAME.KEY (whether the algorithm declares KEY is not known here)
  const auto word = [](std::string_view w) {
    return !w.empty() && std::all_of(w.begin(), w.end(), [](char c) {
      return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
    });
  };
  const std::size_t dot = name.find('.');
  if (dot != std::string::npos && word(std::string_view(name).substr(0, dot)) &&
      word(std::string_view(name).substr(dot + 1)))
    return {};
  return "pair: unknown parameter '" + name +
         "' (a run parameter, like algorithm or robots, or an algorithm's own as NAME.KEY, like hesitant.p)";
}

const std::vector<std::string>& sweep_parameter_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const Key& k : keys()) n.push_back(k.name);
    return n;
  }();
  return names;
}

world::Scenario SweepPoint::scenario() const {
  world::Scenario sc;
  sc.target = target ? *target : shape::Shape::unbounded();
  sc.params = params;
  sc.block_limit = block_limit;
  return sc;
}

SweepConfig load_sweep_config(const std::string& path, const ShapeLoader& load_shape,
                              const std::vector<std::string>& overrides, SweepTargets targets) {
  toml::table root;
  // the one reader of input files: a regular file only, never waiting on a FIFO
  const output::InputText in = output::read_input_file(path, kMaxSweepConfigBytes);
  if (!in.problem.empty()) throw ConfigError(output::one_line(path) + ": " + in.problem);
  try {
    root = toml::parse(in.text, path);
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
    if (key == "seed") fail(at, "seed: a sweep's base seed is a top-level key (seed = 1), not a run parameter");
    const std::optional<Key> spec = key_named(key);
    if (!spec) fail(at, "unknown parameter '" + key + "' (known: " + known_names() + ")");
    if (target_table && !spec->target) fail(at, "'" + key + "' is a run parameter: put it in [params], not [target]");
    if (!target_table && spec->target) fail(at, "'" + key + "' is a target: put it in [target], not [params]");
    if (fixed.count(key)) fail(at, "'" + key + "' is given twice");
    fixed[key] = read_value(path, *spec, node);
  };
  // the plug-ins first: an algorithm named anywhere may be one of theirs
  if (const toml::node* plugins = root.get("plugins")) detail::load_toml_plugins(path, *plugins);
  for (auto&& [k, node] : root) {
    const std::string key(k.str());
    const std::string at = where(path, k.source());
    if (key == "plugins") {
      continue;
    } else if (key == "runs") {
      if (!node.is_integer()) fail(where(path, node.source()), "runs: expected an integer");
      const std::int64_t r = node.as_integer()->get();
      if (r < 1 || r > 1'000'000)
        fail(where(path, node.source()), fmt::format("runs: {} is out of range 1..1000000", r));
      cfg.runs = static_cast<int>(r);
    } else if (key == "seed") {
      if (!node.is_integer() || node.as_integer()->get() < 0)
        fail(where(path, node.source()), "seed: expected a non-negative integer");
      cfg.seed = static_cast<std::uint64_t>(node.as_integer()->get());
    } else if (key == "series") {
      if (!node.is_boolean()) fail(where(path, node.source()), "series: expected true or false");
      cfg.series = node.as_boolean()->get();
    } else if (key == "series_every") {
      if (!node.is_integer()) fail(where(path, node.source()), "series_every: expected an integer");
      const std::int64_t every = node.as_integer()->get();
      if (every < 1 || every > 1'000'000'000'000)
        fail(where(path, node.source()), fmt::format("series_every: {} is out of range 1..1000000000000", every));
      cfg.series_every = every;
    } else if (key == "pair") {
      read_pair(path, node, cfg.pair);
    } else if (key == "target" || key == "params") {
      if (!node.is_table()) fail(at, "[" + key + "] must be a table");
      for (auto&& [pk, pnode] : *node.as_table()) {
        // [params.hesitant]: an algorithm's own parameters, "hesitant.KEY"
        if (const toml::table* own = pnode.as_table(); own && key == "params") {
          for (auto&& [ak, anode] : *own)
            add_fixed(std::string(pk.str()) + "." + std::string(ak.str()), anode, where(path, ak.source()), false);
          continue;
        }
        add_fixed(std::string(pk.str()), pnode, where(path, pk.source()), key == "target");
      }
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
        if (name == "seed") fail(gat, "seed: a sweep's base seed is a top-level key (seed = 1), not a grid key");
        const std::optional<Key> spec = key_named(name);
        if (!spec) fail(gat, "unknown parameter '" + name + "' (known: " + known_names() + ")");
        if (!gnode.is_array() || gnode.as_array()->empty())
          fail(where(path, gnode.source()), "grid." + name + ": expected a non-empty list of values, like [1, 2, 3]");
        std::vector<Value> values;
        for (const toml::node& e : *gnode.as_array()) values.push_back(read_value(path, *spec, e));
        grid.emplace_back(name, std::move(values));
      }
    } else {
      fail(at,
           "unknown key '" + key +
               "' (a sweep config has runs, seed, series, series_every, pair, plugins, [target], [params] and [grid])");
    }
  }
  // overrides from the command line (--set KEY=VALUE) replace what the file says
  for (const std::string& o : overrides) {
    const std::string at = "--set " + o;
    const std::size_t eq = o.find('=');
    if (eq == std::string::npos || eq == 0) fail(at, "expected KEY=VALUE, like runs=2 or robots=[1,5]");
    // one key and its value: a newline would let the rest be read as more TOML
    if (std::any_of(o.begin(), o.end(), [](char c) { return static_cast<unsigned char>(c) < 0x20 || c == 0x7f; }))
      fail(at, "expected one KEY=VALUE on one line, without a newline or another control character");
    const std::string key = o.substr(0, eq);
    toml::table t;
    try {
      t = detail::parse_set_value(o.substr(eq + 1));
    } catch (const toml::parse_error& e) {
      fail(at, std::string(e.description()));
    }
    if (t.size() != 1 || !t.contains("v")) fail(at, "expected one KEY=VALUE, like runs=2 or robots=[1,5]");
    const toml::node& node = *t.get("v");
    if (key == "runs" || key == "seed") {
      if (!node.is_integer()) fail(at, key + ": expected an integer");
      const std::int64_t n = node.as_integer()->get();
      if (key == "runs" && (n < 1 || n > 1'000'000)) fail(at, fmt::format("runs: {} is out of range 1..1000000", n));
      if (key == "seed" && n < 0) fail(at, "seed: expected a non-negative integer");
      if (key == "runs")
        cfg.runs = static_cast<int>(n);
      else
        cfg.seed = static_cast<std::uint64_t>(n);
      continue;
    }
    // the per-step data, as the file's top-level series and series_every
    if (key == "series") {
      if (!node.is_boolean()) fail(at, "series: expected true or false");
      cfg.series = node.as_boolean()->get();
      continue;
    }
    if (key == "series_every") {
      if (!node.is_integer()) fail(at, "series_every: expected an integer");
      const std::int64_t every = node.as_integer()->get();
      if (every < 1 || every > 1'000'000'000'000)
        fail(at, fmt::format("series_every: {} is out of range 1..1000000000000", every));
      cfg.series_every = every;
      continue;
    }
    // the parameters left out of the seeds, as the file's pair list
    if (key == "pair") {
      read_pair(path, node, cfg.pair, &at);
      continue;
    }
    const std::optional<Key> spec = key_named(key);
    if (!spec)
      fail(at,
           "unknown parameter '" + key + "' (known: runs, seed, series, series_every, pair, " + known_names() + ")");
    std::erase_if(grid, [&](const auto& g) { return g.first == key; });
    fixed.erase(key);
    if (const toml::array* list = node.as_array()) {
      if (list->empty()) fail(at, key + ": expected a non-empty list of values");
      std::vector<Value> values;
      for (const toml::node& e : *list) {
        values.push_back(read_value(path, *spec, e, &at));
      }
      grid.emplace_back(key, std::move(values));
    } else {
      fixed[key] = read_value(path, *spec, node, &at);
    }
  }
  // a target given on the command line replaces the file's target of another kind
  for (const std::string& o : overrides) {
    const std::string key = o.substr(0, o.find('='));
    const Key* spec = find_key(key);
    if (spec == nullptr || !spec->target) continue;
    for (const char* other : {"square", "blocks", "shape"}) {
      if (key == other) continue;
      fixed.erase(other);
      std::erase_if(grid, [&](const auto& g) { return g.first == other; });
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

  // the grid's points: the Cartesian product, the first key varying slowest; each point costs a
  // few kilobytes before any run starts (a million took gigabytes and minutes from a 1 KB file)
  std::size_t count = 1;
  for (const auto& [name, values] : grid) {
    count *= values.size();
    if (count > kMaxGridPoints)
      fail(values.front().where, fmt::format("the grid has more than {} points", kMaxGridPoints));
  }
  // a run count the engine can hold (each run is a job)
  if (static_cast<double>(count) * cfg.runs > 10'000'000.0)
    fail(path, fmt::format("{} points x {} runs is more than 10000000 runs", count, cfg.runs));
  // one copy of each target, shared by every point that builds it (a point holds a pointer)
  std::map<std::string, std::shared_ptr<const shape::Shape>> shapes;
  std::set<std::string> checked_files;
  const std::filesystem::path base = std::filesystem::path(path).parent_path();
  nlohmann::json points = nlohmann::json::array();
  std::set<std::string> algorithms_run;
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
    for (const auto& [name, v] : at) {
      if (name.find('.') != std::string::npos)
        (void)algorithms::set_algorithm_param(p, name, v.v);
      else if (!find_key(name)->target)
        (void)world::set_param(p, name, v.v);
    }
    // a point runs with its own algorithm's parameters only (another's would change its seed, not its runs)
    algorithms::keep_own_algorithm_params(p);
    algorithms_run.insert(p.algorithm);
    // the target, and the combinations the CLI refuses too
    sim::TargetSpec spec;
    if (at.count("square")) spec.square = static_cast<int>(integer_of(at["square"]));
    if (at.count("blocks")) spec.blocks = integer_of(at["blocks"]);
    if (at.count("shape")) spec.shape = std::get<std::string>(at["shape"].v);
    if (const std::string problem = sim::combination_problem(spec, p); !problem.empty()) {
      // point at the value at fault: the parameter the message names, else the target
      const std::string named = problem.substr(0, problem.find_first_of(": "));
      const std::string target_key = spec.square > 0 ? "square" : (spec.blocks > 0 ? "blocks" : "shape");
      fail(at.count(named) ? at[named].where : at[target_key].where, problem);
    }
    // the shapes of then_shape are read by run only (docs/reuse.md)
    if (!p.then_shape.empty())
      fail(at.count("then_shape") ? at["then_shape"].where : path,
           "then_shape: a sweep does not take a structure over for another shape yet; use swarmbuild run");
    point.target_name = spec.name();
    point.params = p;
    // a check-only load (a listing) builds a target only to check it, and drops it after the point
    const bool check_only = targets == SweepTargets::check_only;
    const bool workspace = p.caches > 0 || p.entry_radius > 0.0 || !p.replace.empty();
    if (spec.square > 0) {
      auto& shared = shapes["square:" + std::to_string(spec.square)];
      if (!shared && (!check_only || workspace))
        shared = std::make_shared<const shape::Shape>(shape::Shape::square(spec.square));
      point.target = shared;
    } else if (spec.blocks > 0) {
      auto& shared = shapes["unbounded"];
      if (!shared) shared = std::make_shared<const shape::Shape>(shape::Shape::unbounded());
      point.target = shared;
      point.block_limit = spec.blocks;
    } else {
      const Value& sv = at["shape"];
      const std::string file =
          std::filesystem::path(spec.shape).is_absolute() ? spec.shape : (base / spec.shape).string();
      auto& shared = shapes["file:" + file];
      // each file is read and checked once, even when it is not kept
      if (!shared && (!check_only || workspace || checked_files.insert(file).second)) {
        shape::Shape loaded;
        std::string error;
        if (!load_shape(file, loaded, error)) throw ConfigError(sv.where + ": shape: " + error);
        shared = std::make_shared<const shape::Shape>(std::move(loaded));
      }
      point.target = shared;
    }
    if (workspace)
      if (const std::string problem = sim::workspace_problem(point.scenario()); !problem.empty()) {
        const std::string named = problem.substr(0, problem.find(':'));
        fail(at.count(named) ? at[named].where : path, problem);
      }
    if (check_only) {
      point.target.reset();
      shapes.clear();
    }
    // every parameter, for the seed and the resolved config
    nlohmann::json all = nlohmann::json::object();
    for (const char* t : {"square", "blocks", "shape"})
      if (at.count(t)) {
        point.canonical += std::string(t) + "=" + text_of(at[t]) + ";";
        all[t] = json_of(at[t]);
      }
    // the seed's text leaves the paired parameters out; the target's part is never paired
    point.seed_text = point.canonical + world::canonical_text(p, cfg.pair);
    point.canonical += world::canonical_text(p);
    world::for_each_param(p, [&](const world::ParamInfo& info, const auto& member) {
      if (info.name != "seed") all[std::string(info.name)] = member;
    });
    // its algorithm's own parameters, every one (as a summary lists them), when it declares any
    const algorithms::Algorithm& alg = algorithms::algorithm_named(p.algorithm);
    for (const world::ParamInfo& info : alg.parameters())
      all["params"][std::string(alg.name())][std::string(info.name)] =
          json_of(algorithms::algorithm_param_value(alg, p, info));
    points.push_back({{"index", index}, {"parameters", all}});
    cfg.points.push_back(std::move(point));
  }
  // an algorithm's parameter is for a point that runs it
  for (const auto& [name, v] : fixed)
    if (name.find('.') != std::string::npos && !algorithms_run.count(name.substr(0, name.find('.'))))
      fail(v.where, name + ": no point of the sweep runs " + name.substr(0, name.find('.')));
  for (const auto& [name, values] : grid)
    if (name.find('.') != std::string::npos && !algorithms_run.count(name.substr(0, name.find('.'))))
      fail(values.front().where, name + ": no point of the sweep runs " + name.substr(0, name.find('.')));
  cfg.resolved["file"] = path;
  cfg.resolved["runs"] = cfg.runs;
  cfg.resolved["seed"] = cfg.seed;
  cfg.resolved["pair"] = cfg.pair;
  nlohmann::json fixed_json = nlohmann::json::object();
  for (const auto& [name, v] : fixed) fixed_json[name] = json_of(v);
  cfg.resolved["fixed"] = fixed_json;
  // only when asked for, so that the manifest of a sweep without series keeps its bytes
  if (cfg.series) {
    cfg.resolved["series"] = true;
    cfg.resolved["series_every"] = cfg.series_every;
  }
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
