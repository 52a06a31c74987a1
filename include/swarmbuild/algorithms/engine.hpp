#pragma once
/// \file
/// The engine: one step of the simulation in fixed phases (ARGoS CSpace::Update, MuJoCo
/// mj_step), the same physics for every algorithm. It does everything a robot does but decide
/// at the perimeter (entering from the circle or a cache, moving toward the marker's signal,
/// waiting when blocked, giving up, attaching for A steps, fetching the next block), checks
/// Fig. 2 and the target on every attachment, and asks the algorithm (Algorithm::at_perimeter,
/// signal_attach, on_attached, deliver) for the rest.
///
/// Update rule (docs/decisions/0001-update-rule.md): every step the robots act one at a time in
/// a fresh seeded random order; each senses its 3x3 neighbourhood as it is at its turn (so it
/// sees what robots earlier in the order did), decides, and its move or attachment is applied
/// at once. A robot whose next cell holds another robot waits. Then block-to-block messages due
/// this step are delivered, then observers record the step. With update_order = synchronous
/// (world/rules.hpp) robots still take their turns in that order, but each moves only into a cell
/// free as the step began and not yet taken, and attachments and removals due are made at the end
/// of the robots' phase (StepRunner::finish_deferred).
///
/// engine_step is a template over the algorithm's class so that an algorithm declared `final`
/// has its rules inlined into the robots' loop; Algorithm::step's default runs it through the
/// interface (virtual calls), so an algorithm that does not override step() works the same.
/// Built-in algorithms override step() with `engine_step(*this, ...)` (docs/performance.md).

#include <algorithm>
#include <bit>
#include <cassert>
#include <cmath>
#include <limits>
#include <numbers>
#include <span>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "swarmbuild/algorithms/algorithm.hpp"
#include "swarmbuild/algorithms/perimeter.hpp"
#include "swarmbuild/algorithms/removal.hpp"
#include "swarmbuild/world/faults.hpp"
#include "swarmbuild/world/observer.hpp"
#include "swarmbuild/world/physics.hpp"
#include "swarmbuild/world/rules.hpp"

