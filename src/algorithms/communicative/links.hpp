#pragma once
// Reliable block-to-block links over a faulty medium (message_loss, message_jitter;
// docs/faults.md). Each hop is one link: the sender numbers its messages, keeps each until the
// receiver acknowledges it and sends it again when no acknowledgement has come within the
// longest round trip; the receiver acknowledges every copy and hands the protocol each message
// once, in the order sent. Transmissions, acknowledgements and the senders' timers all wait in
// World::messages (in due order), so the stall clock counts a message awaiting retransmission
// as in flight. Used only when w.faults.links; otherwise messages travel as plain messages.

#include <vector>

#include "swarmbuild/world/scenario.hpp"
#include "swarmbuild/world/world.hpp"

namespace swarmbuild::algorithms::communicative {

/// Sends protocol message `m` (m.to is a block beside the sender, in direction m.travel) over
/// its link.
void link_send(const world::Scenario& sc, world::World& w, world::Message m);

/// The block that sent hop `m`: one step back along its travel from its receiver (invalid if
/// none is there).
[[nodiscard]] world::BlockId link_sender(const world::World& w, const world::Message& m);

/// Block `b` has been taken out of the structure: the transmissions and timers of the hops it
/// was sending on are cut. (A link knows a hop's sender only by its cell, so one still in the
/// air when a new block fills the cell would count on the new block's link and stall it.)
void link_forget_sender(world::World& w, world::BlockId b);

/// Takes in `t`, a transmission or timer now due, and appends to `up` the protocol messages it
/// makes deliverable, in their link's order.
void link_receive(const world::Scenario& sc, world::World& w, const world::Message& t, std::vector<world::Message>& up);

}  // namespace swarmbuild::algorithms::communicative
