#include "swarmbuild/io/shape_file.hpp"

#include <png.h>

#include <fmt/format.h>
#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <optional>
#include <utility>

#include "swarmbuild/output/input_file.hpp"
#include "swarmbuild/output/text.hpp"

namespace swarmbuild::io {

using lattice::Box;
using lattice::Cell;
using shape::kMaxCells;
using shape::kMaxExtent;

namespace {

constexpr std::string_view kPngSignature{"\x89PNG\r\n\x1a\n", 8};
/// The largest |X| or |Y| a rectangles file may name, so that every sum stays far from overflow.
constexpr std::int64_t kMaxCoordinate = 1'000'000'000;

[[noreturn]] void fail(const std::string& path, std::string_view message) {
  throw ShapeFileError(fmt::format("{}: {}", path, message));
}

[[noreturn]] void fail_at(const std::string& path, std::int64_t line, std::int64_t col, std::string_view message) {
  throw ShapeFileError(fmt::format("{}:{}:{}: {}", path, line, col, message));
}

/// A byte as it should appear inside quotes in a one-line message.
std::string quoted(unsigned char c) {
  if (c == '\'' || c == '\\') return fmt::format("'\\{}'", static_cast<char>(c));
  if (c == '\t') return "'\\t'";
  if (c == '\r') return "'\\r'";
  if (c < 0x20 || c >= 0x7f) return fmt::format("'\\x{:02X}'", static_cast<unsigned>(c));
  return fmt::format("'{}'", static_cast<char>(c));
}

/// A token as it should appear inside quotes in a one-line message (escaped, and cut when long).
std::string quoted(std::string_view token) {
  std::string out = "'";
  for (std::size_t i = 0; i < token.size() && i < 32; ++i) {
    const std::string q = quoted(static_cast<unsigned char>(token[i]));
    out += q.substr(1, q.size() - 2);
  }
  if (token.size() > 32) out += "...";
  return out + "'";
}

/// Calls `f(line_number, line)` for every line of `text`, 1-based, without the '\n' or a trailing '\r'.
/// A final line without '\n' counts; the empty piece after a final '\n' does not.
template <typename F>
void for_each_line(std::string_view text, F f) {
  std::int64_t number = 0;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(start, end - start);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    f(++number, line);
    start = end + 1;
  }
}

void check_size(std::string_view content, const std::string& path) {
  if (static_cast<std::int64_t>(content.size()) > kMaxFileBytes)
    fail(path, fmt::format("file is larger than the limit of {} bytes", kMaxFileBytes));
}

/// Fails unless the box of file positions stays within kMaxExtent; `line`/`col` name the cell that grew it.
void check_extent(const Box& box, const std::string& path, std::int64_t line, std::int64_t col, const char* unit) {
  if (box.width() > kMaxExtent || box.height() > kMaxExtent)
    fail_at(path, line, col,
            fmt::format("the shape's bounding box grows to {} by {} {}, more than the limit of {} in width or height",
                        box.width(), box.height(), unit, kMaxExtent));
}

std::string read_bytes(const std::string& path) {
  // the one reader of input files: a regular file only, never waiting on a FIFO or a device
  output::InputText in = output::read_input_file(path, static_cast<std::uint64_t>(kMaxFileBytes));
  // the name escaped: one holding a NUL byte would cut a message passed on as C text (Python's)
  if (!in.problem.empty()) fail(output::one_line(path), in.problem);
  return std::move(in.text);
}

bool has_extension(const std::string& path, std::string_view ext) {
  if (path.size() < ext.size()) return false;
  return std::equal(ext.begin(), ext.end(), path.end() - static_cast<std::ptrdiff_t>(ext.size()),
                    [](char a, char b) { return a == std::tolower(static_cast<unsigned char>(b)); });
}

/// True when the first line that is neither blank nor a '#' comment starts with "rect" or "marker".
bool looks_like_rectangles(std::string_view text) {
  std::optional<bool> answer;
  for_each_line(text, [&](std::int64_t, std::string_view line) {
    if (answer) return;
    const std::size_t first = line.find_first_not_of(" \t");
    if (first == std::string_view::npos || line[first] == '#') return;
    line.remove_prefix(first);
    answer = line.starts_with("rect") || line.starts_with("marker");
  });
  return answer.value_or(false);
}

// ---- text grid ----------------------------------------------------------------------------

struct Position {
  std::int64_t line = 0;
  std::int64_t col = 0;
};

// ---- rectangles ---------------------------------------------------------------------------

struct Token {
  std::string_view text;
  std::int64_t col = 0;
};

struct Rect {
  std::int64_t x = 0, y = 0, w = 0, h = 0;
};

std::vector<Token> tokenize(std::string_view line) {
  std::vector<Token> tokens;
  std::size_t i = 0;
  while (i < line.size()) {
    if (line[i] == ' ' || line[i] == '\t') {
      ++i;
      continue;
    }
    std::size_t end = i;
    while (end < line.size() && line[end] != ' ' && line[end] != '\t') ++end;
    tokens.push_back(Token{line.substr(i, end - i), static_cast<std::int64_t>(i) + 1});
    i = end;
  }
  return tokens;
}

std::int64_t parse_integer(const Token& t, const std::string& path, std::int64_t line) {
  std::int64_t value = 0;
  const char* first = t.text.data();
  const char* last = first + t.text.size();
  const auto [ptr, ec] = std::from_chars(first, last, value);
  if (ec == std::errc::result_out_of_range)
    fail_at(path, line, t.col, fmt::format("integer {} is out of range", quoted(t.text)));
  if (ec != std::errc{} || ptr != last)
    fail_at(path, line, t.col, fmt::format("expected an integer, got {}", quoted(t.text)));
  return value;
}

std::int64_t parse_coordinate(const Token& t, const std::string& path, std::int64_t line) {
  const std::int64_t v = parse_integer(t, path, line);
  if (v < -kMaxCoordinate || v > kMaxCoordinate)
    fail_at(path, line, t.col, fmt::format("coordinate {} is out of range (at most {} either way)", v, kMaxCoordinate));
  return v;
}

std::int64_t parse_length(const Token& t, const char* name, const std::string& path, std::int64_t line) {
  const std::int64_t v = parse_integer(t, path, line);
  if (v < 1) fail_at(path, line, t.col, fmt::format("{} must be at least 1, got {}", name, v));
  if (v > kMaxExtent)
    fail_at(path, line, t.col, fmt::format("{} {} is more than the limit of {}", name, v, kMaxExtent));
  return v;
}

}  // namespace