namespace swarmbuild::algorithms {

namespace engine_detail {

using lattice::neighbour;
using world::attachment_legal;
using world::entry_radius;
using world::Observer;
using world::removal_legal;
using world::RobotId;
using world::RobotPhase;

/// East or west (north or south) toward a goal `delta` away along x (y), without a branch.
inline Dir toward_x(int delta) { return static_cast<Dir>(2 * static_cast<int>(delta <= 0)); }
inline Dir toward_y(int delta) { return static_cast<Dir>(1 + 2 * static_cast<int>(delta <= 0)); }

/// The moves that bring `p` closer to `goal`, best first (empty when there): of the two axis
/// moves toward the goal, the one that keeps the robot nearer the straight line from `origin`
/// to `goal` comes first, so a robot travels a digital straight line (like Bresenham's).
inline int greedy_moves(Cell p, Cell origin, Cell goal, Dir out[2]) {
  const int ddx = goal.x - p.x;
  const int ddy = goal.y - p.y;
  int n = 0;
  const Dir mx = toward_x(ddx);
  const Dir my = toward_y(ddy);
  if (ddx == 0 || ddy == 0) {
    if (ddx != 0) out[n++] = mx;
    if (ddy != 0) out[n++] = my;
    return n;
  }
  // distance (times the line's length) of a cell from the line origin -> goal
  const std::int64_t lx = std::int64_t{goal.x} - origin.x;
  const std::int64_t ly = std::int64_t{goal.y} - origin.y;
  // the cross product at p, and at its two candidate neighbours by one step either way
  const std::int64_t e = (std::int64_t{p.x} - origin.x) * ly - (std::int64_t{p.y} - origin.y) * lx;
  const std::int64_t ex = e + (ddx > 0 ? ly : -ly);
  const std::int64_t ey = e - (ddy > 0 ? lx : -lx);
  const bool x_first = (ex < 0 ? -ex : ex) <= (ey < 0 ? -ey : ey);
  // the two moves in order, swapped without a branch when the y move comes first
  const auto a = static_cast<unsigned>(mx);
  const auto b = static_cast<unsigned>(my);
  const unsigned flip = (a ^ b) & (0U - static_cast<unsigned>(!x_first));
  out[0] = static_cast<Dir>(a ^ flip);
  out[1] = static_cast<Dir>(b ^ flip);
  return 2;
}

/// The moves toward the marker of approach path `path` from `p` (entered at `origin`), best
/// first: line is greedy_moves; the others prefer x (axis_first), the larger coordinate
/// difference (larger_first, x on a tie) or a random axis (random_manhattan, one draw of `rng`
/// while both axes reduce the distance), the other reducing move second.
inline int approach_moves(world::ApproachPath path, Cell p, Cell origin, world::Rng& rng, Dir out[2]) {
  if (path == world::ApproachPath::line) return greedy_moves(p, origin, Cell{0, 0}, out);
  const int ddx = -p.x;
  const int ddy = -p.y;
  const Dir mx = toward_x(ddx);
  const Dir my = toward_y(ddy);
  int n = 0;
  if (ddx == 0 || ddy == 0) {
    if (ddx != 0) out[n++] = mx;
    if (ddy != 0) out[n++] = my;
    return n;
  }
  const bool x_first = path == world::ApproachPath::axis_first     ? true
                       : path == world::ApproachPath::larger_first ? std::abs(ddx) >= std::abs(ddy)
                                                                   : rng.below(2) == 0;
  out[0] = x_first ? mx : my;
  out[1] = x_first ? my : mx;
  return 2;
}

inline bool free_cell(const World& w, Cell c) { return !w.has_block(c) && !w.has_robot(c) && !w.is_cache(c); }

/// free_cell() for the neighbour in direction `d`, read from a view taken since nothing moved.
inline bool free_in(const LocalView& v, Dir d) { return v.free(d); }

inline void notify_remove(std::span<Observer* const> obs, const Scenario& sc, const World& w, RobotId id,
                          world::BlockId b, Cell c) {
  for (Observer* o : obs) o->on_remove(sc, w, id, b, c);
}

inline void notify_attach(std::span<Observer* const> obs, const Scenario& sc, const World& w, RobotId id, Cell c) {
  for (Observer* o : obs) o->on_attach(sc, w, id, c);
}

/// Which cache's signal a robot follows: the nearest.
inline int nearest_cache(const World& w, Cell p) {
  int best = -1;
  int best_d = 0;
  for (std::size_t i = 0; i < w.caches.size(); ++i) {
    const int d = lattice::manhattan(p, w.caches[i]);
    if (best < 0 || d < best_d) {
      best = static_cast<int>(i);
      best_d = d;
    }
  }
  return best;
}

/// The synchronous update's bookkeeping for one step (world/rules.hpp, UpdateOrder::synchronous):
/// the robot at each occupied cell as the step began, the cells robots moved or entered into
/// since, and the attachments and removals due at the step's end. Kept from step to step by
/// engine_step so its storage is reused; a sequential step has none.
struct SyncStep {
  std::unordered_map<std::uint64_t, std::uint32_t> start_robots;
  std::unordered_set<std::uint64_t> taken;
  std::vector<RobotId> deferred;
  void clear() {
    start_robots.clear();
    taken.clear();
    deferred.clear();
  }
};

template <class A>
class StepRunner {
 public:
  /// `sync`: the synchronous update's bookkeeping, cleared, or null for the sequential update.
  StepRunner(const Scenario& sc, const A& alg, World& w, std::span<Observer* const> obs, SyncStep* sync)
      : sc_(sc),
        alg_(alg),
        w_(w),
        obs_(obs),
        near_structure_(w.structure_bounds().grown(1)),
        sense_target_(alg.senses_target() && sc.target.bounded()),
        approach_path_(w.rules.approach_path),
        give_up_rule_(w.rules.give_up_rule),
        same_point_(w.rules.reenter == world::Reenter::same_point),
        synchronous_(sync != nullptr),
        sync_(sync) {
    if (same_point_ && w.entry_angles.size() != w.robots.size()) w.entry_angles.assign(w.robots.size(), kNoAngle);
    // synchronous: the robots' cells as the step starts
    if (synchronous_)
      for (std::uint32_t i = 0; i < w.robots.size(); ++i)
        if (w.robots[i].on_grid) sync_->start_robots.emplace(key(w.robots[i].pos), i);
  }

