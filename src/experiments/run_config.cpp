#include "swarmbuild/experiments/run_config.hpp"

#include "swarmbuild/output/digest.hpp"
#include "swarmbuild/world/faults.hpp"

#include <filesystem>
#include <optional>

#include <nlohmann/json.hpp>

#include "config_plugins.hpp"
#include "config_values.hpp"
#include "swarmbuild/algorithms/parameters.hpp"
#include "swarmbuild/algorithms/registry.hpp"
#include "swarmbuild/experiments/run.hpp"
#include "swarmbuild/output/input_file.hpp"
#include "swarmbuild/output/text.hpp"

namespace swarmbuild::experiments {

namespace {

using detail::fail;

constexpr std::uint64_t kMaxConfigBytes = std::uint64_t{64} << 20;

/// A file's text, refusing anything but a regular file of sane size (never waiting on a FIFO).
std::string read_config_text(const std::string& path) {
  output::InputText in = output::read_input_file(path, kMaxConfigBytes);
  if (!in.problem.empty()) fail(output::one_line(path), in.problem);
  return std::move(in.text);
}

/// The line and column of byte `offset` of `text` (1-based).
std::string position(const std::string& path, const std::string& text, std::size_t offset) {
  std::size_t line = 1;
  std::size_t column = 1;
  for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return path + ":" + std::to_string(line) + ":" + std::to_string(column);
}

void set_target(const std::string& at, sim::TargetSpec& t, const std::string& key, const world::ParamValue& v) {
  if (const std::string problem = sim::set_target_key(t, key, v); !problem.empty()) fail(at, problem);
}

/// Sets an algorithm's own parameter ("hesitant.p"; algorithms/parameters.hpp).
void set_algorithm_parameter(const std::string& at, RunConfig& c, const std::string& name, const world::ParamValue& v) {
  if (const std::string problem = algorithms::set_algorithm_param(c.params, name, v); !problem.empty())
    fail(at, problem);
  c.given.push_back(name);
}

void set_parameter(const std::string& at, RunConfig& c, const std::string& key, const world::ParamValue& v) {
  const std::string problem = world::set_param(c.params, key, v);
  if (!problem.empty()) fail(at, problem);
  if (key == "algorithm")
    if (const std::string unknown = algorithms::algorithm_problem(c.params.algorithm); !unknown.empty())
      fail(at, unknown);
  c.given.push_back(key);
}

bool is_target_key(const std::string& k) { return k == "square" || k == "blocks" || k == "shape" || k == "scale"; }

RunConfig load_toml(const std::string& path, const std::string& text) {
  toml::table root;
  try {
    root = toml::parse(text, path);
  } catch (const toml::parse_error& e) {
    const auto& src = e.source();
    if (src.begin.line == 0) fail(path, "cannot read: " + std::string(e.description()));
    fail(detail::where(path, src), std::string(e.description()));
  }
  RunConfig c;
  const std::filesystem::path base = std::filesystem::path(path).parent_path();
  // the plug-ins first: the algorithm may be one of theirs
  if (const toml::node* plugins = root.get("plugins")) detail::load_toml_plugins(path, *plugins);
  for (auto&& [k, node] : root) {
    const std::string key(k.str());
    const std::string at = detail::where(path, k.source());
    if (key == "plugins") continue;
    if (key != "target" && key != "params")
      fail(at, "unknown key '" + key + "' (a run config has plugins, [target] and [params])");
    if (!node.is_table()) fail(at, "[" + key + "] must be a table");
    for (auto&& [pk, pnode] : *node.as_table()) {
      const std::string name(pk.str());
      const std::string vat = detail::where(path, pnode.source());
      const std::optional<world::ParamValue> v = detail::toml_value(pnode);
      if (key == "target") {
        if (!is_target_key(name))
          fail(detail::where(path, pk.source()), "'" + name + "' is not a target (square, blocks or shape)");
        if (!v) fail(vat, name + ": expected a single value");
        set_target(vat, c.target, name, *v);
        if (name == "shape" && std::filesystem::path(c.target.shape).is_relative())
          c.target.shape = (base / c.target.shape).string();
        continue;
      }
      // an algorithm's own parameters: [params.hesitant] (a table of its keys) or "hesitant.p"
      if (const toml::table* own = pnode.as_table()) {
        for (auto&& [ak, anode] : *own) {
          const std::string full = name + "." + std::string(ak.str());
          const std::optional<world::ParamValue> av = detail::toml_value(anode);
          if (!av) fail(detail::where(path, anode.source()), full + ": expected a single value");
          set_algorithm_parameter(detail::where(path, anode.source()), c, full, *av);
        }
        continue;
      }
      if (name.find('.') != std::string::npos) {
        if (!v) fail(vat, name + ": expected a single value");
        set_algorithm_parameter(vat, c, name, *v);
        continue;
      }
      if (world::find_param(name) == nullptr)
        fail(detail::where(path, pk.source()), "unknown parameter '" + name + "'");
      if (!v) fail(vat, name + ": expected a single value");
      set_parameter(vat, c, name, *v);
    }
  }
  if (c.target.given() > 1) fail(path, "give exactly one kind of target (square, blocks or shape)");
  return c;
}

/// Keys a summary holds beside parameters and the target: results and facts about the run.
bool is_summary_key(const std::string& k) {
  for (const ResultInfo& r : result_table())
    if (r.name == k) return true;
  // and the keys a repair (§7.2) or a disassembly (§7.1) adds to the summary
  for (const char* other :
       {"stuck_reason", "stop_reason", "faults", "target", "version", "git_commit", "wall_seconds", "replaced_blocks",
        "removed_blocks", "rebuilt_blocks", "task", "initial_blocks", "remaining_blocks", "refused_removals",
        "then_shape_removed_blocks", "then_shape_kept_out_blocks", "then_shape_eroded_blocks", "shape_sha256",
        "then_shape_sha256"})
    if (k == other) return true;
  return false;
}

/// Reads JSON only to find where it cannot be read as a summary: the last key before the first
/// error, and the byte its token begins at, which nlohmann's own exception for a number beyond a double
/// ("1e400") does not give.
class JsonErrorLocator : public nlohmann::json_sax<nlohmann::json> {
 public:
  std::string last_key;
  std::size_t byte = 0;
  std::string message;
  bool null() override { return true; }
  bool boolean(bool) override { return true; }
  bool number_integer(number_integer_t) override { return true; }
  bool number_unsigned(number_unsigned_t) override { return true; }
  bool number_float(number_float_t, const string_t&) override { return true; }
  bool string(string_t&) override { return true; }
  bool binary(binary_t&) override { return true; }
  bool start_object(std::size_t) override { return true; }
  bool key(string_t& k) override {
    last_key = k;
    return true;
  }
  bool end_object() override { return true; }
  bool start_array(std::size_t) override { return true; }
  bool end_array() override { return true; }
  bool parse_error(std::size_t position, const std::string& token, const nlohmann::detail::exception& e) override {
    // where the token began: the parser stands just past it
    byte = position >= token.size() ? position - token.size() : 0;
    message = e.what();
    return false;
  }
};

/// A JSON scalar as a parameter value; nothing for null, arrays and objects.
std::optional<world::ParamValue> json_scalar(const nlohmann::json& value) {
  if (value.is_boolean()) return value.get<bool>();
  if (value.is_number_unsigned()) return value.get<std::uint64_t>();
  if (value.is_number_integer()) return value.get<std::int64_t>();
  if (value.is_number_float()) return value.get<double>();
  if (value.is_string()) return value.get<std::string>();
  return std::nullopt;
}

RunConfig load_json(const std::string& path, const std::string& text) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    const std::string what = e.what();
    const std::size_t cut = what.find("parse error");
    fail(position(path, text, e.byte > 0 ? e.byte - 1 : 0), cut == std::string::npos ? what : what.substr(cut));
  } catch (const nlohmann::json::exception& e) {
    // a number beyond a double (1e400): name its key and where it stands
    JsonErrorLocator at;
    (void)nlohmann::json::sax_parse(text, &at);
    std::string what = at.message.empty() ? e.what() : at.message;
    if (const std::size_t cut = what.find("] "); cut != std::string::npos) what = what.substr(cut + 2);
    fail(position(path, text, at.byte), at.last_key.empty() ? what : at.last_key + ": " + what);
  }
  if (!j.is_object()) fail(path, "expected a JSON object (a summary written by --json)");
  RunConfig c;
  c.summary = true;
  // the plug-ins first, as the run had them: its algorithm may be one of theirs
  if (j.contains("plugins")) detail::load_json_plugins(path, j["plugins"]);
  for (const auto& [key, value] : j.items()) {
    if (key == "plugins") continue;
    // the one task a summary names (a build's summary names none)
    if (key == "task") {
      if (!value.is_string() || value.get<std::string>() != "disassemble")
        fail(path, "task: expected \"disassemble\" (the task of a summary written by swarmbuild disassemble)");
      c.disassembly = true;
      continue;
    }
    // the algorithm's own parameters: {"hesitant": {"p": 0.5}}
    if (key == "params") {
      if (!value.is_object())
        fail(path, "params: expected an object of algorithms' parameters, like {\"hesitant\": {\"p\": 0.5}}");
      for (const auto& [algorithm, own] : value.items()) {
        if (!own.is_object()) fail(path, "params." + algorithm + ": expected an object of its parameters");
        for (const auto& [k, av] : own.items()) {
          const std::string full = algorithm + "." + k;
          const std::optional<world::ParamValue> pv = json_scalar(av);
          if (!pv) fail(path, full + ": expected a single value");
          set_algorithm_parameter(path, c, full, *pv);
        }
      }
      continue;
    }
    world::ParamValue v;
    if (const std::optional<world::ParamValue> scalar = json_scalar(value))
      v = *scalar;
    else if (key == "then_shape_sha256" && value.is_array()) {
      for (const auto& d : value) {
        if (!d.is_string()) fail(path, "then_shape_sha256: expected strings");
        c.then_shape_sha256.push_back(d.get<std::string>());
      }
      continue;
    } else if (is_summary_key(key))
      continue;
    else
      fail(path, key + ": expected a single value");
    if (is_target_key(key)) {
      set_target(path, c.target, key, v);
      // relative to the summary's folder, as in a TOML config (a summary records it resolved)
      const std::filesystem::path base = std::filesystem::path(path).parent_path();
      if (key == "shape" && std::filesystem::path(c.target.shape).is_relative())
        c.target.shape = (base / c.target.shape).string();
      continue;
    }
    if (key == "shape_sha256") {
      if (!value.is_string()) fail(path, "shape_sha256: expected a string");
      c.shape_sha256 = value.get<std::string>();
      continue;
    }
    if (world::find_param(key) != nullptr) {
      set_parameter(path, c, key, v);
      continue;
    }
    if (!is_summary_key(key)) fail(path, "unknown key '" + key + "' (not a parameter, a target or a summary key)");
  }
  if (c.target.given() > 1) fail(path, "give exactly one kind of target (square, blocks or shape)");
  return c;
}

}  // namespace

