#pragma once
/// \file
/// Pictures of a run drawn with cairo: snapshots like the paper's Figs. 5 and 7, a contact
/// sheet of successive snapshots (left to right, top to bottom), and raw frames for video.
/// Colours are the paper's: blocks white, robots grey, robots attaching light grey, cells still
/// to be built dark grey, cells never to be built black; with side states, each block side as
/// in Fig. 6 (open white, corner light grey, closed medium grey, done dark grey). Every image has
/// a status line, a colour key and a scale bar.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "swarmbuild/render/frame.hpp"
#include "swarmbuild/render/trace.hpp"

namespace swarmbuild::render {

/// An sRGB colour.
struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
  friend bool operator==(const Rgb&, const Rgb&) = default;
};

/// The paper's palette (Figs. 5-7), shared with the browser viewer.
namespace palette {
inline constexpr Rgb kBlock{255, 255, 255};
inline constexpr Rgb kRobot{128, 128, 128};
inline constexpr Rgb kAttaching{200, 200, 200};
inline constexpr Rgb kToBuild{64, 64, 64};
inline constexpr Rgb kNever{0, 0, 0};
inline constexpr Rgb kBlockEdge{0, 0, 0};
inline constexpr Rgb kCache{150, 150, 150};
inline constexpr Rgb kPage{255, 255, 255};
inline constexpr Rgb kInk{20, 20, 20};
/// Fig. 6, indexed by world::SideState (open, closed, corner, done).
inline constexpr Rgb kSide[4] = {{255, 255, 255}, {140, 140, 140}, {200, 200, 200}, {80, 80, 80}};
}  // namespace palette

enum class ImageFormat : std::uint8_t { png, svg };

/// How pictures are drawn.
struct ImageStyle {
  /// Pixels (SVG: points) per lattice cell.
  int cell_px = 16;
  /// Colour each block side by its state, as in Fig. 6 (communicative blocks only).
  bool side_states = false;
};

/// Where things land in a snapshot, for callers and tests that look at pixels.
struct SnapshotLayout {
  int width = 0;
  int height = 0;
  /// The map's top-left pixel; cell (x, y) spans [map_x + (x - view.min.x) * cell_px, ...).
  int map_x = 0;
  int map_y = 0;
  int map_width = 0;
  int map_height = 0;
  int cell_px = 0;
  lattice::Box view;
  /// The top-left pixel of cell `c` (y grows north, so rows are flipped).
  [[nodiscard]] std::pair<int, int> cell_origin(lattice::Cell c) const {
    return {map_x + (c.x - view.min.x) * cell_px, map_y + (view.max.y - c.y) * cell_px};
  }
};

/// The layout of a snapshot of `t` in `style` (the same for every frame of a trace).
[[nodiscard]] SnapshotLayout snapshot_layout(const Trace& t, const ImageStyle& style);

/// One snapshot of frame `f`: the map, a status line, the key and a scale bar. PNG or SVG bytes.
[[nodiscard]] std::string snapshot_image(const Trace& t, const Frame& f, const ImageStyle& style, ImageFormat format);

/// Where things land in a panel.
struct PanelLayout {
  int width = 0;
  int height = 0;
  int columns = 0;
  int rows = 0;
  /// Top-left pixel of each tile's map, in frame order.
  std::vector<std::pair<int, int>> tiles;
  int map_width = 0;
  int map_height = 0;
};

/// The layout of a panel of `count` frames in `columns` columns (0: about square).
[[nodiscard]] PanelLayout panel_layout(const Trace& t, std::size_t count, int columns, const ImageStyle& style);

/// A contact sheet of `frames`, left to right and top to bottom (Figs. 5 and 7), each tile
/// labelled with its step, one key and scale bar below. Precondition: `frames` is not empty.
[[nodiscard]] std::string panel_image(const Trace& t, std::span<const Frame> frames, int columns,
                                      const ImageStyle& style, ImageFormat format);

/// A snapshot as packed 8-bit RGB rows (for video), its size rounded up to even numbers.
struct Raster {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;
};
[[nodiscard]] Raster snapshot_raster(const Trace& t, const Frame& f, const ImageStyle& style);

}  // namespace swarmbuild::render
