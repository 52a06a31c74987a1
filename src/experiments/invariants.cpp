#include "swarmbuild/experiments/invariants.hpp"

#include <fmt/format.h>

#include <deque>
#include <unordered_set>

namespace swarmbuild::experiments {

using lattice::Axis;
using lattice::Cell;
using lattice::Dir;
using lattice::neighbour;

namespace {

/// Whether `c` can still lie in the segment being walked: a target cell, and for the
/// unbounded target a cell within the structure's box (beyond it no block can lie).
bool in_segment(const world::Scenario& sc, const world::World& w, Cell c) {
  if (sc.target.bounded()) return sc.target.contains(c);
  return w.structure_bounds().contains(c);
}

}  // namespace

bool segment_contiguous(const world::Scenario& sc, const world::World& w, Cell c, Axis axis) {
  const Dir fwd = axis == Axis::row ? Dir::east : Dir::north;
  const Dir back = lattice::opposite(fwd);
  // walk to the start of the segment, then count runs of placed blocks along it
  Cell p = c;
  while (in_segment(sc, w, neighbour(p, back))) p = neighbour(p, back);
  int runs = 0;
  bool in_run = false;
  for (; in_segment(sc, w, p); p = neighbour(p, fwd)) {
    const bool placed = w.has_block(p);
    if (placed && !in_run) ++runs;
    in_run = placed;
  }
  return runs <= 1;
}

namespace {

/// The blocks 4-connected to the marker's cell (none when the marker's block is gone).
std::size_t reach_from_marker(const world::World& w) {
  if (!w.has_block(Cell{0, 0})) return 0;
  std::unordered_set<Cell> seen{Cell{0, 0}};
  std::deque<Cell> queue{Cell{0, 0}};
  while (!queue.empty()) {
    const Cell c = queue.front();
    queue.pop_front();
    for (const Dir d : lattice::kAllDirs) {
      const Cell n = neighbour(c, d);
      if (w.has_block(n) && seen.insert(n).second) queue.push_back(n);
    }
  }
  return seen.size();
}

}  // namespace

std::vector<std::string> check_connected(const world::World& w) {
  std::vector<std::string> out;
  if (w.block_count() == 0) return out;
  if (!w.has_block(Cell{0, 0})) {
    out.push_back(fmt::format("the marker's block was removed with {} blocks left", w.block_count()));
    return out;
  }
  const std::size_t reached = reach_from_marker(w);
  if (reached != w.block_count())
    out.push_back(
        fmt::format("structure is not connected: {} of {} blocks reach the marker", reached, w.block_count()));
  return out;
}

void ConnectivityChecker::on_remove(const world::Scenario& /*sc*/, const world::World& w, world::RobotId robot,
                                    world::BlockId /*block*/, Cell c) {
  for (std::string& v : check_connected(w))
    if (violations_.size() < 50)
      violations_.push_back(fmt::format("step {}: robot {} removed ({}, {}): {}", w.step, robot.value, c.x, c.y, v));
}

void ConnectivityChecker::on_step(const world::Scenario& /*sc*/, const world::World& w) {
  for (std::string& v : check_connected(w))
    if (violations_.size() < 50) violations_.push_back(fmt::format("after step {}: {}", w.step, v));
}

std::vector<std::string> check_invariants(const world::Scenario& sc, const world::World& w, bool contiguity) {
  std::vector<std::string> out;
  const std::vector<Cell> cells = w.structure_cells();
  if (!w.has_block(Cell{0, 0})) out.emplace_back("the marker block is missing");
  // every block in the target, and every segment through it contiguous
  for (const Cell c : cells) {
    if (!sc.target.contains(c)) out.push_back(fmt::format("block at ({}, {}) lies outside the target", c.x, c.y));
    if (!contiguity) continue;
    for (const Axis a : {Axis::row, Axis::column})
      if (!segment_contiguous(sc, w, c, a))
        out.push_back(
            fmt::format("the {} segment through ({}, {}) has a gap", a == Axis::row ? "row" : "column", c.x, c.y));
  }
  // the structure is one connected piece
  const std::size_t reached = reach_from_marker(w);
  if (reached != cells.size())
    out.push_back(fmt::format("structure is not connected: {} of {} blocks reach the marker", reached, cells.size()));
  // no refused attachment
  if (contiguity && w.counters.refused_attachments > 0)
    out.push_back(fmt::format("{} attachments broke the rule of Fig. 2", w.counters.refused_attachments));
  return out;
}

void InvariantChecker::add(std::string v) {
  if (violations_.size() < 50) violations_.push_back(std::move(v));
}

void InvariantChecker::on_attach(const world::Scenario& sc, const world::World& w, world::RobotId, Cell c) {
  if (!sc.target.contains(c)) add(fmt::format("step {}: block at ({}, {}) outside the target", w.step, c.x, c.y));
  if (!contiguity_) return;
  for (const Axis a : {Axis::row, Axis::column})
    if (!segment_contiguous(sc, w, c, a))
      add(fmt::format("step {}: attaching at ({}, {}) left a gap in its {}", w.step, c.x, c.y,
                      a == Axis::row ? "row segment" : "column segment"));
}

void InvariantChecker::on_refused(const world::Scenario&, const world::World& w, world::RobotId r, Cell c) {
  if (!contiguity_) return;  // a rule that does not promise it (the baseline)
  add(fmt::format("step {}: robot {} tried an illegal attachment at ({}, {})", w.step, r.value, c.x, c.y));
}

void InvariantChecker::on_step(const world::Scenario& sc, const world::World& w) {
  if (full_every_ <= 0 || w.step % full_every_ != 0) return;
  for (auto& v : check_invariants(sc, w, contiguity_)) add(fmt::format("step {}: {}", w.step, v));
}

void InvariantChecker::on_finish(const world::Scenario& sc, const world::World& w) {
  for (auto& v : check_invariants(sc, w, contiguity_)) add(fmt::format("end: {}", v));
}

}  // namespace swarmbuild::experiments
