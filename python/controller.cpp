#include "controller.hpp"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <bit>
#include <cstring>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

#include "instance.hpp"
#include "swarmbuild/algorithms/baseline.hpp"
#include "swarmbuild/algorithms/communicative.hpp"
#include "swarmbuild/algorithms/engine.hpp"
#include "swarmbuild/algorithms/parameters.hpp"
#include "swarmbuild/algorithms/perimeter.hpp"
#include "swarmbuild/algorithms/registry.hpp"
#include "swarmbuild/world/rng.hpp"

namespace swarmbuild::python {

using algorithms::Action;
using algorithms::LocalView;
using lattice::Cell;
using lattice::Dir;
using world::Scenario;
using world::World;

namespace rule_detail {

// --- what a rule senses --------------------------------------------------------------------

/// The senses a rule may leave out (swarmbuild.rule(senses=...)); blocks it always senses.
enum Sense : unsigned { kSenseRobots = 1, kSenseFence = 2, kSenseAnswers = 4, kSenseAll = 7 };

/// The answer codes of Views.answers (swarmbuild.Answer); kNone: no block on that side.
enum AnswerCode : std::int8_t { kNone = 0, kYes = 1, kNo = 2, kWait = 3, kUnasked = 4 };
const char* const kAnswerNames[5] = {"", "yes", "no", "wait", "unasked"};
const char* const kSideNames[4] = {"east", "north", "west", "south"};

/// The action codes a rule returns (swarmbuild.Action), in this order.
const Action kActions[5] = {Action::follow, Action::attach, Action::wait, Action::leave, Action::leave_to_remove};
const char* const kActionNames[5] = {"follow", "attach", "wait", "leave", "leave_to_remove"};

/// A Python rule's robot memory: this header (zeroed by the engine with the rest, so `live` says
/// whether the robot's dict is this trip's), then the fields the rule declares.
struct Header {
  std::uint8_t live;       ///< the robot's memory dict belongs to this trip
  std::uint8_t signalled;  ///< §4.1's signal reached it since its last turn
  std::uint8_t pad[6];
};
constexpr std::size_t kHeader = sizeof(Header);

/// Everything a rule's decision may depend on at one robot's turn, but its memory.
struct Inputs {
  std::uint32_t id = 0;
  Cell pos{};
  Dir heading = Dir::east;
  std::int64_t moves = 0;
  bool carrying = false;
  bool in_target = false;
  bool signalled = false;
  bool switch_role = false;  ///< the blocks ask this builder to take blocks away (§7.2)
  LocalView view;
  std::int8_t answers[4] = {kNone, kNone, kNone, kNone};
};

/// The same inputs as far as a rule with `senses` can tell.
bool same_inputs(const Inputs& a, const Inputs& b, unsigned senses) {
  if (a.id != b.id || a.pos != b.pos || a.heading != b.heading || a.moves != b.moves || a.carrying != b.carrying ||
      a.in_target != b.in_target || a.signalled != b.signalled || a.switch_role != b.switch_role)
    return false;
  for (int oy = -1; oy <= 1; ++oy)
    for (int ox = -1; ox <= 1; ++ox) {
      if (a.view.block(ox, oy) != b.view.block(ox, oy)) return false;
      if ((senses & kSenseRobots) != 0 && a.view.robot(ox, oy) != b.view.robot(ox, oy)) return false;
      if ((senses & kSenseFence) != 0 && a.view.fenced_out(ox, oy) != b.view.fenced_out(ox, oy)) return false;
    }
  if ((senses & kSenseAnswers) != 0)
    for (int i = 0; i < 4; ++i)
      if (a.answers[i] != b.answers[i]) return false;
  return true;
}

std::int8_t answer_code(algorithms::communicative::Answer a) {
  using algorithms::communicative::Answer;
  switch (a) {
    case Answer::yes:
      return kYes;
    case Answer::no:
      return kNo;
    case Answer::wait:
      return kWait;
    case Answer::consult:
      break;
  }
  return kUnasked;
}

/// A number in [0, 1) of the run's seed, the robot and the step alone: the same in both forms
/// of a rule and whatever else draws random numbers.
double turn_random(std::uint64_t seed, std::uint32_t id, std::int64_t step) {
  std::uint64_t s = seed ^ (0x9E3779B97F4A7C15ULL * (std::uint64_t{id} + 1));
  std::uint64_t t = world::splitmix64(s) ^ static_cast<std::uint64_t>(step);
  return static_cast<double>(world::splitmix64(t) >> 11) * 0x1.0p-53;
}

/// A 3x3 numpy bool array of `has(ox, oy)`, north row first, west column first.
template <class F>
void fill3(bool* out, F&& has) {
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out[3 * r + c] = has(c - 1, 1 - r);
}

class PythonRule;
class Speculation;

}  // namespace rule_detail

// --- a rule bound to a World ---------------------------------------------------------------

using namespace rule_detail;

class RuleContext {
 public:
  py::object function;
  bool batched = false;
  std::shared_ptr<PythonRule> rule;
  std::string name;
  py::object dtype;                  ///< the declared memory's numpy dtype, or None (a dict a robot)
  py::object views_type;             ///< swarmbuild.Views
  py::object asarray;                ///< numpy.asarray
  py::object object_new;             ///< object.__new__
  py::array record;                  ///< a per-robot form's memory: one record, reused at every turn
  py::object record_view;            ///< and the numpy.record over it that view.memory gives
  py::dict params;                   ///< the rule's parameters as view.params gives them (made at the first turn)
  world::AlgorithmParams params_of;  ///< the run's values `params` was made of
  bool params_made = false;
  // what it keeps between turns, for the world it last stepped
  const World* world = nullptr;
  std::vector<py::object> dicts;  ///< each robot's memory dict (Header::live says it is current)
  // the batched form's guesses for this step (Speculation)
  std::int64_t guess_step = -1;
  struct Guess {
    bool made = false;
    Action action = Action::follow;
    Inputs in;
  };
  std::vector<Guess> guesses;
  std::vector<std::byte> memory_in;   ///< each guessed robot's record as it was given
  std::vector<std::byte> memory_out;  ///< and as the rule left it
  std::shared_ptr<void> declaration;  ///< what swarmbuild.rule declared (rule_detail::Declaration)
  ~RuleContext();
};

namespace rule_detail {

thread_local RuleContext* t_rule = nullptr;
std::vector<std::shared_ptr<RuleContext>> g_process_rules;  // written with the GIL held, before any step

/// An owned row of a Python rule's parameter table.
struct OwnedParam {
  std::string key, default_text, unit, help;
  world::ParamKind kind = world::ParamKind::real;
  double lowest = 0.0, highest = 0.0;
};

class PythonRule final : public algorithms::Algorithm, public algorithms::BlockRule, public algorithms::LocalSites {
 public:
  PythonRule(std::string registered, const std::string& rule, const algorithms::Algorithm& base)
      : base_(&base),
        name_(std::move(registered)),
        description_("A robot rule written in Python (" + rule + ") with the blocks of " + std::string(base.name())) {}