LoadedShape parse_text_grid(std::string_view text, const std::string& path) {
  check_size(text, path);
  // collect the blocks in file coordinates (x = column, y = -line, so y grows north)
  std::vector<Cell> blocks;
  Box box;
  std::optional<Position> marker;
  for_each_line(text, [&](std::int64_t line, std::string_view row) {
    for (std::size_t i = 0; i < row.size(); ++i) {
      const auto c = static_cast<unsigned char>(row[i]);
      const auto col = static_cast<std::int64_t>(i) + 1;
      if (c == '.' || c == ' ') continue;
      if (c != '#' && c != 'M') fail_at(path, line, col, fmt::format("unknown character {}", quoted(c)));
      if (c == 'M') {
        if (marker)
          fail_at(path, line, col, fmt::format("second marker 'M' (the first is at {}:{})", marker->line, marker->col));
        marker = Position{line, col};
      }
      if (static_cast<std::int64_t>(blocks.size()) >= kMaxCells)
        fail_at(path, line, col, fmt::format("more than {} target cells, the limit", kMaxCells));
      const Cell cell{static_cast<std::int32_t>(col), static_cast<std::int32_t>(-line)};
      box.include(cell);
      check_extent(box, path, line, col, "cells");
      blocks.push_back(cell);
    }
  });
  if (!marker) fail(path, "no marker 'M'");

  // translate so the marker lands on the origin, and map lattice cells back to line:col
  const Position m = *marker;
  LoadedShape out{
      shape::Shape::from_cells(blocks, Cell{static_cast<std::int32_t>(m.col), static_cast<std::int32_t>(-m.line)}),
      path, nullptr};
  out.locate = [path, m](Cell c) { return fmt::format("{}:{}:{}", path, m.line - c.y, m.col + c.x); };
  return out;
}

