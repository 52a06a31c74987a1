#pragma once
/// \file
/// The live half of a simulation (MuJoCo's mjData): blocks, robots, block side states, messages
/// in flight, the clock and the counters. Advanced only by sim::step(); the rules that change
/// it live in algorithms/ and sim/.

#include <array>
#include <cassert>
#include <cstdint>
#include <deque>
#include <string>
#include <unordered_map>
#include <vector>

#include "swarmbuild/lattice/cell.hpp"
#include "swarmbuild/lattice/grid.hpp"
#include "swarmbuild/lattice/tiled_grid.hpp"
#include "swarmbuild/world/ids.hpp"
#include "swarmbuild/world/reuse.hpp"
#include "swarmbuild/world/rng.hpp"
#include "swarmbuild/world/robot_memory.hpp"
#include "swarmbuild/world/rules.hpp"
#include "swarmbuild/world/scenario.hpp"
#include "swarmbuild/world/survey.hpp"

namespace swarmbuild::world {

using lattice::Box;
using lattice::Cell;
using lattice::Dir;

/// The state of one block side (§5.1, Fig. 6), ordered so that knowledge only rises:
/// open < closed < corner < done.
enum class SideState : std::uint8_t { open = 0, closed = 1, corner = 2, done = 3 };
[[nodiscard]] const char* to_string(SideState s);

/// One side of a communicative block: its state plus the bookkeeping of the row consultation
/// (§5.1) that guards the first block of an open row segment.
struct BlockSide {
  SideState state = SideState::open;
  /// A consultation has reserved the facing row segment for the site `claim`.
  bool has_claim = false;
  /// This block started the consultation for `claim` and it has been refused.
  bool failed = false;
  /// This block started the consultation for `claim` and every guard confirmed.
  bool granted = false;
  /// Confirmations still awaited by this block's own consultation.
  std::uint8_t pending = 0;
  /// Consultation number, so late answers to an abandoned consultation are ignored.
  std::uint32_t epoch = 0;
  Cell claim{0, 0};
};

/// The kinds of block-to-block message (§5.1, Algorithm 2).
enum class MessageKind : std::uint8_t {
  consult,   ///< "attachment is being considered at `site`": reserve the row segment.
  confirm,   ///< a guard's promise not to grant another first block, back to the initiator.
  deny,      ///< the segment is not empty, or a consultation with priority holds it.
  close,     ///< Algorithm 2's close(S): lock the row out, except next to its blocks.
  attached,  ///< Algorithm 2's attached(S): the facing cell now borders a block in its row.
  // disassembly (§7.1, docs/disassembly.md): a block asking its diagonal block to stay put.
  // The request goes from the asking block (at `site`) one hop to a neighbour, then one hop to
  // the diagonal block, and the answer comes back the same way; `travel` is always the hop's
  // direction and `side` the direction of the other hop of the way.
  pin_ask,     ///< at the neighbour: pass it on to the diagonal block, or say there is none
  pin_hold,    ///< at the diagonal block: promise to stay (nonempty = yes) and answer
  pin_back,    ///< at the neighbour: pass the answer back to the asking block
  pin_answer,  ///< at the asking block: the diagonal block's answer (nonempty = it stays)
  pin_none,    ///< at the asking block, from the neighbour: there is no diagonal block
  // error correction (§7.2, docs/repair.md): the faulty block's survey of its quadrants, each
  // message one hop with `travel` its direction; `epoch` holds the flood and the flags, `site`
  // the counts (survey_payload() reads them)
  survey_arm,       ///< outward along an arm: you lie on the arm `travel` points along
  survey_arm_back,  ///< back along an arm to the faulty block: its length, its marker
  survey_explore,   ///< a flood's wave into a sector
  survey_echo,      ///< a flood's echo, back toward the faulty block, with what it gathered
  survey_decide,    ///< the chosen quadrant, to every block
  survey_member,    ///< to a neighbour: whether I am in the quadrant (nonempty = yes)
  survey_near,      ///< to a neighbour: whether the quadrant touches me or I am in it (nonempty = yes)
};
[[nodiscard]] const char* to_string(MessageKind k);

/// What a message is to the reliable links that carry messages when transmissions can be
/// lost or delayed (message_loss, message_jitter; docs/faults.md). With neither, every
/// message is `plain` and delivered as it arrives.
enum class LinkRole : std::uint8_t {
  plain,       ///< no link layer: the message itself, delivered when due
  data,        ///< one transmission of the message, numbered `seq` on its link
  ack,         ///< the receiver's acknowledgement of data `seq` (travelling back to `to`)
  retransmit,  ///< the sender's timer: when due, data `seq` is sent again unless acknowledged
};

/// A message travelling from block to block, one hop per `message_delay` steps.
struct Message {
  MessageKind kind = MessageKind::close;
  Dir side = Dir::north;    ///< the side S the message is about, on every block it visits
  Dir travel = Dir::east;   ///< the direction it is moving along the row of blocks
  bool nonempty = false;    ///< for deny: the segment already holds a block
  std::uint32_t epoch = 0;  ///< for confirm/deny: the initiator's consultation number
  BlockId to;
  Cell site{0, 0};  ///< the site a consultation concerns
  // the reliable link, in what was padding (the sender of a hop is the block one step back
  // along `travel` from `to`, so it need not be stored)
  std::uint32_t seq : 24 = 0;  ///< its number on its link, modulo 2^24 (LinkRole other than plain)
  LinkRole link : 8 = LinkRole::plain;
  std::int64_t due = 0;  ///< the step at which it is delivered
};
static_assert(sizeof(Message) == 32, "the link fields must fit in the padding of a message");

/// Sequence numbers on a link count modulo 2^24 (Message::seq).
inline constexpr std::uint32_t kLinkSeqMask = (1U << 24) - 1;

/// What a robot is doing (the phases of Algorithms 1 and 2, part B, plus delivery).
enum class RobotPhase : std::uint8_t {
  outside,    ///< off the grid, about to enter from the circle holding a block (L = 0)
  approach,   ///< moving toward the marker's signal until it reaches the perimeter
  follow,     ///< following the perimeter counter-clockwise, holding a block
  attaching,  ///< in the act of attaching (A steps)
  to_cache,   ///< empty-handed, navigating toward a cache's signal
  picking,    ///< picking a block up at a cache
  idle,       ///< the structure is complete, or the robot has failed (Robot::health)
  // disassembly (§7.1)
  seek,       ///< empty-handed, following the perimeter for a block to remove
  removing,   ///< in the act of removing a block (A steps)
  returning,  ///< carrying a removed block to a cache's signal
};
[[nodiscard]] const char* to_string(RobotPhase p);

/// Whether a robot still works (faults, §8; docs/faults.md). A failed robot's phase is idle.
enum class RobotHealth : std::uint8_t {
  working,
  lost,    ///< gone from the workspace for good, with any block it carried
  frozen,  ///< stopped for good where it stood: an obstacle while on the grid
};
[[nodiscard]] const char* to_string(RobotHealth h);

/// One robot's body and what the engine keeps of it (its phase, its leg, its timers). What an
/// algorithm remembers lives apart, in World::memory (world/robot_memory.hpp); controllers read
/// this state, their own memory and a local view. A robot is one cache line, aligned to one, so
/// the engine prefetches one line a robot (docs/performance.md, "One line a robot").
struct alignas(64) Robot {
  Cell pos{0, 0};
  /// The storage index of `pos` in the world's layers while on the grid with its 3x3 in storage,
  /// else -1 (World keeps it).
  std::int64_t slot = -1;
  /// Where the current straight-line leg began (entry point, cache, or wall leave point); while
  /// removing a block (phase removing), that block's cell.
  Cell origin{0, 0};
  Dir heading = Dir::east;
  RobotPhase phase = RobotPhase::outside;
  bool carrying = false;
  /// Standing on the grid (put_robot) rather than off it (outside, or lifted to attach).
  bool on_grid = false;
  /// Navigation: following a wall around the structure (Bug-style) and the distance at which it began.
  bool wall_mode = false;
  RobotHealth health = RobotHealth::working;
  /// It left the structure to come back empty-handed and take a repair's blocks away (§7.2;
  /// its algorithm said so with Action::leave_to_remove).
  bool switching = false;
  int wall_start_distance = 0;
  int wall_steps = 0;
  int cache = -1;
  /// Consecutive steps it has been unable to move.
  std::int32_t stuck = 0;
  /// Steps left in attaching or picking.
  std::int32_t timer = 0;
  /// Cells moved along the perimeter since reaching it with the current block (D of §6.1).
  std::int64_t perimeter_moves = 0;
};

static_assert(sizeof(Robot) == 64, "a robot's memory is one cache line (docs/performance.md)");

/// A block's part in a disassembly (§7.1, docs/disassembly.md).
struct RemovalState {
  /// What the block has answered a robot asking to remove it.
  enum class Request : std::uint8_t {
    none,     ///< nobody asked, or the last request was settled
    pending,  ///< waiting for the diagonal block's answer
    granted,  ///< a robot may pull it out until `deadline`
    refused,  ///< the diagonal block is missing or will not stay
  };
  Request request = Request::none;
  /// A robot is pulling it out (physics: one robot grips a block at a time).
  bool gripped = false;
  /// Request number, so a late answer to an abandoned request is ignored.
  std::uint32_t epoch = 0;
  /// The step the pending request was sent, on the block's own clock.
  std::int64_t asked = 0;
  /// For granted: the last step at which the grant holds (the pin's lease, as the block knows it).
  std::int64_t deadline = 0;
  /// It has promised to stay until this step (a pin from a block diagonal to it).
  std::int64_t pinned_until = -1;
  /// Its neighbours (bit index(d) for each side d) when it learnt that no block lies between
  /// them diagonally: criterion 2 fails for as long as they stay the same. 0xff: not known.
  std::uint8_t unsupported = 0xff;
};

/// Counters a run reports.
struct Counters {
  std::int64_t attachments = 0;
  std::int64_t refused_attachments = 0;
  /// Blocks taken out of the structure, and removals the world refused (§7.1's physics).
  std::int64_t removals = 0;
  std::int64_t refused_removals = 0;
  std::int64_t last_remove_step = 0;
  std::int64_t messages_sent = 0;
  std::int64_t messages_delivered = 0;
  std::int64_t robot_moves = 0;
  std::int64_t robot_steps = 0;
  std::int64_t give_ups = 0;
  std::int64_t last_attach_step = 0;
  /// Steps since the last attachment that ended with no block-to-block message in flight: the
  /// stall detector's clock (a step spent waiting for messages is not a stalled step).
  std::int64_t quiet_steps = 0;
  /// Sum over attachments of the perimeter cells the attaching robot travelled (D of §6.1).
  std::int64_t perimeter_moves_at_attach = 0;
};

/// One direction of a block-to-block link (a block and a side it sends through), as the
/// reliable links of docs/faults.md keep it: the sender's numbering and unacknowledged
/// messages, and the receiving end's next expected number and the messages that overtook it
/// (numbers modulo 2^24, kLinkSeqMask).
struct LinkState {
  std::uint32_t next_seq = 0;
  std::vector<std::uint32_t> unacked;
  std::uint32_t expected = 0;
  std::vector<Message> early;
};

/// The faults of a run (§8; world/faults.hpp applies them) and what they did. Inactive, and
/// never consulted, when every fault parameter is at its default.
struct FaultState {
  /// Some robot fault is configured (lose_robots, freeze_robots, robot_failure_rate).
  bool robots = false;
  /// Links may lose or delay transmissions (message_loss, message_jitter).
  bool links = false;
  /// Separate random streams, derived from the run's seed, so the main stream is untouched.
  Rng robot_rng{0};
  Rng link_rng{0};
  double lose_fraction = 0.0;
  std::int64_t lose_step = -1;  ///< -1: done or never
  double freeze_fraction = 0.0;
  std::int64_t freeze_step = -1;
  /// Why the run can no longer finish, once faults have made it so (reported as stuck_reason).
  std::string fatal;
  std::int64_t robots_failed = 0;
  std::int64_t transmissions = 0;  ///< data and acknowledgements put on the wire, lost or not
  std::int64_t messages_lost = 0;  ///< transmissions lost
  std::int64_t retransmissions = 0;
  std::int64_t acks = 0;
  /// Indexed by block * 4 + the sending direction.
  std::vector<LinkState> link_states;
  // silent blocks (block_failure_rate; docs/faults.md, "Silent blocks")
  /// Blocks may fall silent (block_failure_rate > 0).
  bool blocks = false;
  Rng block_rng{0};
  /// Per block id: the step it fell silent, or -1 (sized as blocks are placed).
  std::vector<std::int64_t> silent_since;
  /// Silent blocks whose neighbours have not yet found out, in the order they fell silent.
  std::vector<BlockId> undetected;
  /// Silent blocks found out and waiting for their repair, in the order found (one repair at a time).
  std::deque<BlockId> to_replace;
  /// Silent blocks still in the structure: the run is not over while there are any.
  std::int64_t silent_left = 0;
  std::int64_t blocks_failed = 0;
  /// Repair messages (survey and pins) that reached a silent block before it was found out: its
  /// proxy handles them once it is (their senders retransmit until then).
  std::vector<Message> held;
};

/// The mutable world. Construct through sim::make_world().
class World {
 public:
  World() = default;

