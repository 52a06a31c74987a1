#pragma once
/// \file
/// A dense, growable 2D array over lattice cells: the flat storage behind the world's
/// occupancy layers. Reads outside the allocated box return the fill value; writes grow it.

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <type_traits>
#include <vector>

#include "swarmbuild/lattice/cell.hpp"

namespace swarmbuild::lattice {

/// An axis-aligned box of cells, inclusive of both corners. Empty when `min.x > max.x`.
struct Box {
  Cell min{0, 0};
  Cell max{-1, -1};
  [[nodiscard]] bool empty() const { return min.x > max.x || min.y > max.y; }
  [[nodiscard]] bool contains(Cell c) const {
    // & rather than &&: one well-predicted test instead of four data-dependent branches
    return static_cast<bool>(static_cast<int>(c.x >= min.x) & static_cast<int>(c.x <= max.x) &
                             static_cast<int>(c.y >= min.y) & static_cast<int>(c.y <= max.y));
  }
  [[nodiscard]] std::int64_t width() const { return empty() ? 0 : std::int64_t{max.x} - min.x + 1; }
  [[nodiscard]] std::int64_t height() const { return empty() ? 0 : std::int64_t{max.y} - min.y + 1; }
  /// The smallest box holding this one and `c`.
  [[gnu::always_inline]] void include(Cell c) {
    if (empty()) {
      min = max = c;
      return;
    }
    min = {std::min(min.x, c.x), std::min(min.y, c.y)};
    max = {std::max(max.x, c.x), std::max(max.y, c.y)};
  }
  [[nodiscard]] Box grown(int margin) const {
    return Box{{min.x - margin, min.y - margin}, {max.x + margin, max.y + margin}};
  }
};

/// Dense storage of one value per cell over a box that grows on demand (doubling), so
/// unbounded growth (§4, §6.1) costs amortised constant time per new cell.
template <typename T>
class Grid {
 public:
  explicit Grid(T fill = T{}) : fill_(fill) {}
  Grid(Box box, T fill) : fill_(fill) { reserve(box); }