  /// Synchronous update: the attachments and removals due this step, made now in the step's
  /// random order (world/rules.hpp, UpdateOrder::synchronous). An attachment legal as the step
  /// began (Fig. 2 and the target) that is no longer legal after those before it, or within two
  /// cells of one made before it (the reach of §4.1's signal, which came too late for a robot
  /// that decided in the same step), is not made: the robot forgets its left corner, as the
  /// signal would have it do, and looks again next step.
  void finish_deferred() {
    if (sync_ == nullptr || sync_->deferred.empty()) return;
    const std::vector<RobotId>& deferred = sync_->deferred;
    std::vector<char> legal_at_start(deferred.size(), 0);
    for (std::size_t k = 0; k < deferred.size(); ++k) {
      const Robot& r = w_.robots[deferred[k].value];
      if (r.phase == RobotPhase::attaching)
        legal_at_start[k] = static_cast<char>(attachment_legal(w_, r.pos) && sc_.target.contains(r.pos));
    }
    std::vector<Cell> made;
    for (std::size_t k = 0; k < deferred.size(); ++k) {
      const RobotId id = deferred[k];
      Robot& r = w_.robots[id.value];
      if (r.phase == RobotPhase::removing) {
        finish_remove(id);
        continue;
      }
      const Cell c = r.pos;
      const bool near_made =
          std::any_of(made.begin(), made.end(), [c](Cell m) { return lattice::manhattan(m, c) <= 2; });
      if (legal_at_start[k] != 0 && (near_made || !attachment_legal(w_, c) || !sc_.target.contains(c))) {
        r.phase = RobotPhase::follow;
        w_.memory.clear(id.value);
        continue;
      }
      const auto before = w_.counters.attachments;
      finish_attach(id);
      if (w_.counters.attachments != before) made.push_back(c);
    }
    sync_->deferred.clear();
  }

  void act(RobotId id) {
    Robot& r = w_.robots[id.value];
    ++w_.counters.robot_steps;
    // the two phases that take nearly every turn first, as plain tests (an indirect jump on
    // the phase of robots taken in random order mispredicts more often)
    if (r.phase == RobotPhase::approach) {
      approach(id);
      return;
    }
    if (r.phase == RobotPhase::follow) {
      follow(id);
      return;
    }
    switch (r.phase) {
      case RobotPhase::idle:  // complete, or the robot has failed (world/faults.hpp)
        return;
      case RobotPhase::outside:
        enter(id);
        return;
      case RobotPhase::attaching:
        if (--r.timer <= 0) finish_or_defer(id);
        return;
      case RobotPhase::picking:
        if (--r.timer <= 0) picked(id);
        return;
      case RobotPhase::to_cache:
      case RobotPhase::returning:
        navigate_to_cache(id);
        return;
      case RobotPhase::seek:
        seek(id);
        return;
      case RobotPhase::removing:
        if (--r.timer <= 0) finish_or_defer(id);
        return;
      case RobotPhase::approach:
        approach(id);
        return;
      case RobotPhase::follow:
        follow(id);
        return;
    }
  }

 private:
  /// Enter from a uniformly random point of the entry circle, if that cell is free (with reenter =
  /// same_point, a robot that gave up comes back at the point it last entered from).
  [[gnu::noinline]] void enter(RobotId id) {
    Robot& r = w_.robots[id.value];
    // a finite target's circle never changes: work its radius out once a step
    if (!sc_.target.bounded() || bounded_radius_ < 0.0) bounded_radius_ = entry_radius(sc_, w_);
    const double radius = bounded_radius_;
    const bool again = same_point_ && !std::isnan(w_.entry_angles[id.value]);
    const double theta = again ? w_.entry_angles[id.value] : 2.0 * std::numbers::pi * w_.rng.uniform();
    const Cell c{static_cast<std::int32_t>(std::lround(radius * std::cos(theta))),
                 static_cast<std::int32_t>(std::lround(radius * std::sin(theta)))};
    if (!can_enter(c)) return;
    w_.put_robot(id, c);
    take(c);
    if (same_point_) w_.entry_angles[id.value] = theta;
    r.origin = c;
    // it sets out afresh: its algorithm's memory starts at zero (MemoryLayout)
    w_.memory.clear(id.value);
    // builders fetch a block first; in a disassembly robots come empty-handed (and one that
    // gave up holding a removed block takes it to a cache)
    // in a repair (§7.2) some come empty-handed to take the quadrant away; with L = 0 the others
    // take a block at the circle
    bool remover = false;
    if (sc_.disassemble || !wants_removers()) {
      r.switching = false;
    } else if (w_.caches.empty()) {
      // one that left a repair to switch roles comes back to remove; others may
      remover = r.switching || w_.rng.uniform() < sc_.params.repair_removers;
      r.switching = false;
    } else if (!r.carrying) {
      remover = w_.rng.uniform() < sc_.params.repair_removers;
    }
    // (with L = 0 a builder takes a block at the circle, a remover leaves it there)
    if (!sc_.disassemble && w_.caches.empty()) r.carrying = !remover;
    // with caches, one switching roles takes its block to a cache first
    const bool put_down = sc_.disassemble || r.switching;
    const bool to_structure = sc_.disassemble ? !r.carrying : r.switching ? false : r.carrying || remover;
    r.phase = to_structure ? RobotPhase::approach : (put_down ? RobotPhase::returning : RobotPhase::to_cache);
    r.stuck = 0;
    r.wall_mode = false;
    if (!to_structure) r.cache = nearest_cache(w_, c);
  }

