#pragma once
/// \file
/// The controller interface (ARGoS's sensors and actuators): what an algorithm's robots sense
/// and may do, and what its blocks do. Algorithm 1 (inert), Algorithm 2 (communicative) and the
/// baseline are implementations, each in its own folder under src/algorithms/, registered by
/// name in algorithms/registry.hpp. The engine (sim::step) enforces physics and Fig. 2 for all:
/// an algorithm decides, the world checks and applies.
///
/// Robots. A robot holding a block that has reached the structure follows its perimeter; at
/// every turn its algorithm's at_perimeter() decides one of the actions below from the robot's
/// local view (its 3x3 neighbourhood), its own memory (Robot's memory fields) and, for blocks
/// that talk, the answers of the blocks it touches (RobotTurn::touching). The engine does the
/// rest of a robot's life the same way for every algorithm: entering from the circle or a cache,
/// moving toward the marker's signal (§3), waiting when blocked and giving up (§4.1), attaching
/// for A steps, fetching the next block.
///
/// Blocks. on_attached() runs when a block joins the structure (the marker too, when the world
/// is built), deliver() once a step in the message phase.

#include <memory>
#include <span>
#include <string_view>
#include <vector>

#include "swarmbuild/algorithms/local_view.hpp"
#include "swarmbuild/world/observer.hpp"
#include "swarmbuild/world/world.hpp"

namespace swarmbuild::algorithms {

using world::BlockId;
using world::Robot;
using world::Scenario;
using world::World;

/// What a robot at the perimeter, holding a block, does this turn.
enum class Action : std::uint8_t {
  follow,  ///< move one cell counter-clockwise along the perimeter (the left-hand rule)
  attach,  ///< attach the block at this cell; the world refuses it unless Fig. 2 holds and the
           ///< cell is in the target (a refusal is counted, never done)
  wait,    ///< stay put this turn
  leave,   ///< leave the structure and come back later from the entry circle, block in hand
  remove,  ///< (disassembly, §7.1) grip the block one step in RobotTurn::remove_dir and pull it
           ///< out over A steps; the world refuses it unless it can slide out (a refusal is
           ///< counted, never done); a block another robot holds is left to it
};
[[nodiscard]] const char* to_string(Action a);

/// One robot's turn at the perimeter: what it senses and whom it can talk to.
struct RobotTurn {
  const Scenario& scenario;  ///< static: the target, the parameters
  World& world;              ///< for the blocks' side of a conversation only (see touching())
  Robot& robot;              ///< the robot's memory (passed_left_corner, evaluated_here, memory)
  LocalView view;            ///< its 3x3 neighbourhood now (with the target's edge if sensed)
  /// The block the robot touches one step in direction `d`, to ask it (Algorithm 2, part B).
  /// Precondition: view.block(d).
  [[nodiscard]] BlockId touching(Dir d) const { return world.block_beside(robot, d); }
  /// The eight cells around the block one step in direction `d` (an inert-block robot senses
  /// them to judge a removal, §7.1), as a view centred on that block.
  [[nodiscard]] LocalView around(Dir d) const { return look(scenario, world, lattice::neighbour(robot.pos, d), false); }
  /// Out, for Action::remove: the side of the robot's cell holding the block to remove.
  Dir remove_dir = Dir::east;
};

/// A construction algorithm: a robot rule and a block rule, plus what experiments ask of it.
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
  /// Blocks keep per-side states (§5.1, Fig. 6), which pictures can draw.
  [[nodiscard]] virtual bool has_side_states() const { return false; }

  // --- robots
  /// Decides a robot's action at a perimeter cell (it holds a block and follows the perimeter).
  [[nodiscard]] virtual Action at_perimeter(RobotTurn& turn) const = 0;
  /// A robot is about to attach (and again once its block is in place): Algorithm 1's signal
  /// to the robots following it (§4.1). Default: nothing.
  virtual void signal_attach(const Scenario& /*sc*/, World& /*w*/, const Robot& /*robot*/) const {}
  /// As a block of attach_time > 1 steps comes to rest at `c`: whether the blocks it would touch
  /// still take it (communicative blocks stop taking blocks while they survey their quadrants,
  /// §7.2); if not, the robot pulls it back and follows on. Default: yes.
  [[nodiscard]] virtual bool still_accepts(const Scenario& /*sc*/, const World& /*w*/, lattice::Cell /*c*/) const {
    return true;
  }

