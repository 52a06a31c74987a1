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

#include "swarmbuild/lattice/cell.hpp"
#include "swarmbuild/sim/observer.hpp"
#include "swarmbuild/world/scenario.hpp"
#include "swarmbuild/world/world.hpp"

namespace swarmbuild::experiments {

/// The path a robot takes from its entry point toward the marker, for the D(n) experiment.
enum class Approach : std::uint8_t {
  /// The simulator's own approach (sim/step.cpp): a digital straight line toward the marker.
  line,
  /// Along the x axis until level with the marker, then along y (an alternative kept to study
  /// how much D(n) depends on the approach; docs/reproduce.md).
  axis_first,
};
[[nodiscard]] const char* to_string(Approach a);
/// Parses "line" or "axis_first"; false on anything else.
[[nodiscard]] bool parse_approach(std::string_view text, Approach& out);

/// The conditions of one D(n) run.
struct DnOptions {
  std::string algorithm = "inert";
  /// D is measured for n = 1 .. max_blocks blocks already in the structure.
  std::int64_t max_blocks = 1000;
  /// Radius of the entry circle (clamped up to just beyond the structure, as in the simulator).
  double radius = 1e6;
  Approach approach = Approach::line;
  /// Steps per block-to-block message hop (communicative blocks).
  int message_delay = 1;
  /// Really walk the robot in from the circle through sim::step (slow for a large radius;
  /// only Approach::line). Otherwise the empty-space approach is fast-forwarded: the robot is
  /// put on its own path at the first cell that touches the structure, after the messages in
  /// flight have been delivered (they would be, long before a robot from a large circle
  /// arrives). Both give the same D for a radius larger than the structure's rows.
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
/// outside the structure's bounding box grown by one.
[[nodiscard]] lattice::Cell approach_contact(const world::World& w, lattice::Cell entry, Approach approach);

}  // namespace swarmbuild::experiments