RunConfig load_run_config(const std::string& path) {
  const std::string text = read_config_text(path);
  const std::size_t first = text.find_first_not_of(" \t\r\n");
  if (first != std::string::npos && text[first] == '{') return load_json(path, text);
  return load_toml(path, text);
}

std::string RunConfig::changed_input(bool shape, bool then_shape) const {
  const auto differs = [](const std::string& key, const std::string& file, const std::string& recorded) {
    const std::string now = output::file_sha256(file);
    if (now == recorded) return std::string();
    if (now.empty()) return key + ": " + file + " cannot be read (the summary was built from it)";
    return key + ": " + file + " has changed since the summary was written (SHA-256 " + now.substr(0, 12) +
           "..., the summary records " + recorded.substr(0, 12) + "...); give --shape to build it as it is now";
  };
  if (shape && !shape_sha256.empty() && !target.shape.empty())
    if (std::string d = differs("shape", target.shape, shape_sha256); !d.empty()) return d;
  if (then_shape && !then_shape_sha256.empty()) {
    std::vector<world::ThenShapeAt> list;
    if (!world::parse_then_shapes(params.then_shape, &list).empty() || list.size() != then_shape_sha256.size())
      return "then_shape_sha256: does not match the then_shape list";
    for (std::size_t i = 0; i < list.size(); ++i)
      if (std::string d = differs("then_shape", list[i].file, then_shape_sha256[i]); !d.empty()) return d;
  }
  return {};
}

}  // namespace swarmbuild::experiments
