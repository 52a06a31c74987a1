#include "swarmbuild/algorithms/communicative.hpp"

#include <algorithm>
#include <bit>

#include "links.hpp"
#include "swarmbuild/algorithms/engine.hpp"

namespace swarmbuild::algorithms::communicative {

using lattice::Cell;
using lattice::left_of;
using lattice::neighbour;
using lattice::opposite;
using lattice::right_of;
using world::BlockSide;
using world::Message;
using world::MessageKind;
using world::SideState;

world::SideState f(SideState s) {
  if (s == SideState::done) return SideState::corner;
  if (s == SideState::open) return SideState::open;
  return SideState::closed;
}

namespace {

/// Raise a side's knowledge, never lower it (states only rise: open < closed < corner < done).
void raise(BlockSide& s, SideState to) { s.state = std::max(s.state, to); }

/// Consultation priority: the site that is smaller in (y, x) wins.
bool wins(Cell a, Cell b) { return a.y != b.y ? a.y < b.y : a.x < b.x; }

/// Whether a cell counts as part of the row segment being followed. The paper's literal rules
/// (params.literal_rules) follow whole lattice rows, straight across cells outside the target.
bool in_scope(const Scenario& sc, Cell c) { return sc.params.literal_rules || sc.target.contains(c); }

/// The site beyond side `side` of block `b`.
Cell site_of(const World& w, BlockId b, Dir side) { return neighbour(w.block_cell(b), side); }

/// The next block along the row of blocks guarding one segment: the block one step in
/// `travel`, provided its same side faces a target cell (so the row segment continues).
BlockId next_in_run(const Scenario& sc, const World& w, BlockId b, Dir side, Dir travel) {
  const Cell n = neighbour(w.block_cell(b), travel);
  const BlockId nb = w.block_at(n);
  if (!nb.valid()) return nb;
  if (!in_scope(sc, neighbour(n, side))) return BlockId{};
  return nb;
}

}  // namespace

void send(const Scenario& sc, World& w, Message m) {
  ++w.counters.messages_sent;
  // over links that may lose or delay it: acknowledged, retransmitted, delivered in order
  if (w.faults.links) {
    link_send(sc, w, m);
    return;
  }
  if (sc.params.message_delay <= 0) {
    m.due = w.step;
    w.immediate.push_back(m);
  } else {
    m.due = w.step + sc.params.message_delay;
    w.messages.push_back(m);
  }
}

namespace {

/// Sends `m` to the neighbour of `from` one step in `m.travel`, if a block is there.
void send_along(const Scenario& sc, World& w, BlockId from, Message m) {
  const BlockId to = w.block_at(neighbour(w.block_cell(from), m.travel));
  if (!to.valid()) return;
  m.to = to;
  send(sc, w, m);
}

/// The initiator of a consultation about `site` on side `side` is the block facing it.
bool is_initiator(const World& w, BlockId b, Dir side, Cell site) { return site_of(w, b, side) == site; }

void grant(const Scenario& sc, World& w, BlockId b, Dir side) {
  BlockSide& s = w.sides[b.value][lattice::index(side)];
  s.granted = true;
  // lock the rest of the row segment out (Algorithm 2's close(S)), both ways along the row
  for (const Dir t : {left_of(side), right_of(side)}) {
    const BlockId n = next_in_run(sc, w, b, side, t);
    if (!n.valid()) continue;
    Message m;
    m.kind = MessageKind::close;
    m.side = side;
    m.travel = t;
    m.to = n;
    send(sc, w, m);
  }
}

void start_consultation(const Scenario& sc, World& w, BlockId b, Dir side) {
  BlockSide& s = w.sides[b.value][lattice::index(side)];
  s.has_claim = true;
  s.claim = site_of(w, b, side);
  s.failed = false;
  s.granted = false;
  s.pending = 0;
  ++s.epoch;
  // tell the row, both ways, that attachment at this site is being considered
  for (const Dir t : {left_of(side), right_of(side)}) {
    const BlockId n = next_in_run(sc, w, b, side, t);
    if (!n.valid()) continue;
    Message m;
    m.kind = MessageKind::consult;
    m.side = side;
    m.travel = t;
    m.to = n;
    m.site = s.claim;
    m.epoch = s.epoch;
    ++s.pending;
    send(sc, w, m);
  }
  // a row of one has nobody else to ask
  if (s.pending == 0) grant(sc, w, b, side);
}

void handle_consult(const Scenario& sc, World& w, const Message& m) {
  BlockSide& s = w.sides[m.to.value][lattice::index(m.side)];
  Message reply;
  reply.side = m.side;
  reply.travel = opposite(m.travel);
  reply.site = m.site;
  reply.epoch = m.epoch;
  // a guard that knows the segment holds a block, or holds a claim with priority, refuses
  if (s.state != SideState::open || (s.has_claim && s.claim != m.site && wins(s.claim, m.site))) {
    reply.kind = MessageKind::deny;
    reply.nonempty = s.state != SideState::open;
    send_along(sc, w, m.to, reply);
    return;
  }
  // otherwise it promises the site priority; its own weaker consultation, if any, is lost
  if (s.has_claim && s.claim != m.site && is_initiator(w, m.to, m.side, s.claim)) s.failed = true;
  s.has_claim = true;
  s.claim = m.site;
  // pass the consultation on, or answer from the end of the row
  const BlockId next = next_in_run(sc, w, m.to, m.side, m.travel);
  if (next.valid()) {
    Message fwd = m;
    fwd.to = next;
    send(sc, w, fwd);
    return;
  }
  reply.kind = MessageKind::confirm;
  send_along(sc, w, m.to, reply);
}

void handle_reply(const Scenario& sc, World& w, const Message& m) {
  BlockSide& s = w.sides[m.to.value][lattice::index(m.side)];
  // a refusal because the segment holds a block teaches every block it passes
  if (m.kind == MessageKind::deny && m.nonempty) raise(s, SideState::closed);
  if (!is_initiator(w, m.to, m.side, m.site)) {
    Message fwd = m;
    send_along(sc, w, m.to, fwd);
    return;
  }
  // at the initiator: count confirmations of the current consultation, ignore stale ones
  if (m.epoch != s.epoch || !s.has_claim || s.claim != m.site || s.failed || s.granted) return;
  if (m.kind == MessageKind::deny) {
    s.failed = true;
    s.pending = 0;
    return;
  }
  if (s.pending > 0 && --s.pending == 0) grant(sc, w, m.to, m.side);
}

void handle(const Scenario& sc, World& w, const Message& m) {
  ++w.counters.messages_delivered;
  if (m.kind >= MessageKind::pin_ask) {
    // a block taken out of the structure (§7) hears nothing more
    if (w.removed(m.to)) return;
    if (m.kind >= MessageKind::survey_arm)
      handle_survey_message(sc, w, m);
    else
      handle_removal_message(sc, w, m);
    return;
  }
  BlockSide& s = w.sides[m.to.value][lattice::index(m.side)];
  switch (m.kind) {
    case MessageKind::consult:
      handle_consult(sc, w, m);
      break;
    case MessageKind::confirm:
    case MessageKind::deny:
      handle_reply(sc, w, m);
      break;
    case MessageKind::close: {
      raise(s, SideState::closed);
      const BlockId next = next_in_run(sc, w, m.to, m.side, m.travel);
      if (next.valid()) {
        Message fwd = m;
        fwd.to = next;
        send(sc, w, fwd);
      }
      break;
    }
    case MessageKind::attached:
      // mark the newly formed corner, if the facing cell is part of the target
      if (in_scope(sc, site_of(w, m.to, m.side))) raise(s, SideState::corner);
      break;
    case MessageKind::pin_ask:
    case MessageKind::pin_hold:
    case MessageKind::pin_back:
    case MessageKind::pin_answer:
    case MessageKind::pin_none:
    case MessageKind::survey_arm:
    case MessageKind::survey_arm_back:
    case MessageKind::survey_explore:
    case MessageKind::survey_echo:
    case MessageKind::survey_decide:
    case MessageKind::survey_member:
    case MessageKind::survey_near:
      break;  // handled above
  }
}

/// A message reaching a silent block (block_failure_rate; docs/faults.md, "Silent blocks") before
/// its neighbours have found it out waits (its sender would retransmit until then): true if it
/// goes no further now. Once the block has been found out, its proxy handles what it is sent.
bool stopped_by_silence(const Scenario& sc, World& w, const Message& m) {
  // a link's timer belongs to the hop's sender, everything else to the block it reaches
  const BlockId owner = m.link == world::LinkRole::retransmit ? link_sender(w, m) : m.to;
  if (!owner.valid() || !world::silent_unnoticed(sc, w, owner)) return false;
  w.faults.held.push_back(m);
  return true;
}

/// A message taken from a queue: handled, or first through its link (faults, docs/faults.md).
void arrive(const Scenario& sc, World& w, const Message& m) {
  if (w.faults.blocks && stopped_by_silence(sc, w, m)) [[unlikely]]
    return;
  if (m.link == world::LinkRole::plain) {
    handle(sc, w, m);
    return;
  }
  std::vector<Message> up;
  link_receive(sc, w, m, up);
  for (const Message& u : up) handle(sc, w, u);
}

}  // namespace

void drain_immediate(const Scenario& sc, World& w) {
  while (!w.immediate.empty()) {
    const Message m = w.immediate.front();
    w.immediate.pop_front();
    arrive(sc, w, m);
  }
}

namespace {

Answer answer_from(const Scenario& sc, const World& w, BlockId b, Dir side) {
  if (!sc.target.contains(site_of(w, b, side))) return Answer::no;
  return peek_in_target(w, b, side);
}

}  // namespace

Answer peek(const Scenario& sc, const World& w, BlockId b, Dir side) { return answer_from(sc, w, b, side); }

Answer answer(const Scenario& sc, World& w, BlockId b, Dir side) {
  const Answer a = answer_from(sc, w, b, side);
  if (a != Answer::consult) return a;
  start_consultation(sc, w, b, side);
  drain_immediate(sc, w);
  const Answer after = answer_from(sc, w, b, side);
  return after == Answer::consult ? Answer::wait : after;
}

void on_attached(const Scenario& sc, World& w, BlockId nb) {
  const Cell c = w.block_cell(nb);
  if (!w.repairs.freed.empty()) on_repair_attachment(w, c);
  // neighbours: the side touching the new block is done; tell the blocks beside that side
  for (const Dir d : lattice::kAllDirs) {
    const BlockId n = w.block_at(neighbour(c, d));
    if (!n.valid()) continue;
    const Dir s = opposite(d);
    w.sides[n.value][lattice::index(s)].state = SideState::done;
    for (const Dir t : {left_of(s), right_of(s)}) {
      Message m;
      m.kind = MessageKind::attached;
      m.side = s;
      m.travel = t;
      send_along(sc, w, n, m);
    }
  }
  // the new block: done where attached, else f() of the neighbour beside, else open
  for (const Dir s : lattice::kAllDirs) {
    BlockSide& side = w.sides[nb.value][lattice::index(s)];
    const Cell facing = neighbour(c, s);
    if (w.has_block(facing)) {
      side.state = SideState::done;
      continue;
    }
    if (!in_scope(sc, facing)) {
      side.state = SideState::closed;
      continue;
    }
    side.state = SideState::open;
    for (const Dir a : {left_of(s), right_of(s)}) {
      const BlockId beside = w.block_at(neighbour(c, a));
      // only a neighbour whose same side faces the same row segment knows about it
      if (!beside.valid() || !in_scope(sc, neighbour(neighbour(c, a), s))) continue;
      const BlockSide& known = w.sides[beside.value][lattice::index(s)];
      raise(side, f(known.state));
      if (known.state == SideState::open && known.has_claim && (!side.has_claim || wins(known.claim, side.claim))) {
        side.has_claim = true;
        side.claim = known.claim;
      }
    }
  }
  drain_immediate(sc, w);
}

void deliver_due(const Scenario& sc, World& w) {
  if (w.faults.blocks) [[unlikely]] {
    // the repair messages held at silent blocks now found out go to their proxies, in the order
    // they arrived
    if (!w.faults.held.empty()) {
      std::vector<Message> ready;
      std::size_t kept = 0;
      for (const Message& m : w.faults.held) {
        const BlockId owner = m.link == world::LinkRole::retransmit ? link_sender(w, m) : m.to;
        if (owner.valid() && world::silent_unnoticed(sc, w, owner))
          w.faults.held[kept++] = m;
        else
          ready.push_back(m);
      }
      w.faults.held.resize(kept);
      for (const Message& m : ready) arrive(sc, w, m);
    }
    if (!w.faults.to_replace.empty()) start_due_repair(sc, w);
  }
  if (!w.repairs.pending.empty()) start_due_repair(sc, w);
  drain_immediate(sc, w);
  while (!w.messages.empty() && w.messages.front().due <= w.step) {
    const Message m = w.messages.front();
    w.messages.pop_front();
    arrive(sc, w, m);
  }
  if (w.reuse.clearing) [[unlikely]]
    advance_reuse(sc, w);
}

namespace {

/// Calls `visit(site)` for each empty target cell touching the structure where every adjacent
/// block would answer yes or consult; stops early when `visit` returns false.
template <typename Visit>
void for_each_grantable_site(const Scenario& sc, const World& w, Visit visit) {
  for (std::size_t i = 0; i < w.block_cells().size(); ++i) {
    if (w.removed(BlockId{static_cast<std::uint32_t>(i)})) continue;
    const Cell c = w.block_cells()[i];
    for (const Dir d : lattice::kAllDirs) {
      const Cell site = neighbour(c, d);
      if (w.has_block(site) || !sc.target.contains(site)) continue;
      // count each site once: from its first neighbouring block in counter-clockwise order
      bool first = true;
      for (const Dir e : lattice::kAllDirs) {
        if (e == opposite(d)) break;
        if (w.has_block(neighbour(site, e))) first = false;
      }
      if (!first) continue;
      // every block around the site must be willing
      bool ok = true;
      for (const Dir e : lattice::kAllDirs) {
        const BlockId b = w.block_at(neighbour(site, e));
        if (!b.valid()) continue;
        const Answer a = peek(sc, w, b, opposite(e));
        if (a != Answer::yes && a != Answer::consult) {
          ok = false;
          break;
        }
      }
      if (ok && !visit(site)) return;
    }
  }
}

}  // namespace

bool any_grantable_site(const Scenario& sc, const World& w) {
  bool any = false;
  for_each_grantable_site(sc, w, [&](Cell) {
    any = true;
    return false;
  });
  return any;
}

std::vector<Cell> grantable_sites(const Scenario& sc, const World& w) {
  std::vector<Cell> out;
  for_each_grantable_site(sc, w, [&](Cell c) {
    out.push_back(c);
    return true;
  });
  return out;
}

Decision decide(bool any_no, bool any_wait, bool any_block) {
  if (!any_block || any_no) return Decision::move;
  if (any_wait) return Decision::wait;
  return Decision::attach;
}

}  // namespace swarmbuild::algorithms::communicative

