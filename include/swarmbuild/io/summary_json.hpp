#pragma once
/// \file
/// The JSON form of a run's summary (the CLI's --json). Keys are a public interface:
/// completed, stuck, steps, structure_blocks, target_blocks, refused_attachments, algorithm,
/// robots, seed, and more beside them (docs/cli.md): every result of experiments::Summary, every
/// parameter of world::Params under its table name (an algorithm's own under "params"), the target (square, blocks or
/// shape, and its name under `target`), and the program's version and git commit, so that `swarmbuild run --config
/// SUMMARY.json` re-runs the run exactly.

#include <nlohmann/json.hpp>
#include <string>

#include "swarmbuild/experiments/run.hpp"
#include "swarmbuild/sim/scenarios.hpp"

namespace swarmbuild::io {

/// The summary as a JSON object; `target` names what was built (a file, "square 21", ...);
/// `spec`, when given, adds its square, blocks or shape key.
[[nodiscard]] nlohmann::json summary_to_json(const experiments::Summary& s, const std::string& target,
                                             const sim::TargetSpec* spec = nullptr);

/// Every parameter of `p` as a key of `j`, under its table name, and the parameters its
/// algorithm declares as "params": {"ALGORITHM": {"KEY": value}} (every one, defaults too; no
/// "params" key when the algorithm declares none).
void params_to_json(const world::Params& p, nlohmann::json& j);
/// The target's square, blocks or shape key.
void target_to_json(const sim::TargetSpec& t, nlohmann::json& j);

}  // namespace swarmbuild::io
