#include "swarmbuild/io/summary_json.hpp"

namespace swarmbuild::io {

nlohmann::json summary_to_json(const experiments::Summary& s, const std::string& target) {
  nlohmann::json j;
  j["completed"] = s.completed;
  j["stuck"] = s.stuck;
  if (s.stuck) j["stuck_reason"] = s.stuck_reason;
  j["steps"] = s.steps;
  j["structure_blocks"] = s.structure_blocks;
  j["target_blocks"] = s.target_blocks;
  j["refused_attachments"] = s.refused_attachments;
  j["algorithm"] = world::to_string(s.params.algorithm);
  j["robots"] = s.params.robots;
  j["seed"] = s.params.seed;
  j["target"] = target;
  j["message_delay"] = s.params.message_delay;
  j["attach_time"] = s.params.attach_time;
  j["caches"] = s.params.caches;
  j["messages_sent"] = s.messages_sent;
  j["give_ups"] = s.give_ups;
  j["robot_moves"] = s.robot_moves;
  j["mean_perimeter_distance"] = s.mean_perimeter_distance;
  return j;
}

}  // namespace swarmbuild::io