  /// Done at a cache: a builder has picked a block up, a remover has put its block down; it
  /// sets out afresh (its algorithm's memory starts at zero).
  void picked(RobotId id) {
    Robot& r = w_.robots[id.value];
    w_.memory.clear(id.value);
    if (r.carrying) {
      // put down: a removed block, or a builder's that switched to removing (§7.2)
      r.carrying = false;
      r.switching = false;
    } else {
      // picked up, unless a repair wants it to come empty-handed
      r.carrying = !sc_.disassemble && !(wants_removers() && w_.rng.uniform() < sc_.params.repair_removers);
    }
    r.phase = RobotPhase::approach;
  }

  /// A robot that cannot move into `ahead`: count the steps, and maybe give up and leave (§4.1,
  /// by give_up_rule).
  void blocked(RobotId id, Cell ahead) {
    Robot& r = w_.robots[id.value];
    // ahead_blocked: a step counts only when the robot in the way is stuck too
    if (give_up_rule_ == world::GiveUpRule::ahead_blocked) {
      RobotId other = w_.robot_at(ahead);
      if (synchronous_) {
        // the robot that was in the way as the step began
        const auto it = sync_->start_robots.find(key(ahead));
        other = it == sync_->start_robots.end() ? RobotId{} : RobotId{it->second};
      }
      if (other.valid() && w_.robots[other.value].stuck == 0) return;
    }
    ++r.stuck;
    const double scale = sc_.params.give_up_steps;
    if (scale <= 0.0) return;
    if (give_up_rule_ == world::GiveUpRule::fixed) {
      if (static_cast<double>(r.stuck) >= scale) leave(id);
      return;
    }
    const double p = std::min(1.0, static_cast<double>(r.stuck) / scale);
    if (w_.rng.uniform() >= p) return;
    leave(id);
  }

  /// The robot's local view (with the target's edge for an algorithm whose robots sense it).
  [[nodiscard]] [[gnu::always_inline]] LocalView look(const Robot& r) const {
    return algorithms::look(sc_, w_, r, sense_target_);
  }

  void moved(Robot& r) {
    r.stuck = 0;
    ++w_.counters.robot_moves;
  }

  /// Move toward the marker's signal until the structure is within touch.
  void approach(RobotId id) {
    Robot& r = w_.robots[id.value];
    if (!near_structure_.contains(r.pos)) {
      // more than one cell beyond the structure's box: no block in sight, so the full view
      // would say no more than whether the next cell holds a robot or a cache
      Dir moves[2]{};
      const int n = approach_moves(approach_path_, r.pos, r.origin, w_.rng, moves);
      for (int i = 0; i < n; ++i) {
        if (synchronous_) {
          const SyncMove m = sync_move(id, neighbour(r.pos, moves[i]));
          if (m == SyncMove::occupied) continue;
          if (m == SyncMove::lost) break;
        } else if (!w_.try_move_robot(id, moves[i])) {
          continue;
        }
        moved(r);
        return;
      }
      blocked(id, neighbour(r.pos, moves[0]));
      return;
    }
    const LocalView view = look(r);
    if (view.touches_structure()) {
      // reached the perimeter: start following it, and look at this very cell
      r.phase = r.carrying ? RobotPhase::follow : RobotPhase::seek;
      r.heading = algorithms::arrival_heading(view);
      r.perimeter_moves = 0;
      if (r.carrying)
        follow(id);
      else
        seek(id);
      return;
    }
    Dir moves[2]{};
    const int n = approach_moves(approach_path_, r.pos, r.origin, w_.rng, moves);
    for (int i = 0; i < n; ++i) {
      if (synchronous_) {
        const SyncMove m = sync_move(id, neighbour(r.pos, moves[i]));
        if (m == SyncMove::occupied) continue;
        if (m == SyncMove::lost) break;
        moved(r);
        return;
      }
      if (!free_in(view, moves[i])) continue;
      [[maybe_unused]] const bool moved_there = w_.try_move_robot(id, moves[i]);
      assert(moved_there);  // the view said the cell is free, and nothing has moved since
      moved(r);
      return;
    }
    blocked(id, neighbour(r.pos, moves[0]));
  }