  [[nodiscard]] std::string_view name() const override { return name_; }
  [[nodiscard]] std::string_view description() const override { return description_; }
  [[nodiscard]] std::span<const world::ParamInfo> parameters() const override { return infos_; }
  [[nodiscard]] algorithms::MemoryLayout robot_memory() const override { return {kHeader + record_size_, 8}; }
  [[nodiscard]] bool senses_target() const override { return base_->senses_target(); }
  [[nodiscard]] bool builds_shapes() const override { return base_->builds_shapes(); }
  // a rule in Python makes no promise about Fig. 2 or the rows: only physics is checked
  [[nodiscard]] bool keeps_construction_invariants() const override { return false; }

  [[nodiscard]] Action at_perimeter(algorithms::RobotTurn& turn) const override;
  /// §4.1's signal, whatever the base: each robot following the perimeter within two cells
  /// finds view.signalled at its next turn (Algorithm 1's robots forget their left corner).
  void signal_attach(const Scenario& /*sc*/, World& w, const world::Robot& robot) const override {
    for (std::uint32_t i = 0; i < w.robots.size(); ++i) {
      const world::Robot& o = w.robots[i];
      if (&o != &robot && o.phase == world::RobotPhase::follow && lattice::manhattan(o.pos, robot.pos) <= 2)
        reinterpret_cast<Header*>(w.memory.of(i))->signalled = 1;
    }
  }
  void step(const Scenario& sc, World& w, std::span<world::Observer* const> observers) const override;

  [[nodiscard]] std::vector<Cell> sites(const Scenario& sc, const World& w) const override {
    return base_->sites(sc, w);
  }
  [[nodiscard]] bool may_progress(const Scenario& sc, const World& w) const override {
    return base_->may_progress(sc, w);
  }

  // the base's capabilities
  [[nodiscard]] const algorithms::BlockRule* blocks() const override {
    return base_->blocks() != nullptr ? this : nullptr;
  }
  [[nodiscard]] const algorithms::Disassembly* disassembly() const override { return base_->disassembly(); }
  [[nodiscard]] const algorithms::Repair* repair() const override { return base_->repair(); }
  [[nodiscard]] const algorithms::Reuse* reuse() const override { return base_->reuse(); }
  [[nodiscard]] const algorithms::LocalSites* local_sites() const override {
    return base_->local_sites() != nullptr ? this : nullptr;
  }
  [[nodiscard]] bool is_site(const Scenario& sc, const World& w, Cell c) const override {
    return base_->local_sites()->is_site(sc, w, c);
  }
  [[nodiscard]] bool has_side_states() const override { return base_->blocks()->has_side_states(); }
  void on_attached(const Scenario& sc, World& w, world::BlockId b) const override {
    base_->blocks()->on_attached(sc, w, b);
  }
  void on_removed(const Scenario& sc, World& w, world::BlockId b) const override {
    base_->blocks()->on_removed(sc, w, b);
  }
  void deliver(const Scenario& sc, World& w) const override { base_->blocks()->deliver(sc, w); }
  [[nodiscard]] bool still_accepts(const Scenario& sc, const World& w, Cell c) const override {
    return base_->blocks()->still_accepts(sc, w, c);
  }
  [[nodiscard]] bool confirm_site(const Scenario& sc, World& w, Cell site) const override {
    return base_->blocks()->confirm_site(sc, w, site);
  }

  /// The robot's inputs at its turn (`ask`: the blocks are asked, as Algorithm 2's robots ask,
  /// which may start a row consultation; otherwise what they would say now, untouched).
  [[nodiscard]] Inputs inputs(const Scenario& sc, World& w, std::uint32_t id, const LocalView& view, Dir heading,
                              std::int64_t moves, bool ask) const;

  // the declarations, fixed once registered
  const algorithms::Algorithm* base_;
  std::size_t record_size_ = 0;
  unsigned senses_ = kSenseAll;
  std::vector<OwnedParam> params_;
  std::vector<world::ParamInfo> infos_;

  [[nodiscard]] bool asks_blocks() const { return algorithms::has_side_states(*base_); }

