#pragma once
/// \file
/// Algorithm 2 (§5.1) with compound shapes (§5.2): communicative blocks keep a state per side,
/// pass close/attached messages along rows at finite speed, and consult the row before the
/// first block of an open row segment; robots attach where every adjacent block says yes.
///
/// Deviation from the paper (docs/decisions/0002-segment-scoped-side-states.md): every side
/// state refers to the row *segment* of the target that the facing cell belongs to, not the
/// whole lattice row. Messages and the f() initialisation never cross a cell outside the
/// target, and sides facing cells outside the target refuse.

#include <cstdint>
#include <unordered_set>
#include <vector>

#include "swarmbuild/algorithms/algorithm.hpp"
#include "swarmbuild/algorithms/local_view.hpp"
#include "swarmbuild/world/faults.hpp"
#include "swarmbuild/world/world.hpp"

namespace swarmbuild::algorithms::communicative {

using world::BlockId;
using world::Scenario;
using world::World;

/// A block's answer to a robot asking to attach against one of its sides.
enum class Answer : std::uint8_t {
  yes,      ///< corner, or an open segment this site has been granted by the row
  no,       ///< closed, outside the target, or reserved for another site
  wait,     ///< the row is being consulted for this site
  consult,  ///< (peek only) open: asking would start a row consultation
};

/// Algorithm 2's f: the state a new block's side takes from the same-facing side of the
/// neighbour it is attached beside. f(done) = corner, f(open) = open, f(anything else) = closed.
[[nodiscard]] world::SideState f(world::SideState s);

/// Whether block `b` refuses attachment because of error correction's survey
/// (§7.2: it has been reached and the choice has not, or it lies in the chosen quadrant; a cheap test when none runs).
[[nodiscard]] inline bool survey_holds(const World& w, BlockId b) {
  if (w.survey.stage == world::Survey::Stage::idle) return false;
  const auto it = w.survey.nodes.find(b.value);
  return it != w.survey.nodes.end() && !it->second.released;
}

/// What block `b` would answer about the site beyond its side `side`, without acting on it.
[[nodiscard]] Answer peek(const Scenario& sc, const World& w, BlockId b, Dir side);
/// peek() for a site already known to lie in the target (a robot asking all the blocks round
/// its cell checks that once). Inline: robots ask at every perimeter cell.
[[nodiscard]] inline Answer peek_in_target(const World& w, BlockId b, Dir side) {
  // while a new target's clearing is under way no block grants a site (docs/reuse.md)
  if (survey_holds(w, b) || w.reuse.clearing) return Answer::no;
  // a silent block (block_failure_rate) does not answer, and no answer is a refusal
  if (w.faults.blocks && world::is_silent(w, b)) [[unlikely]]
    return Answer::no;
  const world::BlockSide& s = w.sides[b.value][lattice::index(side)];
  switch (s.state) {
    case world::SideState::done:
    case world::SideState::closed:
      return Answer::no;
    case world::SideState::corner:
      return Answer::yes;
    case world::SideState::open:
      break;
  }
  if (!s.has_claim) return Answer::consult;
  if (s.claim != lattice::neighbour(w.block_cell(b), side)) return Answer::no;
  if (s.granted) return Answer::yes;
  return s.failed ? Answer::no : Answer::wait;
}

/// Block `b`'s answer to a robot at the site beyond `side` (Algorithm 2, part A): may start a
/// row consultation, and with message delay 0 completes it before returning.
[[nodiscard]] Answer answer(const Scenario& sc, World& w, BlockId b, Dir side);

/// Runs the blocks' side of an attachment just made at `nb` (part A, "just finished getting
/// attached" and "a new block was just attached to side S").
void on_attached(const Scenario& sc, World& w, BlockId nb);

/// Delivers every message due by the world's current step (the message phase of a step).
void deliver_due(const Scenario& sc, World& w);

/// True when some empty target cell touching the structure could still be granted: every
/// adjacent block would answer yes or consult. With no message in flight and no attachment
/// under way, false means the run can never progress.
[[nodiscard]] bool any_grantable_site(const Scenario& sc, const World& w);

/// Every empty target cell touching the structure where a robot could attach now or after a
/// row consultation: all adjacent blocks would answer yes or consult (Fig. 11's "sites where
/// attachment is permissible"). Each site once, in no particular order.
[[nodiscard]] std::vector<lattice::Cell> grantable_sites(const Scenario& sc, const World& w);

/// Puts message `m` in flight to m.to, one hop (delivered at once with message_delay 0).
void send(const Scenario& sc, World& w, world::Message m);
/// Delivers the messages of delay 0 (World::immediate) until none is left.
void drain_immediate(const Scenario& sc, World& w);

// --- disassembly (§7.1, docs/disassembly.md): the blocks decide whether they may go
/// Steps a pin lasts: long enough for the answer to travel back (two hops of at most
/// message_delay + message_jitter steps), a robot to notice the grant and pull the block out over
/// A steps, with two steps to spare.
[[nodiscard]] std::int64_t pin_lease(const Scenario& sc);
/// Block `b`'s answer to a robot asking to remove it: yes (pull it out now), no, or wait (it has
/// asked its diagonal block to stay, and the answer is on its way). May send messages.
[[nodiscard]] Answer removal_answer(const Scenario& sc, World& w, BlockId b);
/// At the moment a robot pulls `b` out: the block's grant still holds (or it needs none).
[[nodiscard]] bool removal_granted(const Scenario& sc, World& w, BlockId b);
/// Delivers one pin message (kinds pin_ask .. pin_answer) to its block.
void handle_removal_message(const Scenario& sc, World& w, const world::Message& m);

// --- error correction (§7.2, docs/repair.md): the blocks find the quadrants themselves
/// Block `faulty` starts the survey of its quadrants: arms, then two floods per sector, then the
/// choice, sent to every block. Every block the survey reaches refuses attachment until the
/// choice reaches it; the blocks of the chosen quadrant go on refusing. False (and nothing
/// sent) if a survey is already under way.
bool start_survey(const Scenario& sc, World& w, BlockId faulty);
/// Delivers one survey message (kinds survey_arm .. survey_near) to its block.
void handle_survey_message(const Scenario& sc, World& w, const world::Message& m);
/// Starts the run's next replacement (Params::replace) if its step has come, a block stands at
/// its cell and no repair is under way (the delivery phase calls it every step).
void start_due_repair(const Scenario& sc, World& w);
/// During a repair: block `b` belongs to the chosen quadrant, the faulty block is still in, and
/// `b` has told its neighbours: a robot may take it away (§7.1's criteria still apply).
[[nodiscard]] bool repair_wants_removed(const World& w, BlockId b);
/// During a repair, robots setting out for the structure may come to take blocks away.
[[nodiscard]] bool repair_wants_removers(const World& w);
/// Part B's role switch (§7.2): during a repair or a reuse's clearing, whether the builder of
/// `turn`, touching the `n` blocks `blocks`, leaves to put its block down and come back to take
/// blocks away (Action::leave_to_remove). Draws the world's random number exactly as Algorithm 2's
/// robots do, so a rule that replaces part B (a Python rule) asks it where they do: before asking
/// the blocks.
[[nodiscard]] bool builder_switches_role(RobotTurn& turn, const BlockId* blocks, int n);
/// A repair's block `b` has been taken out: once it is the faulty block, the repair ends: the
/// blocks beside the emptied cells learn their rows afresh and every block answers again.
void on_repair_removal(const Scenario& sc, World& w, BlockId b);
/// A block has been attached at `c`: counted as rebuilt if a repair had emptied `c`.
void on_repair_attachment(World& w, Cell c);

/// The guards of the target segment through `c` along `along` (east: a row; north: a column)
/// learn it afresh from the structure as it stands: a side facing a cell of it becomes done if a
/// block faces it, corner if a block stands next to that cell in the segment, closed if the
/// segment holds a block, open otherwise, with no claim (docs/repair.md, "Rebuild").
void relearn_segment(const Scenario& sc, World& w, Cell c, Dir along);

// --- reuse for another shape (then_shape, docs/reuse.md)
/// The blocks of the structure the target of `next` does not keep, by id: those outside it, and
/// of those in it every one not connected to the marker through the others, and every piece of a
/// row or column segment of `next` but one (the marker's, else the longest, ties to the one
/// smaller in (y, x)), until nothing more goes.
[[nodiscard]] std::unordered_set<std::uint32_t> blocks_to_go(const Scenario& next, const World& w);
/// The target has just become next.target: blocks_to_go() is to be taken away, and no block grants
/// a site until the clearing ends.
void start_reuse(const Scenario& next, World& w);
/// Once a step (the delivery phase): when every block to go is out, nothing is in flight and no
/// robot attaches or removes, the clearing ends and every side facing the target learns its rows
/// afresh; while no block to go meets §7.1's criteria, the kept block nearest to them that does
/// is sent away too (with what the kept part then cannot build on).
void advance_reuse(const Scenario& sc, World& w);
/// Block `b` has been taken out during a clearing.
void on_reuse_removal(World& w, BlockId b);

/// The robot's decision (Algorithm 2, part B) from the answers of its adjacent blocks.
enum class Decision : std::uint8_t { attach, wait, move };
[[nodiscard]] Decision decide(bool any_no, bool any_wait, bool any_block);

/// The controller, as registered (algorithms/registry.hpp).
[[nodiscard]] const Algorithm& algorithm();

}  // namespace swarmbuild::algorithms::communicative
