// Disassembly with communicative blocks (§7.1, docs/disassembly.md): a block asked by a robot
// decides whether it may go, pinning its diagonal block with messages when it has two
// neighbours, so that two blocks each removable alone are never pulled out together (Fig. 12).
#include <bit>

#include "swarmbuild/algorithms/communicative.hpp"
#include "swarmbuild/algorithms/removal.hpp"

namespace swarmbuild::algorithms::communicative {

using lattice::Cell;
using lattice::neighbour;
using lattice::opposite;
using world::Message;
using world::MessageKind;
using world::RemovalState;
using Request = world::RemovalState::Request;

namespace {

RemovalState& state_of(World& w, BlockId b) {
  if (w.removal.size() <= b.value) w.removal.resize(w.block_cells().size());
  return w.removal[b.value];
}

/// Which sides of block `b` touch a block: what a block senses of its own neighbours.
LocalView around(const Scenario& sc, const World& w, BlockId b) { return look(sc, w, w.block_cell(b), false); }

/// Priority between two blocks that ask each other to stay: the smaller (y, x) has it.
bool has_priority(Cell a, Cell b) { return a.y != b.y ? a.y < b.y : a.x < b.x; }

/// Sends `m` to the block at `c`, if one is there.
void send_to(const Scenario& sc, World& w, Cell c, Message m) {
  const BlockId to = w.block_at(c);
  if (!to.valid()) return;
  m.to = to;
  send(sc, w, m);
}

/// The grant of a block with two neighbours holds until the pin it rests on may end, as the
/// block knows it: from when it asked, on its own clock.
bool grant_holds(const Scenario& sc, const World& w, const RemovalState& s) {
  return s.request == Request::granted && w.step <= s.asked + pin_lease(sc);
}

/// The diagonal block at `m.to` is asked to stay for the block at `m.site`.
void hold(const Scenario& sc, World& w, const Message& m) {
  RemovalState& s = state_of(w, m.to);
  const Cell here = w.block_cell(m.to);
  bool stays = true;
  if (s.gripped || grant_holds(sc, w, s)) {
    stays = false;  // it is on its way out already
  } else if (s.request == Request::pending) {
    // the Fig. 12 pair, each asking the other: one withdraws
    if (has_priority(here, m.site))
      stays = false;
    else
      s.request = Request::refused;
  }
  if (stays) s.pinned_until = std::max(s.pinned_until, w.step + pin_lease(sc));
  // back the way it came; `side` still names the first hop's direction
  Message back = m;
  back.kind = MessageKind::pin_back;
  back.nonempty = stays;
  back.travel = opposite(m.travel);
  send_to(sc, w, neighbour(here, back.travel), back);
}

}  // namespace

std::int64_t pin_lease(const Scenario& sc) {
  // four hops at most message_delay + message_jitter steps each (docs/faults.md): a lost and
  // retransmitted one may still miss it, and is then refused and asked again
  return 4 * (std::int64_t{sc.params.message_delay} + sc.params.message_jitter) + sc.params.attach_time + 2;
}

Answer removal_answer(const Scenario& sc, World& w, BlockId b) {
  // a silent block not yet found out answers nothing: a refusal (once found out, its proxy answers)
  if (w.faults.blocks && world::silent_unnoticed(sc, w, b)) return Answer::no;
  RemovalState& s = state_of(w, b);
  if (s.gripped || s.pinned_until >= w.step) return Answer::no;
  const Cell here = w.block_cell(b);
  const LocalView v = around(sc, w, b);
  // the marker goes last; a block that cannot slide out stays
  if (here == Cell{0, 0}) return v.side_blocks() == 0 ? Answer::yes : Answer::no;
  if (!slides_out(v)) return Answer::no;
  Dir a = Dir::east, c = Dir::north;
  if (!corner_pair(v, a, c)) return Answer::yes;            // one neighbour: nothing can part through it
  if (s.unsupported == v.side_blocks()) return Answer::no;  // known: nothing joins its two neighbours
  switch (s.request) {
    case Request::granted:
      // a robot that grips it now must be done, A steps on, within the pin's lease
      if (w.step + sc.params.attach_time - 1 <= s.asked + pin_lease(sc)) return Answer::yes;
      break;
    case Request::pending:
      if (w.step <= s.asked + pin_lease(sc)) return Answer::wait;
      break;  // the answer was lost with a block on its way: ask again
    case Request::refused:
      s.request = Request::none;
      return Answer::no;
    case Request::none:
      break;
  }
  // ask the diagonal block, through the neighbour on side a, to stay. Every hop's `travel` is
  // the way it goes (the links of docs/faults.md find a hop's sender from it); `side` is the
  // other turn of the way, so each block on it knows the next hop
  s.request = Request::pending;
  s.asked = w.step;
  ++s.epoch;
  Message m;
  m.kind = MessageKind::pin_ask;
  m.travel = a;
  m.side = c;
  m.site = here;
  m.epoch = s.epoch;
  send_to(sc, w, neighbour(here, a), m);
  drain_immediate(sc, w);
  // delivering may have grown the state vector (a repair's blocks join while others come out)
  RemovalState& after = state_of(w, b);
  if (after.request == Request::granted) return Answer::yes;
  if (after.request == Request::refused) {
    after.request = Request::none;
    return Answer::no;
  }
  return Answer::wait;
}

bool removal_granted(const Scenario& sc, World& w, BlockId b) {
  if (w.faults.blocks && world::silent_unnoticed(sc, w, b)) return false;
  RemovalState& s = state_of(w, b);
  const LocalView v = around(sc, w, b);
  const Cell here = w.block_cell(b);
  if (here == Cell{0, 0}) return v.side_blocks() == 0;
  if (s.pinned_until >= w.step) return false;
  Dir a = Dir::east, c = Dir::north;
  if (!corner_pair(v, a, c)) return slides_out(v);
  const bool ok = grant_holds(sc, w, s);
  s.request = Request::none;
  return ok;
}

void handle_removal_message(const Scenario& sc, World& w, const Message& m) {
  const Cell here = w.block_cell(m.to);
  switch (m.kind) {
    case MessageKind::pin_ask: {
      // the neighbour: on to the diagonal block, or answer that there is none (criterion 2)
      Message next = m;
      if (w.has_block(neighbour(here, m.side))) {
        next.kind = MessageKind::pin_hold;
        next.travel = m.side;
        next.side = m.travel;
      } else {
        next.kind = MessageKind::pin_none;
        next.travel = opposite(m.travel);
      }
      send_to(sc, w, neighbour(here, next.travel), next);
      return;
    }
    case MessageKind::pin_hold:
      hold(sc, w, m);
      return;
    case MessageKind::pin_back: {
      Message next = m;
      next.kind = MessageKind::pin_answer;
      next.travel = opposite(m.side);
      send_to(sc, w, neighbour(here, next.travel), next);
      return;
    }
    case MessageKind::pin_answer: {
      RemovalState& s = state_of(w, m.to);
      if (s.request != Request::pending || m.epoch != s.epoch) return;  // abandoned, or superseded
      s.request = m.nonempty ? Request::granted : Request::refused;
      return;
    }
    case MessageKind::pin_none: {
      // criterion 2 fails, and will until a neighbour goes: remember it, so no robot waits here again
      RemovalState& s = state_of(w, m.to);
      s.unsupported = static_cast<std::uint8_t>(around(sc, w, m.to).side_blocks());
      if (s.request == Request::pending && m.epoch == s.epoch) s.request = Request::refused;
      return;
    }
    default:
      return;
  }
}

}  // namespace swarmbuild::algorithms::communicative
