#pragma once
/// \file
/// manifest.json of a batch command (`reproduce`, `faults`): what it ran under, so that
/// `--resume` goes on only with the same conditions (docs/reproduce.md, "Partial files and --resume").

#include <string>

#include <nlohmann/json.hpp>

namespace swarmbuild::experiments {

/// The manifest's path in folder `out`.
[[nodiscard]] std::string manifest_path(const std::string& out);

/// A batch command's manifest, program, `version` and `conditions`, for folder `out`. With
/// `resume` and a manifest already in `out`, that one's conditions must be these: otherwise
/// SweepError names each that differs ("KEY OLD there, NEW now"), or the file if it is not a
/// manifest.
[[nodiscard]] nlohmann::json resumable_manifest(const std::string& out, const std::string& version,
                                                const nlohmann::json& conditions, bool resume);

}  // namespace swarmbuild::experiments