LoadedShape parse_rectangles(std::string_view text, const std::string& path) {
  check_size(text, path);
  // parse every line, checking each rectangle and the growing bounding box as it comes
  std::vector<Rect> rects;
  std::optional<Cell> marker;
  Position marker_at;
  std::int64_t min_x = 0, min_y = 0, max_x = -1, max_y = -1;
  for_each_line(text, [&](std::int64_t line, std::string_view row) {
    row = row.substr(0, row.find('#'));
    const std::vector<Token> tokens = tokenize(row);
    if (tokens.empty()) return;
    const Token& keyword = tokens[0];
    const std::size_t fields = keyword.text == "rect" ? 4 : (keyword.text == "marker" ? 2 : 0);
    if (fields == 0)
      fail_at(path, line, keyword.col,
              fmt::format("unknown keyword {} (expected 'rect' or 'marker')", quoted(keyword.text)));
    if (tokens.size() != fields + 1) {
      const std::int64_t col = tokens.size() > fields + 1 ? tokens[fields + 1].col : keyword.col;
      fail_at(path, line, col,
              fmt::format("'{}' takes {} numbers ({}), got {}", keyword.text, fields, fields == 4 ? "X Y W H" : "X Y",
                          tokens.size() - 1));
    }
    if (fields == 2) {
      if (marker)
        fail_at(path, line, keyword.col,
                fmt::format("second 'marker' line (the first is at {}:{})", marker_at.line, marker_at.col));
      marker = Cell{static_cast<std::int32_t>(parse_coordinate(tokens[1], path, line)),
                    static_cast<std::int32_t>(parse_coordinate(tokens[2], path, line))};
      marker_at = Position{line, keyword.col};
      return;
    }
    Rect r{parse_coordinate(tokens[1], path, line), parse_coordinate(tokens[2], path, line),
           parse_length(tokens[3], "width", path, line), parse_length(tokens[4], "height", path, line)};
    // a bound on what a file may allocate before the union is counted
    if (static_cast<std::int64_t>(rects.size()) >= kMaxRectangles)
      fail_at(path, line, keyword.col, fmt::format("more than {} rectangles, the limit", kMaxRectangles));
    if (r.w * r.h > kMaxCells)
      fail_at(path, line, tokens[3].col,
              fmt::format("area {} x {} = {} is more than the limit of {} cells", r.w, r.h, r.w * r.h, kMaxCells));
    if (rects.empty()) {
      min_x = r.x, min_y = r.y, max_x = r.x + r.w - 1, max_y = r.y + r.h - 1;
    } else {
      min_x = std::min(min_x, r.x), min_y = std::min(min_y, r.y);
      max_x = std::max(max_x, r.x + r.w - 1), max_y = std::max(max_y, r.y + r.h - 1);
    }
    if (max_x - min_x + 1 > kMaxExtent || max_y - min_y + 1 > kMaxExtent)
      fail_at(path, line, keyword.col,
              fmt::format(
                  "the rectangles' bounding box grows to {} by {} cells, more than the limit of {} in width or height",
                  max_x - min_x + 1, max_y - min_y + 1, kMaxExtent));
    rects.push_back(r);
  });

  // the marker: present once, inside some rectangle
  if (!marker) fail(path, "no 'marker' line");
  const Cell m = *marker;
  const bool inside = std::any_of(rects.begin(), rects.end(), [&](const Rect& r) {
    return m.x >= r.x && m.x < r.x + r.w && m.y >= r.y && m.y < r.y + r.h;
  });
  if (!inside)
    fail_at(path, marker_at.line, marker_at.col, fmt::format("marker ({}, {}) is not inside any rectangle", m.x, m.y));

  // rasterise the union row by row: a 2D difference array whose events are kept per row
  const auto width = static_cast<std::size_t>(max_x - min_x + 1);
  const auto height = static_cast<std::size_t>(max_y - min_y + 1);
  std::vector<std::vector<std::pair<std::size_t, int>>> events(height + 1);
  for (const Rect& r : rects) {
    const auto x0 = static_cast<std::size_t>(r.x - min_x), x1 = x0 + static_cast<std::size_t>(r.w);
    const auto y0 = static_cast<std::size_t>(r.y - min_y), y1 = y0 + static_cast<std::size_t>(r.h);
    events[y0].emplace_back(x0, 1);
    events[y0].emplace_back(x1, -1);
    events[y1].emplace_back(x0, -1);
    events[y1].emplace_back(x1, 1);
  }
  std::vector<int> column_sums(width + 1, 0);
  std::vector<Cell> cells;
  for (std::size_t y = 0; y < height; ++y) {
    for (const auto& [x, delta] : events[y]) column_sums[x] += delta;
    int cover = 0;
    for (std::size_t x = 0; x < width; ++x) {
      cover += column_sums[x];
      if (cover <= 0) continue;
      if (static_cast<std::int64_t>(cells.size()) >= kMaxCells)
        fail(path, fmt::format("the rectangles cover more than {} cells, the limit", kMaxCells));
      cells.push_back(Cell{static_cast<std::int32_t>(min_x + static_cast<std::int64_t>(x)),
                           static_cast<std::int32_t>(min_y + static_cast<std::int64_t>(y))});
    }
  }

  LoadedShape out{shape::Shape::from_cells(cells, m), path, nullptr};
  out.locate = [path, m](Cell c) { return fmt::format("{}:cell {},{}", path, c.x + m.x, c.y + m.y); };
  return out;
}

