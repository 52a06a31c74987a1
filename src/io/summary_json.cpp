#include "swarmbuild/io/summary_json.hpp"

#include <filesystem>
#include <type_traits>

#include "swarmbuild/algorithms/parameters.hpp"
#include "swarmbuild/algorithms/registry.hpp"
#include "swarmbuild/experiments/plugins.hpp"
#include "swarmbuild/output/digest.hpp"

#include "swarmbuild/version.hpp"
#include "swarmbuild/world/faults.hpp"

namespace swarmbuild::io {

namespace {

/// `file` as an absolute path without `.` or `..` (links kept: the name the user gave, made whole).
std::string resolved(const std::string& file) {
  std::error_code ec;
  const std::filesystem::path p = std::filesystem::absolute(file, ec);
  return ec ? file : p.lexically_normal().string();
}

template <class T>
nlohmann::json json_value(const T& v) {
  return v;
}

}  // namespace

void params_to_json(const world::Params& p, nlohmann::json& j) {
  world::for_each_param(p,
                        [&](const world::ParamInfo& info, const auto& member) { j[std::string(info.name)] = member; });
  // the algorithm's own parameters, every one it declares (defaults too), under its name; no
  // key at all for an algorithm that declares none
  if (const algorithms::Algorithm* a = algorithms::find_algorithm(p.algorithm))
    for (const world::ParamInfo& info : a->parameters())
      j["params"][std::string(a->name())][std::string(info.name)] =
          std::visit([](const auto& v) { return nlohmann::json(v); }, algorithms::algorithm_param_value(*a, p, info));
}

void target_to_json(const sim::TargetSpec& t, nlohmann::json& j) {
  if (t.square > 0) j["square"] = t.square;
  if (t.blocks > 0) j["blocks"] = t.blocks;
  if (!t.shape.empty()) j["shape"] = t.shape;
  if (t.scale > 1) j["scale"] = t.scale;
}

nlohmann::json summary_to_json(const experiments::Summary& s, const std::string& target, const sim::TargetSpec* spec) {
  nlohmann::json j;
  experiments::for_each_result(
      s, [&](const experiments::ResultInfo& info, const auto& v) { j[std::string(info.name)] = json_value(v); });
  if (s.stuck) j["stuck_reason"] = s.stuck_reason;
  if (!s.stop_reason.empty()) j["stop_reason"] = s.stop_reason;
  if (s.disassembly) {
    j["task"] = "disassemble";
    j["initial_blocks"] = s.initial_blocks;
    j["removed_blocks"] = s.removed_blocks;
    j["remaining_blocks"] = s.remaining_blocks;
    j["refused_removals"] = s.refused_removals;
  }
  if (!s.params.replace.empty() || s.params.block_failure_rate > 0.0) {
    j["replaced_blocks"] = s.replaced_blocks;
    j["removed_blocks"] = s.removed_blocks;
    j["rebuilt_blocks"] = s.rebuilt_blocks;
  }
  if (!s.params.then_shape.empty()) {
    // reuse (docs/reuse.md): removed_blocks counts them too
    j["then_shape_removed_blocks"] = s.then_shape_removed_blocks;
    j["then_shape_kept_out_blocks"] = s.then_shape_kept_out_blocks;
    j["then_shape_eroded_blocks"] = s.then_shape_eroded_blocks;
    j["removed_blocks"] = s.removed_blocks;
  }
  if (world::any_fault(s.params))
    j["faults"] = {{"robots_failed", s.robots_failed},
                   {"transmissions", s.transmissions},
                   {"messages_lost", s.messages_lost},
                   {"retransmissions", s.retransmissions}};
  if (s.params.block_failure_rate > 0.0) j["faults"]["failed_blocks"] = s.blocks_failed;
  params_to_json(s.params, j);
  if (spec) target_to_json(*spec, j);
  // the files it was built from, resolved and with their digests: `run --config` from any folder
  // reads these very files, or says they have changed (RunConfig::changed_input)
  if (spec && !spec->shape.empty()) {
    j["shape"] = resolved(spec->shape);
    j["shape_sha256"] = output::file_sha256(spec->shape);
  }
  if (std::vector<world::ThenShapeAt> later;
      !s.params.then_shape.empty() && world::parse_then_shapes(s.params.then_shape, &later).empty()) {
    std::string list;
    nlohmann::json digests = nlohmann::json::array();
    for (const world::ThenShapeAt& at : later) {
      list += (list.empty() ? "" : ";") + resolved(at.file) + "@" + std::to_string(at.step);
      digests.push_back(output::file_sha256(at.file));
    }
    j["then_shape"] = list;
    j["then_shape_sha256"] = digests;
  }
  j["target"] = target;
  // a target named after its file is named after the file resolved, so that a re-run from another
  // folder names it alike
  if (spec && !spec->shape.empty() && target == spec->name()) {
    sim::TargetSpec named = *spec;
    named.shape = resolved(spec->shape);
    j["target"] = named.name();
  }
  j["version"] = std::string(version());
  j["git_commit"] = std::string(git_commit());
  // the plug-ins the program had loaded, with their digests: the code the run may have come from
  experiments::record_plugins(j);
  return j;
}

}  // namespace swarmbuild::io