  // --- clock and randomness
  std::int64_t step = 0;
  Rng rng{1};

  // --- blocks
  [[nodiscard]] BlockId block_at(Cell c) const { return BlockId{static_cast<std::uint32_t>(block_grid_.get(c))}; }
  [[nodiscard]] bool has_block(Cell c) const { return (occupancy_.get(c) & kBlockFlag) != 0; }
  /// Blocks in the structure now (removed ones not counted).
  [[nodiscard]] std::size_t block_count() const { return block_count_; }
  [[nodiscard]] Cell block_cell(BlockId b) const { return block_cells_[b.value]; }
  /// The cell of every block ever placed, by id (removed ones too: see removed()).
  [[nodiscard]] const std::vector<Cell>& block_cells() const { return block_cells_; }
  /// The cells of the blocks in the structure now, in id order.
  [[nodiscard]] std::vector<Cell> structure_cells() const;
  [[nodiscard]] std::int64_t placed_step(BlockId b) const { return placed_steps_[b.value]; }
  /// Block `b` has been taken out of the structure (§7).
  [[nodiscard]] bool removed(BlockId b) const { return removed_steps_[b.value] >= 0; }
  /// The step at which block `b` was taken out, or -1.
  [[nodiscard]] std::int64_t removed_step(BlockId b) const { return removed_steps_[b.value]; }
  /// Blocks taken out so far.
  [[nodiscard]] std::size_t removed_count() const { return block_cells_.size() - block_count_; }
  /// Puts a block at `c` (no rule is checked here; see sim::try_attach) and returns its id.
  BlockId add_block(Cell c);
  /// Makes room for `n` blocks in the per-block arrays up front, so that a structure known to
  /// reach `n` blocks never holds two copies of them while an array grows.
  void reserve_blocks(std::size_t n);
  /// Takes block `b` out of the structure (no rule is checked here; the engine checks §7.1's
  /// physics). Its id stays taken: ids are never reused, so events and traces stay in order.
  void remove_block(BlockId b);
  /// Per-block state of a disassembly (§7.1), sized by the algorithm that needs it.
  std::vector<RemovalState> removal;
  /// Error correction's survey of the quadrants around a faulty block (§7.2).
  Survey survey;
  /// The run's replacements and what they did (§7.2).
  Repairs repairs;
  /// The targets taken over during the run and the clearing after each (docs/reuse.md).
  Reuse reuse;
  /// A repair is under way or still to come, or a target still to take over or being cleared
  /// for: the run is not over even if every cell is filled.
  [[nodiscard]] bool repairing() const {
    return survey.stage != Survey::Stage::idle || !repairs.pending.empty() || faults.silent_left > 0 ||
           reuse.clearing || reuse.next_step >= 0;
  }
  /// Side states of communicative blocks, indexed by block then Dir.
  std::vector<std::array<BlockSide, 4>> sides;
  /// The box holding every block.
  [[nodiscard]] Box structure_bounds() const { return structure_bounds_; }

