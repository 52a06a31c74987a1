// Reuse of a structure for another shape (then_shape, docs/reuse.md). When the target changes,
// the blocks work out which of them the new target keeps: those in it, connected to the marker
// through kept blocks, with every row and column segment of the new target holding one piece
// (two pieces would leave between them a cell flanked on opposite sides, which no block can ever
// slide into). The others are taken away by the robots under §7.1's criteria, exactly as a
// repair's quadrant is; no block grants a site meanwhile. Where no block still to go meets the
// criteria, the kept block nearest to them that does goes too (the way a repair takes a quadrant
// away from its far end). Once all are gone and nothing is in flight, every side learns the new
// target's rows afresh, as after a repair, and Algorithm 2 builds the rest.
// docs/reuse.md: the blocks learn the new target, and the set to keep, by fiat.

#include <algorithm>
#include <deque>
#include <unordered_map>

#include "swarmbuild/algorithms/communicative.hpp"
#include "swarmbuild/algorithms/removal.hpp"

namespace swarmbuild::algorithms::communicative {

using lattice::Cell;
using lattice::neighbour;
using lattice::opposite;

namespace {

using Packed = std::uint64_t;
Packed pack(Cell c) { return world::Repairs::pack(c); }

/// Smaller in (y, x): the tie-break between two pieces of equal length.
bool before(Cell a, Cell b) { return a.y != b.y ? a.y < b.y : a.x < b.x; }

/// Of the cells `keep`, those connected to the marker's cell through cells of `keep`.
std::unordered_set<Packed> connected_to_marker(const std::unordered_set<Packed>& keep) {
  std::unordered_set<Packed> reached;
  if (!keep.contains(pack(Cell{0, 0}))) return reached;
  std::vector<Cell> todo{Cell{0, 0}};
  reached.insert(pack(Cell{0, 0}));
  while (!todo.empty()) {
    const Cell c = todo.back();
    todo.pop_back();
    for (const Dir d : lattice::kAllDirs) {
      const Cell n = neighbour(c, d);
      if (keep.contains(pack(n)) && reached.insert(pack(n)).second) todo.push_back(n);
    }
  }
  return reached;
}

/// Leaves in `keep` one piece of every segment of the target along `along`: the marker's, else
/// the longest, ties to the one smaller in (y, x). True if it took any cell out.
bool one_piece_per_segment(const Scenario& sc, std::unordered_set<Packed>& keep, Dir along) {
  const Dir back = opposite(along);
  struct Piece {
    Cell start{0, 0};
    std::int64_t length = 0;
    bool marker = false;
  };
  std::vector<std::pair<Packed, Piece>> pieces;  // by the segment's first cell
  for (const Packed p : keep) {
    const Cell c{static_cast<std::int32_t>(p >> 32), static_cast<std::int32_t>(p & 0xffffffffU)};
    if (keep.contains(pack(neighbour(c, back)))) continue;  // not the first of its piece
    Piece piece{c, 0, false};
    for (Cell q = c; keep.contains(pack(q)); q = neighbour(q, along)) {
      ++piece.length;
      piece.marker = piece.marker || q == Cell{0, 0};
    }
    Cell first = c;
    while (sc.target.contains(neighbour(first, back))) first = neighbour(first, back);
    pieces.emplace_back(pack(first), piece);
  }
  std::unordered_map<Packed, Piece> chosen;
  for (const auto& [segment, piece] : pieces) {
    const auto [it, fresh] = chosen.try_emplace(segment, piece);
    if (fresh) continue;
    const Piece& held = it->second;
    const bool better = piece.marker != held.marker   ? piece.marker
                        : piece.length != held.length ? piece.length > held.length
                                                      : before(piece.start, held.start);
    if (better) it->second = piece;
  }
  bool changed = false;
  for (const auto& [segment, piece] : pieces) {
    if (chosen.at(segment).start == piece.start) continue;
    for (Cell q = piece.start; keep.erase(pack(q)) != 0; q = neighbour(q, along)) changed = true;
  }
  return changed;
}

/// Takes out of `keep` what the new target cannot build on, until nothing more goes.
void prune(const Scenario& sc, std::unordered_set<Packed>& keep) {
  for (;;) {
    std::unordered_set<Packed> reached = connected_to_marker(keep);
    bool changed = reached.size() != keep.size();
    keep = std::move(reached);
    changed = one_piece_per_segment(sc, keep, Dir::east) || changed;
    changed = one_piece_per_segment(sc, keep, Dir::north) || changed;
    if (!changed) return;
  }
}

/// The cells of the blocks in the structure and not in `going`.
std::unordered_set<Packed> staying(const World& w, const std::unordered_set<std::uint32_t>& going) {
  std::unordered_set<Packed> out;
  for (std::size_t i = 0; i < w.block_cells().size(); ++i) {
    const BlockId b{static_cast<std::uint32_t>(i)};
    if (!w.removed(b) && !going.contains(b.value)) out.insert(pack(w.block_cells()[i]));
  }
  return out;
}

/// Adds to `going` every block of the structure not in `keep`; returns how many it added.
std::int64_t send_away(const World& w, const std::unordered_set<Packed>& keep,
                       std::unordered_set<std::uint32_t>& going) {
  std::int64_t added = 0;
  for (std::size_t i = 0; i < w.block_cells().size(); ++i) {
    const BlockId b{static_cast<std::uint32_t>(i)};
    if (!w.removed(b) && !keep.contains(pack(w.block_cells()[i])) && going.insert(b.value).second) ++added;
  }
  return added;
}

/// §7.1's criteria 1 and 2 for block `b`, from the structure as it stands.
bool meets_criteria(const Scenario& sc, const World& w, BlockId b) {
  const Cell c = w.block_cell(b);
  return c != Cell{0, 0} && removable(look(sc, w, c, false));
}

/// No block still to go meets the criteria: the kept block nearest to them (through the
/// structure) that does goes too, with what the kept part then cannot build on.
void erode(const Scenario& sc, World& w) {
  world::Reuse& r = w.reuse;
  std::vector<std::uint32_t> sources(r.to_go.begin(), r.to_go.end());
  std::sort(sources.begin(), sources.end());
  std::unordered_set<Packed> seen;
  std::deque<Cell> todo;
  for (const std::uint32_t id : sources) {
    const Cell c = w.block_cell(BlockId{id});
    seen.insert(pack(c));
    todo.push_back(c);
  }
  while (!todo.empty()) {
    const Cell c = todo.front();
    todo.pop_front();
    for (const Dir d : lattice::kAllDirs) {
      const Cell n = neighbour(c, d);
      const BlockId nb = w.block_at(n);
      if (!nb.valid() || !seen.insert(pack(n)).second) continue;
      if (!r.to_go.contains(nb.value) && meets_criteria(sc, w, nb)) {
        r.to_go.insert(nb.value);
        std::unordered_set<Packed> keep = staying(w, r.to_go);
        prune(sc, keep);
        r.eroded += 1 + send_away(w, keep, r.to_go);
        return;
      }
      todo.push_back(n);
    }
  }
}

}  // namespace

std::unordered_set<std::uint32_t> blocks_to_go(const Scenario& next, const World& w) {
  std::unordered_set<Packed> keep;
  for (std::size_t i = 0; i < w.block_cells().size(); ++i)
    if (!w.removed(BlockId{static_cast<std::uint32_t>(i)}) && next.target.contains(w.block_cells()[i]))
      keep.insert(pack(w.block_cells()[i]));
  prune(next, keep);
  std::unordered_set<std::uint32_t> going;
  (void)send_away(w, keep, going);
  return going;
}

void start_reuse(const Scenario& next, World& w) {
  world::Reuse& r = w.reuse;
  r.to_go = blocks_to_go(next, w);
  for (const std::uint32_t id : r.to_go)
    if (next.target.contains(w.block_cell(BlockId{id}))) ++r.kept_out;
  // no block grants a site until the clearing ends, when every side learns the new rows
  r.clearing = true;
}

void advance_reuse(const Scenario& sc, World& w) {
  world::Reuse& r = w.reuse;
  if (!r.clearing) return;
  if (r.to_go.empty()) {
    // nothing in flight that was sent under the old rows, no robot attaching or removing
    if (!w.messages.empty() || !w.immediate.empty()) return;
    for (const world::Robot& robot : w.robots)
      if (robot.phase == world::RobotPhase::attaching || robot.phase == world::RobotPhase::removing) return;
    r.clearing = false;
    // every side facing the new target learns its row and column afresh (docs/reuse.md: by fiat)
    for (const Cell c : sc.target.cells()) {
      if (!sc.target.contains(neighbour(c, Dir::west))) relearn_segment(sc, w, c, Dir::east);
      if (!sc.target.contains(neighbour(c, Dir::south))) relearn_segment(sc, w, c, Dir::north);
    }
    return;
  }
  for (const std::uint32_t id : r.to_go)
    if (meets_criteria(sc, w, BlockId{id})) return;
  erode(sc, w);
}

void on_reuse_removal(World& w, BlockId b) {
  if (w.reuse.to_go.erase(b.value) != 0) ++w.reuse.removed;
}

}  // namespace swarmbuild::algorithms::communicative
