#pragma once
/// \file
/// Cells and directions of the square lattice (paper §3, Fig. 1): the structure's implicit
/// coordinate system, with the marker at the origin and y growing north.

#include <array>
#include <compare>
#include <cstdint>
#include <functional>
#include <string>

namespace swarmbuild::lattice {

/// One cell of the unbounded square lattice.
struct Cell {
  std::int32_t x = 0;
  std::int32_t y = 0;
  friend constexpr auto operator<=>(const Cell&, const Cell&) = default;
};

/// The four lattice directions, in counter-clockwise order starting east.
enum class Dir : std::uint8_t { east = 0, north = 1, west = 2, south = 3 };

inline constexpr std::array<Dir, 4> kAllDirs = {Dir::east, Dir::north, Dir::west, Dir::south};

/// The two axes of the lattice: rows run along x, columns along y.
enum class Axis : std::uint8_t { row = 0, column = 1 };

[[nodiscard]] constexpr int index(Dir d) { return static_cast<int>(d); }
[[nodiscard]] constexpr Dir dir_from_index(int i) { return static_cast<Dir>(((i % 4) + 4) % 4); }
/// The direction a quarter turn counter-clockwise (to the left) of `d`.
[[nodiscard]] constexpr Dir left_of(Dir d) { return dir_from_index(index(d) + 1); }
/// The direction a quarter turn clockwise (to the right) of `d`.
[[nodiscard]] constexpr Dir right_of(Dir d) { return dir_from_index(index(d) + 3); }
[[nodiscard]] constexpr Dir opposite(Dir d) { return dir_from_index(index(d) + 2); }
/// The axis along which a move in direction `d` travels.
[[nodiscard]] constexpr Axis axis_of(Dir d) { return (d == Dir::east || d == Dir::west) ? Axis::row : Axis::column; }
[[nodiscard]] constexpr Axis other(Axis a) { return a == Axis::row ? Axis::column : Axis::row; }

namespace detail {
// lookups rather than comparisons: a robot's direction is data, and branches on it mispredict
inline constexpr std::array<int, 4> kDx = {1, 0, -1, 0};
inline constexpr std::array<int, 4> kDy = {0, 1, 0, -1};
}  // namespace detail
[[nodiscard]] constexpr int dx(Dir d) { return detail::kDx[static_cast<std::size_t>(d) & 3U]; }
[[nodiscard]] constexpr int dy(Dir d) { return detail::kDy[static_cast<std::size_t>(d) & 3U]; }

/// The neighbour of `c` one step in direction `d`.
[[nodiscard]] constexpr Cell neighbour(Cell c, Dir d) { return Cell{c.x + dx(d), c.y + dy(d)}; }

[[nodiscard]] constexpr int manhattan(Cell a, Cell b) {
  return (a.x > b.x ? a.x - b.x : b.x - a.x) + (a.y > b.y ? a.y - b.y : b.y - a.y);
}

[[nodiscard]] const char* to_string(Dir d);
[[nodiscard]] std::string to_string(Cell c);

}  // namespace swarmbuild::lattice

template <>
struct std::hash<swarmbuild::lattice::Cell> {
  std::size_t operator()(const swarmbuild::lattice::Cell& c) const noexcept {
    return std::hash<std::uint64_t>{}((static_cast<std::uint64_t>(static_cast<std::uint32_t>(c.x)) << 32) |
                                      static_cast<std::uint32_t>(c.y));
  }
};