namespace swarmbuild::algorithms::communicative {

namespace {

/// A builder touching a block that asks to be taken away switches roles with probability
/// repair_removers (§7.2).
[[gnu::noinline]] bool switches_role(RobotTurn& turn, const BlockId* blocks, int n) {
  if (!repair_wants_removers(turn.world)) return false;
  for (int i = 0; i < n; ++i)
    if (repair_wants_removed(turn.world, blocks[i])) {
      return turn.world.rng.uniform() < turn.scenario.params.repair_removers;
    }
  return false;
}

/// Algorithm 2 as a controller: part B for the robots, part A and the messages for the blocks.
class Communicative final : public Algorithm,
                            public BlockRule,
                            public Disassembly,
                            public Repair,
                            public Reuse,
                            public LocalSites {
 public:
  void step(const Scenario& sc, World& w, std::span<world::Observer* const> observers) const override {
    engine_step(*this, sc, w, observers);
  }
  [[nodiscard]] std::string_view name() const override { return "communicative"; }
  [[nodiscard]] std::string_view description() const override {
    return "Algorithm 2 (§5.1-5.2): communicative blocks keep side states and pass messages along rows; builds any "
           "hole-free shape exactly (row segments, docs/decisions/0002)";
  }
  [[nodiscard]] bool has_side_states() const override { return true; }

  /// Part B: ask every adjacent block; attach only if all say yes, wait while one consults.
  [[nodiscard]] [[gnu::always_inline]] Action at_perimeter(RobotTurn& turn) const override {
    const LocalView& view = turn.view;
    if (!view.touches_structure()) return Action::follow;
    // the view says which sides hold blocks; only those are asked
    BlockId blocks[4];
    Dir sides[4];
    int n = 0;
    for (unsigned m = view.side_blocks(); m != 0; m &= m - 1) {
      const Dir d = lattice::dir_from_index(std::countr_zero(m));
      blocks[n] = turn.touching(d);
      sides[n++] = opposite(d);
    }
    // a repair (§7.2) asks for its quadrant's blocks to be taken away: some builders who touch
    // one switch roles, leaving to put their block down and come back empty-handed
    if ((turn.world.survey.stage == world::Survey::Stage::decided || turn.world.reuse.clearing) &&
        switches_role(turn, blocks, n))
      return Action::leave_to_remove;
    // a refusal from any block settles it before anyone starts consulting its row (every
    // block refuses a site outside the target)
    if (!turn.scenario.target.contains(turn.robot.pos)) return Action::follow;
    for (int i = 0; i < n; ++i)
      if (peek_in_target(turn.world, blocks[i], sides[i]) == Answer::no) return Action::follow;
    bool any_no = false;
    bool any_wait = false;
    for (int i = 0; i < n; ++i) {
      const Answer a = answer(turn.scenario, turn.world, blocks[i], sides[i]);
      any_no = any_no || a == Answer::no;
      any_wait = any_wait || a == Answer::wait;
    }
    switch (decide(any_no, any_wait, n > 0)) {
      case Decision::attach:
        return Action::attach;
      case Decision::wait:
        return Action::wait;
      case Decision::move:
        break;
    }
    return Action::follow;
  }

  [[nodiscard]] const BlockRule* blocks() const override { return this; }
  [[nodiscard]] const Disassembly* disassembly() const override { return this; }
  [[nodiscard]] const Repair* repair() const override { return this; }
  [[nodiscard]] const Reuse* reuse() const override { return this; }
  [[nodiscard]] const LocalSites* local_sites() const override { return this; }
  /// Disassembly (§7.1): ask the blocks it touches, the one on its left first, whether they
  /// may be removed; the first that does not refuse settles it.
  [[nodiscard]] Action at_perimeter_empty(RobotTurn& turn) const override {
    const LocalView& view = turn.view;
    // in a repair (§7.2) only the chosen quadrant's blocks go, and only until the faulty one has
    const bool repair = !turn.scenario.disassemble;
    if (repair && !repair_wants_removers(turn.world)) return Action::leave;
    const Dir left = lattice::left_of(turn.robot.heading);
    for (int k = 0; k < 4; ++k) {
      const Dir d = lattice::dir_from_index(lattice::index(left) - k);
      if (!view.block(d)) continue;
      if (repair && !repair_wants_removed(turn.world, turn.touching(d))) continue;
      switch (removal_answer(turn.scenario, turn.world, turn.touching(d))) {
        case Answer::yes:
          turn.remove_dir = d;
          return Action::remove;
        case Answer::wait:
          return Action::wait;
        case Answer::no:
        case Answer::consult:
          break;
      }
    }
    return Action::follow;
  }
  [[nodiscard]] bool confirm_removal(const Scenario& sc, World& w, BlockId b) const override {
    if (!sc.disassemble && !repair_wants_removed(w, b)) return false;
    return removal_granted(sc, w, b);
  }
  void on_target_changed(const Scenario& next, World& w) const override { start_reuse(next, w); }
  [[nodiscard]] bool wants_removers(const World& w) const override { return repair_wants_removers(w); }
  void on_removed(const Scenario& sc, World& w, BlockId b) const override {
    if (!sc.disassemble) on_repair_removal(sc, w, b);
  }

  [[nodiscard]] bool still_accepts(const Scenario& /*sc*/, const World& w, Cell c) const override {
    // a new target's clearing: the site was granted under the old rows (docs/reuse.md)
    if (w.reuse.clearing) return false;
    // a block that has fallen silent since it said yes no longer answers: no answer is a refusal
    if (w.survey.stage == world::Survey::Stage::idle && !w.faults.blocks) return true;
    for (const Dir d : lattice::kAllDirs) {
      const BlockId b = w.block_at(neighbour(c, d));
      if (b.valid() && (survey_holds(w, b) || (w.faults.blocks && world::is_silent(w, b)))) return false;
    }
    return true;
  }
  void on_attached(const Scenario& sc, World& w, BlockId b) const override { communicative::on_attached(sc, w, b); }
  void deliver(const Scenario& sc, World& w) const override { deliver_due(sc, w); }

  [[nodiscard]] std::vector<Cell> sites(const Scenario& sc, const World& w) const override {
    return grantable_sites(sc, w);
  }
  [[nodiscard]] bool is_site(const Scenario& sc, const World& w, Cell site) const override {
    if (w.has_block(site) || !sc.target.contains(site)) return false;
    for (const Dir e : lattice::kAllDirs) {
      const BlockId b = w.block_at(neighbour(site, e));
      if (!b.valid()) continue;
      const Answer a = peek(sc, w, b, opposite(e));
      if (a != Answer::yes && a != Answer::consult) return false;
    }
    return true;
  }
  /// Asks every block around `site`, as a robot does: all must say yes (a refusal from any
  /// settles it before anyone starts consulting its row).
  [[nodiscard]] bool confirm_site(const Scenario& sc, World& w, Cell site) const override {
    for (const Dir d : lattice::kAllDirs) {
      const BlockId b = w.block_at(neighbour(site, d));
      if (b.valid() && peek(sc, w, b, opposite(d)) == Answer::no) return false;
    }
    bool all_yes = true;
    for (const Dir d : lattice::kAllDirs) {
      const BlockId b = w.block_at(neighbour(site, d));
      if (b.valid() && answer(sc, w, b, opposite(d)) != Answer::yes) all_yes = false;
    }
    return all_yes;
  }
  [[nodiscard]] bool may_progress(const Scenario& sc, const World& w) const override {
    return w.repairing() || any_grantable_site(sc, w);
  }
};

}  // namespace

const Algorithm& algorithm() {
  static const Communicative kCommunicative;
  return kCommunicative;
}

bool builder_switches_role(RobotTurn& turn, const BlockId* blocks, int n) {
  return (turn.world.survey.stage == world::Survey::Stage::decided || turn.world.reuse.clearing) &&
         switches_role(turn, blocks, n);
}

}  // namespace swarmbuild::algorithms::communicative