 private:
  std::string name_;
  std::string description_;
};

/// The context of the rule stepping on this thread, checked to be `rule`'s.
RuleContext& current(const PythonRule& rule) {
  RuleContext* ctx = t_rule;
  if (ctx == nullptr)
    for (const auto& c : g_process_rules)
      if (c->rule.get() == &rule) ctx = c.get();
  if (ctx == nullptr || ctx->rule.get() != &rule)
    throw std::invalid_argument(
        "algorithm " + std::string(rule.name()) +
        ": a rule written in Python runs from Python only: swarmbuild.World(..., controller=f)");
  return *ctx;
}

Inputs PythonRule::inputs(const Scenario& sc, World& w, std::uint32_t id, const LocalView& view, Dir heading,
                          std::int64_t moves, bool ask) const {
  const world::Robot& r = w.robots[id];
  Inputs in;
  in.id = id;
  in.pos = r.pos;
  in.heading = heading;
  in.moves = moves;
  in.carrying = r.carrying;
  in.in_target = sc.target.contains(r.pos);
  in.view = view;
  in.signalled = reinterpret_cast<const Header*>(w.memory.of(id))->signalled != 0;
  if (!asks_blocks()) return in;
  // the blocks' side of the conversation (no Python is needed for it), as Algorithm 2's robots
  // ask: a block that refuses at once settles it, and the others are not asked
  using algorithms::communicative::Answer;
  world::BlockId touching[4];
  world::BlockId touched[4];
  int n = 0;
  for (unsigned m = view.side_blocks(); m != 0; m &= m - 1) {
    const int i = std::countr_zero(m);
    touching[i] = w.block_at(lattice::neighbour(r.pos, lattice::dir_from_index(i)));
    touched[n++] = touching[i];
  }
  // a repair's (or a reuse's) call for removers first, as Algorithm 2's robots hear it: it draws
  // a random number, so only at the robot's turn (a guess supposes no call); the blocks are then
  // not asked
  if (ask && n > 0) {
    algorithms::RobotTurn turn{sc, w, r, world::RobotId{id}, view};
    in.switch_role = algorithms::communicative::builder_switches_role(turn, touched, n);
    if (in.switch_role) return in;
  }
  bool refused = !in.in_target;
  for (unsigned m = view.side_blocks(); m != 0; m &= m - 1) {
    const int i = std::countr_zero(m);
    const Dir d = lattice::dir_from_index(i);
    const Answer a =
        in.in_target ? algorithms::communicative::peek_in_target(w, touching[i], lattice::opposite(d)) : Answer::no;
    in.answers[i] = answer_code(a);
    refused = refused || a == Answer::no;
  }
  if (refused) return in;
  for (unsigned m = view.side_blocks(); m != 0; m &= m - 1) {
    const int i = std::countr_zero(m);
    const Dir side = lattice::opposite(lattice::dir_from_index(i));
    if (ask) {
      in.answers[i] = answer_code(algorithms::communicative::answer(sc, w, touching[i], side));
    } else {
      // asking would start a consultation: the answer is then "wait" unless it ends at once
      const Answer a = algorithms::communicative::peek(sc, w, touching[i], side);
      in.answers[i] = a == Answer::consult ? std::int8_t{kWait} : answer_code(a);
    }
  }
  return in;
}

// --- calling the rule ------------------------------------------------------------------------

/// What a robot at the perimeter, holding a block, senses: a per-robot rule's argument.
struct View {
  Inputs in;
  std::int64_t step = 0;
  double random = 0.0;
  unsigned senses = kSenseAll;
  bool asks = false;
  py::object memory;
  py::dict params;
};

/// Ctrl-C felt inside a rule's own code on this thread, to be raised between two steps.
thread_local bool t_rule_interrupted = false;

/// Calls the rule with `arg`. A KeyboardInterrupt raised in its code (Python runs signal handlers
/// there) is taken to the step's end: the call is made again (`redo` first puts back what the
/// interrupted call may have changed), the step finishes, and the World raises it between two
/// steps (take_rule_interrupt). A second one before then propagates.
template <class Make, class Redo>
py::object call_rule(RuleContext& ctx, Make&& make_arg, Redo&& redo) {
  try {
    return ctx.function(make_arg());
  } catch (py::error_already_set& e) {
    if (!e.matches(PyExc_KeyboardInterrupt) || t_rule_interrupted) throw;
    t_rule_interrupted = true;
  }
  redo();
  return ctx.function(make_arg());
}

/// The rule's parameters, as view.params gives them: {KEY: value} of the run (held or default).
py::dict rule_params(RuleContext& ctx, const Scenario& sc) {
  // a sweep's runs each have their own scenario: the values decide, not where they live
  if (ctx.params_made && ctx.params_of == sc.params.algorithm_params) return ctx.params;
  py::dict d;
  for (const world::ParamInfo& p : ctx.rule->infos_) {
    const world::ParamValue v = algorithms::algorithm_param_value(*ctx.rule, sc.params, p);
    std::visit([&](const auto& x) { d[py::str(std::string(p.name))] = py::cast(x); }, v);
  }
  ctx.params = d;
  ctx.params_of = sc.params.algorithm_params;
  ctx.params_made = true;
  return d;
}

Action action_of(py::handle result, const char* who) {
  if (py::isinstance<py::str>(result)) {
    const std::string s = result.cast<std::string>();
    for (int i = 0; i < 5; ++i)
      if (s == kActionNames[i]) return kActions[i];
  } else if (py::isinstance<py::int_>(result) || py::hasattr(result, "__index__")) {
    const auto code = py::int_(py::reinterpret_borrow<py::object>(result)).cast<long long>();
    if (code >= 0 && code < 5 && !py::isinstance<py::bool_>(result)) return kActions[code];
  }
  throw py::value_error(std::string(who) + ": returned " + py::repr(result).cast<std::string>() +
                        "; expected 'attach', 'follow', 'wait', 'leave' or 'leave_to_remove' (or swarmbuild.Action)");
}

/// The robot's memory dict for this trip.
py::object memory_dict(RuleContext& ctx, const World& w, std::uint32_t id, Header& h) {
  if (ctx.world != &w || ctx.dicts.size() != w.robots.size()) {
    ctx.dicts.assign(w.robots.size(), py::none());
    ctx.world = &w;
  }
  if (h.live == 0 || ctx.dicts[id].is_none()) {
    ctx.dicts[id] = py::dict();
    h.live = 1;
  }
  return ctx.dicts[id];
}

/// The per-robot form: one call of the rule with the robot's View.
Action call_one(RuleContext& ctx, const Scenario& sc, World& w, const Inputs& in) {
  py::gil_scoped_acquire gil;
  std::byte* mem = w.memory.of(in.id);
  auto& h = *reinterpret_cast<Header*>(mem);
  View v;
  v.in = in;
  v.step = w.step;
  v.random = turn_random(sc.params.seed, in.id, w.step);
  v.senses = ctx.rule->senses_;
  v.asks = ctx.rule->asks_blocks();
  v.params = rule_params(ctx, sc);
  if (ctx.dtype.is_none()) {
    v.memory = memory_dict(ctx, w, in.id, h);
  } else {
    std::memcpy(ctx.record.mutable_data(), mem + kHeader, ctx.rule->record_size_);
    v.memory = ctx.record_view;
  }
  const py::object arg = py::cast(std::move(v));
  const py::object result = call_rule(
      ctx, [&] { return arg; },
      [&] {
        if (!ctx.dtype.is_none()) std::memcpy(ctx.record.mutable_data(), mem + kHeader, ctx.rule->record_size_);
      });
  const Action a = action_of(result, "controller");
  if (!ctx.dtype.is_none()) std::memcpy(mem + kHeader, ctx.record.data(), ctx.rule->record_size_);
  h.signalled = 0;
  return a;
}

template <class T>
py::array_t<T> column(std::size_t n) {
  return py::array_t<T>(static_cast<py::ssize_t>(n));
}

/// The 9 cells of a view as bits, bit 3 * (1 - oy) + (1 + ox) for offset (ox, oy): the flat
/// index of the 3x3 arrays (north row first, west column first).
template <class F>
std::uint16_t bits9(F&& has) {
  std::uint16_t b = 0;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      if (has(c - 1, 1 - r)) b = static_cast<std::uint16_t>(b | (1U << (3 * r + c)));
  return b;
}

/// The batched form: one call of the rule with the Views of robots `ins` (their memory records
/// from `records`, written back there); returns their actions.
std::vector<Action> call_batch(RuleContext& ctx, const Scenario& sc, const World& w, const std::vector<Inputs>& ins,
                               std::byte* records, std::size_t stride) {
  py::gil_scoped_acquire gil;
  const std::size_t n = ins.size();
  const PythonRule& rule = *ctx.rule;
  const bool asks = rule.asks_blocks();
  auto id = column<std::int64_t>(n), x = column<std::int64_t>(n), y = column<std::int64_t>(n);
  auto heading = column<std::int8_t>(n);
  auto moves = column<std::int64_t>(n);
  auto carrying = column<bool>(n), at_structure = column<bool>(n), attachable = column<bool>(n);
  auto signalled = column<bool>(n);
  auto switch_role = column<bool>(n);
  auto random = column<double>(n);
  auto block_bits = column<std::uint16_t>(n), robot_bits = column<std::uint16_t>(n);
  auto fence_bits = column<std::uint16_t>(n);
  py::array_t<std::int8_t> answers({static_cast<py::ssize_t>(n), py::ssize_t{4}});
  for (std::size_t k = 0; k < n; ++k) {
    const Inputs& in = ins[k];
    id.mutable_data()[k] = in.id;
    x.mutable_data()[k] = in.pos.x;
    y.mutable_data()[k] = in.pos.y;
    heading.mutable_data()[k] = static_cast<std::int8_t>(lattice::index(in.heading));
    moves.mutable_data()[k] = in.moves;
    carrying.mutable_data()[k] = in.carrying;
    at_structure.mutable_data()[k] = in.view.touches_structure();
    attachable.mutable_data()[k] = in.in_target && algorithms::baseline::attachable(in.view);
    signalled.mutable_data()[k] = in.signalled;
    switch_role.mutable_data()[k] = in.switch_role;
    random.mutable_data()[k] = turn_random(sc.params.seed, in.id, w.step);
    block_bits.mutable_data()[k] = bits9([&](int ox, int oy) { return in.view.block(ox, oy); });
    robot_bits.mutable_data()[k] = bits9([&](int ox, int oy) { return (ox != 0 || oy != 0) && in.view.robot(ox, oy); });
    fence_bits.mutable_data()[k] = bits9([&](int ox, int oy) { return in.view.fenced_out(ox, oy); });
    for (int i = 0; i < 4; ++i) answers.mutable_data()[4 * k + i] = in.answers[i];
  }
  py::dict v;
  v["id"] = id;
  v["x"] = x;
  v["y"] = y;
  v["heading"] = heading;
  v["moves"] = moves;
  v["step"] = w.step;
  v["carrying"] = carrying;
  v["at_structure"] = at_structure;
  v["attachable"] = attachable;
  v["signalled"] = signalled;
  if (asks) v["switch_role"] = switch_role;
  v["random"] = random;
  v["block_bits"] = block_bits;
  if ((rule.senses_ & kSenseRobots) != 0) v["robot_bits"] = robot_bits;
  if ((rule.senses_ & kSenseFence) != 0) v["fence_bits"] = fence_bits;
  if ((rule.senses_ & kSenseAnswers) != 0 && asks) v["answers"] = answers;
  v["params"] = rule_params(ctx, sc);
  py::array memory;
  if (!ctx.dtype.is_none()) {
    memory = py::array(py::dtype::from_args(ctx.dtype), std::vector<py::ssize_t>{static_cast<py::ssize_t>(n)});
    auto* out = static_cast<std::byte*>(memory.mutable_data());
    for (std::size_t k = 0; k < n; ++k)
      std::memcpy(out + k * rule.record_size_, records + k * stride, rule.record_size_);
    v["memory"] = memory;
  } else {
    v["memory"] = py::none();
  }
  const py::object result = call_rule(
      ctx,
      [&] {
        // a Views whose attributes are the dict itself: no keywords packed, no __init__ run
        py::object views = ctx.object_new(ctx.views_type);
        views.attr("__dict__") = v;
        return views;
      },
      [&] {
        if (ctx.dtype.is_none()) return;
        auto* again = static_cast<std::byte*>(memory.mutable_data());
        for (std::size_t k = 0; k < n; ++k)
          std::memcpy(again + k * rule.record_size_, records + k * stride, rule.record_size_);
      });
  // actions: an array (or sequence) of n codes, names or booleans (True: attach, False: follow)
  const py::array got = ctx.asarray(result);
  if (got.ndim() != 1 || static_cast<std::size_t>(got.shape(0)) != n)
    throw py::value_error("controller: a batched rule returns one action a robot (" + std::to_string(n) + "), not " +
                          py::repr(result).cast<std::string>());
  std::vector<Action> actions(n);
  const char kind = got.dtype().kind();
  if (kind == 'b') {
    const auto b = got.cast<py::array_t<bool, py::array::c_style | py::array::forcecast>>();
    for (std::size_t k = 0; k < n; ++k) actions[k] = b.data()[k] ? Action::attach : Action::follow;
  } else if (kind == 'i' || kind == 'u') {
    const auto c = got.cast<py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>>();
    for (std::size_t k = 0; k < n; ++k) {
      const std::int64_t code = c.data()[k];
      if (code < 0 || code > 4)
        throw py::value_error("controller: returned action code " + std::to_string(code) +
                              "; expected 0..4 (swarmbuild.Action)");
      actions[k] = kActions[code];
    }
  } else {
    for (std::size_t k = 0; k < n; ++k) actions[k] = action_of(got[py::int_(k)], "controller");
  }
  if (!ctx.dtype.is_none()) {
    const auto* in = static_cast<const std::byte*>(memory.data());
    for (std::size_t k = 0; k < n; ++k)
      std::memcpy(records + k * stride, in + k * rule.record_size_, rule.record_size_);
  }
  return actions;
}

Action PythonRule::at_perimeter(algorithms::RobotTurn& turn) const {
  RuleContext& ctx = current(*this);
  World& w = turn.world;
  const Inputs in =
      inputs(turn.scenario, w, turn.id.value, turn.view, turn.robot.heading, turn.robot.perimeter_moves, true);
  if (!ctx.batched) return call_one(ctx, turn.scenario, w, in);
  std::byte* mem = w.memory.of(in.id);
  auto& h = *reinterpret_cast<Header*>(mem);
  // the guess made for it as the step began holds when nothing it senses has changed since
  if (ctx.guess_step == w.step && ctx.world == &w && in.id < ctx.guesses.size()) {
    const RuleContext::Guess& g = ctx.guesses[in.id];
    const std::size_t off = std::size_t{in.id} * record_size_;
    if (g.made && same_inputs(g.in, in, senses_) &&
        (record_size_ == 0 || std::memcmp(mem + kHeader, ctx.memory_in.data() + off, record_size_) == 0)) {
      if (record_size_ != 0) std::memcpy(mem + kHeader, ctx.memory_out.data() + off, record_size_);
      h.signalled = 0;
      return g.action;
    }
  }
  const Action a = call_batch(ctx, turn.scenario, w, {in}, mem + kHeader, 0)[0];
  h.signalled = 0;
  return a;
}

void PythonRule::step(const Scenario& sc, World& w, std::span<world::Observer* const> observers) const {
  RuleContext* ctx = t_rule;
  if (ctx == nullptr)
    for (const auto& c : g_process_rules)
      if (c->rule.get() == this) ctx = c.get();
  if (ctx != nullptr && ctx->rule.get() == this && ctx->batched) {
    // the robots that will decide this step, and what they would sense now: one call guesses
    // every decision, and each robot's turn checks its guess
    const auto n = static_cast<std::uint32_t>(w.robots.size());
    const algorithms::MemoryLayout layout = robot_memory();
    if (w.memory.robots() != n || w.memory.size() != layout.size) w.memory.fit(n, layout.size, layout.align);
    const bool sense = senses_target() && sc.target.bounded();
    std::vector<Inputs> ins;
    for (std::uint32_t i = 0; i < n; ++i) {
      const world::Robot& r = w.robots[i];
      if (!r.on_grid || !r.carrying) continue;
      const LocalView view = algorithms::look(sc, w, r, sense);
      if (r.phase == world::RobotPhase::follow)
        ins.push_back(inputs(sc, w, i, view, r.heading, r.perimeter_moves, false));
      else if (r.phase == world::RobotPhase::approach && view.touches_structure())
        ins.push_back(inputs(sc, w, i, view, algorithms::arrival_heading(view), 0, false));
    }
    ctx->guess_step = w.step;
    ctx->world = &w;
    ctx->guesses.assign(n, {});
    ctx->memory_in.resize(std::size_t{n} * record_size_);
    ctx->memory_out.resize(std::size_t{n} * record_size_);
    if (!ins.empty()) {
      // the records, packed, in the order of `ins`
      std::vector<std::byte> packed(ins.size() * record_size_);
      for (std::size_t k = 0; k < ins.size(); ++k)
        if (record_size_ != 0)
          std::memcpy(packed.data() + k * record_size_, w.memory.of(ins[k].id) + kHeader, record_size_);
      const std::vector<Action> actions = call_batch(*ctx, sc, w, ins, packed.data(), record_size_);
      for (std::size_t k = 0; k < ins.size(); ++k) {
        const std::uint32_t id = ins[k].id;
        ctx->guesses[id] = {true, actions[k], ins[k]};
        if (record_size_ == 0) continue;
        std::memcpy(ctx->memory_in.data() + std::size_t{id} * record_size_, w.memory.of(id) + kHeader, record_size_);
        std::memcpy(ctx->memory_out.data() + std::size_t{id} * record_size_, packed.data() + k * record_size_,
                    record_size_);
      }
    }
  }
  algorithms::engine_step(*this, sc, w, observers);
}

// --- the registered rules --------------------------------------------------------------------

/// "python" and "python-communicative": names a World's algorithm may take beside a controller.
class LegacyName final : public algorithms::Algorithm {
 public:
  LegacyName(const char* name, const char* base) : name_(name), base_(algorithms::algorithm_named(base)) {}
  [[nodiscard]] std::string_view name() const override { return name_; }
  [[nodiscard]] std::string_view description() const override {
    return name_ == std::string_view(kPythonAlgorithm)
               ? "A robot rule in Python with blocks that say nothing (swarmbuild.World(controller=f))"
               : "A robot rule in Python with Algorithm 2's blocks (swarmbuild.World(controller=f))";
  }
  [[nodiscard]] Action at_perimeter(algorithms::RobotTurn& /*turn*/) const override {
    throw std::invalid_argument("algorithm " + std::string(name_) +
                                ": needs a Python controller: use swarmbuild.World(..., controller=f)");
  }
  [[nodiscard]] std::vector<Cell> sites(const Scenario& sc, const World& w) const override {
    return base_.sites(sc, w);
  }

