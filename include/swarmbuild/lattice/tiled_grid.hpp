#pragma once
/// \file
/// A sparse 2D array over lattice cells: square tiles of cells, each allocated when a value
/// other than the fill is first written into it, found through a small dense directory. What
/// it costs follows where values were written, not the box around them: the world keeps its
/// block ids in one, so a structure that spreads in thin branches over a box of 5 x 10^8 cells
/// takes a few megabytes for them instead of gigabytes (docs/performance.md, "Block ids in tiles").

#include <cstddef>
#include <cstdint>
#include <vector>

#include "swarmbuild/lattice/cell.hpp"
#include "swarmbuild/lattice/grid.hpp"

namespace swarmbuild::lattice {

template <typename T>
class TiledGrid {
 public:
  /// Tiles are kSide x kSide cells (kSide = 2^kLog).
  static constexpr int kLog = 6;
  static constexpr std::int32_t kSide = std::int32_t{1} << kLog;
  static constexpr std::size_t kTileCells = static_cast<std::size_t>(kSide) * kSide;

  explicit TiledGrid(T fill = T{}) : fill_(fill) {}

  /// The value at `c`, or the fill value where nothing was written.
  [[nodiscard]] T get(Cell c) const {
    const std::int32_t t = directory_.get(tile_of(c));
    return t < 0 ? fill_ : values_[(static_cast<std::size_t>(t) << (2 * kLog)) | offset_in_tile(c)];
  }
  /// Sets the value at `c`, allocating its tile unless `v` is the fill value.
  void set(Cell c, T v) {
    const Cell tc = tile_of(c);
    std::int32_t t = directory_.get(tc);
    if (t < 0) {
      if (v == fill_) return;
      t = static_cast<std::int32_t>(tile_count());
      values_.resize(values_.size() + kTileCells, fill_);
      directory_.set(tc, t);
    }
    values_[(static_cast<std::size_t>(t) << (2 * kLog)) | offset_in_tile(c)] = v;
  }
  /// Tiles allocated so far (they are kept once allocated).
  [[nodiscard]] std::size_t tile_count() const { return values_.size() / kTileCells; }
  /// Bytes of storage: the tiles and the directory.
  [[nodiscard]] std::size_t bytes() const {
    const Box d = directory_.allocated();
    return values_.capacity() * sizeof(T) + static_cast<std::size_t>(d.width() * d.height()) * sizeof(std::int32_t);
  }
  [[nodiscard]] T fill() const { return fill_; }

 private:
  /// The tile holding `c` (>> on a signed value rounds toward minus infinity in C++20).
  [[nodiscard]] static Cell tile_of(Cell c) { return Cell{c.x >> kLog, c.y >> kLog}; }
  [[nodiscard]] static std::size_t offset_in_tile(Cell c) {
    return (static_cast<std::size_t>(c.y & (kSide - 1)) << kLog) | static_cast<std::size_t>(c.x & (kSide - 1));
  }

  T fill_;
  /// The number of each tile in values_, by tile coordinates; -1 where none is allocated.
  Grid<std::int32_t> directory_{-1};
  /// The tiles, one after another (tile t from t x kTileCells on), so a read is two loads.
  std::vector<T> values_;
};

}  // namespace swarmbuild::lattice
