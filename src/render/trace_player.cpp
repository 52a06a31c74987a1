#include "swarmbuild/render/trace_player.hpp"

#include <algorithm>
#include <limits>

namespace swarmbuild::render {

namespace {

std::uint64_t read_varint(const std::vector<std::uint8_t>& s, std::size_t& pos) {
  std::uint64_t v = 0;
  for (int shift = 0; shift < 64; shift += 7) {
    if (pos >= s.size()) throw TraceError("trace: robot stream ends early");
    const std::uint8_t b = s[pos++];
    v |= std::uint64_t{b & 0x7fU} << shift;
    if ((b & 0x80U) == 0) return v;
  }
  throw TraceError("trace: malformed number in the robot stream");
}

std::int32_t read_zigzag(const std::vector<std::uint8_t>& s, std::size_t& pos) {
  const std::uint64_t u = read_varint(s, pos);
  const std::int64_t v = static_cast<std::int64_t>(u >> 1) ^ -static_cast<std::int64_t>(u & 1U);
  // a lattice coordinate is 32 bits: anything wider is a damaged trace, not a place
  if (v < std::numeric_limits<std::int32_t>::min() || v > std::numeric_limits<std::int32_t>::max())
    throw TraceError("trace: a robot coordinate beyond 32 bits");
  return static_cast<std::int32_t>(v);
}

}  // namespace

TracePlayer::TracePlayer(const Trace& t) : t_(t) { reset(); }

void TracePlayer::reset() {
  frame_ = Frame{};
  frame_.step = -1;
  frame_.robots.assign(static_cast<std::size_t>(t_.robot_count), RobotMark{});
  offset_ = 0;
  side_event_ = 0;
  advance();
}

void TracePlayer::seek(std::int64_t f) {
  f = std::clamp<std::int64_t>(f, 0, t_.frames - 1);
  if (f < frame_.step) reset();
  while (frame_.step < f) advance();
}

void TracePlayer::advance() {
  const std::int64_t f = frame_.step + 1;
  const std::vector<std::uint8_t>& s = t_.robot_stream;
  // robots: one code each, then the jump's cell and the new state when flagged
  for (RobotMark& r : frame_.robots) {
    if (offset_ >= s.size()) throw TraceError("trace: robot stream ends early");
    const std::uint8_t code = s[offset_++];
    const std::uint8_t move = code & robot_code::kMoveMask;
    if (move >= 1 && move <= 4) {
      r.pos = lattice::neighbour(r.pos, lattice::dir_from_index(move - 1));
    } else if (move == robot_code::kJump) {
      r.pos.x = read_zigzag(s, offset_);
      r.pos.y = read_zigzag(s, offset_);
    }
    if ((code & robot_code::kState) != 0) {
      if (offset_ >= s.size()) throw TraceError("trace: robot stream ends early");
      const std::uint8_t st = s[offset_++];
      r.phase = static_cast<world::RobotPhase>(st & robot_state::kPhaseMask);
      r.carrying = (st & robot_state::kCarrying) != 0;
      r.on_grid = (st & robot_state::kOnGrid) != 0;
    }
  }
  // blocks placed by this frame, and their sides' new states
  while (frame_.blocks < t_.blocks.size() && t_.blocks[frame_.blocks].frame <= f) ++frame_.blocks;
  if (t_.has_removals) {
    frame_.removed = 0;
    for (std::size_t b = 0; b < frame_.blocks; ++b)
      if (!t_.shows(b, f)) ++frame_.removed;
  }
  if (t_.has_sides) {
    frame_.sides.resize(frame_.blocks, {world::SideState::open, world::SideState::open, world::SideState::open,
                                        world::SideState::open});
    while (side_event_ < t_.sides.size() && t_.sides[side_event_].frame <= f) {
      const SideEvent& e = t_.sides[side_event_++];
      if (e.block >= frame_.sides.size()) frame_.sides.resize(e.block + 1);
      frame_.sides[e.block][lattice::index(e.dir)] = e.state;
    }
  }
  frame_.available_sites = static_cast<std::size_t>(f) < t_.sites.size() ? t_.sites[static_cast<std::size_t>(f)] : 0;
  frame_.step = f;
}

}  // namespace swarmbuild::render
