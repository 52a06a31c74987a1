#pragma once
/// \file
/// The one place where scenarios are built (Box2D's shared/): the CLI, tests, benchmarks and
/// experiments all construct their runs through these functions.

#include <string>
#include <string_view>

#include "swarmbuild/shape/validate.hpp"
#include "swarmbuild/world/scenario.hpp"

namespace swarmbuild::sim {

/// What to build, as the CLI (--square, --blocks, --shape), configs ([target]) and summaries
/// name it: exactly one of the three is set.
struct TargetSpec {
  static constexpr int kMaxSquare = 4096;
  static constexpr std::int64_t kMaxBlocks = 10'000'000;
  int square = 0;           ///< an N x N square, marker at its centre
  std::int64_t blocks = 0;  ///< unbounded growth to N blocks, marker included
  std::string shape;        ///< a shape file (text grid, rectangles or PNG)
  /// The shape file magnified: each of its cells becomes a scale x scale block of cells (the
  /// result within the limits of a shape file, shape::kMaxCells and shape::kMaxExtent).
  int scale = 1;
  static constexpr int kMaxScale = 4096;
  /// How many of the three are set (a valid spec has exactly one).
  [[nodiscard]] int given() const { return (square > 0) + (blocks > 0) + !shape.empty(); }
  /// "square 21", "unbounded, 500 blocks", or the shape file's path.
  [[nodiscard]] std::string name() const;
};

/// Sets target key `key` (square, blocks or shape) of `t` to `v`, as configs and summaries give
/// it; returns the problem ("square: 0 is out of range 1..4096") or the empty string.
[[nodiscard]] std::string set_target_key(TargetSpec& t, std::string_view key, const world::ParamValue& v);

/// What is wrong with building `t` with `p`, in one line, or the empty string: exactly one
/// target, a registered algorithm, caches only with a finite target, a shape file only for an
/// algorithm that builds shapes. Messages name parameters by their table names.
[[nodiscard]] std::string combination_problem(const TargetSpec& t, const world::Params& p);

/// What is wrong with taking `t` apart with `p` (§7.1), in one line, or the empty string: a
/// square or a shape (not unbounded growth), and a registered algorithm whose robots can
/// disassemble (Algorithm::disassembles).
[[nodiscard]] std::string disassembly_problem(const TargetSpec& t, const world::Params& p);

/// An n-by-n square target with the marker at its centre (§6.2 uses n = 21). For inert blocks
/// the square is a fence: no attachment outside it.
[[nodiscard]] world::Scenario square_scenario(int n, world::Params params);

/// Unbounded growth until `blocks` blocks (counting the marker) are placed (§4.1, §6.1).
[[nodiscard]] world::Scenario unbounded_scenario(std::int64_t blocks, world::Params params);

/// A user-specified target (§5.2).
[[nodiscard]] world::Scenario shape_scenario(shape::Shape target, world::Params params);

/// The step bound used when params.max_steps is 0.
[[nodiscard]] std::int64_t default_max_steps(const world::Scenario& sc);

/// The step a run of `sc` stops at unfinished: params.max_steps, or default_max_steps(sc) when
/// that is 0. A then_shape target that would take over at this step or later is never reached
/// (a target takes over at the start of a step, and the run ends when its step count reaches the
/// bound); the CLI refuses one whose step is not below this bound for the targets before it
/// (docs/reuse.md, "Steps beyond the bound").
[[nodiscard]] std::int64_t step_bound(const world::Scenario& sc);

/// The most cells all the targets of one run may hold together, the first and every then_shape
/// target (docs/reuse.md): four of the largest single target (shape::kMaxCells). Each target is
/// held whole for the run (its cells, 8 bytes each, and its mask, a byte a cell of its bounding
/// box: some 9 bytes a cell), so this keeps the targets near 600 MB, beside a world of at most
/// 4 GiB, on the project's 24 GiB machine; twenty targets of 16 M cells each did not fit.
inline constexpr std::int64_t kMaxRunTargetCells = 4 * shape::kMaxCells;

/// `sc` with one more target to take over (then_shape, docs/reuse.md): from step `step` on the
/// target is `next`, after those already added with an earlier or equal step. Precondition:
/// `sc` and `next` bounded, `next` holding the marker's cell.
[[nodiscard]] world::Scenario then_shape_scenario(world::Scenario sc, shape::Shape next, std::int64_t step);

}  // namespace swarmbuild::sim