  /// The algorithm's robot rule at the current perimeter cell, then one counter-clockwise move.
  void follow(RobotId id) {
    Robot& r = w_.robots[id.value];
    algorithms::RobotTurn turn{sc_, w_, r, id, look(r)};
    const LocalView& view = turn.view;
    switch (alg_.at_perimeter(turn)) {
      case Action::attach:
        begin_attach(id);
        return;
      case Action::wait:
        return;
      case Action::leave:
        leave(id);
        return;
      case Action::leave_to_remove:
        leave_to_remove(id);
        return;
      case Action::follow:
      case Action::remove:  // a builder holds a block: it cannot grip another
        break;
    }
    along_perimeter(id, view);
  }

  /// One counter-clockwise move along the perimeter from a view taken since nothing moved.
  [[gnu::always_inline]] void along_perimeter(RobotId id, const LocalView& view) {
    Robot& r = w_.robots[id.value];
    // the view is still the world around the robot: asking blocks moves nothing
    const Dir d = algorithms::perimeter_move(view, r.heading);
    if (synchronous_) {
      if (sync_move(id, neighbour(r.pos, d)) != SyncMove::moved) {
        blocked(id, neighbour(r.pos, d));
        return;
      }
    } else {
      if (!free_in(view, d)) {
        blocked(id, neighbour(r.pos, d));
        return;
      }
      [[maybe_unused]] const bool moved_there = w_.try_move_robot(id, d);
      assert(moved_there);  // the view said the cell is free, and nothing has moved since
    }
    r.heading = d;
    ++r.perimeter_moves;
    moved(r);
  }

  /// Disassembly (§7.1): an empty-handed robot at the perimeter; the algorithm decides whether
  /// to remove a block it touches.
  [[gnu::noinline]] void seek(RobotId id) {
    Robot& r = w_.robots[id.value];
    algorithms::RobotTurn turn{sc_, w_, r, id, look(r)};
    const LocalView& view = turn.view;
    if (!view.sees_block()) {
      // the blocks beside it were taken away: it heads for the marker's signal again from its
      // next turn (calling approach() here would make the two recursive, and approach() is the
      // hottest call of a construction run, which must stay inlined into the step)
      r.phase = RobotPhase::approach;
      r.origin = r.pos;
      return;
    }
    const auto* dis = disassembler();
    switch (dis != nullptr ? dis->at_perimeter_empty(turn) : Action::follow) {
      case Action::remove:
        begin_remove(id, turn.remove_dir);
        return;
      case Action::wait:
        return;
      case Action::leave:
      case Action::leave_to_remove:  // it is empty-handed already
        leave(id);
        return;
      case Action::follow:
      case Action::attach:  // nothing to attach
        break;
    }
    along_perimeter(id, view);
  }

  /// Grip the block beside the robot in direction `d`, if the world lets it.
  void begin_remove(RobotId id, Dir d) {
    Robot& r = w_.robots[id.value];
    const Cell c = neighbour(r.pos, d);
    const world::BlockId b = w_.block_at(c);
    if (w_.removal.size() < w_.block_cells().size()) w_.removal.resize(w_.block_cells().size());
    if (!b.valid() || !removal_legal(w_, c)) {
      ++w_.counters.refused_removals;  // the algorithm asked for what physics forbids
      along_perimeter(id, look(r));
      return;
    }
    // another robot holds it already: the robot feels that and moves on, as from a robot ahead
    if (w_.removal[b.value].gripped) {
      along_perimeter(id, look(r));
      return;
    }
    w_.removal[b.value].gripped = true;
    r.origin = c;  // no leg is under way while it removes
    r.phase = RobotPhase::removing;
    r.timer = sc_.params.attach_time - 1;
    if (r.timer <= 0) finish_or_defer(id);
  }

  [[gnu::noinline]] void finish_remove(RobotId id) {
    Robot& r = w_.robots[id.value];
    const Cell c = r.origin;
    const world::BlockId b = w_.block_at(c);
    assert(b.valid());
    w_.removal[b.value].gripped = false;
    // the world: it must still slide out; the algorithm: it must still be safe to take
    const auto* dis = disassembler();
    if (!removal_legal(w_, c) || (dis != nullptr && !dis->confirm_removal(sc_, w_, b))) {
      r.phase = RobotPhase::seek;
      return;
    }
    w_.remove_block(b);
    ++w_.counters.removals;
    w_.counters.last_remove_step = w_.step;
    if (const auto* blocks = block_rule()) blocks->on_removed(sc_, w_, b);
    notify_remove(obs_, sc_, w_, id, b, c);
    // carry it away: off the grid at once (L = 0), or to the nearest cache
    r.stuck = 0;
    r.wall_mode = false;
    if (w_.caches.empty()) {
      w_.lift_robot(id);
      r.carrying = false;
      r.phase = RobotPhase::outside;
      if (same_point_) w_.entry_angles[id.value] = kNoAngle;  // a new trip: a new point
      return;
    }
    r.carrying = true;
    r.phase = RobotPhase::returning;
    r.origin = r.pos;
    r.cache = nearest_cache(w_, r.pos);
  }