 private:
  const char* name_;
  const algorithms::Algorithm& base_;
};

/// A declared parameter's kind from its default's Python type.
world::ParamKind kind_of(py::handle v) {
  if (py::isinstance<py::bool_>(v)) return world::ParamKind::boolean;
  if (py::isinstance<py::int_>(v)) return world::ParamKind::integer;
  if (py::isinstance<py::float_>(v)) return world::ParamKind::real;
  if (py::isinstance<py::str>(v)) return world::ParamKind::text;
  throw py::value_error("swarmbuild.rule: a parameter's default is a number, a boolean or text, not " +
                        py::repr(v).cast<std::string>());
}

std::string default_text(py::handle v, world::ParamKind kind) {
  switch (kind) {
    case world::ParamKind::boolean:
      return v.cast<bool>() ? "true" : "false";
    case world::ParamKind::text:
      return v.cast<std::string>();
    case world::ParamKind::real:
      return py::repr(v).cast<std::string>();
    default:
      return py::str(v).cast<std::string>();
  }
}

/// The declaration swarmbuild.rule() left on the function (its `_swarmbuild_rule` dict), or
/// the defaults: the function's name, a dict of memory, no parameters, every sense.
struct Declaration {
  std::string name;
  py::object dtype = py::none();
  std::size_t record_size = 0;
  unsigned senses = kSenseAll;
  std::vector<OwnedParam> params;
};

Declaration declaration_of(py::handle f) {
  Declaration d;
  const py::object decl = py::getattr(f, "_swarmbuild_rule", py::none());
  if (decl.is_none()) {
    std::string n = py::str(py::getattr(f, "__name__", py::str("rule"))).cast<std::string>();
    for (char& c : n)
      if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-') c = '_';
    while (!n.empty() && n.front() == '_') n.erase(0, 1);
    while (!n.empty() && n.back() == '_') n.pop_back();
    d.name = n.empty() ? "rule" : n;
    return d;
  }
  const py::dict decl_dict = decl.cast<py::dict>();
  d.name = decl_dict["name"].cast<std::string>();
  if (!decl_dict["memory"].is_none()) {
    d.dtype = decl_dict["memory"];
    d.record_size = d.dtype.attr("itemsize").cast<std::size_t>();
  }
  d.senses = 0;
  for (const py::handle s : decl_dict["senses"]) {
    const std::string sense = s.cast<std::string>();
    if (sense == "robots") d.senses |= kSenseRobots;
    if (sense == "fence") d.senses |= kSenseFence;
    if (sense == "answers") d.senses |= kSenseAnswers;
  }
  for (const py::handle p : decl_dict["params"]) {
    const py::dict row = p.cast<py::dict>();
    OwnedParam o;
    o.key = row["key"].cast<std::string>();
    o.kind = kind_of(row["default"]);
    o.default_text = default_text(row["default"], o.kind);
    if (!row["range"].is_none()) {
      o.lowest = row["range"][py::int_(0)].cast<double>();
      o.highest = row["range"][py::int_(1)].cast<double>();
    }
    o.help = row["help"].cast<std::string>();
    o.unit = row["unit"].cast<std::string>();
    d.params.push_back(std::move(o));
  }
  return d;
}

/// The declaration as text, to tell two apart.
std::string signature(const Declaration& d, std::string_view base) {
  std::string out = std::string(base) + "|" + std::to_string(d.record_size) + "|" + std::to_string(d.senses);
  if (!d.dtype.is_none()) out += "|" + py::str(d.dtype).cast<std::string>();
  for (const OwnedParam& o : d.params)
    out += "|" + o.key + "=" + o.default_text + ":" + std::to_string(static_cast<int>(o.kind)) + ":" +
           std::to_string(o.lowest) + ":" + std::to_string(o.highest);
  return out;
}

void declare(PythonRule& r, const Declaration& d) {
  r.record_size_ = d.record_size;
  r.senses_ = d.senses;
  r.params_ = d.params;
  r.infos_.clear();
  for (const OwnedParam& o : r.params_)
    r.infos_.push_back({o.key, o.kind, o.default_text, o.lowest, o.highest, o.unit, o.help});
  if (const std::string problem = algorithms::declaration_problem(r); !problem.empty())
    throw py::value_error("swarmbuild.rule: " + problem);
}

/// The registered rules: one a name, declaration and base; the first of a name is
/// "python:NAME", a later one with other declarations or another base "python:NAME~2", ...
std::mutex g_rules_mutex;
std::unordered_map<std::string, std::shared_ptr<PythonRule>> g_rules;  // by name and signature
std::unordered_map<std::string, int> g_rule_names;                     // registrations of a name

}  // namespace rule_detail

RuleContext::~RuleContext() = default;

bool is_python_algorithm(std::string_view name) {
  return name == kPythonAlgorithm || name == kPythonCommunicativeAlgorithm || name.starts_with(kRulePrefix);
}

void register_python_algorithms() {
  if (algorithms::find_algorithm(kPythonAlgorithm) == nullptr)
    algorithms::register_algorithm(std::make_shared<const LegacyName>(kPythonAlgorithm, "baseline"));
  if (algorithms::find_algorithm(kPythonCommunicativeAlgorithm) == nullptr)
    algorithms::register_algorithm(std::make_shared<const LegacyName>(kPythonCommunicativeAlgorithm, "communicative"));
}

std::shared_ptr<RuleContext> bind_rule(py::handle controller, bool batched) {
  if (!PyCallable_Check(controller.ptr()))
    throw py::value_error("controller: expected a function of a View (or, batched, of a Views), not " +
                          py::repr(controller).cast<std::string>());
  Declaration d = declaration_of(controller);
  auto ctx = std::make_shared<RuleContext>();
  ctx->function = py::reinterpret_borrow<py::object>(controller);
  ctx->batched = batched;
  ctx->name = d.name;
  ctx->dtype = d.dtype;
  ctx->views_type = py::module_::import("swarmbuild._rules").attr("Views");
  ctx->asarray = py::module_::import("numpy").attr("asarray");
  ctx->object_new = py::module_::import("builtins").attr("object").attr("__new__");
  if (!d.dtype.is_none()) {
    ctx->record = py::array(py::dtype::from_args(d.dtype), std::vector<py::ssize_t>{1});
    std::memset(ctx->record.mutable_data(), 0, d.record_size);
    ctx->record_view = ctx->record.attr("view")(py::module_::import("numpy").attr("recarray"))[py::int_(0)];
  }
  ctx->declaration = std::make_shared<Declaration>(std::move(d));
  return ctx;
}

const std::string& rule_name(const RuleContext& rule) { return rule.name; }
std::string rule_algorithm(const RuleContext& rule) { return std::string(rule.rule->name()); }
std::string rule_base(const RuleContext& rule) {
  const std::string base(rule.rule->base_->name());
  return base;
}

void set_rule_base(RuleContext& rule, const std::string& base) {
  std::string name = base;
  if (name == kPythonAlgorithm) name = "baseline";
  if (name == kPythonCommunicativeAlgorithm) name = "communicative";
  if (name.starts_with(kRulePrefix))
    throw py::value_error("controller: runs with the blocks of a built-in or plug-in algorithm, not of the rule " +
                          name);
  const algorithms::Algorithm* a = algorithms::find_algorithm(name);
  if (a == nullptr) throw py::value_error(algorithms::algorithm_problem(name));
  const auto& d = *static_cast<const Declaration*>(rule.declaration.get());
  const std::string key = d.name + "\n" + signature(d, a->name());
  const std::lock_guard lock(g_rules_mutex);
  if (auto it = g_rules.find(key); it != g_rules.end()) {
    rule.rule = it->second;
    return;
  }
  const int k = ++g_rule_names[d.name];
  std::string registered = std::string(kRulePrefix) + d.name;
  if (k > 1) registered += "~" + std::to_string(k);
  auto r = std::make_shared<PythonRule>(registered, d.name, *a);
  declare(*r, d);
  algorithms::register_algorithm(r);
  g_rules.emplace(key, r);
  rule.rule = r;
}

py::dict rule_record(const RuleContext& rule) {
  py::dict d;
  d["name"] = rule.name;
  d["base"] = rule_base(rule);
  d["batched"] = rule.batched;
  return d;
}

bool take_rule_interrupt() {
  const bool was = t_rule_interrupted;
  t_rule_interrupted = false;
  return was;
}

ControllerScope::ControllerScope(RuleContext* rule) : outer_(t_rule) { t_rule = rule; }
ControllerScope::~ControllerScope() { t_rule = outer_; }

void set_process_rules(std::vector<std::shared_ptr<RuleContext>> rules) { g_process_rules = std::move(rules); }

void prepare_numpy() {
  // pybind11 looks numpy's C API up once, in a function-local static (npy_api::get()) whose
  // initialiser imports numpy.core.multiarray: Python code, which may hand the GIL to another
  // thread. Left to the first array a controller's View makes, on a thread that took the GIL
  // back inside step(), a second thread holding the GIL would wait on that static's guard
  // while its first user waits for the GIL. Made here, at import, with the GIL held, no array
  // made later starts an initialiser.
  (void)py::array_t<bool>(py::ssize_t{0});
  (void)py::array_t<std::int64_t>(py::ssize_t{0});
}

namespace rule_detail {

py::array_t<bool> grid_of(const LocalView& v, int which) {
  py::array_t<bool> a({3, 3});
  fill3(a.mutable_data(), [&](int ox, int oy) {
    if (which == 0) return v.block(ox, oy);
    if (which == 1) return (ox != 0 || oy != 0) && v.robot(ox, oy);
    return v.fenced_out(ox, oy);
  });
  return a;
}

[[noreturn]] void unsensed(const char* what) {
  throw py::attribute_error(std::string("View.") + what +
                            ": this rule does not sense it (swarmbuild.rule(senses=...) leaves it out)");
}

}  // namespace rule_detail

void bind_view(py::module_& m) {
  // every attribute takes `self` as an object: View.__new__(View) makes one never built
  const auto view = [](py::handle self) -> View& { return initialised<View>(self, "View"); };
  py::class_<View>(m, "View",
                   "What a robot at the perimeter, holding a block, senses: the argument of a World's controller "
                   "(docs/python.md)")
      .def_property_readonly(
          "id", [view](py::handle self) { return view(self).in.id; }, "the robot's number, 0 to robots - 1")
      .def_property_readonly(
          "x", [view](py::handle self) { return view(self).in.pos.x; }, "its cell's x (east)")
      .def_property_readonly(
          "y", [view](py::handle self) { return view(self).in.pos.y; }, "its cell's y (north)")
      .def_property_readonly(
          "cell", [view](py::handle self) { return py::make_tuple(view(self).in.pos.x, view(self).in.pos.y); },
          "its cell, (x, y), the marker at (0, 0)")
      .def_property_readonly(
          "heading", [view](py::handle self) { return kSideNames[lattice::index(view(self).in.heading)]; },
          "the way it faces along the perimeter, the structure on its left: 'east', 'north', 'west' or 'south'")
      .def_property_readonly(
          "step", [view](py::handle self) { return view(self).step; }, "the step it decides in")
      .def_property_readonly(
          "moves", [view](py::handle self) { return view(self).in.moves; },
          "cells it has moved along the perimeter since it reached the structure on this trip")
      .def_property_readonly(
          "carrying", [view](py::handle self) { return view(self).in.carrying; }, "it holds a block")
      .def_property_readonly(
          "at_structure", [view](py::handle self) { return view(self).in.view.touches_structure(); },
          "a block lies on one of its four sides")
      .def_property_readonly(
          "attachable",
          [view](py::handle self) {
            const View& v = view(self);
            return v.in.in_target && algorithms::baseline::attachable(v.in.view);
          },
          "its cell is to be built and Fig. 2 allows a block there now (two adjacent sides free)")
      .def_property_readonly(
          "blocks", [view](py::handle self) { return grid_of(view(self).in.view, 0); },
          "3x3 numpy bool array of blocks around it, north row first, west column first")
      .def_property_readonly(
          "robots",
          [view](py::handle self) {
            const View& v = view(self);
            if ((v.senses & kSenseRobots) == 0) unsensed("robots");
            return grid_of(v.in.view, 1);
          },
          "3x3 numpy bool array of other robots (and caches) around it")
      .def_property_readonly(
          "fenced",
          [view](py::handle self) {
            const View& v = view(self);
            if ((v.senses & kSenseFence) == 0) unsensed("fenced");
            return grid_of(v.in.view, 2);
          },
          "3x3 numpy bool array of the cells outside the target, for an algorithm whose robots sense its edge "
          "(inert on a finite target); all False otherwise")
      .def_property_readonly(
          "answers",
          [view](py::handle self) {
            const View& v = view(self);
            if ((v.senses & kSenseAnswers) == 0) unsensed("answers");
            py::dict d;
            if (v.asks)
              for (int i = 0; i < 4; ++i)
                if (v.in.answers[i] != kNone) d[kSideNames[i]] = kAnswerNames[static_cast<int>(v.in.answers[i])];
            return d;
          },
          "blocks that keep side states (communicative) only: {side: 'yes' | 'no' | 'wait' | 'unasked'} for each "
          "block it touches (east, north, west, south); empty for blocks that say nothing")
      .def_property_readonly(
          "signalled", [view](py::handle self) { return view(self).in.signalled; },
          "§4.1's signal reached it since its last turn: a robot within two cells attached, or is attaching")
      .def_property_readonly(
          "switch_role", [view](py::handle self) { return view(self).in.switch_role; },
          "blocks that keep side states only: a repair (or a reuse's clearing) asks this builder to switch roles "
          "(§7.2): Algorithm 2's robots return 'leave_to_remove' then, and the blocks were not asked")
      .def_property_readonly(
          "random", [view](py::handle self) { return view(self).random; },
          "a number in [0, 1) of the run's seed, the robot and the step: the same in both forms of a rule")
      .def_property_readonly(
          "memory", [view](py::handle self) { return view(self).memory; },
          "the robot's own memory, kept between its turns and reset when it sets out again: a dict, or a numpy "
          "record of the fields swarmbuild.rule(memory=...) declares")
      .def_property_readonly(
          "params", [view](py::handle self) { return view(self).params; },
          "the rule's parameters in this run, {key: value} (swarmbuild.rule(params=...))")
      .def("__repr__", [view](py::handle self) {
        const View& v = view(self);
        return "View(id=" + std::to_string(v.in.id) + ", cell=(" + std::to_string(v.in.pos.x) + ", " +
               std::to_string(v.in.pos.y) + "), heading=" + kSideNames[lattice::index(v.in.heading)] +
               ", step=" + std::to_string(v.step) +
               ", attachable=" + (v.in.in_target && algorithms::baseline::attachable(v.in.view) ? "True" : "False") +
               ")";
      });
}

}  // namespace swarmbuild::python
