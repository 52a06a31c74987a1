#pragma once
/// \file
/// The controller interface (ARGoS's controllers, sensors and actuators): what an algorithm's
/// robots sense and may do, and what its blocks do. Algorithm 1 (inert), Algorithm 2
/// (communicative) and the baseline are implementations, each in its own folder under
/// src/algorithms/, registered by name in algorithms/registry.hpp; a plug-in registers its own
/// (algorithms/plugin.hpp). The engine (sim::step) enforces physics and Fig. 2 for all: an
/// algorithm decides, the world checks and applies.
///
/// A rule is a small base, `Algorithm`, which every rule implements (its robots' decision at the
/// perimeter, its memory and parameters, the sites it offers), and capabilities, each a small
/// interface of its own that a rule may also implement and hands out from a getter (ARGoS's
/// sensors and actuators, which an entity may or may not carry): `BlockRule` (blocks that keep
/// state and talk, §5), `Disassembly` (§7.1), `Repair` (§7.2), `Reuse` (docs/reuse.md) and
/// `LocalSites`. Code that needs a capability asks for it (`if (auto* d = alg.disassembly())`),
/// so a new capability never widens the base for every rule (docs/decisions/0009).
///
/// Robots. A robot holding a block that has reached the structure follows its perimeter; at
/// every turn its algorithm's at_perimeter() decides one of the actions below from the robot's
/// local view (its 3x3 neighbourhood), its own memory (RobotTurn::memory) and, for blocks that
/// talk, the answers of the blocks it touches (RobotTurn::touching). The engine does the rest of
/// a robot's life the same way for every algorithm: entering from the circle or a cache, moving
/// toward the marker's signal (§3), waiting when blocked and giving up (§4.1), attaching for A
/// steps, fetching the next block.

#include <cstddef>
#include <memory>
#include <span>
#include <string_view>
#include <type_traits>
#include <vector>

#include "swarmbuild/algorithms/local_view.hpp"
#include "swarmbuild/world/observer.hpp"
#include "swarmbuild/world/world.hpp"

namespace swarmbuild::algorithms {

using world::BlockId;
using world::Robot;
using world::Scenario;
using world::World;

/// What a robot at the perimeter does this turn.
enum class Action : std::uint8_t {
  follow,           ///< move one cell counter-clockwise along the perimeter (the left-hand rule)
  attach,           ///< attach the block at this cell; the world refuses it unless Fig. 2 holds and the
                    ///< cell is in the target (a refusal is counted, never done)
  wait,             ///< stay put this turn
  leave,            ///< leave the structure and come back later from the entry circle, block in hand
  remove,           ///< (disassembly, §7.1) grip the block one step in RobotTurn::remove_dir and pull it
                    ///< out over A steps; the world refuses it unless it can slide out (a refusal is
                    ///< counted, never done); a block another robot holds is left to it
  leave_to_remove,  ///< (repair, §7.2) leave, put the block down, and come back empty-handed to
                    ///< take blocks away (Disassembly::at_perimeter_empty then decides which)
};
[[nodiscard]] const char* to_string(Action a);

/// The per-robot state an algorithm keeps: a trivially copyable struct of its own, of which the
/// engine knows only the size and alignment. The engine stores one beside each robot
/// (World::memory) and zeroes it each time the robot sets out for the structure (entering from
/// the circle, or leaving a cache) and when an attachment it decided is not made at the end of a
/// synchronous step (it looks afresh); the algorithm reads and writes it as
/// `turn.memory<MyMemory>()`.
struct MemoryLayout {
  std::size_t size = 0;
  std::size_t align = 1;
  friend bool operator==(const MemoryLayout&, const MemoryLayout&) = default;
};
/// The layout of memory struct `T`, for Algorithm::robot_memory().
template <class T>
[[nodiscard]] constexpr MemoryLayout memory_layout() {
  static_assert(std::is_trivially_copyable_v<T>, "a robot's memory is a trivially copyable struct");
  return {sizeof(T), alignof(T)};
}

/// One robot's turn at the perimeter: what it senses and whom it can talk to.
struct RobotTurn {
  const Scenario& scenario;  ///< static: the target, the parameters
  World& world;              ///< for the blocks' side of a conversation only (see touching())
  const Robot& robot;        ///< the robot as the engine keeps it (cell, heading, phase, carrying)
  world::RobotId id;         ///< which robot it is
  LocalView view;            ///< its 3x3 neighbourhood now (with the target's edge if sensed)
  /// The robot's own memory as the algorithm's struct `T` (the one its robot_memory() names).
  template <class T>
  [[nodiscard]] T& memory() const {
    return world.memory.as<T>(id.value);
  }
  /// The block the robot touches one step in direction `d`, to ask it (Algorithm 2, part B).
  /// Precondition: view.block(d).
  [[nodiscard]] BlockId touching(Dir d) const { return world.block_beside(robot, d); }
  /// The eight cells around the block one step in direction `d` (an inert-block robot senses
  /// them to judge a removal, §7.1), as a view centred on that block.
  [[nodiscard]] LocalView around(Dir d) const { return look(scenario, world, lattice::neighbour(robot.pos, d), false); }
  /// Out, for Action::remove: the side of the robot's cell holding the block to remove.
  Dir remove_dir = Dir::east;
};

class BlockRule;
class Disassembly;
class Repair;
class Reuse;
class LocalSites;

/// A construction algorithm: what every rule has (a robot rule at the perimeter, its memory and
/// parameters, the sites it offers), and getters for the capabilities it may also have.
class Algorithm {
 public:
  virtual ~Algorithm() = default;
  /// The name it is registered under (the `algorithm` parameter).
  [[nodiscard]] virtual std::string_view name() const = 0;
  /// One line for `swarmbuild algorithms`.
  [[nodiscard]] virtual std::string_view description() const = 0;
  /// The parameters it declares itself (algorithms/parameters.hpp), in the form of the run
  /// parameter table; each name is the short key ("p"), the full name "ALGORITHM.KEY". Default:
  /// none. The span must stay valid while the algorithm is registered.
  [[nodiscard]] virtual std::span<const world::ParamInfo> parameters() const { return {}; }
  /// The per-robot memory its robots keep (memory_layout<MyMemory>()); none by default.
  [[nodiscard]] virtual MemoryLayout robot_memory() const { return {}; }

