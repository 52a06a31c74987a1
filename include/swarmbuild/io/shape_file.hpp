#pragma once
/// \file
/// Loading target shapes (paper §5.2) from files: a text grid, a list of rectangles, or a PNG
/// image. The formats, limits and messages are described in docs/shape-files.md.

#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "swarmbuild/lattice/cell.hpp"
#include "swarmbuild/shape/shape.hpp"
#include "swarmbuild/shape/validate.hpp"

namespace swarmbuild::io {

/// Thrown for unreadable or malformed shape files; what() is one line "FILE:LINE:COL: message"
/// (or "FILE: message" when no position applies).
class ShapeFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The largest shape file, in bytes, that the loader reads.
inline constexpr std::int64_t kMaxFileBytes = std::int64_t{256} << 20;
/// The most `rect` lines a rectangles file may hold.
inline constexpr std::int64_t kMaxRectangles = 1'000'000;

/// A shape read from a file, with the way back from lattice cells to positions in that file.
struct LoadedShape {
  /// The target in lattice coordinates, marker at (0, 0), y growing north.
  shape::Shape shape;
  /// The path the shape was read from, as given.
  std::string path;
  /// The position of a lattice cell in the file's own coordinates: "FILE:LINE:COL" for text grids,
  /// "FILE:ROW:COL" (1-based pixel row and column) for PNG images, "FILE:cell X,Y" (the coordinates as
  /// written in the file) for rectangle files, which have no line per cell.
  std::function<std::string(lattice::Cell)> locate;
};

/// Loads a shape file, choosing the format by content/extension: PNG (magic bytes), rectangles (.rects
/// extension, or first non-comment line starting with "rect" or "marker"), else the text grid. A file
/// named *.png without the PNG signature is an error rather than a text grid.
/// Throws ShapeFileError when the file cannot be read ("FILE: cannot read: <reason>"), is larger than
/// kMaxFileBytes, is malformed, or holds a shape beyond shape::kMaxCells or shape::kMaxExtent.
[[nodiscard]] LoadedShape load_shape_file(const std::string& path);

/// `s` magnified `k` times: each cell (x, y) becomes the k x k cells (k x + i, k y + j), so the
/// marker stays at (0, 0); `locate` names the file's cell a scaled cell came from. Throws
/// ShapeFileError, before allocating anything, when the result would exceed shape::kMaxCells
/// cells or shape::kMaxExtent in width or height (the limits of a shape file), or k < 1.
[[nodiscard]] LoadedShape scale_shape(const LoadedShape& s, int k);

/// Parses text-grid content given in memory (path used only in messages): '#' a target cell, 'M' the
/// marker's target cell (exactly one), '.' or ' ' empty; the first line is the north edge.
[[nodiscard]] LoadedShape parse_text_grid(std::string_view text, const std::string& path);
/// Parses rectangles content given in memory (path used only in messages): "marker X Y" once and
/// "rect X Y W H" lines (X, Y the south-west cell, y north), '#' starting a comment.
[[nodiscard]] LoadedShape parse_rectangles(std::string_view text, const std::string& path);
/// Decodes PNG bytes given in memory (path used only in messages): dark pixels are target cells, the one
/// chromatic pixel is the marker, pixel row 0 is the north edge.
[[nodiscard]] LoadedShape parse_png(std::string_view bytes, const std::string& path);

/// shape::validate() on the shape, each problem formatted "FILE:LINE:COL: what" via locate (one line
/// each; a problem naming several cells gives one line per cell, one naming none gives "FILE: what").
[[nodiscard]] std::vector<std::string> check_shape(const LoadedShape& s);

/// check_shape()'s problems of the file at `path` in one line, as `run` says them: the first,
/// and how many more `swarmbuild shape check PATH` lists; "" when there are none.
[[nodiscard]] std::string one_line(const std::vector<std::string>& problems, const std::string& path);

/// Loads the shape file at `path` and checks it: true and the shape in `out`, or false and one
/// line in `error` (the ShapeFileError's message, or one_line() of its problems).
[[nodiscard]] bool load_valid_shape(const std::string& path, shape::Shape& out, std::string& error);

/// The text-grid rendering of a set of blocks: '#' block, 'M' the marker cell (0,0) when it holds a block,
/// '.' empty, first line the north edge, over the blocks' bounding box; ends with '\n'. Duplicates are
/// allowed; no blocks gives "". Throws std::length_error when the box holds more than 2^30 cells.
[[nodiscard]] std::string to_text_grid(const std::vector<lattice::Cell>& blocks);

}  // namespace swarmbuild::io