LoadedShape parse_png(std::string_view bytes, const std::string& path) {
  check_size(bytes, path);
  // read the header first, and refuse oversized images before any pixel is decoded
  png_image image;
  std::memset(&image, 0, sizeof image);
  image.version = PNG_IMAGE_VERSION;
  struct Freer {
    png_image* image;
    ~Freer() { png_image_free(image); }
  } freer{&image};
  if (png_image_begin_read_from_memory(&image, bytes.data(), bytes.size()) == 0)
    fail(path, fmt::format("not a readable PNG image: {}", image.message));
  if (image.width > static_cast<png_uint_32>(kMaxExtent) || image.height > static_cast<png_uint_32>(kMaxExtent))
    fail(path, fmt::format("image is {} by {} pixels, more than the limit of {} in width or height", image.width,
                           image.height, kMaxExtent));

  // decode to 8-bit sRGB with straight alpha, whatever the file's colour type
  image.format = PNG_FORMAT_RGBA;
  std::vector<png_byte> pixels(PNG_IMAGE_SIZE(image));
  if (png_image_finish_read(&image, nullptr, pixels.data(), 0, nullptr) == 0)
    fail(path, fmt::format("corrupt PNG image: {}", image.message));

  // classify the pixels: chromatic is the marker, dark is a block; positions are 1-based row:col
  std::vector<Cell> blocks;
  std::optional<Position> marker;
  const std::size_t w = image.width;
  for (std::size_t row = 0; row < image.height; ++row)
    for (std::size_t col = 0; col < w; ++col) {
      const png_byte* p = &pixels[(row * w + col) * 4];
      if (p[3] < 128) continue;
      const int hi = std::max({p[0], p[1], p[2]});
      const int lo = std::min({p[0], p[1], p[2]});
      const bool chromatic = hi - lo >= 96;
      const bool dark = 299 * p[0] + 587 * p[1] + 114 * p[2] < 128'000;
      if (!chromatic && !dark) continue;
      const Position at{static_cast<std::int64_t>(row) + 1, static_cast<std::int64_t>(col) + 1};
      if (chromatic) {
        if (marker)
          fail_at(path, at.line, at.col,
                  fmt::format("second marker pixel (the first is at {}:{}); exactly one pixel may be chromatic",
                              marker->line, marker->col));
        marker = at;
      }
      if (static_cast<std::int64_t>(blocks.size()) >= kMaxCells)
        fail_at(path, at.line, at.col, fmt::format("more than {} block pixels, the limit", kMaxCells));
      blocks.push_back(Cell{static_cast<std::int32_t>(col), -static_cast<std::int32_t>(row)});
    }
  if (!marker) fail(path, "no marker pixel (one pixel must be chromatic: max(r,g,b) - min(r,g,b) >= 96)");

  const Position m = *marker;
  LoadedShape out{shape::Shape::from_cells(
                      blocks, Cell{static_cast<std::int32_t>(m.col - 1), static_cast<std::int32_t>(1 - m.line)}),
                  path, nullptr};
  out.locate = [path, m](Cell c) { return fmt::format("{}:{}:{}", path, m.line - c.y, m.col + c.x); };
  return out;
}

LoadedShape load_shape_file(const std::string& path) {
  const std::string bytes = read_bytes(path);
  if (bytes.starts_with(kPngSignature)) return parse_png(bytes, path);
  if (has_extension(path, ".png")) fail(path, "not a PNG image (the file does not start with the PNG signature)");
  if (has_extension(path, ".rects") || looks_like_rectangles(bytes)) return parse_rectangles(bytes, path);
  return parse_text_grid(bytes, path);
}

