#pragma once
/// \file
/// The D(n) experiment of §6.1 (Fig. 8): one robot at a time starts at a random point of a
/// large circle centred on the marker, moves toward the marker until it reaches the structure's
/// perimeter, and D is the number of perimeter cells it moves along before it finds a valid
/// site; the structure grows by one block each time (unbounded growth, or the unbounded target
/// for communicative blocks).

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "swarmbuild/experiments/sweep_config.hpp"
#include "swarmbuild/lattice/cell.hpp"
#include "swarmbuild/shape/shape.hpp"
#include "swarmbuild/sim/observer.hpp"
#include "swarmbuild/world/rules.hpp"
#include "swarmbuild/world/scenario.hpp"
#include "swarmbuild/world/world.hpp"

namespace swarmbuild::experiments {

/// The path a robot takes from its entry point toward the marker, for the D(n) experiment: the
/// run parameter approach_path's rules (world/rules.hpp), so the robots of Fig. 10 and 11 can
/// take the same paths.
using Approach = world::ApproachPath;
[[nodiscard]] const char* to_string(Approach a);
/// Parses "line", "axis_first", "larger_first" or "random_manhattan"; false on anything else.
[[nodiscard]] bool parse_approach(std::string_view text, Approach& out);

/// The D(n) experiment's target: unbounded growth, or a finite shape for communicative blocks
/// (inert structures always grow without bound, as in the paper).
struct DnTarget {
  /// As given: "unbounded", "square:S", "disc:R" or a shape file's path.
  std::string text = "unbounded";
  shape::Shape shape = shape::Shape::unbounded();
};
/// Reads `text` into `out`: "unbounded", "square:S" (S odd, 3..4095), "disc:R" (the cells within
/// R of the marker, R 1..2000) or a shape file read by `load` (nullptr: files refused). Returns the
/// problem, without the option's name, or "".
[[nodiscard]] std::string parse_dn_target(const std::string& text, const ShapeLoader& load, DnTarget& out);

/// The conditions of one D(n) run.
struct DnOptions {
  std::string algorithm = "inert";
  /// The algorithm's own parameters (algorithms/parameters.hpp).
  world::AlgorithmParams algorithm_params;
  /// D is measured for n = 1 .. max_blocks blocks already in the structure.
  std::int64_t max_blocks = 1000;
  /// Radius of the entry circle (clamped up to just beyond the structure, as in the simulator).
  double radius = 1e6;
  Approach approach = Approach::line;
  /// The communicative structure's target (blocks that cannot build a given shape, like inert
  /// ones, grow without bound whatever it is: Algorithm::builds_shapes); D is
  /// measured while the structure is not complete, so at most for n = 1 .. target size - 1.
  shape::Shape target = shape::Shape::unbounded();
  /// Steps per block-to-block message hop (communicative blocks).
  int message_delay = 1;
  /// Really walk the robot in from the circle through sim::step, on the path of run parameter
  /// approach_path (slow for a large radius). Otherwise the empty-space approach is
  /// fast-forwarded: the robot is put on its own path at the first cell that touches the
  /// structure, after the messages in flight have been delivered (they would be, long before a
  /// robot from a large circle arrives). Both give the same D for a radius larger than the
  /// structure's rows: run for run for the deterministic paths, in distribution for
  /// random_manhattan (whose draws come from another stream when fast-forwarded).
  bool walk = false;
};

/// One measurement: the n-th robot's perimeter distance, and the structure it met.
struct DnSample {
  std::int64_t n = 0;      ///< blocks already in the structure (marker included)
  std::int64_t d = 0;      ///< perimeter cells moved before attaching (D)
  std::int64_t width = 0;  ///< the structure's bounding box, before the attachment
  std::int64_t height = 0;
};

/// Runs the experiment once: one sample for each n = 1 .. max_blocks, in order.
/// The seed drives the world's generator, which draws the entry angles (and nothing else).
/// `observers` see every step of the run (tests check the invariants with them).
/// Throws std::runtime_error if a robot finds no site within a generous bound.
[[nodiscard]] std::vector<DnSample> measure_dn(const DnOptions& options, std::uint64_t seed,
                                               std::span<sim::Observer* const> observers = {});

/// The first cell of the approach from `entry` toward the marker that touches the structure
/// of `w` (a block on one of its four sides). Precondition: `entry` holds no block and lies
/// outside the structure's bounding box grown by one. The deterministic paths jump along their
/// closed form (approach_cell_after) to the last cell outside the box of cells that could touch
/// the structure, then move as the engine does (algorithms::approach_moves); random_manhattan
/// jumps by binomial draws from `rng` (exact in distribution: each move is x or y with
/// probability 1/2 while both reduce the distance), then moves as the engine does.
[[nodiscard]] lattice::Cell approach_contact(const world::World& w, lattice::Cell entry, Approach approach,
                                             world::Rng* rng = nullptr);

/// The cell a deterministic approach path (line, axis_first, larger_first) from `origin` occupies
/// after `k` moves, 0 <= k <= |origin.x| + |origin.y|: the path's closed form.
[[nodiscard]] lattice::Cell approach_cell_after(lattice::Cell origin, std::int64_t k, Approach approach);

}  // namespace swarmbuild::experiments