  /// Leave to come back empty-handed and take a repair's blocks away (§7.2).
  [[gnu::noinline]] void leave_to_remove(RobotId id) {
    w_.robots[id.value].switching = true;
    leave(id);
  }

  /// Give up (§4.1): leave the structure's vicinity and come back later from the circle, with
  /// the block in hand if it holds one.
  void leave(RobotId id) {
    Robot& r = w_.robots[id.value];
    w_.lift_robot(id);
    ++w_.counters.give_ups;
    r.phase = RobotPhase::outside;
    r.stuck = 0;
  }

  void begin_attach(RobotId id) {
    Robot& r = w_.robots[id.value];
    alg_.signal_attach(sc_, w_, r);
    r.phase = RobotPhase::attaching;
    r.timer = sc_.params.attach_time - 1;
    if (r.timer <= 0) finish_or_defer(id);
  }

  [[gnu::noinline]] void finish_attach(RobotId id) {
    Robot& r = w_.robots[id.value];
    const Cell c = r.pos;
    // a block that takes more than a step to slide in is pulled back when the blocks it would
    // touch refuse by now (also when the target has changed under it, docs/reuse.md)
    const bool fits = attachment_legal(w_, c);
    const auto* blocks = block_rule();
    if (fits && sc_.params.attach_time > 1 && blocks != nullptr && !blocks->still_accepts(sc_, w_, c)) {
      r.phase = RobotPhase::follow;
      return;
    }
    // the world enforces Fig. 2 and the target, whatever the algorithm decided
    if (!fits || !sc_.target.contains(c)) {
      ++w_.counters.refused_attachments;
      for (Observer* o : obs_) o->on_refused(sc_, w_, id, c);
      r.phase = RobotPhase::follow;
      return;
    }
    alg_.signal_attach(sc_, w_, r);
    w_.lift_robot(id);
    const world::BlockId b = w_.add_block(c);
    near_structure_ = w_.structure_bounds().grown(1);
    ++w_.counters.attachments;
    w_.counters.last_attach_step = w_.step;
    w_.counters.perimeter_moves_at_attach += r.perimeter_moves;
    if (blocks != nullptr) blocks->on_attached(sc_, w_, b);
    notify_attach(obs_, sc_, w_, id, c);
    leave_after_attach(id, c);
  }

  /// L = 0: fetch the next block at once and re-enter from the circle; with caches, step back
  /// off the new block and head for the nearest cache.
  [[gnu::noinline]] void leave_after_attach(RobotId id, Cell c) {
    Robot& r = w_.robots[id.value];
    r.stuck = 0;
    r.wall_mode = false;
    if (same_point_) w_.entry_angles[id.value] = kNoAngle;  // a new trip: a new point
    if (w_.caches.empty()) {
      r.carrying = true;
      r.phase = RobotPhase::outside;
      return;
    }
    r.carrying = false;
    r.phase = RobotPhase::outside;
    for (const Dir d : lattice::kAllDirs) {
      const Cell to = neighbour(c, d);
      if (!can_enter(to)) continue;
      w_.put_robot(id, to);
      take(to);
      r.origin = to;
      r.phase = RobotPhase::to_cache;
      r.cache = nearest_cache(w_, to);
      return;
    }
  }

