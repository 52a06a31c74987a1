#include "swarmbuild/render/trace_recorder.hpp"

#include <cassert>

#include "swarmbuild/algorithms/registry.hpp"
#include "swarmbuild/io/summary_json.hpp"

namespace swarmbuild::render {

using lattice::Cell;
using lattice::Dir;

namespace {

constexpr std::uint8_t kUnrecorded = 0xff;

void put_varint(std::vector<std::uint8_t>& out, std::uint64_t v) {
  while (v >= 0x80U) {
    out.push_back(static_cast<std::uint8_t>((v & 0x7fU) | 0x80U));
    v >>= 7;
  }
  out.push_back(static_cast<std::uint8_t>(v));
}

void put_zigzag(std::vector<std::uint8_t>& out, std::int64_t v) {
  put_varint(out, (static_cast<std::uint64_t>(v) << 1) ^ static_cast<std::uint64_t>(v >> 63));
}

std::uint8_t state_byte(const RobotMark& m) {
  return static_cast<std::uint8_t>(static_cast<unsigned>(m.phase) | (m.carrying ? robot_state::kCarrying : 0U) |
                                   (m.on_grid ? robot_state::kOnGrid : 0U));
}

/// 1..4 for a unit move east, north, west, south; 0 for anything else.
std::uint8_t unit_move(Cell from, Cell to) {
  for (const Dir d : lattice::kAllDirs)
    if (lattice::neighbour(from, d) == to) return static_cast<std::uint8_t>(lattice::index(d) + 1);
  return 0;
}

nlohmann::json params_json(const world::Scenario& sc) {
  nlohmann::json j;
  io::params_to_json(sc.params, j);
  // an algorithm's own parameters one row each, by full name ("hesitant.p"), as the viewer lists keys
  if (j.contains("params")) {
    const nlohmann::json own = j["params"];
    j.erase("params");
    for (const auto& [algorithm, values] : own.items())
      for (const auto& [key, v] : values.items()) j[algorithm + "." + key] = v;
  }
  j["block_limit"] = sc.block_limit;
  return j;
}

bool counters_moved(const world::Counters& a, const world::Counters& b) {
  return a.attachments != b.attachments || a.removals != b.removals || a.messages_sent != b.messages_sent ||
         a.messages_delivered != b.messages_delivered || a.refused_attachments != b.refused_attachments;
}

}  // namespace

void TraceRecorder::on_start(const world::Scenario& sc, const world::World& w) {
  trace_ = Trace{};
  trace_.target = sc.target;
  trace_.caches = w.caches;
  trace_.robot_count = static_cast<std::int32_t>(w.robots.size());
  trace_.goal_blocks = sc.goal_blocks();
  alg_ = &algorithms::algorithm_named(sc.params.algorithm);
  // a structure taken apart has no side states to show (the blocks never built it)
  trace_.has_sides = algorithms::has_side_states(*alg_) && !sc.disassemble;
  trace_.info["params"] = params_json(sc);
  last_robots_.assign(w.robots.size(), RobotMark{});
  before_last_robots_ = last_robots_;
  attached_.clear();
  removed_.clear();
  reshaped_ = false;
  was_repairing_ = false;
  last_sides_.clear();
  touched_.clear();
  touched_mark_.clear();
  in_flight_.clear();
  frontier_.clear();
  frontier_index_ = lattice::Grid<std::int32_t>(-1);
  last_counters_ = w.counters;
  // the blocks already there (the marker; a disassembly's whole structure) were placed by nobody
  for (std::uint32_t b = 0; b < w.block_cells().size(); ++b) attached_.push_back({b, w.block_cells()[b], -1});
  for (std::uint32_t b = 0; b < w.block_cells().size(); ++b)
    if (w.removed(world::BlockId{b})) removed_.push_back(b);
  record_frame(sc, w);
}

void TraceRecorder::on_attach(const world::Scenario& /*sc*/, const world::World& w, world::RobotId robot,
                              lattice::Cell cell) {
  const world::BlockId b = w.block_at(cell);
  assert(b.valid() && b.value + 1 == w.block_cells().size());
  attached_.push_back({b.value, cell, robot.valid() ? static_cast<std::int32_t>(robot.value) : std::int32_t{-1}});
}

void TraceRecorder::on_remove(const world::Scenario& /*sc*/, const world::World& w, world::RobotId /*robot*/,
                              world::BlockId block, lattice::Cell cell) {
  removed_.push_back(block.value);
  reshaped_ = true;
  // the cell emptied may be a site again, and a neighbour that touched only this block no longer
  // touches the structure (is_site() asks only of cells that do)
  const auto touches_structure = [&](Cell c) {
    for (const Dir d : lattice::kAllDirs)
      if (w.has_block(lattice::neighbour(c, d))) return true;
    return false;
  };
  if (target().contains(cell) && touches_structure(cell)) frontier_add(cell);
  for (const Dir d : lattice::kAllDirs) {
    const Cell n = lattice::neighbour(cell, d);
    if (!touches_structure(n)) frontier_remove(n);
  }
}

void TraceRecorder::on_target_changed(const world::Scenario& next, const world::World& w) {
  // shown from the frame this step ends with
  trace_.retargets.push_back(Retarget{trace_.frames, next.target, next.goal_blocks()});
  reshaped_ = true;
  rebuild_frontier(w);
}

const shape::Shape& TraceRecorder::target() const {
  return trace_.retargets.empty() ? trace_.target : trace_.retargets.back().target;
}

void TraceRecorder::rebuild_frontier(const world::World& w) {
  for (const Cell c : frontier_) frontier_index_.set(c, -1);
  frontier_.clear();
  const shape::Shape& now = target();
  for (std::uint32_t b = 0; b < w.block_cells().size(); ++b) {
    if (w.removed(world::BlockId{b})) continue;
    for (const Dir d : lattice::kAllDirs) {
      const Cell n = lattice::neighbour(w.block_cells()[b], d);
      if (!w.has_block(n) && now.contains(n)) frontier_add(n);
    }
  }
}

void TraceRecorder::on_step(const world::Scenario& sc, const world::World& w) { record_frame(sc, w); }

void TraceRecorder::on_finish(const world::Scenario& /*sc*/, const world::World& w) {
  // the run may have changed robots (idle on completion) and its counts after the last step:
  // re-record them
  trace_.robot_stream.resize(last_frame_offset_);
  last_robots_ = before_last_robots_;
  record_robots(w);
  trace_.messages_in_flight.pop_back();
  trace_.give_ups.pop_back();
  record_counts(w);
  // the default view: the target, or the structure grown, with the caches and a margin
  lattice::Box view = trace_.target.bounded() ? trace_.target.bounds() : w.structure_bounds();
  for (const Retarget& r : trace_.retargets) {
    view.include(r.target.bounds().min);
    view.include(r.target.bounds().max);
  }
  for (const Cell c : w.block_cells()) view.include(c);  // removed ones too: they were shown
  for (const Cell c : w.caches) view.include(c);
  trace_.view = view.grown(3);
}

Trace TraceRecorder::finish(const std::string& name, const nlohmann::json& summary) const {
  Trace t = trace_;
  t.info["name"] = name;
  t.info["summary"] = summary;
  return t;
}

void TraceRecorder::record_frame(const world::Scenario& sc, const world::World& w) {
  // the first frame, a removal, a new target or a repair (§7.2 relearns side states, and so
  // sites, by fiat) under way or just ended: the frame is looked at afresh, everywhere
  const bool afresh = trace_.frames == 0 || reshaped_ || was_repairing_ || w.repairing();
  const bool changed = afresh || counters_moved(w.counters, last_counters_);
  const std::size_t first_new = trace_.blocks.size();
  record_robots(w);
  record_blocks(w);
  // blocks removed this step leave the picture from this frame on (trace blocks are world ids)
  for (const std::uint32_t b : removed_) {
    trace_.blocks[b].removed = trace_.frames;
    trace_.has_removals = true;
  }
  removed_.clear();
  if (trace_.has_sides) record_sides(sc, w, first_new, changed, afresh);
  record_sites(sc, w, changed);
  record_counts(w);
  last_counters_ = w.counters;
  reshaped_ = false;
  was_repairing_ = w.repairing();
  ++trace_.frames;
}

void TraceRecorder::record_counts(const world::World& w) {
  // as experiments::SeriesRecorder counts them
  trace_.messages_in_flight.push_back(static_cast<std::int64_t>(w.messages.size() + w.immediate.size()));
  trace_.give_ups.push_back(w.counters.give_ups);
}

void TraceRecorder::record_robots(const world::World& w) {
  before_last_robots_ = last_robots_;
  last_frame_offset_ = trace_.robot_stream.size();
  std::vector<std::uint8_t>& out = trace_.robot_stream;
  const std::vector<RobotMark> now = robot_marks(w);
  for (std::size_t i = 0; i < now.size(); ++i) {
    RobotMark& was = last_robots_[i];
    const RobotMark& is = now[i];
    // the position counts only on the grid; off it the decoder keeps the last one
    std::uint8_t code = robot_code::kStay;
    const bool moved = is.on_grid && is.pos != was.pos;
    if (moved) code = unit_move(was.pos, is.pos);
    if (moved && code == 0) code = robot_code::kJump;
    const bool state = is.phase != was.phase || is.carrying != was.carrying || is.on_grid != was.on_grid;
    if (state) code |= robot_code::kState;
    out.push_back(code);
    if ((code & robot_code::kMoveMask) == robot_code::kJump) {
      put_zigzag(out, is.pos.x);
      put_zigzag(out, is.pos.y);
    }
    if (state) out.push_back(state_byte(is));
    if (moved) was.pos = is.pos;
    was.phase = is.phase;
    was.carrying = is.carrying;
    was.on_grid = is.on_grid;
  }
}

void TraceRecorder::record_blocks(const world::World& w) {
  // the attachments of this step, in the order the world applied them
  const shape::Shape& now = target();
  for (const Attached& a : attached_) {
    assert(a.block == trace_.blocks.size());
    trace_.blocks.push_back(BlockEvent{trace_.frames, a.cell, a.robot});
    // the new block is no longer a site; its empty target neighbours may become ones
    frontier_remove(a.cell);
    for (const Dir d : lattice::kAllDirs) {
      const Cell n = lattice::neighbour(a.cell, d);
      if (!w.has_block(n) && now.contains(n)) frontier_add(n);
    }
  }
  attached_.clear();
}

void TraceRecorder::record_sides(const world::Scenario& sc, const world::World& w, std::size_t first_new, bool changed,
                                 bool afresh) {
  // by block id: removed blocks keep their ids, so there are as many as were ever placed
  const std::size_t ids = trace_.blocks.size();
  last_sides_.resize(ids, {kUnrecorded, kUnrecorded, kUnrecorded, kUnrecorded});
  touched_mark_.resize(ids, 0);
  // messages delivered at once may have run anywhere along the rows: then look at every block,
  // as in a frame looked at afresh
  if (afresh || (sc.params.message_delay <= 0 && changed)) {
    for (std::uint32_t b = 0; b < ids; ++b)
      if (!w.removed(world::BlockId{b})) diff_side(w, b);
    for (const std::uint32_t b : touched_) touched_mark_[b] = 0;
    touched_.clear();
  } else {
    // a side changes only when a block is attached beside it or a message is delivered to
    // it, and with delay >= 1 every message delivered now was in flight at the last frame
    for (std::size_t b = first_new; b < ids; ++b) {
      touch(static_cast<std::uint32_t>(b));
      for (const Dir d : lattice::kAllDirs) {
        const world::BlockId n = w.block_at(lattice::neighbour(w.block_cells()[b], d));
        if (n.valid()) touch(n.value);
      }
    }
    if (w.counters.messages_delivered != last_counters_.messages_delivered)
      for (const std::uint32_t b : in_flight_) touch(b);
    for (const std::uint32_t b : touched_) {
      diff_side(w, b);
      touched_mark_[b] = 0;
    }
    touched_.clear();
  }
  in_flight_.clear();
  for (const world::Message& m : w.messages) in_flight_.push_back(m.to.value);
}

void TraceRecorder::touch(std::uint32_t b) {
  if (b >= touched_mark_.size() || touched_mark_[b] != 0) return;
  touched_mark_[b] = 1;
  touched_.push_back(b);
}

void TraceRecorder::diff_side(const world::World& w, std::uint32_t b) {
  for (const Dir d : lattice::kAllDirs) {
    const world::SideState s = w.sides[b][lattice::index(d)].state;
    std::uint8_t& last = last_sides_[b][lattice::index(d)];
    if (last == static_cast<std::uint8_t>(s)) continue;
    last = static_cast<std::uint8_t>(s);
    trace_.sides.push_back(SideEvent{trace_.frames, b, d, s});
  }
}

void TraceRecorder::record_sites(const world::Scenario& sc, const world::World& w, bool changed) {
  // a structure taken apart has no sites to attach at (§7.1)
  if (sc.disassemble) {
    trace_.sites.push_back(0);
    return;
  }
  // sites change only when blocks are attached or blocks talk; otherwise repeat the last count
  if (!changed && !trace_.sites.empty()) {
    trace_.sites.push_back(trace_.sites.back());
    return;
  }
  std::int32_t n = 0;
  const algorithms::Algorithm& alg = *alg_;
  if (const algorithms::LocalSites* local = alg.local_sites()) {
    // a site is a property of its own cell (Algorithm 2: every adjacent block would grant it)
    for (const Cell site : frontier_) n += local->is_site(sc, w, site) ? 1 : 0;
  } else {
    n = static_cast<std::int32_t>(alg.sites(sc, w).size());
  }
  trace_.sites.push_back(n);
}

void TraceRecorder::frontier_add(Cell c) {
  if (frontier_index_.get(c) != -1) return;
  frontier_index_.set(c, static_cast<std::int32_t>(frontier_.size()));
  frontier_.push_back(c);
}

void TraceRecorder::frontier_remove(Cell c) {
  const std::int32_t i = frontier_index_.get(c);
  if (i == -1) return;
  const Cell moved = frontier_.back();
  frontier_[static_cast<std::size_t>(i)] = moved;
  frontier_index_.set(moved, i);
  frontier_.pop_back();
  frontier_index_.set(c, -1);
}

}  // namespace swarmbuild::render
