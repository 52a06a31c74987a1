// Error correction (§7.2, docs/repair.md): the faulty block's survey of its quadrants, carried
// out by the blocks with messages. Three stages, each ending at the faulty block F:
//  1. arms: survey_arm runs out along each of F's four directions while blocks continue; every
//     block it passes learns it lies on that arm; survey_arm_back returns the length and whether
//     the marker lies on it.
//  2. floods: for each sector k (between arms k and k + 1) two floods, one after the other,
//     each Segall's echo algorithm rooted at F: the wave runs along one arm and from each arm
//     block into the sector's side, then through every block that is on no arm; each block
//     answers every wave it receives once, and echoes its subtree's count (and whether it holds
//     the marker) to the block its first wave came from. The second flood also counts the
//     blocks the first one reached, so F learns which components touch one arm or both.
//  3. choice: F computes the quadrants from the census (algorithms/quadrants.hpp) and sends its
//     choice to every block; each block then knows whether it belongs to the chosen quadrant.
// Every block the survey reaches refuses attachment until the choice reaches it, so the
// structure the floods count is the structure the choice is made on.

#include "links.hpp"
#include "swarmbuild/algorithms/communicative.hpp"
#include "swarmbuild/algorithms/quadrants.hpp"

namespace swarmbuild::algorithms::communicative {

using lattice::Cell;
using lattice::neighbour;
using lattice::opposite;
using world::Message;
using world::MessageKind;
using world::Survey;
using world::SurveyNode;

namespace {

constexpr std::int8_t kFaultyArm = 4;
constexpr std::uint8_t kMarkerFlag = 1;      // the marker is among the blocks counted
constexpr std::uint8_t kMarkerBothFlag = 2;  // ... among those the sector's other flood reached too

bool is_marker(const World& w, BlockId b) { return w.block_cell(b) == Cell{0, 0}; }

int mod4(int k) { return ((k % 4) + 4) % 4; }
/// Flood f = 2k + p runs along arm k + p into sector k.
int flood_arm(int f) { return mod4(f / 2 + f % 2); }
/// The side of that arm the sector lies on.
Dir flood_side(int f) { return lattice::dir_from_index(f % 2 == 0 ? f / 2 + 1 : f / 2); }

SurveyNode& node(World& w, BlockId b) { return w.survey.nodes[b.value]; }

/// The current survey's number as its messages carry it (the top 16 bits of `epoch`).
std::uint32_t generation(const World& w) { return w.repairs.surveys & 0xffffU; }

/// Sends a survey message one hop from `from` in `m.travel`; false if no block is there.
bool hop(const Scenario& sc, World& w, BlockId from, Message m) {
  const BlockId to = w.block_at(neighbour(w.block_cell(from), m.travel));
  if (!to.valid()) return false;
  m.to = to;
  m.epoch = (m.epoch & 0xffffU) | (generation(w) << 16);
  send(sc, w, m);
  return true;
}

Message explore(int f, Dir travel) {
  Message m;
  m.kind = MessageKind::survey_explore;
  m.epoch = static_cast<std::uint32_t>(f);
  m.travel = travel;
  return m;
}

void echo(const Scenario& sc, World& w, BlockId from, int f, Dir travel, std::uint32_t count, std::uint32_t both,
          std::uint8_t flags) {
  Message m;
  m.kind = MessageKind::survey_echo;
  m.epoch = static_cast<std::uint32_t>(f) | (static_cast<std::uint32_t>(flags) << 8);
  m.site = Cell{static_cast<std::int32_t>(count), static_cast<std::int32_t>(both)};
  m.travel = travel;
  hop(sc, w, from, m);
}

void broadcast_choice(const Scenario& sc, World& w, BlockId b, Dir except, bool has_except);

void decide_here(World& w, BlockId b, int k, std::uint8_t extra) {
  SurveyNode& n = node(w, b);
  if (n.decided) return;
  n.decided = true;
  QuadrantPlace place;
  if (n.arm == kFaultyArm) {
    place.kind = QuadrantPlace::Kind::faulty;
  } else if (n.arm >= 0) {
    place.kind = QuadrantPlace::Kind::arm;
    place.index = n.arm;
  } else if (n.reached == 0) {
    return;  // no flood reached it: not part of the structure surveyed
  } else {
    // a block on no arm lies in one sector: the floods that reached it are that sector's
    for (int f = 0; f < SurveyNode::kFloods; ++f) {
      if ((n.reached & (1U << f)) == 0) continue;
      place.index = f / 2;
      (f % 2 == 0 ? place.first : place.second) = true;
    }
  }
  n.in_quadrant = k >= 0 && in_quadrant(place, k, extra);
}

/// Sends a one-bit survey message to every neighbour of `b`.
void tell_neighbours(const Scenario& sc, World& w, BlockId b, MessageKind kind, bool bit) {
  for (const Dir d : lattice::kAllDirs) {
    Message m;
    m.kind = kind;
    m.travel = d;
    m.nonempty = bit;
    hop(sc, w, b, m);
  }
}

/// The neighbours of `b` now, a bit per side.
std::uint8_t neighbour_bits(const World& w, BlockId b) {
  std::uint8_t bits = 0;
  for (const Dir d : lattice::kAllDirs)
    if (w.has_block(neighbour(w.block_cell(b), d))) bits |= static_cast<std::uint8_t>(1U << lattice::index(d));
  return bits;
}

/// After the choice has reached `b`: round 1, tell the neighbours whether it is in the quadrant.
void begin_rounds(const Scenario& sc, World& w, BlockId b) {
  SurveyNode& n = node(w, b);
  n.neighbours = neighbour_bits(w, b);
  tell_neighbours(sc, w, b, MessageKind::survey_member, n.in_quadrant);
}

/// Moves `b` on through the rounds as far as what it has heard allows.
void advance_rounds(const Scenario& sc, World& w, BlockId b) {
  SurveyNode& n = node(w, b);
  if (!n.decided || n.rounds_done) return;
  // a neighbour taken away has been heard: only the quadrant's blocks go, each once it has heard
  // both rounds from this block, so it was in the quadrant, and its last word, lost on a lossy
  // link with it gone, would only have said so
  if (const auto gone = static_cast<std::uint8_t>(n.neighbours & ~neighbour_bits(w, b)); gone != 0) {
    n.heard_member |= gone;
    n.heard_near |= gone;
    n.quadrant_next = true;
    n.quadrant_near = true;
  }
  // round 2 starts once every neighbour has said whether it is in the quadrant
  if ((n.heard_member & n.neighbours) != n.neighbours) return;
  if ((n.heard_near & 0x80) == 0) {
    n.heard_near |= 0x80;  // round 2 sent
    tell_neighbours(sc, w, b, MessageKind::survey_near, n.in_quadrant || n.quadrant_next);
  }
  if ((n.heard_near & n.neighbours) != n.neighbours) return;
  n.rounds_done = true;
  // outside the quadrant and more than two cells from it: nothing it knows rests on the quadrant
  n.released = !n.in_quadrant && !n.quadrant_next && !n.quadrant_near;
}

/// F has every flood's echo: the census, the choice, and the word to every block.
void choose(const Scenario& sc, World& w) {
  Survey& s = w.survey;
  s.choice = choose_quadrant(s.census);
  s.stage = Survey::Stage::decided;
  s.finished = w.step;
  s.placed_at_choice = w.block_cells().size();
  const int k = s.choice.chosen;
  const std::uint8_t extra = k >= 0 ? s.choice.quadrants[k].extra : 0;
  decide_here(w, s.faulty, k, extra);
  broadcast_choice(sc, w, s.faulty, Dir::east, false);
  begin_rounds(sc, w, s.faulty);
  advance_rounds(sc, w, s.faulty);
}

void broadcast_choice(const Scenario& sc, World& w, BlockId b, Dir except, bool has_except) {
  const int k = w.survey.choice.chosen;
  const std::uint8_t extra = k >= 0 ? w.survey.choice.quadrants[k].extra : 0;
  for (const Dir d : lattice::kAllDirs) {
    if (has_except && d == except) continue;
    Message m;
    m.kind = MessageKind::survey_decide;
    m.epoch = static_cast<std::uint32_t>(k & 0xff) | (static_cast<std::uint32_t>(extra) << 8);
    m.travel = d;
    hop(sc, w, b, m);
  }
}

void flood_done(const Scenario& sc, World& w, int f);

void start_flood(const Scenario& sc, World& w, int f) {
  Survey& s = w.survey;
  SurveyNode& n = node(w, s.faulty);
  n.reached |= static_cast<std::uint8_t>(1U << f);
  n.count[f] = 0;
  n.both[f] = 0;
  n.flags[f] = 0;
  n.pending[f] = hop(sc, w, s.faulty, explore(f, lattice::dir_from_index(flood_arm(f)))) ? 1 : 0;
  // an arm of no blocks: nothing of the sector touches it
  if (n.pending[f] == 0) flood_done(sc, w, f);
}

/// Starts the eight floods (the second of each sector waits for the first).
void start_floods(const Scenario& sc, World& w) {
  w.survey.stage = Survey::Stage::floods;
  w.survey.awaiting = SurveyNode::kFloods;
  for (int k = 0; k < 4; ++k) start_flood(sc, w, 2 * k);
}

/// F records a finished flood and starts what it allows.
void flood_done(const Scenario& sc, World& w, int f) {
  Survey& s = w.survey;
  const SurveyNode& n = node(w, s.faulty);
  world::SectorTally& t = s.census.sectors[f / 2];
  const bool marker = (n.flags[f] & kMarkerFlag) != 0;
  const bool marker_both = (n.flags[f] & kMarkerBothFlag) != 0;
  if (f % 2 == 0) {
    // provisional: the second flood tells which of these it reaches too
    t.first_only = world::Tally{n.count[f], marker};
    start_flood(sc, w, f + 1);
  } else {
    t.both = world::Tally{n.both[f], marker_both};
    t.first_only.blocks -= n.both[f];
    t.first_only.marker = t.first_only.marker && !marker_both;
    t.second_only = world::Tally{n.count[f] - n.both[f], marker && !marker_both};
  }
  if (--s.awaiting == 0) choose(sc, w);
}

void handle_explore(const Scenario& sc, World& w, const Message& m) {
  const int f = static_cast<int>(m.epoch & 0xff);
  const BlockId b = m.to;
  const Dir back = opposite(m.travel);
  SurveyNode& n = node(w, b);
  const bool along_arm = n.arm == flood_arm(f) && m.travel == lattice::dir_from_index(n.arm);
  // F, and arm blocks reached from the side, belong to no sector: they answer with nothing
  if ((n.arm >= 0 && !along_arm) || (n.reached & (1U << f)) != 0) {
    echo(sc, w, b, f, back, 0, 0, 0);
    return;
  }
  n.reached |= static_cast<std::uint8_t>(1U << f);
  n.parent[f] = static_cast<std::uint8_t>(lattice::index(back));
  n.count[f] = 0;
  n.both[f] = 0;
  n.flags[f] = 0;
  std::uint8_t sent = 0;
  if (along_arm) {
    // on to the next arm block, and into the sector's side
    if (hop(sc, w, b, explore(f, m.travel))) ++sent;
    if (hop(sc, w, b, explore(f, flood_side(f)))) ++sent;
  } else {
    n.count[f] = 1;
    const bool in_both = f % 2 == 1 && (n.reached & (1U << (f - 1))) != 0;
    n.both[f] = in_both ? 1 : 0;
    if (is_marker(w, b)) n.flags[f] = static_cast<std::uint8_t>(kMarkerFlag | (in_both ? kMarkerBothFlag : 0));
    for (const Dir d : lattice::kAllDirs)
      if (d != back && hop(sc, w, b, explore(f, d))) ++sent;
  }
  n.pending[f] = sent;
  if (sent == 0) echo(sc, w, b, f, back, n.count[f], n.both[f], n.flags[f]);
}

void handle_echo(const Scenario& sc, World& w, const Message& m) {
  const int f = static_cast<int>(m.epoch & 0xff);
  const auto flags = static_cast<std::uint8_t>((m.epoch >> 8) & 0xffU);
  SurveyNode& n = node(w, m.to);
  n.count[f] += static_cast<std::uint32_t>(m.site.x);
  n.both[f] += static_cast<std::uint32_t>(m.site.y);
  n.flags[f] |= flags;
  if (n.pending[f] == 0 || --n.pending[f] != 0) return;
  if (m.to == w.survey.faulty) {
    flood_done(sc, w, f);
    return;
  }
  echo(sc, w, m.to, f, lattice::dir_from_index(n.parent[f]), n.count[f], n.both[f], n.flags[f]);
}

}  // namespace

bool start_survey(const Scenario& sc, World& w, BlockId faulty) {
  Survey& s = w.survey;
  if (s.stage != Survey::Stage::idle && s.stage != Survey::Stage::decided) return false;
  s = Survey{};
  ++w.repairs.surveys;
  s.stage = Survey::Stage::arms;
  s.faulty = faulty;
  s.started = w.step;
  s.census.faulty_is_marker = is_marker(w, faulty);
  node(w, faulty).arm = kFaultyArm;
  for (const Dir d : lattice::kAllDirs) {
    Message m;
    m.kind = MessageKind::survey_arm;
    m.travel = d;
    if (hop(sc, w, faulty, m)) ++s.awaiting;
  }
  if (s.awaiting == 0) start_floods(sc, w);  // a lone block: no arm, no sector
  drain_immediate(sc, w);
  return true;
}

void handle_survey_message(const Scenario& sc, World& w, const Message& m) {
  Survey& s = w.survey;
  // a late message of a survey that has ended
  if (s.stage == Survey::Stage::idle || (m.epoch >> 16) != generation(w)) return;
  switch (m.kind) {
    case MessageKind::survey_arm: {
      SurveyNode& n = node(w, m.to);
      n.arm = static_cast<std::int8_t>(lattice::index(m.travel));
      Message fwd = m;
      if (hop(sc, w, m.to, fwd)) return;
      // the arm's last block: turn back with its length so far
      Message back;
      back.kind = MessageKind::survey_arm_back;
      back.travel = opposite(m.travel);
      back.site = Cell{1, 0};
      back.nonempty = is_marker(w, m.to);
      hop(sc, w, m.to, back);
      break;
    }
    case MessageKind::survey_arm_back: {
      if (m.to == s.faulty) {
        s.census.arms[lattice::index(opposite(m.travel))] =
            world::Tally{static_cast<std::uint32_t>(m.site.x), m.nonempty};
        if (--s.awaiting == 0) start_floods(sc, w);
        return;
      }
      Message fwd = m;
      fwd.site.x += 1;
      fwd.nonempty = m.nonempty || is_marker(w, m.to);
      hop(sc, w, m.to, fwd);
      break;
    }
    case MessageKind::survey_explore:
      handle_explore(sc, w, m);
      break;
    case MessageKind::survey_echo:
      handle_echo(sc, w, m);
      break;
    case MessageKind::survey_decide: {
      const SurveyNode& n = node(w, m.to);
      if (n.decided) return;
      const int k = static_cast<std::int8_t>(m.epoch & 0xff);
      decide_here(w, m.to, k, static_cast<std::uint8_t>((m.epoch >> 8) & 0xffU));
      broadcast_choice(sc, w, m.to, opposite(m.travel), true);
      begin_rounds(sc, w, m.to);
      advance_rounds(sc, w, m.to);
      break;
    }
    case MessageKind::survey_member:
    case MessageKind::survey_near: {
      SurveyNode& n = node(w, m.to);
      const auto from = static_cast<std::uint8_t>(1U << lattice::index(opposite(m.travel)));
      if (m.kind == MessageKind::survey_member) {
        n.heard_member |= from;
        n.quadrant_next = n.quadrant_next || m.nonempty;
      } else {
        n.heard_near |= from;
        n.quadrant_near = n.quadrant_near || m.nonempty;
      }
      advance_rounds(sc, w, m.to);
      break;
    }
    default:
      break;
  }
}

// --- the repair around a survey: removal, then the rebuild

void start_due_repair(const Scenario& sc, World& w) {
  world::Repairs& r = w.repairs;
  if (w.survey.stage != Survey::Stage::idle) return;
  if (!r.pending.empty() && r.pending.front().step <= w.step) {
    // no block there yet: the one that lands there later is the faulty one
    const BlockId b = w.block_at(r.pending.front().cell);
    if (b.valid()) {
      r.pending.erase(r.pending.begin());
      start_survey(sc, w, b);
      return;
    }
  }
  // silent blocks their neighbours have found out (block_failure_rate), in the order found; one
  // that went out with an earlier repair's quadrant needs no repair of its own
  std::deque<BlockId>& silent = w.faults.to_replace;
  while (!silent.empty()) {
    const BlockId b = silent.front();
    silent.pop_front();
    if (w.removed(b)) continue;
    start_survey(sc, w, b);
    return;
  }
}

bool repair_wants_removers(const World& w) {
  // a new target's clearing (docs/reuse.md) asks for removers as a repair does
  if (w.reuse.clearing) return !w.reuse.to_go.empty();
  return w.survey.stage == Survey::Stage::decided && w.survey.choice.chosen >= 0 && !w.removed(w.survey.faulty);
}

bool repair_wants_removed(const World& w, BlockId b) {
  if (w.reuse.clearing) return w.reuse.to_go.contains(b.value);
  if (!repair_wants_removers(w)) return false;
  const auto it = w.survey.nodes.find(b.value);
  return it != w.survey.nodes.end() && it->second.in_quadrant && it->second.rounds_done;
}

namespace {

/// A side of the block at `g` facing cell `p` of a segment: its state from what stands now
/// (done, corner, closed if the segment holds a block, else open), with no claim.
void relearn_side(World& w, Cell g, Dir side, Cell p, bool segment_has_block, bool beside_block) {
  const BlockId b = w.block_at(g);
  if (!b.valid()) return;
  world::BlockSide& s = w.sides[b.value][lattice::index(side)];
  if (w.has_block(p))
    s.state = world::SideState::done;
  else if (beside_block)
    s.state = world::SideState::corner;
  else if (segment_has_block)
    s.state = world::SideState::closed;
  else
    s.state = world::SideState::open;
  // the segment held blocks until the repair, so no consultation about it is under way: a claim
  // left from when it was first built would hold its first site for ever
  s.has_claim = false;
  s.granted = false;
  s.failed = false;
  s.pending = 0;
  ++s.epoch;
}

}  // namespace

void relearn_segment(const Scenario& sc, World& w, Cell c, Dir along) {
  const Dir back = opposite(along);
  Cell first = c;
  while (sc.target.contains(neighbour(first, back))) first = neighbour(first, back);
  bool has_block = false;
  for (Cell p = first; sc.target.contains(p); p = neighbour(p, along)) has_block = has_block || w.has_block(p);
  for (Cell p = first; sc.target.contains(p); p = neighbour(p, along)) {
    const bool beside = (sc.target.contains(neighbour(p, along)) && w.has_block(neighbour(p, along))) ||
                        (sc.target.contains(neighbour(p, back)) && w.has_block(neighbour(p, back)));
    // the guards stand either side of the segment and face it
    for (const Dir out : {lattice::left_of(along), lattice::right_of(along)})
      relearn_side(w, neighbour(p, out), opposite(out), p, has_block, beside);
  }
}

void on_repair_removal(const Scenario& sc, World& w, BlockId b) {
  world::Repairs& r = w.repairs;
  if (w.reuse.clearing) {
    // a block the new target does not keep (docs/reuse.md); a transmission of its still in the
    // air must not count on the link of a block that fills its cell later
    if (w.faults.links) link_forget_sender(w, b);
    on_reuse_removal(w, b);
    return;
  }
  if (w.faults.blocks) world::on_block_removed(w, b);
  if (w.faults.links) link_forget_sender(w, b);
  ++r.removed;
  r.freed.insert(world::Repairs::pack(w.block_cell(b)));
  if (b != w.survey.faulty) {
    // its neighbours still in their rounds need not wait for its word any more
    for (const Dir d : lattice::kAllDirs) {
      const BlockId n = w.block_at(neighbour(w.block_cell(b), d));
      if (n.valid() && w.survey.nodes.contains(n.value)) advance_rounds(sc, w, n);
    }
    drain_immediate(sc, w);
    return;
  }
  ++r.replaced;
  // the faulty block is out: the blocks beside every emptied cell learn its row and column
  // afresh (a block whose side said corner because of a block now gone would otherwise grant a
  // site two cells from the next block of its row), and every block answers robots again.
  // docs/repair.md: this step stands in for a sweep of messages along the rows of guards.
  // the segments beside an emptied cell too: a block taken out may have been the one that
  // granted the first site of the segment it guarded, which the rest of its guards now keep
  // closed for a robot that will never be told yes
  std::unordered_set<std::uint64_t> rows, columns;
  const auto relearn = [&](Cell c, Dir along, std::unordered_set<std::uint64_t>& done) {
    if (!sc.target.contains(c)) return;
    Cell start = c;
    while (sc.target.contains(neighbour(start, opposite(along)))) start = neighbour(start, opposite(along));
    if (done.insert(world::Repairs::pack(start)).second) relearn_segment(sc, w, c, along);
  };
  for (const std::uint64_t packed : r.freed) {
    const Cell c{static_cast<std::int32_t>(packed >> 32), static_cast<std::int32_t>(packed & 0xffffffffU)};
    for (const Cell row : {c, neighbour(c, Dir::north), neighbour(c, Dir::south)}) relearn(row, Dir::east, rows);
    for (const Cell column : {c, neighbour(c, Dir::east), neighbour(c, Dir::west)})
      relearn(column, Dir::north, columns);
  }
  w.survey = Survey{};
}

void on_repair_attachment(World& w, Cell c) {
  if (w.repairs.freed.erase(world::Repairs::pack(c)) != 0) ++w.repairs.rebuilt;
}

}  // namespace swarmbuild::algorithms::communicative