  // --- robots
  std::vector<Robot> robots;
  /// The angle (radians) of the entry circle's point each robot last entered from, by robot
  /// index: kept only when a robot that gives up comes back at the same point (reenter =
  /// same_point), empty otherwise.
  std::vector<double> entry_angles;
  /// What the algorithm's robots remember, by robot index, sized by the engine from the
  /// algorithm's robot_memory() (algorithms/algorithm.hpp).
  RobotMemory memory;
  /// Robot `r`'s memory as the algorithm's struct `T` (RobotMemory::as).
  template <class T>
  [[nodiscard]] T& memory_of(RobotId r) {
    return memory.as<T>(r.value);
  }
  /// The robot standing at `c`, or an invalid id. A scan of the robots (for drawing and tests;
  /// the simulation itself only asks has_robot, from the occupancy layer).
  [[nodiscard]] RobotId robot_at(Cell c) const {
    if (!has_robot(c)) return RobotId{};
    for (std::size_t i = 0; i < robots.size(); ++i)
      if (robots[i].on_grid && robots[i].pos == c) return RobotId{static_cast<std::uint32_t>(i)};
    return RobotId{};
  }
  [[nodiscard]] bool has_robot(Cell c) const { return (flags(c) & kRobotFlag) != 0; }
  /// Places robot `r` on the grid at `c` (must be free).
  void put_robot(RobotId r, Cell c) {
    assert(!has_robot(c) && !has_block(c) && !robots[r.value].on_grid);
    Robot& robot = robots[r.value];
    robot.pos = c;
    robot.on_grid = true;
    robot.slot = interior_slot(c);
    mark_robot(robot.slot, c);
  }
  /// Takes robot `r` off the grid.
  void lift_robot(RobotId r) {
    assert(robots[r.value].on_grid);
    Robot& robot = robots[r.value];
    robot.on_grid = false;
    unmark_robot(robot.slot, robot.pos);
    robot.slot = -1;
  }
  /// Moves robot `r` one cell (destination must be free).
  void move_robot(RobotId r, Cell to) {
    assert(!has_robot(to) && !has_block(to));
    lift_robot(r);
    put_robot(r, to);
  }
  /// Moves robot `r` one cell in direction `d` if nothing (block, robot, cache) is there;
  /// false otherwise. From the robot's slot, without working out any index.
  [[nodiscard]] bool try_move_robot(RobotId r, Dir d) {
    Robot& robot = robots[r.value];
    if (robot.slot < 0) [[unlikely]]
      return try_move_far(robot, d);
    std::int64_t j = robot.slot + slot_step_[lattice::index(d)];
    const std::uint8_t there = occupancy_.at_index(j);
    if ((there & kOccupiedFlags) != 0) return false;
    const Cell to = lattice::neighbour(robot.pos, d);
    occupancy_.at_index(robot.slot) &= static_cast<std::uint8_t>(~kRobotFlag);
    // onto the layers' edge ring: grow them first, so every robot keeps its 3x3 in storage
    // (or, past what the layers may cover, the robot is kept by its cell: see far_cells())
    if ((there & kEdgeFlag) != 0) j = interior_slot(to);
    robot.pos = to;
    robot.slot = j;
    mark_robot(j, to);
    return true;
  }
  /// Asks the processor to bring robot `r`'s memory into its cache (a hint: it changes nothing).
  void prefetch_robot(RobotId r) const {
    __builtin_prefetch(robots.data() + r.value);  // one line (Robot's alignment)
    memory.prefetch(r.value);
  }
  /// Asks the processor to bring the occupancy of robot `r`'s 3x3 neighbourhood into its cache,
  /// if it stands on the grid (a hint: it changes nothing).
  void prefetch_surroundings(RobotId r) const {
    const Robot& robot = robots[r.value];
    if (robot.slot >= 0) occupancy_.prefetch3x3(robot.slot);
  }
  /// The block one step in direction `d` from robot `r`'s cell, found from its slot.
  [[nodiscard]] BlockId block_beside(const Robot& r, Dir d) const {
    // the flags say whether a block is there (their line is in the cache after look()); only
    // a block's id needs its tile
    if (r.slot >= 0 && (occupancy_.at_index(r.slot + slot_step_[lattice::index(d)]) & kBlockFlag) == 0) [[likely]]
      return BlockId{};
    return block_at(lattice::neighbour(r.pos, d));
  }

