#pragma once
// Private to experiments/: a config's `plugins` list loaded (experiments/plugins.hpp).

#include <string>

#include <toml++/toml.h>
#include <nlohmann/json.hpp>

namespace swarmbuild::experiments::detail {

/// Loads every plug-in of a TOML config's `plugins` (`node`, in the file at `path`; relative
/// paths from its folder). Throws ConfigError at the value at fault.
void load_toml_plugins(const std::string& path, const toml::node& node);

/// Loads every plug-in a JSON summary's `plugins` lists (`{"path", "sha256"}` objects, or files),
/// refusing one whose file has changed since. Throws ConfigError naming `path`.
void load_json_plugins(const std::string& path, const nlohmann::json& value);

}  // namespace swarmbuild::experiments::detail