  /// One step of the whole simulation with this algorithm (algorithms/engine.hpp). The default
  /// runs the engine through this interface; a `final` algorithm class may override it with
  /// `engine_step(*this, sc, w, observers)` to have its rules inlined (the built-in ones do).
  virtual void step(const Scenario& sc, World& w, std::span<world::Observer* const> observers) const;

  // --- error correction (§7.2, docs/repair.md)
  /// Its blocks can replace a faulty block while the structure is being built (run --replace).
  [[nodiscard]] virtual bool repairs() const { return false; }
  /// A repair wants robots setting out for the structure to come empty-handed and take blocks
  /// away (at_perimeter_empty then says which). Default: never.
  [[nodiscard]] virtual bool wants_removers(const World& /*w*/) const { return false; }
  /// Block `b` has just been taken out of the structure (a disassembly's or a repair's).
  virtual void on_removed(const Scenario& /*sc*/, World& /*w*/, BlockId /*b*/) const {}

  // --- reuse for another shape (then_shape, docs/reuse.md)
  /// Its blocks can take a structure over for another target (run --then-shape).
  [[nodiscard]] virtual bool reuses() const { return false; }
  /// The target has just become next.target (sim::step, at a then_shape's step): the blocks
  /// learn it and take away what it does not keep. Default: nothing.
  virtual void on_target_changed(const Scenario& /*next*/, World& /*w*/) const {}

  // --- disassembly (§7.1, docs/disassembly.md)
  /// Its robots can take a structure apart (swarmbuild disassemble).
  [[nodiscard]] virtual bool disassembles() const { return false; }
  /// Decides the action of a robot without a block at a perimeter cell during a disassembly:
  /// remove (setting turn.remove_dir), follow, wait or leave. Default: follow.
  [[nodiscard]] virtual Action at_perimeter_empty(RobotTurn& /*turn*/) const { return Action::follow; }
  /// The moment a robot that gripped block `b` A steps ago pulls it out: whether it still may
  /// (inert: the robot senses the eight cells again; communicative: the block's grant holds).
  /// The world has checked that it can slide out. Default: yes.
  [[nodiscard]] virtual bool confirm_removal(const Scenario& /*sc*/, World& /*w*/, BlockId /*b*/) const { return true; }

  // --- blocks
  /// Block `b` has just joined the structure (the marker when the world is built).
  virtual void on_attached(const Scenario& /*sc*/, World& /*w*/, BlockId /*b*/) const {}
  /// The message phase of a step: deliver what is due.
  virtual void deliver(const Scenario& /*sc*/, World& /*w*/) const {}

  // --- for experiments (Fig. 9, Fig. 11, stuck detection)
  /// Every empty cell where a robot of this algorithm could attach now (or after a row
  /// consultation), each once: Fig. 11's available sites.
  [[nodiscard]] virtual std::vector<lattice::Cell> sites(const Scenario& sc, const World& w) const = 0;
  /// Whether a cell's being a site depends on that cell's surroundings alone, so that
  /// is_site() can test cells one by one (Algorithm 2: the blocks around it would grant it);
  /// false when only the whole structure tells (Algorithm 1: the corner before it on the tour).
  [[nodiscard]] virtual bool sites_are_local() const { return false; }
  /// For sites_are_local() algorithms: whether the empty cell `c` touching the structure is one
  /// of sites() now.
  [[nodiscard]] virtual bool is_site(const Scenario& /*sc*/, const World& /*w*/, lattice::Cell /*c*/) const {
    return false;
  }
  /// In the large-N limit (§6.1): whether a robot at `site`, one of sites() at the start of the
  /// step, may still attach after the attachments made earlier in the step (Fig. 2 is checked
  /// by the caller). Communicative blocks are asked, as a robot asks them. Default: yes.
  [[nodiscard]] virtual bool confirm_site(const Scenario& /*sc*/, World& /*w*/, lattice::Cell /*site*/) const {
    return true;
  }
  /// Whether the run can still progress when no robot is attaching and no message is in flight;
  /// false means it is stuck for good. Default: true (stuck only by stall_steps).
  [[nodiscard]] virtual bool may_progress(const Scenario& /*sc*/, const World& /*w*/) const { return true; }
};

}  // namespace swarmbuild::algorithms