  /// Head for the cache's signal; go round the structure when it is in the way (a Bug-style
  /// wall follow that leaves the wall once closer to the goal than where it met it).
  [[gnu::noinline]] void navigate_to_cache(RobotId id) {
    Robot& r = w_.robots[id.value];
    if (r.cache < 0) r.cache = nearest_cache(w_, r.pos);
    const Cell goal = w_.caches[static_cast<std::size_t>(r.cache)];
    const int dist = lattice::manhattan(r.pos, goal);
    if (dist <= 1) {
      r.phase = RobotPhase::picking;
      r.timer = sc_.params.pickup_time;
      r.wall_mode = false;
      r.origin = r.pos;
      if (r.timer <= 0) picked(id);
      return;
    }
    const LocalView view = look(r);
    Dir moves[2]{};
    const int n = greedy_moves(r.pos, r.wall_mode ? r.pos : r.origin, goal, moves);
    const bool may_leave_wall = !r.wall_mode || dist < r.wall_start_distance ||
                                r.wall_steps > 8 * (w_.structure_bounds().width() + w_.structure_bounds().height() + 4);
    if (may_leave_wall) {
      bool wall = false;
      for (int i = 0; i < n; ++i) {
        const Cell to = neighbour(r.pos, moves[i]);
        if (w_.has_block(to)) {
          wall = true;
          continue;
        }
        if (synchronous_ ? !free_at_start(to) : !free_cell(w_, to)) continue;
        if (taken(to)) {
          blocked(id, to);  // synchronous: another robot won the cell
          return;
        }
        if (r.wall_mode) r.origin = r.pos;
        r.wall_mode = false;
        w_.move_robot(id, to);
        take(to);
        moved(r);
        return;
      }
      if (!wall) {
        blocked(id, neighbour(r.pos, moves[0]));
        return;
      }
      if (!r.wall_mode) {
        r.wall_mode = true;
        r.wall_start_distance = dist;
        r.wall_steps = 0;
        r.heading = algorithms::arrival_heading(view);
      }
    }
    const Dir d = algorithms::perimeter_move(view, r.heading);
    const Cell to = neighbour(r.pos, d);
    if (!can_enter(to)) {
      blocked(id, to);
      return;
    }
    w_.move_robot(id, to);
    take(to);
    r.heading = d;
    ++r.wall_steps;
    moved(r);
  }

  /// The algorithm's capabilities (their getters' answers), through its own class when that
  /// class implements the interface, so that a final class's hooks are called directly.
  template <class Cap>
  [[nodiscard]] auto typed(const Cap* asked) const {
    if constexpr (std::is_base_of_v<Cap, A>)
      return asked != nullptr ? static_cast<const A*>(&alg_) : nullptr;
    else
      return asked;
  }
  [[nodiscard]] auto block_rule() const { return typed<BlockRule>(alg_.blocks()); }
  [[nodiscard]] auto disassembler() const { return typed<Disassembly>(alg_.disassembly()); }
  /// A repair wants robots setting out to come empty-handed (Repair::wants_removers).
  [[nodiscard]] bool wants_removers() const {
    const auto* repair = typed<Repair>(alg_.repair());
    return repair != nullptr && repair->wants_removers(w_);
  }

 public:
  /// The message phase of the step (BlockRule::deliver), for engine_step.
  void deliver() {
    if (const auto* blocks = block_rule()) blocks->deliver(sc_, w_);
  }

 private:
  const Scenario& sc_;
  const A& alg_;
  World& w_;
  std::span<Observer* const> obs_;
  /// The cells within one step of the structure's box: only there can a robot touch it.
  lattice::Box near_structure_;
  /// Robots sense the target's edge (the algorithm asks for it and the target is finite).
  bool sense_target_;
  /// No entry point to come back to (world::World::entry_angles).
  static constexpr double kNoAngle = std::numeric_limits<double>::quiet_NaN();
  /// A cell as one key (synchronous update).
  [[nodiscard]] static std::uint64_t key(Cell c) {
    return (std::uint64_t{static_cast<std::uint32_t>(c.x)} << 32) | std::uint64_t{static_cast<std::uint32_t>(c.y)};
  }
  /// Synchronous update: `c` held no block, cache or robot as the step began (blocks change
  /// only at its end).
  [[nodiscard]] bool free_at_start(Cell c) const {
    return !w_.has_block(c) && !w_.is_cache(c) && !sync_->start_robots.contains(key(c));
  }
  /// Synchronous update: a robot moved or entered into `c` this step (it won the cell).
  [[nodiscard]] bool taken(Cell c) const { return synchronous_ && sync_->taken.contains(key(c)); }
  void take(Cell c) {
    if (synchronous_) sync_->taken.insert(key(c));
  }
  /// A robot may step into `c` now: free (sequential), or free as the step began and not yet
  /// taken (synchronous).
  [[nodiscard]] bool can_enter(Cell c) const { return synchronous_ ? free_at_start(c) && !taken(c) : free_cell(w_, c); }
  /// Synchronous update: what a move decided from the step's starting state comes to.
  enum class SyncMove : std::uint8_t { moved, occupied, lost };
  SyncMove sync_move(RobotId id, Cell to) {
    if (!free_at_start(to)) return SyncMove::occupied;
    if (taken(to)) return SyncMove::lost;
    w_.move_robot(id, to);
    take(to);
    return SyncMove::moved;
  }
  /// An attachment or removal due now: made at once (sequential), or at the step's end
  /// (synchronous, finish_deferred).
  void finish_or_defer(RobotId id) {
    if (synchronous_) {
      sync_->deferred.push_back(id);
      return;
    }
    if (w_.robots[id.value].phase == RobotPhase::removing)
      finish_remove(id);
    else
      finish_attach(id);
  }