  // --- caches (§3)
  std::vector<Cell> caches;
  [[nodiscard]] bool is_cache(Cell c) const { return (flags(c) & kCacheFlag) != 0; }
  void add_cache(Cell c);

  // --- block-to-block messages in flight, in delivery order
  std::deque<Message> messages;
  /// Messages with message_delay 0, delivered before the current action completes.
  std::deque<Message> immediate;

  Counters counters;
  /// What occupies each cell, one byte of flags a cell over the layers' box, read-only: algorithms::look reads its
  /// 3x3 blocks at once (docs/performance.md).
  static constexpr std::uint8_t kBlockFlag = 1;
  static constexpr std::uint8_t kRobotFlag = 2;
  static constexpr std::uint8_t kCacheFlag = 4;
  static constexpr std::uint8_t kOccupiedFlags = kBlockFlag | kRobotFlag | kCacheFlag;
  /// Marks the outermost ring of the allocated layers. No robot stands there (the layers grow
  /// first), so a robot's 3x3 neighbourhood is always in storage and read without bounds checks.
  static constexpr std::uint8_t kEdgeFlag = 8;
  [[nodiscard]] const lattice::Grid<std::uint8_t>& occupancy() const { return occupancy_; }
  /// The flags of cell `c` (the layers' edge ring flag aside), wherever it lies.
  [[nodiscard]] std::uint8_t flags(Cell c) const {
    const std::int64_t i = occupancy_.index(c);
    if (i >= 0) return occupancy_.at_index(i);
    return far_.empty() ? std::uint8_t{0} : far_flags(c);
  }
  /// The low three flag bits of the 3x3 block around `c`, packed as lattice::Grid::packed3x3
  /// does, wherever `c` lies.
  [[nodiscard]] std::uint32_t packed3x3(Cell c) const {
    return far_.empty() ? occupancy_.packed3x3(c) : packed3x3_anywhere(c);
  }
  /// packed3x3 around robot `r`'s cell, from its slot when it has one.
  [[nodiscard]] std::uint32_t packed3x3(const Robot& r) const {
    if (r.slot >= 0) [[likely]]
      return occupancy_.packed3x3_at(r.slot);
    return packed3x3_anywhere(r.pos);
  }

