#pragma once
/// \file
/// What the blocks gather when they look for the quadrants of error correction (§7.2, Fig. 13;
/// docs/repair.md): the census the faulty block collects, the quadrants and the choice it makes,
/// and each block's part in the survey. Plain data; the rules are algorithms/quadrants.hpp and
/// the messages src/algorithms/communicative/repair.cpp.

#include <array>
#include <cstddef>
#include <cstdint>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "swarmbuild/lattice/cell.hpp"
#include "swarmbuild/world/ids.hpp"

namespace swarmbuild::world {

/// A number of blocks and whether the marker's block is among them.
struct Tally {
  std::uint32_t blocks = 0;
  bool marker = false;
  Tally& operator+=(const Tally& o) {
    blocks += o.blocks;
    marker = marker || o.marker;
    return *this;
  }
  friend bool operator==(const Tally&, const Tally&) = default;
};

/// The components of one sector, by the arms they touch: its first arm (k) only, its second
/// (k + 1) only, or both.
struct SectorTally {
  Tally first_only;
  Tally second_only;
  Tally both;
  [[nodiscard]] Tally total() const {
    Tally t = first_only;
    t += second_only;
    t += both;
    return t;
  }
  friend bool operator==(const SectorTally&, const SectorTally&) = default;
};

/// What the faulty block learns from the arms and the sector floods.
struct QuadrantCensus {
  bool faulty_is_marker = false;
  std::array<Tally, 4> arms{};           ///< by arm direction (Dir index)
  std::array<SectorTally, 4> sectors{};  ///< sector k between arms k and k + 1
  friend bool operator==(const QuadrantCensus&, const QuadrantCensus&) = default;
};

/// Which blocks beyond quadrant k's own (F, its two arms, its sector) it takes with it.
enum QuadrantExtra : std::uint8_t {
  kTakesBefore = 1,  ///< sector k + 1's components touching only arm k + 1
  kTakesAfter = 2,   ///< sector k + 3's components touching only arm k
  kTakesSideA = 4,   ///< arm k + 2 and what hangs on it: the side without the marker
  kTakesSideB = 8,   ///< arm k + 3 and what hangs on it: the side without the marker
};

struct Quadrant {
  std::uint32_t blocks = 0;
  bool marker = false;
  std::uint8_t extra = 0;  ///< QuadrantExtra bits
  friend bool operator==(const Quadrant&, const Quadrant&) = default;
};

struct QuadrantChoice {
  std::array<Quadrant, 4> quadrants{};
  int chosen = -1;  ///< -1: none can be removed (the faulty block is the marker's)
};

/// A block's part in the survey: where it lies relative to the faulty block, and its part in
/// each of the eight floods (flood 2k + p is sector k's flood from its first arm, p = 0, or its
/// second, p = 1), each a wave out and an echo back (Segall's echo algorithm).
struct SurveyNode {
  static constexpr int kFloods = 8;
  std::int8_t arm = -1;      ///< the arm it lies on (Dir index), 4 for the faulty block, -1 none
  std::uint8_t reached = 0;  ///< bit f: flood f has reached it
  bool decided = false;      ///< the choice has reached it
  bool in_quadrant = false;  ///< it belongs to the quadrant chosen for removal
  // once decided, two rounds with the neighbours tell a block whether the quadrant lies within
  // two cells of it (then its knowledge of rows may rest on blocks about to go: it keeps refusing)
  std::uint8_t neighbours = 0;                  ///< its neighbours (bit per side) when it decided
  std::uint8_t heard_member = 0;                ///< round 1: sides whose block has said whether it is in the quadrant
  std::uint8_t heard_near = 0;                  ///< round 2: sides heard from (bit 7: its own round 2 sent)
  bool quadrant_next = false;                   ///< a neighbour is in the quadrant
  bool quadrant_near = false;                   ///< a neighbour has a neighbour in the quadrant, or is in it
  bool rounds_done = false;                     ///< both rounds are complete
  bool released = false;                        ///< it answers robots again (outside the quadrant and its ring)
  std::array<std::uint8_t, kFloods> parent{};   ///< per flood: the side its wave came from
  std::array<std::uint8_t, kFloods> pending{};  ///< per flood: echoes still awaited
  std::array<std::uint8_t, kFloods> flags{};    ///< per flood: marker bits gathered so far
  std::array<std::uint32_t, kFloods> count{};   ///< per flood: blocks gathered so far
  std::array<std::uint32_t, kFloods> both{};    ///< per flood: of them, reached by the sector's other flood too
};

/// "X,Y@T": the block at lattice cell (X, Y) is found faulty at step T (replace, §7.2).
struct Replacement {
  lattice::Cell cell{0, 0};
  std::int64_t step = 0;
};

/// The survey of one faulty block, as the blocks hold it (§7.2).
struct Survey {
  enum class Stage : std::uint8_t { idle, arms, floods, decided };
  Stage stage = Stage::idle;
  BlockId faulty;
  std::int64_t started = 0;    ///< the step it began
  std::int64_t finished = -1;  ///< the step the faulty block made its choice
  /// Blocks ever placed when the choice was made: the ones with lower ids are those it was made on.
  std::size_t placed_at_choice = 0;
  int awaiting = 0;  ///< arm or flood echoes the faulty block still awaits
  QuadrantCensus census;
  QuadrantChoice choice;
  /// The blocks the survey has reached, by block id.
  std::unordered_map<std::uint32_t, SurveyNode> nodes;
};

/// A run's replacements (Params::replace): those still to come, and what the repairs did.
struct Repairs {
  /// In the order given; the first is started once its step has come and a block stands there.
  std::vector<Replacement> pending;
  std::int64_t replaced = 0;  ///< faulty blocks taken out (their cells are then rebuilt)
  /// Surveys started so far: a survey's messages carry its number (modulo 2^16), so a late one
  /// from a finished survey is ignored.
  std::uint32_t surveys = 0;
  std::int64_t removed = 0;  ///< blocks taken out by repairs, the faulty ones included
  std::int64_t rebuilt = 0;  ///< blocks attached where a repair had taken one out
  /// Cells a repair emptied and no block has filled since (packed by pack()).
  std::unordered_set<std::uint64_t> freed;
  [[nodiscard]] static std::uint64_t pack(lattice::Cell c) {
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(c.x)) << 32) | static_cast<std::uint32_t>(c.y);
  }
};

}  // namespace swarmbuild::world
