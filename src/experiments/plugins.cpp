// Plug-ins as configs name them and results record them (experiments/plugins.hpp).

#include "swarmbuild/experiments/plugins.hpp"

#include <filesystem>

#include "config_plugins.hpp"
#include "config_values.hpp"
#include "swarmbuild/algorithms/plugin_loader.hpp"
#include "swarmbuild/output/input_file.hpp"

namespace swarmbuild::experiments {

nlohmann::json plugins_json() {
  nlohmann::json list = nlohmann::json::array();
  for (const algorithms::LoadedPlugin& p : algorithms::loaded_plugins())
    list.push_back({{"path", p.path}, {"sha256", p.sha256}});
  return list;
}

void record_plugins(nlohmann::json& j) {
  if (nlohmann::json list = plugins_json(); !list.empty()) j["plugins"] = std::move(list);
}

std::string load_config_plugins(const std::string& path) {
  const output::InputText in = output::read_input_file(path, std::uint64_t{64} << 20);
  if (!in.problem.empty()) return {};
  toml::table root;
  try {
    root = toml::parse(in.text, path);
  } catch (const toml::parse_error&) {
    return {};
  }
  const toml::node* list = root.get("plugins");
  if (list == nullptr) return {};
  try {
    detail::load_toml_plugins(path, *list);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return {};
}

namespace detail {

namespace {

/// Loads `file` (relative to the folder of `config`), refusing one whose SHA-256 is not
/// `sha256` (when given): fails at `at`.
void load_one(const std::string& config, const std::string& at, const std::string& file, const std::string& sha256) {
  if (file.empty()) fail(at, "plugins: expected a plug-in's file, not an empty path");
  std::filesystem::path p(file);
  if (p.is_relative()) p = std::filesystem::path(config).parent_path() / p;
  if (const std::string problem = algorithms::load_plugin(p.string()); !problem.empty())
    fail(at, "plugins: " + problem);
  algorithms::LoadedPlugin loaded;
  if (!sha256.empty() && algorithms::find_loaded_plugin(p.string(), loaded) && loaded.sha256 != sha256)
    fail(at, "plugins: " + loaded.path + " has changed since the summary was written (SHA-256 " +
                 loaded.sha256.substr(0, 12) + "..., the summary records " + sha256.substr(0, 12) +
                 "...); rebuild the plug-in the run used, or take its sha256 out of the summary");
}

}  // namespace

void load_toml_plugins(const std::string& path, const toml::node& node) {
  const std::string at = where(path, node.source());
  const toml::array* list = node.as_array();
  if (list == nullptr) fail(at, "plugins: expected a list of plug-in files, like [\"rules.so\"]");
  for (const toml::node& e : *list) {
    const auto* file = e.as_string();
    if (file == nullptr) fail(where(path, e.source()), "plugins: expected a plug-in's file (text)");
    load_one(path, where(path, e.source()), file->get(), {});
  }
}

void load_json_plugins(const std::string& path, const nlohmann::json& value) {
  if (!value.is_array()) fail(path, "plugins: expected a list of plug-ins");
  for (const nlohmann::json& e : value) {
    if (e.is_string()) {
      load_one(path, path, e.get<std::string>(), {});
      continue;
    }
    if (!e.is_object() || !e.contains("path") || !e["path"].is_string() ||
        (e.contains("sha256") && !e["sha256"].is_string()))
      fail(path, "plugins: expected {\"path\": FILE, \"sha256\": DIGEST} or a file for each plug-in");
    load_one(path, path, e["path"].get<std::string>(), e.value("sha256", std::string()));
  }
}

}  // namespace detail

}  // namespace swarmbuild::experiments
