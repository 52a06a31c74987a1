#include "swarmbuild/algorithms/inert.hpp"

#include <algorithm>

#include "swarmbuild/algorithms/engine.hpp"
#include "swarmbuild/algorithms/removal.hpp"

namespace swarmbuild::algorithms::inert {

Decision decide(const LocalView& view, Dir heading, Memory& memory, world::InertFence fence) {
  const Corner corner = corner_at(view, heading);
  // attach at a right corner, or at a left corner that follows a left corner
  const bool site = corner == Corner::right || (corner == Corner::left && memory.passed_left_corner);
  if (site && !view.here_fenced_out()) return Decision::attach;
  // otherwise remember passing a left corner and keep following the perimeter
  if (corner == Corner::left && (fence == world::InertFence::passed || !view.here_fenced_out()))
    memory.passed_left_corner = true;
  return Decision::move;
}

std::vector<Cell> permissible_sites(const world::Scenario& sc, const world::World& w) {
  std::vector<Cell> out;
  if (w.block_count() == 0) return out;
  // start below the lowest, then leftmost, block, heading east with the structure on the left
  const std::vector<Cell> cells = w.structure_cells();
  Cell low = cells.front();
  for (const Cell c : cells)
    if (c.y < low.y || (c.y == low.y && c.x < low.x)) low = c;
  const Cell start = lattice::neighbour(low, Dir::south);
  // one counter-clockwise tour of the outer perimeter, noting each corner
  struct Seen {
    Cell cell;
    Corner corner;
    bool fenced_out;
  };
  std::vector<Seen> corners;
  Cell p = start;
  Dir heading = Dir::east;
  const std::size_t limit = 8 * w.block_count() + 16;
  for (std::size_t i = 0; i < limit; ++i) {
    const LocalView v = look(sc, w, p, sc.target.bounded());
    const Corner c = corner_at(v, heading);
    if (c != Corner::none) corners.push_back({p, c, v.here_fenced_out()});
    const Dir d = perimeter_move(v, heading);
    p = lattice::neighbour(p, d);
    heading = d;
    if (p == start && heading == Dir::east) break;
  }
  // right corners always; left corners right after a left corner (inside the fence, if so ruled)
  const bool ignore_fenced = w.rules.inert_fence == world::InertFence::ignored;
  for (std::size_t i = 0; i < corners.size(); ++i) {
    const Seen& c = corners[i];
    const Seen& prev = corners[(i + corners.size() - 1) % corners.size()];
    const bool ok = c.corner == Corner::right || (prev.corner == Corner::left && (!ignore_fenced || !prev.fenced_out));
    if (ok && !c.fenced_out) out.push_back(c.cell);
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace swarmbuild::algorithms::inert

namespace swarmbuild::algorithms::inert {

namespace {

/// Algorithm 1 as a controller: the corner rule once per perimeter cell, the flag reset.
class Inert final : public Algorithm, public Disassembly {
 public:
  void step(const Scenario& sc, World& w, std::span<world::Observer* const> observers) const override {
    engine_step(*this, sc, w, observers);
  }
  [[nodiscard]] std::string_view name() const override { return "inert"; }
  [[nodiscard]] std::string_view description() const override {
    return "Algorithm 1 (§4.1): inert blocks; robots attach at a right corner, or at a left corner after passing "
           "one; unbounded sheets and the fenced square only";
  }
  [[nodiscard]] bool senses_target() const override { return true; }
  [[nodiscard]] bool builds_shapes() const override { return false; }

  [[nodiscard]] MemoryLayout robot_memory() const override { return memory_layout<Memory>(); }

  [[nodiscard]] Action at_perimeter(RobotTurn& turn) const override {
    const world::Robot& r = turn.robot;
    Memory& mem = turn.memory<Memory>();
    // the corner rule, once per cell visited (waiting there does not apply it again)
    if (mem.evaluated_at == r.perimeter_moves + 1) return Action::follow;
    mem.evaluated_at = r.perimeter_moves + 1;
    const Decision d = decide(turn.view, r.heading, mem, turn.world.rules.inert_fence);
    return d == Decision::attach ? Action::attach : Action::follow;
  }

  /// §4.1's multi-robot extension: robots following within two cells forget the left corner
  /// they passed. Signalled when a robot decides to attach and again when its block is in place,
  /// so robots that closed up during a long attachment (A > 1) are told too.
  void signal_attach(const Scenario& /*sc*/, World& w, const world::Robot& robot) const override {
    for (std::uint32_t i = 0; i < w.robots.size(); ++i) {
      const world::Robot& o = w.robots[i];
      if (&o != &robot && o.phase == world::RobotPhase::follow && lattice::manhattan(o.pos, robot.pos) <= 2)
        w.memory_of<Memory>(world::RobotId{i}).passed_left_corner = false;
    }
  }

  [[nodiscard]] std::vector<Cell> sites(const Scenario& sc, const World& w) const override {
    return permissible_sites(sc, w);
  }

  [[nodiscard]] const Disassembly* disassembly() const override { return this; }
  /// Disassembly (§7.1): sense the eight cells around each block it touches, the one on its
  /// left first, and remove the first that meets the three criteria.
  [[nodiscard]] Action at_perimeter_empty(RobotTurn& turn) const override {
    const Dir left = lattice::left_of(turn.robot.heading);
    for (int k = 0; k < 4; ++k) {
      const Dir d = lattice::dir_from_index(lattice::index(left) - k);
      if (!turn.view.block(d)) continue;
      if (!removable(turn.around(d), lattice::neighbour(turn.robot.pos, d) == Cell{0, 0})) continue;
      turn.remove_dir = d;
      return Action::remove;
    }
    return Action::follow;
  }
  /// Senses the eight cells again at the moment it pulls the block out: the second robot of a
  /// Fig. 12 pair finds criterion 2 broken and lets go.
  [[nodiscard]] bool confirm_removal(const Scenario& sc, World& w, world::BlockId b) const override {
    const Cell c = w.block_cell(b);
    return removable(look(sc, w, c, false), c == Cell{0, 0});
  }
};

}  // namespace

const Algorithm& algorithm() {
  static const Inert kInert;
  return kInert;
}

}  // namespace swarmbuild::algorithms::inert
