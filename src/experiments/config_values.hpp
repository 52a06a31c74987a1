#pragma once
// Private to experiments/: TOML values as parameter values, shared by sweep configs and run configs.

#include <optional>
#include <string>

#include <fmt/format.h>

#include <toml++/toml.h>

#include "swarmbuild/experiments/sweep_config.hpp"
#include "swarmbuild/world/params.hpp"

namespace swarmbuild::experiments::detail {

/// Refuses a config: a ConfigError "AT: MESSAGE".
[[noreturn]] inline void fail(const std::string& at, const std::string& message) {
  throw ConfigError(at + ": " + message);
}

/// "FILE:LINE:COLUMN" for a node, or "FILE" when toml++ knows no position.
inline std::string where(const std::string& file, const toml::source_region& src) {
  if (src.begin.line == 0) return file;
  return fmt::format("{}:{}:{}", file, src.begin.line, src.begin.column);
}

/// A scalar TOML value as a parameter value; nothing for tables, arrays, dates and times.
inline std::optional<world::ParamValue> toml_value(const toml::node& node) {
  if (const auto* i = node.as_integer()) return world::ParamValue{i->get()};
  if (const auto* r = node.as_floating_point()) return world::ParamValue{r->get()};
  if (const auto* b = node.as_boolean()) return world::ParamValue{b->get()};
  if (const auto* s = node.as_string()) return world::ParamValue{s->get()};
  return std::nullopt;
}

/// Parses `text` as one TOML value (`--set key=VALUE`): a number, true/false, a quoted string or a
/// list; anything else is taken as a bare string. Throws toml::parse_error only for a list that
/// does not parse.
inline toml::table parse_set_value(const std::string& text) {
  try {
    return toml::parse("v = " + text);
  } catch (const toml::parse_error&) {
    if (!text.empty() && text.front() == '[') throw;
    toml::table t;
    t.insert("v", text);
    return t;
  }
}

}  // namespace swarmbuild::experiments::detail