  // --- memory (docs/performance.md, "Memory that follows what the world holds")
  /// The layers always cover the *core*: every block's cell and the target's box, each with
  /// this margin, whatever that costs (it is what the world holds).
  static constexpr std::int32_t kCoreMargin = 4;
  /// Beyond the core, the layers grow (to hold robots and caches, as the entry disc) only while
  /// they cover at most max(kLayersFloorCells, kLayersPerCoreCell x the core's cells) cells.
  static constexpr std::int64_t kLayersFloorCells = std::int64_t{1} << 24;
  static constexpr std::int64_t kLayersPerCoreCell = 16;
  /// The floor of the budget in use (kLayersFloorCells unless a test lowers it).
  std::int64_t layers_floor_cells = kLayersFloorCells;
  /// Bytes the block ids take (apart from the layers, whose one byte a cell is the flags): 64 x 64-cell tiles wherever
  /// a block has been, and their directory.
  [[nodiscard]] std::size_t block_id_bytes() const { return block_grid_.bytes(); }
  /// Makes `box` (grown by kCoreMargin) part of the core, which the layers always cover.
  void include_in_core(Box box);
  /// The most cells the layers may cover now.
  [[nodiscard]] std::int64_t layers_budget_cells() const;
  /// Robots and caches off the layers, kept one by one by their cell (beyond the budget).
  [[nodiscard]] std::size_t far_cells() const { return far_.size(); }
  /// Set when the run can no longer progress.
  bool stuck = false;
  /// Faults (§8): their configuration, random streams and counts.
  FaultState faults;
  /// The run's rules (world/rules.hpp), read from the scenario's parameters once, by
  /// sim::make_world, so a step does not parse their names.
  Rules rules;
  /// Reserves grid storage for `box` up front (avoids growth on the hot path).
  void reserve(Box box);

