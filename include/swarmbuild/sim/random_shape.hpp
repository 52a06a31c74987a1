#pragma once
/// \file
/// Random valid targets (§5.2: connected, no hole, every gap at least two cells wide), for
/// tests and sweeps that must not be tuned to a fixed set of shapes.

#include <cstdint>

#include "swarmbuild/shape/shape.hpp"

#include "swarmbuild/world/rng.hpp"

namespace swarmbuild::sim {

using shape::Shape;

/// The families of random targets.
enum class RandomFamily : std::uint8_t {
  blobs,      ///< unions of overlapping rectangles
  corridors,  ///< two-cell-wide random walks: combs, spirals, mazes with bays
  mixed,      ///< either, at random
};

/// A random valid target of roughly `size` cells (at least 1), marker at a random target cell.
/// Holes are filled and one-cell gaps closed, so the result always passes validate().
[[nodiscard]] Shape random_shape(world::Rng& rng, int size, RandomFamily family = RandomFamily::mixed);

/// Closes every hole and one-cell gap of `cells` by adding cells, until valid (may also add
/// the cells that reconnect nothing: the input must already be 4-connected).
[[nodiscard]] Shape repaired(const Shape& s);

}  // namespace swarmbuild::sim
