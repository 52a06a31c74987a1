#include "swarmbuild/world/world.hpp"

#include <algorithm>
#include <cmath>

#include "swarmbuild/world/physics.hpp"

#include <cassert>

namespace swarmbuild::world {

const char* to_string(SideState s) {
  switch (s) {
    case SideState::open:
      return "open";
    case SideState::closed:
      return "closed";
    case SideState::corner:
      return "corner";
    case SideState::done:
      return "done";
  }
  return "?";
}

const char* to_string(MessageKind k) {
  switch (k) {
    case MessageKind::consult:
      return "consult";
    case MessageKind::confirm:
      return "confirm";
    case MessageKind::deny:
      return "deny";
    case MessageKind::close:
      return "close";
    case MessageKind::attached:
      return "attached";
    case MessageKind::pin_ask:
      return "pin_ask";
    case MessageKind::pin_hold:
      return "pin_hold";
    case MessageKind::pin_back:
      return "pin_back";
    case MessageKind::pin_answer:
      return "pin_answer";
    case MessageKind::pin_none:
      return "pin_none";
    case MessageKind::survey_arm:
      return "survey_arm";
    case MessageKind::survey_arm_back:
      return "survey_arm_back";
    case MessageKind::survey_explore:
      return "survey_explore";
    case MessageKind::survey_echo:
      return "survey_echo";
    case MessageKind::survey_decide:
      return "survey_decide";
    case MessageKind::survey_member:
      return "survey_member";
    case MessageKind::survey_near:
      return "survey_near";
  }
  return "?";
}

const char* to_string(RobotPhase p) {
  switch (p) {
    case RobotPhase::outside:
      return "outside";
    case RobotPhase::approach:
      return "approach";
    case RobotPhase::follow:
      return "follow";
    case RobotPhase::attaching:
      return "attaching";
    case RobotPhase::to_cache:
      return "to_cache";
    case RobotPhase::picking:
      return "picking";
    case RobotPhase::idle:
      return "idle";
    case RobotPhase::seek:
      return "seek";
    case RobotPhase::removing:
      return "removing";
    case RobotPhase::returning:
      return "returning";
  }
  return "?";
}

const char* to_string(RobotHealth h) {
  switch (h) {
    case RobotHealth::working:
      return "working";
    case RobotHealth::lost:
      return "lost";
    case RobotHealth::frozen:
      return "frozen";
  }
  return "?";
}

BlockId World::add_block(Cell c) {
  assert(!has_block(c));
  const BlockId id{static_cast<std::uint32_t>(block_cells_.size())};
  block_cells_.push_back(c);
  placed_steps_.push_back(step);
  removed_steps_.push_back(-1);
  ++block_count_;
  sides.emplace_back();
  include_in_core(Box{c, c});
  block_grid_.set(c, static_cast<std::int32_t>(id.value));
  occupancy_.at_index(occupancy_.index(c)) |= kBlockFlag;
  structure_bounds_.include(c);
  return id;
}

void World::reserve_blocks(std::size_t n) {
  block_cells_.reserve(n);
  placed_steps_.reserve(n);
  removed_steps_.reserve(n);
  sides.reserve(n);
}

void World::remove_block(BlockId b) {
  assert(b.valid() && !removed(b));
  const Cell c = block_cells_[b.value];
  block_grid_.set(c, -1);
  occupancy_.at_index(occupancy_.index(c)) &= static_cast<std::uint8_t>(~kBlockFlag);
  removed_steps_[b.value] = step;
  --block_count_;
  // the box is kept: it bounds where blocks have been, which is all its users need
}

std::vector<Cell> World::structure_cells() const {
  std::vector<Cell> out;
  out.reserve(block_count_);
  for (std::size_t i = 0; i < block_cells_.size(); ++i)
    if (removed_steps_[i] < 0) out.push_back(block_cells_[i]);
  return out;
}

namespace {

/// `old` grown to hold `c` by half its side beyond `c`, on the sides `c` lies beyond only: a
/// structure that grows one way (a branch of a communicative D(n) structure) does not make the
/// layers grow the other way too, as the grids' own policy (half a side on both sides) would, so
/// the layers cover at most about 1.5 x the core's box along each axis (docs/performance.md).
Box grown_toward(Box old, Cell c) {
  if (old.empty()) return lattice::Grid<std::uint8_t>::grown_to_hold(old, c);
  Box b = old;
  b.include(c);
  const auto mx = static_cast<std::int32_t>(std::max<std::int64_t>(8, b.width() / 2));
  const auto my = static_cast<std::int32_t>(std::max<std::int64_t>(8, b.height() / 2));
  if (c.x < old.min.x) b.min.x -= mx;
  if (c.x > old.max.x) b.max.x += mx;
  if (c.y < old.min.y) b.min.y -= my;
  if (c.y > old.max.y) b.max.y += my;
  return b;
}

/// `b` grown by `grow` (grown_toward, or the grids' own policy) until it holds `lo` and `hi`.
template <class Grow>
Box grown_over(Box b, Cell lo, Cell hi, Grow grow) {
  for (const Cell corner : {lo, hi})
    if (!b.contains(corner)) b = grow(b, corner);
  return b;
}

/// The layers' box `b` grown by the grids' own policy (by half a side) to hold the 3x3 around
/// `c`, so that a robot walking out along the edge does not copy the layers at every step.
Box grown_over_3x3(Box b, Cell c) {
  return grown_over(b, Cell{c.x - 1, c.y - 1}, Cell{c.x + 1, c.y + 1}, lattice::Grid<std::uint8_t>::grown_to_hold);
}

std::int64_t cells_of(const Box& b) { return b.width() * b.height(); }

}  // namespace

void World::include_in_core(Box box) {
  const Box want = box.grown(kCoreMargin);
  if (core_.empty()) {
    core_ = want;
  } else {
    core_.include(want.min);
    core_.include(want.max);
  }
  // the core lies inside the edge ring; grown by half a side at a time, so that a structure
  // growing a cell at a time does not copy the layers at every block, and only toward the cells
  // that need it
  reserve(grown_over(occupancy_.allocated(), Cell{core_.min.x - 1, core_.min.y - 1},
                     Cell{core_.max.x + 1, core_.max.y + 1}, grown_toward));
}

std::int64_t World::layers_budget_cells() const {
  const std::int64_t core = core_.width() * core_.height();
  return std::max(layers_floor_cells, kLayersPerCoreCell * core);
}

std::int64_t World::grow_around(Cell c) {
  const Box b = grown_over_3x3(occupancy_.allocated(), c);
  // past the budget the robot is kept by its cell instead: the layers follow what the world
  // holds, not how far out its robots walk
  if (cells_of(b) > layers_budget_cells()) return -1;
  reserve(b);
  return occupancy_.index(c);
}

void World::add_cache(Cell c) {
  caches.push_back(c);
  if (occupancy_.index(c) < 0) {
    const Box b = grown_over_3x3(occupancy_.allocated(), c);
    if (cells_of(b) <= layers_budget_cells()) reserve(b);
  }
  set_flag(c, kCacheFlag);
}

std::uint8_t World::far_flags(Cell c) const {
  const auto it = far_.find(far_key(c));
  return it == far_.end() ? std::uint8_t{0} : it->second;
}

void World::set_flag(Cell c, std::uint8_t f) {
  const std::int64_t i = occupancy_.index(c);
  if (i >= 0)
    occupancy_.at_index(i) |= f;
  else
    far_[far_key(c)] |= f;
}

void World::clear_flag(Cell c, std::uint8_t f) {
  const std::int64_t i = occupancy_.index(c);
  if (i >= 0) {
    occupancy_.at_index(i) &= static_cast<std::uint8_t>(~f);
    return;
  }
  const auto it = far_.find(far_key(c));
  if (it == far_.end()) return;
  it->second &= static_cast<std::uint8_t>(~f);
  if (it->second == 0) far_.erase(it);
}

std::uint32_t World::packed3x3_anywhere(Cell c) const {
  std::uint32_t packed = 0;
  for (int oy = -1; oy <= 1; ++oy)
    for (int ox = -1; ox <= 1; ++ox)
      packed |= (static_cast<std::uint32_t>(flags(Cell{c.x + ox, c.y + oy})) & 7U) << (3 * ((ox + 1) + 3 * (oy + 1)));
  return packed;
}

bool World::try_move_far(Robot& robot, Dir d) {
  const Cell to = lattice::neighbour(robot.pos, d);
  if ((flags(to) & kOccupiedFlags) != 0) return false;
  clear_flag(robot.pos, kRobotFlag);
  robot.pos = to;
  robot.slot = interior_slot(to);
  mark_robot(robot.slot, to);
  return true;
}

void World::reserve(Box box) {
  const Box before = occupancy_.allocated();
  occupancy_.reserve(box);
  const Box after = occupancy_.allocated();
  if (!before.empty() && before.min == after.min && before.max == after.max) return;
  // a new layout: mark its edge ring afresh, take in what was kept off the old layers, and tell
  // every robot on the grid its new slot
  for (std::int32_t y = after.min.y; y <= after.max.y; ++y)
    for (std::int32_t x = after.min.x; x <= after.max.x; ++x) {
      const bool edge = x == after.min.x || x == after.max.x || y == after.min.y || y == after.max.y;
      std::uint8_t& f = occupancy_.at_index(occupancy_.index(Cell{x, y}));
      f = static_cast<std::uint8_t>(edge ? (f | kEdgeFlag) : (f & ~kEdgeFlag));
    }
  for (auto it = far_.begin(); it != far_.end();) {
    const Cell c{static_cast<std::int32_t>(it->first >> 32), static_cast<std::int32_t>(it->first & 0xffffffffU)};
    const std::int64_t i = occupancy_.index(c);
    if (i < 0) {
      ++it;
      continue;
    }
    occupancy_.at_index(i) |= it->second;
    it = far_.erase(it);
  }
  const std::int64_t width = after.width();
  slot_step_ = {1, width, -1, -width};
  for (Robot& r : robots) {
    if (!r.on_grid) continue;
    const std::int64_t i = occupancy_.index(r.pos);
    r.slot = i >= 0 && (occupancy_.at_index(i) & kEdgeFlag) == 0 ? i : -1;
  }
}

double entry_radius(const Scenario& sc, const World& w) {
  lattice::Box b = sc.target.bounded() ? sc.target.bounds() : w.structure_bounds();
  // blocks left from an earlier target (then_shape, docs/reuse.md) may reach beyond this one's
  if (w.reuse.stage > 0 && sc.target.bounded() && !w.structure_bounds().empty()) {
    b.include(w.structure_bounds().min);
    b.include(w.structure_bounds().max);
  }
  double extent = 0.0;
  for (const Cell c : {b.min, b.max, Cell{b.min.x, b.max.y}, Cell{b.max.x, b.min.y}})
    extent = std::max(extent, std::hypot(static_cast<double>(c.x), static_cast<double>(c.y)));
  const double automatic = extent + 1.5 + sc.params.entry_margin;
  if (sc.params.entry_radius > 0.0) return std::max(sc.params.entry_radius, extent + 2.0);
  return automatic;
}

bool attachment_legal(const World& w, Cell c) {
  if (w.has_block(c)) return false;
  bool touches = false;
  bool two_free = false;
  for (const Dir d : lattice::kAllDirs) {
    const bool here = w.has_block(lattice::neighbour(c, d));
    touches = touches || here;
    // two adjacent sides free: this side and the next one counter-clockwise
    if (!here && !w.has_block(lattice::neighbour(c, lattice::left_of(d)))) two_free = true;
  }
  return touches && two_free;
}

bool removal_legal(const World& w, Cell c) {
  if (!w.has_block(c)) return false;
  // two adjacent sides free: as for an attachment, once the block itself is out of the way
  for (const Dir d : lattice::kAllDirs)
    if (!w.has_block(lattice::neighbour(c, d)) && !w.has_block(lattice::neighbour(c, lattice::left_of(d)))) return true;
  return false;
}

}  // namespace swarmbuild::world
