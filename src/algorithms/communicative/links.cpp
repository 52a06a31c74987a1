#include "links.hpp"

#include <algorithm>

namespace swarmbuild::algorithms::communicative {

using lattice::neighbour;
using lattice::opposite;
using world::BlockId;
using world::LinkRole;
using world::LinkState;
using world::Message;
using world::World;

BlockId link_sender(const World& w, const Message& m) {
  return w.block_at(neighbour(w.block_cell(m.to), opposite(m.travel)));
}

void link_forget_sender(World& w, BlockId b) {
  const lattice::Cell c = w.block_cell(b);
  const auto from_b = [&](const Message& m) {
    return m.link != LinkRole::plain && neighbour(w.block_cell(m.to), opposite(m.travel)) == c;
  };
  std::erase_if(w.messages, from_b);
  std::erase_if(w.immediate, from_b);
  std::erase_if(w.faults.held, from_b);
}

namespace {

BlockId sender(const World& w, const Message& m) { return link_sender(w, m); }

/// The state of the link from block `from` in direction `d`.
LinkState& link_of(World& w, BlockId from, lattice::Dir d) {
  const std::size_t i = std::size_t{from.value} * 4 + lattice::index(d);
  if (i >= w.faults.link_states.size()) w.faults.link_states.resize(i + 1);
  return w.faults.link_states[i];
}

/// Puts `m` in the queue at its due step, after everything due no later (the queue stays in due
/// order; delivery among equals stays first come, first served).
void enqueue(World& w, const Message& m) {
  const auto at = std::upper_bound(w.messages.begin(), w.messages.end(), m.due,
                                   [](std::int64_t due, const Message& q) { return due < q.due; });
  w.messages.insert(at, m);
}

/// The longest a transmission and its acknowledgement take: a timer set this long finds the
/// acknowledgement of a transmission neither of which was lost.
std::int64_t round_trip(const world::Scenario& sc) {
  return 2 * (std::int64_t{sc.params.message_delay} + sc.params.message_jitter) + 1;
}

/// One transmission on the wire: lost with probability message_loss, else delivered after the
/// hop's delay plus up to message_jitter extra steps.
void transmit(const world::Scenario& sc, World& w, Message t) {
  world::FaultState& f = w.faults;
  ++f.transmissions;
  if (sc.params.message_loss > 0.0 && f.link_rng.uniform() < sc.params.message_loss) {
    ++f.messages_lost;
    return;
  }
  std::int64_t delay = sc.params.message_delay;
  if (sc.params.message_jitter > 0) delay += f.link_rng.below(static_cast<std::uint32_t>(sc.params.message_jitter) + 1);
  t.due = w.step + delay;
  if (delay <= 0)
    w.immediate.push_back(t);
  else
    enqueue(w, t);
}

/// Arms the sender's timer for data `d`.
void arm(const world::Scenario& sc, World& w, Message d) {
  d.link = LinkRole::retransmit;
  d.due = w.step + round_trip(sc);
  enqueue(w, d);
}

}  // namespace

void link_send(const world::Scenario& sc, World& w, Message m) {
  LinkState& l = link_of(w, sender(w, m), m.travel);
  m.link = LinkRole::data;
  m.seq = l.next_seq & world::kLinkSeqMask;
  l.next_seq = (l.next_seq + 1) & world::kLinkSeqMask;
  l.unacked.push_back(m.seq);
  transmit(sc, w, m);
  arm(sc, w, m);
}

void link_receive(const world::Scenario& sc, World& w, const Message& t, std::vector<Message>& up) {
  // a block taken out of the structure (§7) hears and sends nothing more, and the block beside it,
  // which feels it gone, stops retransmitting to it
  if (t.link != LinkRole::plain) {
    const BlockId from = sender(w, t);
    if (!from.valid()) return;
    if (w.removed(t.to)) {
      if (t.link == LinkRole::retransmit) {
        LinkState& out = link_of(w, from, t.travel);
        out.unacked.erase(std::remove(out.unacked.begin(), out.unacked.end(), t.seq), out.unacked.end());
      }
      return;
    }
  }
  switch (t.link) {
    case LinkRole::plain:
      up.push_back(t);
      return;
    case LinkRole::data: {
      // acknowledge every copy: the acknowledgement of an earlier one may have been lost
      const BlockId from = sender(w, t);
      Message ack = t;
      ack.link = LinkRole::ack;
      ack.to = from;
      ack.travel = opposite(t.travel);
      ++w.faults.acks;
      transmit(sc, w, ack);
      LinkState& in = link_of(w, from, t.travel);
      // how far ahead of the next expected number it is, modulo 2^24 (far ahead: behind)
      const std::uint32_t ahead = (static_cast<std::uint32_t>(t.seq) - in.expected) & world::kLinkSeqMask;
      if (ahead > world::kLinkSeqMask / 2) return;  // a duplicate of one delivered
      if (ahead > 0) {
        // it overtook an earlier message: hold it until the gap is filled
        const bool held =
            std::any_of(in.early.begin(), in.early.end(), [&](const Message& e) { return e.seq == t.seq; });
        if (!held) in.early.push_back(t);
        return;
      }
      up.push_back(t);
      in.expected = (in.expected + 1) & world::kLinkSeqMask;
      // and whatever it held back, in order
      for (auto it = in.early.begin(); it != in.early.end();) {
        if (it->seq != in.expected) {
          ++it;
          continue;
        }
        up.push_back(*it);
        in.expected = (in.expected + 1) & world::kLinkSeqMask;
        in.early.erase(it);
        it = in.early.begin();
      }
      return;
    }
    case LinkRole::ack: {
      // the acknowledgement travels back along the link: its sender is t.to
      LinkState& out = link_of(w, t.to, opposite(t.travel));
      const auto it = std::find(out.unacked.begin(), out.unacked.end(), t.seq);
      if (it != out.unacked.end()) out.unacked.erase(it);
      return;
    }
    case LinkRole::retransmit: {
      LinkState& out = link_of(w, sender(w, t), t.travel);
      if (std::find(out.unacked.begin(), out.unacked.end(), t.seq) == out.unacked.end()) return;  // acknowledged
      ++w.faults.retransmissions;
      Message again = t;
      again.link = LinkRole::data;
      transmit(sc, w, again);
      arm(sc, w, again);
      return;
    }
  }
}

}  // namespace swarmbuild::algorithms::communicative