  // --- what the robots sense and what the algorithm can build
  /// Robots sense the edge of a finite target in their local view (Algorithm 1's fence,
  /// §6.2 note 1); LocalView::fenced_out marks the cells outside it.
  [[nodiscard]] virtual bool senses_target() const { return false; }
  /// Can build an arbitrary user-specified shape (§5.2); false: only an unbounded sheet or the
  /// fenced square (Algorithm 1 cannot guarantee a shape, §4.1).
  [[nodiscard]] virtual bool builds_shapes() const { return true; }
  /// Its rules keep the placed blocks of every row and column segment of the target contiguous
  /// (§4-§5: no gap can ever arise) and never try an attachment Fig. 2 forbids, so the
  /// construction invariants hold in full; a rule that makes no such promise (the baseline, the
  /// control with no rules, whose robots act on what they sensed some steps before) is checked
  /// only for what physics demands (connectivity, the target).
  [[nodiscard]] virtual bool keeps_construction_invariants() const { return true; }

  // --- robots
  /// Decides a robot's action at a perimeter cell (it holds a block and follows the perimeter).
  [[nodiscard]] virtual Action at_perimeter(RobotTurn& turn) const = 0;
  /// A robot is about to attach (and again once its block is in place): Algorithm 1's signal
  /// to the robots following it (§4.1). Default: nothing.
  virtual void signal_attach(const Scenario& /*sc*/, World& /*w*/, const Robot& /*robot*/) const {}

  /// One step of the whole simulation with this algorithm (algorithms/engine.hpp). The default
  /// runs the engine through this interface; a `final` algorithm class may override it with
  /// `engine_step(*this, sc, w, observers)` to have its rules inlined (the built-in ones do).
  virtual void step(const Scenario& sc, World& w, std::span<world::Observer* const> observers) const;

  // --- for experiments (Fig. 9, Fig. 11, stuck detection)
  /// Every empty cell where a robot of this algorithm could attach now (or after a row
  /// consultation), each once: Fig. 11's available sites.
  [[nodiscard]] virtual std::vector<lattice::Cell> sites(const Scenario& sc, const World& w) const = 0;
  /// Whether the run can still progress when no robot is attaching and no message is in flight;
  /// false means it is stuck for good. Default: true (stuck only by stall_steps).
  [[nodiscard]] virtual bool may_progress(const Scenario& /*sc*/, const World& /*w*/) const { return true; }

