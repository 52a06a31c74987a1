#pragma once
/// \file
/// The quadrants of §7.2 (Fig. 13) from the counts the blocks gather (docs/repair.md).
///
/// Arms run from the faulty block F in each direction, as far as blocks continue; arm k points
/// in Dir k (east, north, west, south). The blocks that are neither F nor on an arm fall into
/// connected pieces, the *components*; in a hole-free structure each component touches the arms
/// on one side only, so it lies in one *sector*: sector k lies between arm k and arm k + 1 (sector
/// 0 is north-east). A component of sector k touches arm k, arm k + 1, or both.
///
/// Quadrant k is F, arms k and k + 1, and sector k's components, plus what taking it away would
/// leave isolated: the components of the sectors beside it that touch only one of its arms and,
/// when the two remaining arms are joined only through F, the remaining side without the marker.
/// The quadrant with the fewest blocks, without the marker, is chosen (ties: the lowest k).

#include "swarmbuild/world/survey.hpp"

namespace swarmbuild::algorithms {

using world::Quadrant;
using world::QuadrantCensus;
using world::QuadrantChoice;
using world::SectorTally;
using world::Tally;

/// The four quadrants and the choice, from the census.
[[nodiscard]] QuadrantChoice choose_quadrant(const QuadrantCensus& census);

/// Where a block stands relative to the faulty block, as the floods found it.
struct QuadrantPlace {
  enum class Kind : std::uint8_t { faulty, arm, sector } kind = Kind::sector;
  int index = 0;        ///< the arm's or the sector's number
  bool first = false;   ///< sector: reached from its first arm
  bool second = false;  ///< sector: reached from its second arm
};

/// Whether a block at `place` belongs to quadrant `k` with extras `extra`.
[[nodiscard]] bool in_quadrant(const QuadrantPlace& place, int k, std::uint8_t extra);

}  // namespace swarmbuild::algorithms
