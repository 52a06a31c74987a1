#pragma once
/// \file
/// The one table of run parameters (MuJoCo's mjxmacro.h): every parameter is declared once,
/// below, with its member name, type, default, range, unit and help. The `Params` struct, the
/// CLI options (`--message-delay`), the TOML keys of run and sweep configs, the JSON summary, the
/// sweep's canonical parameter text (hashed for seeds) and docs/cli.md's table are all made from
/// it. Defaults follow §6: L = 0 (robots enter from a circle with a block), A = 1, one cell of
/// travel per step.
///
/// To add a parameter: one X(...) line here, at the end (so older sweeps keep their seeds: a
/// parameter after `literal_rules` enters the canonical text only when it differs from its default).

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

// clang-format off
// X(type, member, default, lowest, highest, unit, help)
// A range of 0..0 means no range (text and booleans).
#define SWARMBUILD_RUN_PARAMETERS(X)                                                                                  \
  X(std::string, algorithm, "communicative", 0, 0, "",                                                                \
    "Construction algorithm, by name: communicative (Algorithm 2), inert (Algorithm 1) or another registered one "  \
    "(swarmbuild algorithms)")                                                                                        \
  X(int, robots, 10, 1, 100'000, "robots", "Number of robots")                                                       \
  X(std::uint64_t, seed, 1, 0, 18446744073709551615.0, "", "Random seed: a run is a pure function of its parameters") \
  X(std::int64_t, max_steps, 0, 0, 1e12, "steps",                                                                     \
    "Stop unfinished after this many steps; 0 picks a generous bound from the target size")                          \
  X(int, message_delay, 1, 0, 100'000, "steps per hop",                                                               \
    "Steps a block-to-block message takes per hop; 0 delivers at once (§5.1, finite speed)")                         \
  X(int, attach_time, 1, 1, 100'000, "steps", "A: steps a robot spends attaching a block (§6)")                       \
  X(int, pickup_time, 1, 0, 100'000, "steps", "Steps a robot spends picking a block up at a cache")                  \
  X(double, entry_radius, 0.0, 0, 100'000, "cells",                                                                   \
    "Radius of the circle robots enter from (§6.1); 0 puts it entry_margin cells beyond the target")                 \
  X(int, entry_margin, 4, 0, 100'000, "cells", "Cells between the target's extent and the entry circle when entry_radius is 0") \
  X(int, caches, 0, 0, 10'000, "caches",                                                                              \
    "K caches placed at random in the workspace (§3); 0: robots enter from the circle holding a block (L = 0)")      \
  X(double, give_up_steps, 50.0, 0, 1e12, "steps",                                                                    \
    "Gridlock give-up (§4.1): a robot unable to move for k steps leaves with probability min(1, k/this) each step; " \
    "0 never gives up")                                                                                               \
  X(std::int64_t, stall_steps, 12'000, 1, 1e12, "steps",                                                              \
    "Report the run stuck after this many steps without an attachment, not counting steps with a message in flight (§6.2 used 12000), or 4 x the entry radius if longer")                            \
  X(bool, literal_rules, false, 0, 0, "",                                                                             \
    "Communicative blocks exactly as the paper states them: whole rows, across cells outside the target (fails on "  \
    "many compound shapes; docs/decisions/0002)")                                                                    \
  X(std::string, lose_robots, "", 0, 0, "F@T",                                                                        \
    "At step T a fraction F of the robots leave for good, with any block they carry (§8; docs/faults.md); empty: "  \
    "never")                                                                                                          \
  X(std::string, freeze_robots, "", 0, 0, "F@T",                                                                      \
    "At step T a fraction F of the robots stop where they are for good, as obstacles (§8); empty: never")           \
  X(double, robot_failure_rate, 0.0, 0, 1, "per robot-step",                                                          \
    "Each working robot fails for good with this probability a step, stopping where it is as an obstacle (§8)")     \
  X(double, message_loss, 0.0, 0, 0.9, "",                                                                            \
    "Each block-to-block transmission (message or acknowledgement) is lost with this probability; links "            \
    "acknowledge and retransmit (docs/faults.md)")                                                                    \
  X(int, message_jitter, 0, 0, 100'000, "steps",                                                                      \
    "Each block-to-block transmission takes up to this many extra steps (uniform), so messages can overtake each "   \
    "other; links deliver in order")                                                                                  \
  X(std::string, replace, "", 0, 0, "X,Y@T",                                                                          \
    "Error correction (§7.2; docs/repair.md): at step T the block at lattice cell (X, Y) is found faulty and "       \
    "replaced; if none is there yet, the block that lands there later is; repeatable (or joined with ';')")           \
  X(double, repair_removers, 0.5, 0, 1, "",                                                                           \
    "During a repair, the share of robots setting out for the structure that come empty-handed to take the "         \
    "quadrant away (§7.2)")                                                                                       \
  X(std::string, approach_path, "line", 0, 0, "",                                                                     \
    "How a robot moves toward the marker's signal (the paper does not say; docs/reproduce.md): line (a digital "    \
    "straight line), axis_first (along x, then y), larger_first (the larger coordinate difference first) or "      \
    "random_manhattan (a random axis that reduces the distance, each move)")                                       \
  X(std::string, give_up_rule, "linear", 0, 0, "",                                                                    \
    "How a blocked robot gives up (§4.1; docs/reproduce.md): linear (probability min(1, k/give_up_steps) a step), " \
    "fixed (after give_up_steps steps blocked) or ahead_blocked (as linear, counting only steps in which the robot " \
    "in the way is blocked too)")                                                                                     \
  X(std::string, inert_fence, "passed", 0, 0, "",                                                                     \
    "Algorithm 1 on a fenced target: a left corner outside the fence counts as passed (passed) or is ignored "      \
    "(ignored; docs/reproduce.md)")                                                                                 \
  X(double, block_failure_rate, 0.0, 0, 1, "per block-step",                                                          \
    "Each attached block but the marker stops answering with this probability a step; its neighbours find out and "  \
    "it is replaced by error correction (§7.2, §8; docs/faults.md)")                                                \
  X(std::string, reenter, "new_point", 0, 0, "",                                                                      \
    "Where a robot that gave up (§4.1) comes back in: new_point (a fresh uniformly random point of the entry "      \
    "circle) or same_point (the point of the circle it last entered from; docs/reproduce.md)")                      \
  X(std::string, update_order, "sequential_random", 0, 0, "",                                                         \
    "How robots act within a step (docs/decisions/0001): sequential_random (one at a time in a fresh random order, " \
    "each seeing what those before it did) or synchronous (all decide from the step's starting state; a random "   \
    "winner takes a contested cell, the others wait; blocks appear at the step's end; docs/reproduce.md)")         \
  X(std::string, then_shape, "", 0, 0, "FILE@T",                                                                      \
    "Reuse (docs/reuse.md): from step T the target is the shape in FILE (same marker); the blocks it does not keep " \
    "are taken away and it is built; repeatable (or joined with ';'), taken in step order")
// clang-format on

namespace swarmbuild::world {

/// A parameter's value, as read from a config file or the command line.
using ParamValue = std::variant<std::int64_t, std::uint64_t, double, bool, std::string>;

/// The values of the parameters an algorithm declares itself (algorithms/parameters.hpp), by
/// full name "ALGORITHM.KEY" ("hesitant.p"), sorted by name. Only values that differ from their
/// declared default are held, so that an empty set is every default and setting a default
/// changes no seed; algorithms::set_algorithm_param keeps it so.
class AlgorithmParams {
 public:
  using Entry = std::pair<std::string, ParamValue>;
  /// The value held for `name`, or nullptr (the declared default applies).
  [[nodiscard]] const ParamValue* find(std::string_view name) const;
  /// Holds `v` for `name`, replacing any value held.
  void set(std::string_view name, ParamValue v);
  /// Drops the value held for `name`, if any.
  void erase(std::string_view name);
  /// Drops every value for which `drop(entry)` is true.
  template <class F>
  void erase_if(F&& drop) {
    std::erase_if(entries_, drop);
  }
  [[nodiscard]] bool empty() const { return entries_.empty(); }
  [[nodiscard]] std::size_t size() const { return entries_.size(); }
  [[nodiscard]] std::vector<Entry>::const_iterator begin() const { return entries_.begin(); }
  [[nodiscard]] std::vector<Entry>::const_iterator end() const { return entries_.end(); }
  friend bool operator==(const AlgorithmParams&, const AlgorithmParams&) = default;

 private:
  std::vector<Entry> entries_;
};

/// Every run parameter, one member per row of SWARMBUILD_RUN_PARAMETERS, with its default, and
/// the values of the parameters algorithms declare.
struct Params {
#define SWARMBUILD_PARAM_MEMBER(type, member, def, lo, hi, unit, help) type member = def;
  SWARMBUILD_RUN_PARAMETERS(SWARMBUILD_PARAM_MEMBER)
#undef SWARMBUILD_PARAM_MEMBER
  /// The algorithms' own parameters ("hesitant.p"), outside the table: for_each_param does not
  /// visit them.
  AlgorithmParams algorithm_params;
  friend bool operator==(const Params&, const Params&) = default;
};

/// A parameter's value type as config files and JSON see it.
enum class ParamKind : std::uint8_t { integer, unsigned_integer, real, boolean, text };

/// One row of the table.
struct ParamInfo {
  std::string_view name;  ///< member name, TOML and JSON key
  ParamKind kind;
  std::string_view default_text;
  double lowest;  ///< the range (inclusive) for numbers; both 0 when there is none
  double highest;
  std::string_view unit;
  std::string_view help;
  /// The CLI option: "--" and the name with '-' for '_'.
  [[nodiscard]] std::string option() const;
  [[nodiscard]] bool ranged() const { return lowest != 0.0 || highest != 0.0; }
  /// "1..100000" (integers exactly, reals in shortest form), or "" when there is no range.
  [[nodiscard]] std::string range_text() const;
};

/// The table, in declaration order.
[[nodiscard]] std::span<const ParamInfo> param_table();
/// The row named `name`, or nullptr.
[[nodiscard]] const ParamInfo* find_param(std::string_view name);

/// Sets parameter `name` of `p` to `v`, converting integers to reals where the kind is real.
/// Returns the empty string, or the problem ("robots: 0 is out of range 1..100000"); `p` is
/// unchanged on a problem.
[[nodiscard]] std::string set_param(Params& p, std::string_view name, const ParamValue& v);
/// The value of parameter `name` of `p`.
[[nodiscard]] ParamValue get_param(const Params& p, std::string_view name);
/// Checks `v` against the kind and range of `info` (a number without a range is any finite
/// one), converting integers to reals where the kind is real: `out` is set to the value as the
/// kind's own alternative (std::int64_t, std::uint64_t, double, bool or std::string). Returns
/// the empty string, or the problem, named `name` ("hesitant.p: 2 is out of range 0..1").
/// set_param checks the table's values with it; algorithms check their own parameters with it.
[[nodiscard]] std::string check_param_value(const ParamInfo& info, std::string_view name, const ParamValue& v,
                                            ParamValue& out);
/// Reads `text` as a value of `info`'s kind (a decimal integer, a number, true or false, or the
/// text as it is) and checks it as check_param_value does: a command line's `--param
/// hesitant.p=0.5`, an algorithm's declared default.
[[nodiscard]] std::string param_value_from_text(const ParamInfo& info, std::string_view name, std::string_view text,
                                                ParamValue& out);
/// A value as text: integers in decimal, reals in the shortest form that reads back exactly,
/// booleans as true/false, text as it is.
[[nodiscard]] std::string value_text(const ParamValue& v);

/// The edit (Levenshtein) distance between two names, for "did you mean" in messages.
[[nodiscard]] std::size_t edit_distance(std::string_view a, std::string_view b);

/// Every parameter of `p` as "name=value;" in table order, seed left out (the sweep hashes it
/// into each run's seed). Parameters declared after `literal_rules` appear only when they
/// differ from their default, so adding one keeps the seeds of older sweeps. The algorithms'
/// own parameters follow as "ALGORITHM.KEY=value;", in name order, for each value held (none
/// at its default), so that a run without them keeps its seed.
[[nodiscard]] std::string canonical_text(const Params& p);

/// `text`, a canonical text, without the items whose name is in `leave_out`: a table parameter
/// ("algorithm") or any other "NAME=value;" item, such as an algorithm's own "hesitant.p". An item
/// begins at the text's start or after a ';' with a name (letters, digits, '_', '-' and '.') and
/// '='; a piece of a value that holds ';' (replace's "3,3@9;4,4@9") is not one, so an item left out
/// goes whole. A sweep hashes what is left into its seeds, so that every value of a parameter named
/// in its `pair` list runs on the same seeds (common random numbers; docs/reproduce.md).
[[nodiscard]] std::string without_params(std::string_view text, std::span<const std::string> leave_out);

/// canonical_text(p) without the parameters named in `leave_out` (without_params).
[[nodiscard]] std::string canonical_text(const Params& p, std::span<const std::string> leave_out);

/// Calls `f(info, member)` for every parameter of `p`, in table order (member is a reference
/// of the parameter's own type).
template <class P, class F>
void for_each_param(P& p, F&& f) {
  std::size_t i = 0;
  const auto table = param_table();
#define SWARMBUILD_PARAM_VISIT(type, member, def, lo, hi, unit, help) f(table[i++], p.member);
  SWARMBUILD_RUN_PARAMETERS(SWARMBUILD_PARAM_VISIT)
#undef SWARMBUILD_PARAM_VISIT
}

}  // namespace swarmbuild::world