 private:
  /// The storage index of robot cell `c` off the layers' edge ring, so that its 3x3 is in
  /// storage: the layers grow to make it so, or, where that would take them past
  /// layers_budget_cells(), -1 (the robot is then kept by its cell).
  std::int64_t interior_slot(Cell c) {
    const std::int64_t i = occupancy_.index(c);
    return i >= 0 && (occupancy_.at_index(i) & kEdgeFlag) == 0 ? i : grow_around(c);
  }
  std::int64_t grow_around(Cell c);
  /// Sets (clears) the robot flag of cell `c`, at storage index `slot` when it has one (>= 0).
  void mark_robot(std::int64_t slot, Cell c) {
    if (slot >= 0) [[likely]]
      occupancy_.at_index(slot) |= kRobotFlag;
    else
      set_flag(c, kRobotFlag);
  }
  void unmark_robot(std::int64_t slot, Cell c) {
    if (slot >= 0) [[likely]]
      occupancy_.at_index(slot) &= static_cast<std::uint8_t>(~kRobotFlag);
    else
      clear_flag(c, kRobotFlag);
  }
  [[gnu::noinline]] bool try_move_far(Robot& robot, Dir d);
  [[nodiscard]] std::uint8_t far_flags(Cell c) const;
  [[gnu::noinline]] std::uint32_t packed3x3_anywhere(Cell c) const;
  void set_flag(Cell c, std::uint8_t f);
  void clear_flag(Cell c, std::uint8_t f);
  [[nodiscard]] static std::uint64_t far_key(Cell c) {
    return (std::uint64_t{static_cast<std::uint32_t>(c.x)} << 32) | static_cast<std::uint32_t>(c.y);
  }
  /// Index steps east, north, west and south in the current layout.
  std::array<std::int64_t, 4> slot_step_{};

  /// The id of the block at each cell, -1 where none: in tiles, allocated where blocks have
  /// been, so that a structure of thin branches does not pay for the box around it.
  lattice::TiledGrid<std::int32_t> block_grid_{-1};
  lattice::Grid<std::uint8_t> occupancy_{0};
  /// Flags of the cells outside the layers that hold a robot or a cache (never a block).
  std::unordered_map<std::uint64_t, std::uint8_t> far_;
  Box core_;
  std::vector<Cell> block_cells_;
  std::vector<std::int64_t> placed_steps_;
  std::vector<std::int64_t> removed_steps_;
  std::size_t block_count_ = 0;
  Box structure_bounds_;
};

}  // namespace swarmbuild::world
