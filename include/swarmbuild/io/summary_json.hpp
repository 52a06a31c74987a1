#pragma once
/// \file
/// The JSON form of a run's summary (the CLI's --json). Keys are a public interface:
/// completed, stuck, steps, structure_blocks, target_blocks, refused_attachments, algorithm,
/// robots, seed, and more beside them (docs/cli.md).

#include <nlohmann/json.hpp>
#include <string>

#include "swarmbuild/experiments/run.hpp"

namespace swarmbuild::io {

/// The summary as a JSON object; `target` names what was built (a file, "square 21", ...).
[[nodiscard]] nlohmann::json summary_to_json(const experiments::Summary& s, const std::string& target);

}  // namespace swarmbuild::io
