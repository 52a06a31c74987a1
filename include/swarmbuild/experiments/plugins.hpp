#pragma once
/// \file
/// Plug-ins (algorithms/plugin_loader.hpp) as configs name them and results record them. A run
/// or sweep config lists the plug-ins it needs at its top level, paths relative to its folder:
///
///     plugins = ["build/hesitant.so"]
///
/// and a JSON summary, a sweep's sweep.json and the manifest.json of `reproduce` and `faults`
/// record every plug-in the program had loaded, resolved, with its SHA-256:
///
///     "plugins": [{"path": "/home/me/rules/build/hesitant.so", "sha256": "9f86d0..."}]
///
/// The key is left out when no plug-in is loaded, so that those files keep their bytes.

#include <string>

#include <nlohmann/json.hpp>

namespace swarmbuild::experiments {

/// Every plug-in loaded, as results record them (an empty array when none).
[[nodiscard]] nlohmann::json plugins_json();

/// Sets `j["plugins"]` to plugins_json() when a plug-in is loaded; leaves `j` as it is otherwise.
void record_plugins(nlohmann::json& j);

/// Loads the plug-ins that the TOML config at `path` (a run or a sweep config) lists in its
/// top-level `plugins`, reading nothing else of it: "" when it lists none or all loaded, or when
/// the file cannot be read as TOML (its full reader says why), else the first problem. For a
/// command that must load them before any thread starts (a sweep under MPI).
[[nodiscard]] std::string load_config_plugins(const std::string& path);

}  // namespace swarmbuild::experiments
