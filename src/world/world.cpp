#include "swarmbuild/world/world.hpp"

#include <cassert>

namespace swarmbuild::world {

const char* to_string(Algorithm a) { return a == Algorithm::inert ? "inert" : "communicative"; }

bool parse_algorithm(std::string_view text, Algorithm& out) {
  if (text == "inert") {
    out = Algorithm::inert;
    return true;
  }
  if (text == "communicative") {
    out = Algorithm::communicative;
    return true;
  }
  return false;
}

const char* to_string(SideState s) {
  switch (s) {
    case SideState::open: return "open";
    case SideState::closed: return "closed";
    case SideState::corner: return "corner";
    case SideState::done: return "done";
  }
  return "?";
}

const char* to_string(MessageKind k) {
  switch (k) {
    case MessageKind::consult: return "consult";
    case MessageKind::confirm: return "confirm";
    case MessageKind::deny: return "deny";
    case MessageKind::close: return "close";
    case MessageKind::attached: return "attached";
  }
  return "?";
}

const char* to_string(RobotPhase p) {
  switch (p) {
    case RobotPhase::outside: return "outside";
    case RobotPhase::approach: return "approach";
    case RobotPhase::follow: return "follow";
    case RobotPhase::attaching: return "attaching";
    case RobotPhase::to_cache: return "to_cache";
    case RobotPhase::picking: return "picking";
    case RobotPhase::idle: return "idle";
  }
  return "?";
}

BlockId World::add_block(Cell c) {
  assert(!has_block(c));
  const BlockId id{static_cast<std::uint32_t>(block_cells_.size())};
  block_cells_.push_back(c);
  placed_steps_.push_back(step);
  sides.emplace_back();
  block_grid_.set(c, static_cast<std::int32_t>(id.value));
  structure_bounds_.include(c);
  return id;
}

void World::put_robot(RobotId r, Cell c) {
  assert(!has_robot(c) && !has_block(c));
  robots[r.value].pos = c;
  robot_grid_.set(c, static_cast<std::int32_t>(r.value));
}

void World::lift_robot(RobotId r) { robot_grid_.set(robots[r.value].pos, -1); }

void World::move_robot(RobotId r, Cell to) {
  robot_grid_.set(robots[r.value].pos, -1);
  put_robot(r, to);
}

void World::add_cache(Cell c) {
  caches.push_back(c);
  cache_grid_.set(c, 1);
}

void World::reserve(Box box) {
  block_grid_.reserve(box);
  robot_grid_.reserve(box);
  cache_grid_.reserve(box);
}

}  // namespace swarmbuild::world