  /// The value at `c`, or the fill value outside the allocated box.
  [[nodiscard]] T get(Cell c) const {
    const std::int64_t i = index(c);
    return i < 0 ? fill_ : data_[static_cast<std::size_t>(i)];
  }
  /// The low three bits of each cell of the 3x3 block around `c`, packed three bits a cell:
  /// the cell at offset (ox, oy) at bits 3k to 3k + 2, k = (ox + 1) + 3 * (oy + 1). For byte
  /// grids of flags: each row is one 4-byte load, folded without branches (a robot's local view).
  [[nodiscard]] std::uint32_t packed3x3(Cell c) const requires std::is_same_v<T, std::uint8_t> {
    const std::int64_t lx = std::int64_t{c.x} - origin_.x;
    const std::int64_t ly = std::int64_t{c.y} - origin_.y;
    if (lx < 1 || ly < 1 || lx + 2 > width_ || ly + 2 > height_) return packed3x3_slow(c);
    return packed3x3_at(ly * width_ + lx);
  }
  /// packed3x3 around the cell at storage index `i`, which must not lie on the allocated box's
  /// outermost ring (so its whole 3x3 is in storage): no bounds check.
  [[nodiscard]] std::uint32_t packed3x3_at(std::int64_t i) const requires std::is_same_v<T, std::uint8_t> {
    const std::uint8_t* r0 = data_.data() + i - width_ - 1;
    std::uint32_t packed = 0;
    for (int row = 0; row < 3; ++row) {
      std::uint32_t x = 0;
      std::memcpy(&x, r0 + row * width_, sizeof x);  // the storage is padded: never past its end
      packed |= pack_row(x) << (9 * row);
    }
    return packed;
  }
  /// The storage index of `c`, or -1 outside the allocated box (for layers that share one box).
  [[nodiscard]] std::int64_t index(Cell c) const {
    const std::int64_t lx = std::int64_t{c.x} - origin_.x;
    const std::int64_t ly = std::int64_t{c.y} - origin_.y;
    // unsigned compares fold the four bounds tests into two, combined without branching
    const bool inside =
        static_cast<bool>(static_cast<int>(static_cast<std::uint64_t>(lx) < static_cast<std::uint64_t>(width_)) &
                          static_cast<int>(static_cast<std::uint64_t>(ly) < static_cast<std::uint64_t>(height_)));
    return inside ? ly * width_ + lx : -1;
  }
  /// Asks the processor to bring the three storage rows of the 3x3 block around storage index
  /// `i` into its cache (a hint: it changes nothing, and an index off the storage is ignored).
  void prefetch3x3(std::int64_t i) const {
    const std::int64_t size = static_cast<std::int64_t>(data_.size());
    for (const std::int64_t j : {i - width_ - 1, i - 1, i + width_ - 1})
      if (j >= 0 && j < size) __builtin_prefetch(data_.data() + j);
  }
  /// The value at a storage index from index() (not -1).
  [[nodiscard]] T& at_index(std::int64_t i) { return data_[static_cast<std::size_t>(i)]; }
  [[nodiscard]] T at_index(std::int64_t i) const { return data_[static_cast<std::size_t>(i)]; }
  /// The box a grid allocated over `old` grows to so that it holds `c`: by half its length,
  /// only along an axis on which `c` lies outside, so a long thin structure keeps a long thin grid.
  [[nodiscard]] static Box grown_to_hold(Box old, Cell c) {
    Box b = old;
    b.include(c);
    const bool out_x = old.empty() || c.x < old.min.x || c.x > old.max.x;
    const bool out_y = old.empty() || c.y < old.min.y || c.y > old.max.y;
    const auto mx = static_cast<std::int32_t>(out_x ? std::max<std::int64_t>(8, b.width() / 2) : 0);
    const auto my = static_cast<std::int32_t>(out_y ? std::max<std::int64_t>(8, b.height() / 2) : 0);
    return Box{{b.min.x - mx, b.min.y - my}, {b.max.x + mx, b.max.y + my}};
  }
  /// Sets the value at `c`, growing the box when `c` lies outside it.
  void set(Cell c, T v) {
    const std::int64_t lx = std::int64_t{c.x} - origin_.x;
    const std::int64_t ly = std::int64_t{c.y} - origin_.y;
    if (lx >= 0 && ly >= 0 && lx < width_ && ly < height_) {
      data_[static_cast<std::size_t>(ly * width_ + lx)] = v;
      return;
    }
    if (!allocated().contains(c)) reserve(grown_to_hold(allocated(), c));
    data_[static_cast<std::size_t>((std::int64_t{c.y} - origin_.y) * width_ + (std::int64_t{c.x} - origin_.x))] = v;
  }
  /// Makes sure `box` is allocated, keeping the current contents.
  void reserve(Box box) {
    Box target = allocated();
    if (target.empty()) {
      target = box;
    } else {
      target.include(box.min);
      target.include(box.max);
    }
    if (!allocated().empty() && target.min == origin_ && target.width() == width_ && target.height() == height_) return;
    // kPad spare elements at the end let flags3x3 load a whole word at the last cell
    std::vector<T> next(static_cast<std::size_t>(target.width() * target.height()) + kPad, fill_);
    for (std::int64_t y = 0; y < height_; ++y)
      for (std::int64_t x = 0; x < width_; ++x) {
        const std::int64_t nx = x + origin_.x - target.min.x;
        const std::int64_t ny = y + origin_.y - target.min.y;
        next[static_cast<std::size_t>(ny * target.width() + nx)] = data_[static_cast<std::size_t>(y * width_ + x)];
      }
    data_ = std::move(next);
    origin_ = target.min;
    width_ = target.width();
    height_ = target.height();
  }
  [[nodiscard]] Box allocated() const {
    if (width_ == 0) return Box{};
    return Box{origin_,
               {static_cast<std::int32_t>(origin_.x + width_ - 1), static_cast<std::int32_t>(origin_.y + height_ - 1)}};
  }
  [[nodiscard]] T fill() const { return fill_; }

 private:
  [[gnu::noinline]] unsigned mask3x3_not_slow(Cell c, T value) const {
    unsigned m = 0;
    for (int oy = -1; oy <= 1; ++oy)
      for (int ox = -1; ox <= 1; ++ox)
        if (get(Cell{c.x + ox, c.y + oy}) != value) m |= 1U << ((ox + 1) + 3 * (oy + 1));
    return m;
  }

  static constexpr std::size_t kPad = sizeof(std::uint32_t);

  /// The low three bits of the first three bytes of `x`, side by side.
  static std::uint32_t pack_row(std::uint32_t x) { return (x & 7U) | ((x >> 5) & 070U) | ((x >> 10) & 0700U); }
  [[gnu::noinline]] std::uint32_t packed3x3_slow(Cell c) const {
    std::uint32_t packed = 0;
    for (int oy = -1; oy <= 1; ++oy)
      for (int ox = -1; ox <= 1; ++ox)
        packed |= (static_cast<std::uint32_t>(get(Cell{c.x + ox, c.y + oy})) & 7U) << (3 * ((ox + 1) + 3 * (oy + 1)));
    return packed;
  }

  T fill_;
  Cell origin_{0, 0};
  std::int64_t width_ = 0;
  std::int64_t height_ = 0;
  std::vector<T> data_;
};

}  // namespace swarmbuild::lattice
