#include "swarmbuild/io/summary_json.hpp"

#include <type_traits>

#include "swarmbuild/version.hpp"
#include "swarmbuild/world/faults.hpp"

namespace swarmbuild::io {

namespace {

template <class T>
nlohmann::json json_value(const T& v) {
  return v;
}

}  // namespace

void params_to_json(const world::Params& p, nlohmann::json& j) {
  world::for_each_param(p,
                        [&](const world::ParamInfo& info, const auto& member) { j[std::string(info.name)] = member; });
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
  j["target"] = target;
  j["version"] = std::string(version());
  j["git_commit"] = std::string(git_commit());
  return j;
}

}  // namespace swarmbuild::io