LoadedShape scale_shape(const LoadedShape& s, int k) {
  if (k < 1) fail(s.path, fmt::format("--scale {}: must be at least 1", k));
  const std::int64_t cells = s.shape.size() * k * k;
  const Box box = s.shape.bounds();
  if (cells > kMaxCells)
    fail(s.path,
         fmt::format(
             "--scale {}: the shape's {} cells become {}, more than the limit of {} (at most --scale {})", k,
             s.shape.size(), cells, kMaxCells,
             static_cast<std::int64_t>(std::sqrt(static_cast<double>(kMaxCells) /
                                                 static_cast<double>(std::max<std::int64_t>(1, s.shape.size()))))));
  if (box.width() * k > kMaxExtent || box.height() * k > kMaxExtent)
    fail(s.path,
         fmt::format("--scale {}: the shape's {} by {} cells become {} by {}, more than the limit of {} in width "
                     "or height",
                     k, box.width(), box.height(), box.width() * k, box.height() * k, kMaxExtent));
  std::vector<Cell> out;
  out.reserve(static_cast<std::size_t>(cells));
  for (const Cell c : s.shape.cells())
    for (int j = 0; j < k; ++j)
      for (int i = 0; i < k; ++i) out.push_back(Cell{c.x * k + i, c.y * k + j});
  LoadedShape scaled;
  scaled.shape = shape::Shape::from_cells(out, shape::Shape::marker());
  scaled.path = s.path;
  scaled.locate = [locate = s.locate, path = s.path, k](Cell c) {
    const Cell from{c.x >= 0 ? c.x / k : -((-c.x + k - 1) / k), c.y >= 0 ? c.y / k : -((-c.y + k - 1) / k)};
    return (locate ? locate(from) : fmt::format("{}:cell {},{}", path, from.x, from.y)) + fmt::format(" (x{})", k);
  };
  return scaled;
}

std::vector<std::string> check_shape(const LoadedShape& s) {
  std::vector<std::string> lines;
  for (const shape::Problem& p : shape::validate(s.shape)) {
    if (p.where.empty()) lines.push_back(fmt::format("{}: {}", s.path, p.what));
    for (const Cell c : p.where) {
      const std::string at = s.locate ? s.locate(c) : fmt::format("{}:cell {},{}", s.path, c.x, c.y);
      lines.push_back(fmt::format("{}: {}", at, p.what));
    }
  }
  return lines;
}

std::string one_line(const std::vector<std::string>& problems, const std::string& path) {
  if (problems.empty()) return "";
  if (problems.size() == 1) return problems.front();
  return fmt::format("{} (and {} more problems: swarmbuild shape check {})", problems.front(), problems.size() - 1,
                     path);
}

bool load_valid_shape(const std::string& path, shape::Shape& out, std::string& error) {
  try {
    LoadedShape loaded = load_shape_file(path);
    if (const std::vector<std::string> problems = check_shape(loaded); !problems.empty()) {
      error = one_line(problems, path);
      return false;
    }
    out = std::move(loaded.shape);
    return true;
  } catch (const ShapeFileError& e) {
    error = e.what();
    return false;
  }
}

std::string to_text_grid(const std::vector<Cell>& blocks) {
  Box box;
  for (const Cell c : blocks) box.include(c);
  if (box.empty()) return "";
  const std::int64_t stride = box.width() + 1;
  if (stride * box.height() > (std::int64_t{1} << 30)) throw std::length_error("to_text_grid: bounding box too large");
  // one row per line, north first, each ending in '\n'
  std::string out(static_cast<std::size_t>(stride * box.height()), '.');
  for (std::int64_t row = 0; row < box.height(); ++row) out[static_cast<std::size_t>(row * stride + stride - 1)] = '\n';
  for (const Cell c : blocks) {
    const std::int64_t row = std::int64_t{box.max.y} - c.y;
    const std::int64_t col = std::int64_t{c.x} - box.min.x;
    out[static_cast<std::size_t>(row * stride + col)] = (c == Cell{0, 0}) ? 'M' : '#';
  }
  return out;
}

}  // namespace swarmbuild::io
