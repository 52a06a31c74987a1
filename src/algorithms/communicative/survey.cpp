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

/// Sends a survey message one hop from `from` in `m.travel`; false if no block is there.
bool hop(const Scenario& sc, World& w, BlockId from, Message m) {
  const BlockId to = w.block_at(neighbour(w.block_cell(from), m.travel));
  if (!to.valid()) return false;
  m.to = to;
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
  const auto flags = static_cast<std::uint8_t>(m.epoch >> 8);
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
      decide_here(w, m.to, k, static_cast<std::uint8_t>(m.epoch >> 8));
      broadcast_choice(sc, w, m.to, opposite(m.travel), true);
      break;
    }
    default:
      break;
  }
}

}  // namespace swarmbuild::algorithms::communicative
