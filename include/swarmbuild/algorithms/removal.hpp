#pragma once
/// \file
/// §7.1's three criteria for removing a block, judged from the eight cells around it (what an
/// inert-block robot senses, and what a communicative block learns from its neighbours), shared
/// by every algorithm that takes structures apart (docs/disassembly.md).

#include "swarmbuild/algorithms/local_view.hpp"

namespace swarmbuild::algorithms {

/// Criterion 1: at most two neighbours, on adjacent sides. `around` is centred on the block.
[[nodiscard]] inline bool slides_out(const LocalView& around) {
  const unsigned sides = around.side_blocks();
  const unsigned free = ~sides & 15U;
  const unsigned next_free = ((free >> 1) | (free << 3)) & 15U;
  return (free & next_free) != 0;
}

/// The two neighbours of a block that passes criterion 1 with exactly two, as the sides they lie
/// on (`a`, then `b` = left_of(a)); false for fewer.
[[nodiscard]] inline bool corner_pair(const LocalView& around, Dir& a, Dir& b) {
  const unsigned sides = around.side_blocks();
  if (__builtin_popcount(sides) != 2) return false;
  for (const Dir d : lattice::kAllDirs)
    if ((sides & (1U << lattice::index(d))) != 0 && (sides & (1U << lattice::index(lattice::left_of(d)))) != 0) {
      a = d;
      b = lattice::left_of(d);
      return true;
    }
  return false;
}

/// Criteria 1 and 2: it slides out, and if it has two neighbours the cell they both border holds
/// a block (Fig. 12's X fails this).
[[nodiscard]] inline bool removable(const LocalView& around) {
  if (!slides_out(around)) return false;
  Dir a = Dir::east, b = Dir::north;
  if (!corner_pair(around, a, b)) return true;
  return around.block(a, b);
}

/// All three criteria for the block at `c`, `marker` saying whether it is the marker's block:
/// the marker goes last, when it has no neighbour left.
[[nodiscard]] inline bool removable(const LocalView& around, bool marker) {
  if (marker) return around.side_blocks() == 0;
  return removable(around);
}

}  // namespace swarmbuild::algorithms
