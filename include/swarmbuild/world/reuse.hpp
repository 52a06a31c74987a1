#pragma once
/// \file
/// Reuse of a structure for another shape (`then_shape`, docs/reuse.md): what the blocks hold
/// while the target changes. Plain data; the rules are src/algorithms/communicative/reuse.cpp.

#include <cstddef>
#include <cstdint>
#include <string>
#include <unordered_set>

namespace swarmbuild::world {

/// "FILE@T": from step T the target is the shape in FILE (then_shape).
struct ThenShapeAt {
  std::string file;
  std::int64_t step = 0;
};

/// The targets after the first (Scenario::then) and the clearing that follows each change.
struct Reuse {
  /// Targets taken over so far: 0 while the scenario's own target holds.
  std::size_t stage = 0;
  /// The step at which the next target takes over, or -1 when none is left.
  std::int64_t next_step = -1;
  /// The blocks the new target does not keep are being taken away; no block grants a site.
  bool clearing = false;
  /// The blocks still to be taken away, by block id.
  std::unordered_set<std::uint32_t> to_go;
  /// Blocks taken away by clearings, in all.
  std::int64_t removed = 0;
  /// Of the blocks the new target holds, those that had to go too (a row or column of the new
  /// target would have held two pieces, or a piece cut off from the marker), in all.
  std::int64_t kept_out = 0;
  /// Blocks of the kept part taken away because no block still to go could be removed (§7.1's
  /// criteria), in all.
  std::int64_t eroded = 0;
};

}  // namespace swarmbuild::world