  // --- capabilities: each getter returns this object as that interface, or null
  /// Its blocks keep state and talk (§5): Algorithm 2's.
  [[nodiscard]] virtual const BlockRule* blocks() const { return nullptr; }
  /// Its robots can take a structure apart (§7.1, swarmbuild disassemble).
  [[nodiscard]] virtual const Disassembly* disassembly() const { return nullptr; }
  /// Its blocks can replace a faulty block while the structure is built (§7.2, run --replace).
  [[nodiscard]] virtual const Repair* repair() const { return nullptr; }
  /// Its blocks can take a structure over for another target (run --then-shape).
  [[nodiscard]] virtual const Reuse* reuse() const { return nullptr; }
  /// Whether a cell is a site can be told from that cell's surroundings alone.
  [[nodiscard]] virtual const LocalSites* local_sites() const { return nullptr; }
};

/// Capability: blocks that keep state and talk (§5). Every hook has a default that does nothing.
class BlockRule {
 public:
  virtual ~BlockRule() = default;
  /// Blocks keep per-side states (§5.1, Fig. 6), which pictures can draw.
  [[nodiscard]] virtual bool has_side_states() const { return false; }
  /// Block `b` has just joined the structure (the marker when the world is built).
  virtual void on_attached(const Scenario& /*sc*/, World& /*w*/, BlockId /*b*/) const {}
  /// Block `b` has just been taken out of the structure (a disassembly's or a repair's).
  virtual void on_removed(const Scenario& /*sc*/, World& /*w*/, BlockId /*b*/) const {}
  /// The message phase of a step: deliver what is due.
  virtual void deliver(const Scenario& /*sc*/, World& /*w*/) const {}
  /// As a block of attach_time > 1 steps comes to rest at `c`: whether the blocks it would touch
  /// still take it (communicative blocks stop taking blocks while they survey their quadrants,
  /// §7.2); if not, the robot pulls it back and follows on. Default: yes.
  [[nodiscard]] virtual bool still_accepts(const Scenario& /*sc*/, const World& /*w*/, lattice::Cell /*c*/) const {
    return true;
  }
  /// In the large-N limit (§6.1): whether a robot at `site`, one of sites() at the start of the
  /// step, may still attach after the attachments made earlier in the step (Fig. 2 is checked
  /// by the caller); the blocks are asked, as a robot asks them. Default: yes.
  [[nodiscard]] virtual bool confirm_site(const Scenario& /*sc*/, World& /*w*/, lattice::Cell /*site*/) const {
    return true;
  }
};

/// Capability: disassembly (§7.1, docs/disassembly.md).
class Disassembly {
 public:
  virtual ~Disassembly() = default;
  /// Decides the action of a robot without a block at a perimeter cell during a disassembly (or
  /// a repair's removal): remove (setting turn.remove_dir), follow, wait or leave.
  [[nodiscard]] virtual Action at_perimeter_empty(RobotTurn& turn) const = 0;
  /// The moment a robot that gripped block `b` A steps ago pulls it out: whether it still may
  /// (inert: the robot senses the eight cells again; communicative: the block's grant holds).
  /// The world has checked that it can slide out. Default: yes.
  [[nodiscard]] virtual bool confirm_removal(const Scenario& /*sc*/, World& /*w*/, BlockId /*b*/) const { return true; }
};

/// Capability: error correction while building (§7.2, docs/repair.md). An algorithm with it has
/// Disassembly too: its removers take the quadrant away.
class Repair {
 public:
  virtual ~Repair() = default;
  /// A repair wants robots setting out for the structure to come empty-handed and take blocks
  /// away (Disassembly::at_perimeter_empty then says which).
  [[nodiscard]] virtual bool wants_removers(const World& w) const = 0;
};

/// Capability: reuse of a structure for another target (run --then-shape, docs/reuse.md).
class Reuse {
 public:
  virtual ~Reuse() = default;
  /// The target has just become next.target (sim::step, at a then_shape's step): the blocks
  /// learn it and take away what it does not keep.
  virtual void on_target_changed(const Scenario& next, World& w) const = 0;
};

/// Capability: whether a cell is a site depends on that cell's surroundings alone, so cells can
/// be tested one by one (Algorithm 2: the blocks around it would grant it; not Algorithm 1,
/// where only the whole tour tells).
class LocalSites {
 public:
  virtual ~LocalSites() = default;
  /// Whether the empty cell `c` touching the structure is one of sites() now.
  [[nodiscard]] virtual bool is_site(const Scenario& sc, const World& w, lattice::Cell c) const = 0;
};

/// Whether `a`'s blocks keep per-side states that pictures can draw (BlockRule::has_side_states).
[[nodiscard]] inline bool has_side_states(const Algorithm& a) {
  const BlockRule* blocks = a.blocks();
  return blocks != nullptr && blocks->has_side_states();
}

}  // namespace swarmbuild::algorithms