  world::ApproachPath approach_path_;
  world::GiveUpRule give_up_rule_;
  bool same_point_;
  bool synchronous_;
  SyncStep* sync_;
  double bounded_radius_ = -1.0;
};

}  // namespace engine_detail

/// How many turns ahead engine_step asks for the cells around a robot (and twice as many for
/// the robot's own memory).
inline constexpr std::uint32_t kPrefetchTurns = 8;

/// Advances the world by one step with algorithm `alg` (of class A; see the file comment).
template <class A>
void engine_step(const A& alg, const Scenario& sc, World& w, std::span<world::Observer* const> observers) {
  using engine_detail::StepRunner;
  using world::RobotId;
  // faults: robots due to leave, freeze or fail do so before anyone acts (their own stream)
  if (w.faults.robots) [[unlikely]]
    world::apply_robot_faults(sc, w);
  // blocks that fall silent, and those whose neighbours find out (their own stream)
  if (w.faults.blocks) [[unlikely]]
    world::apply_block_faults(sc, w);
  // the algorithm's memory beside each robot (zeroed when first made)
  const auto n = static_cast<std::uint32_t>(w.robots.size());
  const MemoryLayout memory = alg.robot_memory();
  if (w.memory.robots() != n || w.memory.size() != memory.size) [[unlikely]]
    w.memory.fit(n, memory.size, memory.align);
  // sense, decide, resolve, apply: the robots act one at a time in a fresh random order
  thread_local std::vector<std::uint32_t> order;
  order.resize(n);
  for (std::uint32_t i = 0; i < n; ++i) order[i] = i;
  for (std::uint32_t i = n; i > 1; --i) std::swap(order[i - 1], order[w.rng.below(i)]);
  // the synchronous update's bookkeeping, its storage kept from step to step
  thread_local engine_detail::SyncStep sync;
  engine_detail::SyncStep* sync_step = nullptr;
  if (w.rules.update_order == world::UpdateOrder::synchronous) {
    sync.clear();
    sync_step = &sync;
  }
  StepRunner<A> runner(sc, alg, w, observers, sync_step);
  // robots taken in random order miss the processor's caches once there are many of them: ask
  // for a robot's memory a few turns ahead, and for the cells around it a few turns after that
  // (hints only, which change nothing; docs/performance.md, "Worlds of ten million blocks")
  const auto prefetch = [&w, n](std::uint32_t k) {
    if (k + 2 * kPrefetchTurns < n) w.prefetch_robot(RobotId{order[k + 2 * kPrefetchTurns]});
    if (k + kPrefetchTurns < n) w.prefetch_surroundings(RobotId{order[k + kPrefetchTurns]});
  };
  if (!sc.disassemble) {
    const std::int64_t goal = sc.goal_blocks();
    for (std::uint32_t k = 0; k < n; ++k) {
      if (static_cast<std::int64_t>(w.block_count()) >= goal && !w.repairing()) break;  // complete(sc, w)
      prefetch(k);
      runner.act(RobotId{order[k]});
    }
  } else {
    for (std::uint32_t k = 0; k < n; ++k) {
      if (w.block_count() == 0) break;  // complete(sc, w)
      prefetch(k);
      runner.act(RobotId{order[k]});
    }
  }
  // synchronous update: the attachments and removals due this step, at its end
  runner.finish_deferred();
  // deliver the block-to-block messages due this step
  runner.deliver();
  // the stall clock runs only while nothing is attached and nothing is in flight
  if (w.counters.last_attach_step == w.step || w.counters.last_remove_step == w.step)
    w.counters.quiet_steps = 0;
  else if (w.messages.empty() && w.immediate.empty() && w.faults.held.empty() &&
           (w.repairs.pending.empty() ||
            w.repairs.pending.front().step <= w.step) &&            // not waiting for a repair's step
           (w.reuse.next_step < 0 || w.reuse.next_step <= w.step))  // nor for a then_shape's
    ++w.counters.quiet_steps;
  // record
  ++w.step;
  for (world::Observer* o : observers) o->on_step(sc, w);
}

}  // namespace swarmbuild::algorithms
