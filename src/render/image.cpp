#include "swarmbuild/render/image.hpp"

#include <cairo-svg.h>
#include <cairo.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

// fontconfig, under cairo's text, loses a few small allocations (about 1 kB) for the life of
// the process; LeakSanitizer would report them as ours
#if defined(__SANITIZE_ADDRESS__)
#define SWARMBUILD_LSAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define SWARMBUILD_LSAN 1
#endif
#endif
#ifdef SWARMBUILD_LSAN
extern "C" const char* __lsan_default_suppressions();
extern "C" const char* __lsan_default_suppressions() { return "leak:libfontconfig.so\n"; }
extern "C" const char* __lsan_default_options();
extern "C" const char* __lsan_default_options() { return "print_suppressions=0"; }
#endif

namespace swarmbuild::render {

using lattice::Box;
using lattice::Cell;

namespace {

/// A robot in the act of attaching or removing a block (drawn light grey).
bool busy(const RobotMark& r) {
  return r.phase == world::RobotPhase::attaching || r.phase == world::RobotPhase::removing;
}

// --- cairo handles that clean up after themselves

struct SurfaceDeleter {
  void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
};
struct ContextDeleter {
  void operator()(cairo_t* c) const { cairo_destroy(c); }
};
using Surface = std::unique_ptr<cairo_surface_t, SurfaceDeleter>;
using Context = std::unique_ptr<cairo_t, ContextDeleter>;

constexpr const char* kFont = "DejaVu Sans";

void set_colour(cairo_t* cr, Rgb c) { cairo_set_source_rgb(cr, c.r / 255.0, c.g / 255.0, c.b / 255.0); }

double font_size(const ImageStyle& s) { return std::max(10.0, s.cell_px * 0.75); }
int margin_px(const ImageStyle& s) { return std::max(6, s.cell_px / 2); }
double line_height(const ImageStyle& s) { return std::ceil(font_size(s) * 1.6); }
/// The dark edge between neighbouring blocks, so each block reads as one (none when tiny).
double edge_px(int cell_px) { return cell_px >= 6 ? std::max(1.0, std::round(cell_px * 0.06)) : 0.0; }

int map_width(const Trace& t, const ImageStyle& s) { return static_cast<int>(t.view.width()) * s.cell_px; }
int map_height(const Trace& t, const ImageStyle& s) { return static_cast<int>(t.view.height()) * s.cell_px; }

void use_font(cairo_t* cr, const ImageStyle& s, bool bold = false) {
  cairo_select_font_face(cr, kFont, CAIRO_FONT_SLANT_NORMAL, bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, font_size(s));
}

double text_width(cairo_t* cr, const std::string& text) {
  cairo_text_extents_t e;
  cairo_text_extents(cr, text.c_str(), &e);
  return e.x_advance;
}

/// A context on a 1x1 surface, for measuring text before the real surface exists.
struct Scratch {
  Surface surface{cairo_image_surface_create(CAIRO_FORMAT_RGB24, 1, 1)};
  Context cr{cairo_create(surface.get())};
};

// --- the map

void draw_map(cairo_t* cr, const Trace& t, const Frame& f, const ImageStyle& st, double ox, double oy) {
  const Box v = t.view;
  const double cs = st.cell_px;
  const auto px = [&](Cell c) { return ox + (c.x - v.min.x) * cs; };
  const auto py = [&](Cell c) { return oy + (v.max.y - c.y) * cs; };
  cairo_save(cr);
  cairo_rectangle(cr, ox, oy, map_width(t, st), map_height(t, st));
  cairo_clip(cr);
  // cells never to be built: black
  set_colour(cr, palette::kNever);
  cairo_paint(cr);
  // cells still to be built: dark grey, one rectangle per run of a row
  // the target of this frame: a later one may have taken over (then_shape)
  const shape::Shape& target = t.target_at(f.step);
  if (target.bounded()) {
    const std::vector<Cell>& cells = target.cells();
    for (std::size_t i = 0; i < cells.size();) {
      std::size_t j = i;
      while (j + 1 < cells.size() && cells[j + 1].y == cells[i].y && cells[j + 1].x == cells[j].x + 1) ++j;
      if (cells[i].y >= v.min.y && cells[i].y <= v.max.y)
        cairo_rectangle(cr, px(cells[i]), py(cells[i]), (cells[j].x - cells[i].x + 1) * cs, cs);
      i = j + 1;
    }
    set_colour(cr, palette::kToBuild);
    cairo_fill(cr);
  }
  // blocks: a dark edge, then the face (white, or the four side states of Fig. 6)
  const std::size_t nblocks = std::min(f.blocks, t.blocks.size());
  const bool sides = st.side_states && t.has_sides && f.sides.size() >= nblocks;
  // with side states a wider edge frames each block, so "done" stands out from the dark target
  const double g = sides ? std::max(edge_px(st.cell_px), std::round(st.cell_px * 0.1)) : edge_px(st.cell_px);
  for (std::size_t b = 0; b < nblocks; ++b) {
    const Cell c = t.blocks[b].cell;
    if (v.contains(c) && t.shows(b, f.step)) cairo_rectangle(cr, px(c), py(c), cs, cs);
  }
  set_colour(cr, palette::kBlockEdge);
  cairo_fill(cr);
  if (!sides) {
    for (std::size_t b = 0; b < nblocks; ++b) {
      const Cell c = t.blocks[b].cell;
      if (v.contains(c) && t.shows(b, f.step)) cairo_rectangle(cr, px(c) + g, py(c) + g, cs - 2 * g, cs - 2 * g);
    }
    set_colour(cr, palette::kBlock);
    cairo_fill(cr);
  } else {
    // one triangle per side, from the block's centre to the two corners on that side
    for (int state = 0; state < 4; ++state) {
      for (std::size_t b = 0; b < nblocks; ++b) {
        const Cell c = t.blocks[b].cell;
        if (!v.contains(c) || !t.shows(b, f.step)) continue;
        const double x0 = px(c) + g, y0 = py(c) + g, x1 = px(c) + cs - g, y1 = py(c) + cs - g;
        const double cx = px(c) + cs / 2, cy = py(c) + cs / 2;
        for (const lattice::Dir d : lattice::kAllDirs) {
          if (static_cast<int>(f.sides[b][lattice::index(d)]) != state) continue;
          cairo_move_to(cr, cx, cy);
          switch (d) {
            case lattice::Dir::east:
              cairo_line_to(cr, x1, y0);
              cairo_line_to(cr, x1, y1);
              break;
            case lattice::Dir::north:
              cairo_line_to(cr, x0, y0);
              cairo_line_to(cr, x1, y0);
              break;
            case lattice::Dir::west:
              cairo_line_to(cr, x0, y0);
              cairo_line_to(cr, x0, y1);
              break;
            case lattice::Dir::south:
              cairo_line_to(cr, x0, y1);
              cairo_line_to(cr, x1, y1);
              break;
          }
          cairo_close_path(cr);
        }
      }
      set_colour(cr, palette::kSide[state]);
      cairo_fill(cr);
    }
    // the diagonals that part the four sides
    for (std::size_t b = 0; b < nblocks; ++b) {
      const Cell c = t.blocks[b].cell;
      if (!v.contains(c) || !t.shows(b, f.step)) continue;
      const double x0 = px(c) + g, y0 = py(c) + g, x1 = px(c) + cs - g, y1 = py(c) + cs - g;
      cairo_move_to(cr, x0, y0);
      cairo_line_to(cr, x1, y1);
      cairo_move_to(cr, x1, y0);
      cairo_line_to(cr, x0, y1);
    }
    set_colour(cr, palette::kBlockEdge);
    cairo_set_line_width(cr, std::max(0.5, cs * 0.04));
    cairo_stroke(cr);
  }
  // the marker: a small dark dot on the seed block (white-ringed over the side states)
  if (nblocks > 0 && t.shows(0, f.step) && v.contains(Cell{0, 0})) {
    cairo_new_sub_path(cr);
    cairo_arc(cr, px(Cell{0, 0}) + cs / 2, py(Cell{0, 0}) + cs / 2, cs * 0.14, 0, 2 * M_PI);
    set_colour(cr, palette::kInk);
    if (sides) {
      cairo_fill_preserve(cr);
      set_colour(cr, palette::kBlock);
      cairo_set_line_width(cr, std::max(1.0, cs * 0.06));
      cairo_stroke(cr);
    } else {
      cairo_fill(cr);
    }
  }
  // caches: a ring with a cross
  for (const Cell c : t.caches) {
    if (!v.contains(c)) continue;
    const double cx = px(c) + cs / 2, cy = py(c) + cs / 2, r = cs * 0.38;
    cairo_new_sub_path(cr);
    cairo_arc(cr, cx, cy, r, 0, 2 * M_PI);
    cairo_move_to(cr, cx - r * 0.7, cy - r * 0.7);
    cairo_line_to(cr, cx + r * 0.7, cy + r * 0.7);
    cairo_move_to(cr, cx + r * 0.7, cy - r * 0.7);
    cairo_line_to(cr, cx - r * 0.7, cy + r * 0.7);
  }
  set_colour(cr, palette::kCache);
  cairo_set_line_width(cr, std::max(1.0, cs * 0.1));
  cairo_stroke(cr);
  // robots: grey discs, light grey while attaching; a ring when empty-handed
  for (const bool attaching : {false, true}) {
    bool any_ring = false;
    for (const RobotMark& r : f.robots) {
      if (!r.on_grid || !v.contains(r.pos) || busy(r) != attaching) continue;
      const double cx = px(r.pos) + cs / 2, cy = py(r.pos) + cs / 2;
      if (r.carrying || attaching) {
        cairo_new_sub_path(cr);
        cairo_arc(cr, cx, cy, cs * 0.42, 0, 2 * M_PI);
      } else {
        any_ring = true;
      }
    }
    set_colour(cr, attaching ? palette::kAttaching : palette::kRobot);
    cairo_fill(cr);
    if (!any_ring) continue;
    for (const RobotMark& r : f.robots) {
      if (!r.on_grid || !v.contains(r.pos) || r.carrying || busy(r)) continue;
      cairo_new_sub_path(cr);
      cairo_arc(cr, px(r.pos) + cs / 2, py(r.pos) + cs / 2, cs * 0.34, 0, 2 * M_PI);
    }
    cairo_set_line_width(cr, std::max(1.0, cs * 0.14));
    set_colour(cr, palette::kRobot);
    cairo_stroke(cr);
  }
  cairo_restore(cr);
}

// --- the key and the scale bar

enum class Key : std::uint8_t {
  block,
  marker,
  robot,
  empty,
  attaching,
  to_build,
  never,
  cache,
  side0,
  side1,
  side2,
  side3
};

struct KeyItem {
  Key key;
  std::string label;
};

std::vector<KeyItem> key_items(const Trace& t, const ImageStyle& st) {
  std::vector<KeyItem> k;
  if (st.side_states && t.has_sides) {
    k.push_back({Key::side0, "open side"});
    k.push_back({Key::side2, "corner"});
    k.push_back({Key::side1, "closed"});
    k.push_back({Key::side3, "done"});
  } else {
    k.push_back({Key::block, "block"});
  }
  k.push_back({Key::marker, "marker"});
  k.push_back({Key::robot, "robot with a block"});
  if (!t.caches.empty() || t.has_removals) k.push_back({Key::empty, "robot without a block"});
  k.push_back({Key::attaching, t.has_removals ? "robot attaching or removing" : "robot attaching"});
  if (t.target.bounded()) {
    k.push_back({Key::to_build, "still to build"});
    k.push_back({Key::never, "never built"});
  } else {
    k.push_back({Key::never, "empty"});
  }
  if (!t.caches.empty()) k.push_back({Key::cache, "cache"});
  return k;
}

void draw_swatch(cairo_t* cr, Key key, double x, double y, double s) {
  const double g = std::max(1.0, std::round(s * 0.08));
  const auto square = [&](Rgb face) {
    cairo_rectangle(cr, x, y, s, s);
    set_colour(cr, palette::kBlockEdge);
    cairo_fill(cr);
    cairo_rectangle(cr, x + g, y + g, s - 2 * g, s - 2 * g);
    set_colour(cr, face);
    cairo_fill(cr);
  };
  const auto disc = [&](Rgb fill, bool ring) {
    cairo_new_sub_path(cr);
    cairo_arc(cr, x + s / 2, y + s / 2, ring ? s * 0.34 : s * 0.45, 0, 2 * M_PI);
    set_colour(cr, fill);
    if (ring) {
      cairo_set_line_width(cr, s * 0.14);
      cairo_stroke(cr);
    } else {
      cairo_fill_preserve(cr);
      set_colour(cr, palette::kInk);
      cairo_set_line_width(cr, 0.6);
      cairo_stroke(cr);
    }
  };
  switch (key) {
    case Key::block:
      square(palette::kBlock);
      break;
    case Key::marker:
      square(palette::kBlock);
      cairo_arc(cr, x + s / 2, y + s / 2, s * 0.16, 0, 2 * M_PI);
      set_colour(cr, palette::kInk);
      cairo_fill(cr);
      break;
    case Key::robot:
      disc(palette::kRobot, false);
      break;
    case Key::empty:
      disc(palette::kRobot, true);
      break;
    case Key::attaching:
      disc(palette::kAttaching, false);
      break;
    case Key::to_build:
      cairo_rectangle(cr, x, y, s, s);
      set_colour(cr, palette::kToBuild);
      cairo_fill(cr);
      break;
    case Key::never:
      cairo_rectangle(cr, x, y, s, s);
      set_colour(cr, palette::kNever);
      cairo_fill(cr);
      break;
    case Key::cache:
      cairo_new_sub_path(cr);
      cairo_arc(cr, x + s / 2, y + s / 2, s * 0.38, 0, 2 * M_PI);
      cairo_move_to(cr, x + s * 0.23, y + s * 0.23);
      cairo_line_to(cr, x + s * 0.77, y + s * 0.77);
      cairo_move_to(cr, x + s * 0.77, y + s * 0.23);
      cairo_line_to(cr, x + s * 0.23, y + s * 0.77);
      set_colour(cr, palette::kCache);
      cairo_set_line_width(cr, s * 0.12);
      cairo_stroke(cr);
      break;
    case Key::side0:
    case Key::side1:
    case Key::side2:
    case Key::side3:
      square(palette::kSide[static_cast<int>(key) - static_cast<int>(Key::side0)]);
      break;
  }
}

/// The scale bar's length in cells: 1, 2, 5, 10, 20, 50, ... fitting in about a third of `width`.
int scale_cells(const Trace& t, const ImageStyle& st, double width) {
  int best = 1;
  for (int k = 1; k <= 100'000; k *= 10)
    for (const int m : {1, 2, 5})
      if (k * m * st.cell_px <= width / 3 && k * m <= t.view.width()) best = std::max(best, k * m);
  return best;
}

/// Lays out (and, when `draw`, draws) the status line, the key and the scale bar in a box of
/// `width` at (x, y); returns the height used.
double legend(cairo_t* cr, const Trace& t, const ImageStyle& st, const std::string& status, double x, double y,
              double width, bool draw) {
  const double fs = font_size(st);
  const double lh = line_height(st);
  double cy = y;
  // the status line
  if (!status.empty()) {
    use_font(cr, st, true);
    if (draw) {
      set_colour(cr, palette::kInk);
      cairo_move_to(cr, x, cy + fs);
      cairo_show_text(cr, status.c_str());
    }
    cy += lh;
  }
  // the colour key, flowing onto further lines as needed
  use_font(cr, st);
  double cx = x;
  for (const KeyItem& k : key_items(t, st)) {
    const double w = fs + fs * 0.4 + text_width(cr, k.label);
    if (cx > x && cx + w > x + width) {
      cx = x;
      cy += lh;
    }
    if (draw) {
      draw_swatch(cr, k.key, cx, cy + fs * 0.1, fs);
      set_colour(cr, palette::kInk);
      cairo_move_to(cr, cx + fs * 1.4, cy + fs * 0.95);
      cairo_show_text(cr, k.label.c_str());
    }
    cx += w + fs;
  }
  cy += lh;
  // the scale bar: k cells in alternating black and white, with its length written beside it
  const int k = scale_cells(t, st, width);
  if (draw) {
    const double bar_h = std::max(4.0, fs * 0.45);
    const double by = cy + fs * 0.35;
    const int parts = k <= 10 ? k : 10;
    const double part = static_cast<double>(k) * st.cell_px / parts;
    for (int i = 0; i < parts; ++i) {
      cairo_rectangle(cr, x + i * part, by, part, bar_h);
      set_colour(cr, i % 2 == 0 ? palette::kInk : palette::kPage);
      cairo_fill(cr);
    }
    cairo_rectangle(cr, x + 0.5, by + 0.5, k * st.cell_px - 1.0, bar_h - 1.0);
    set_colour(cr, palette::kInk);
    cairo_set_line_width(cr, 1.0);
    cairo_stroke(cr);
    const std::string label = fmt::format("{} cell{}  ({} px per cell)", k, k == 1 ? "" : "s", st.cell_px);
    cairo_move_to(cr, x + k * st.cell_px + fs * 0.6, cy + fs * 0.95);
    cairo_show_text(cr, label.c_str());
  }
  cy += lh;
  return cy - y;
}

std::string status_text(std::int64_t step, std::size_t blocks, std::int64_t goal, std::int64_t carrying,
                        std::int32_t sites) {
  return fmt::format("step {}  \u00b7  {} of {} blocks  \u00b7  {} carrying  \u00b7  {} sites", step, blocks, goal,
                     carrying, sites);
}

std::string status_line(const Trace& t, const Frame& f) {
  // the goal of the target this frame builds (a later one may have taken over: then_shape)
  return status_text(f.step, f.in_structure(), t.goal_at(f.step), f.carrying(), f.available_sites);
}

/// The widest status line any frame of `t` can have, so every snapshot of a run is one size.
double widest_status(cairo_t* cr, const Trace& t, const ImageStyle& st) {
  std::int64_t goal = t.goal_blocks;
  for (const Retarget& r : t.retargets) goal = std::max(goal, r.goal_blocks);
  const auto blocks =
      static_cast<std::size_t>(std::max<std::int64_t>(goal, static_cast<std::int64_t>(t.blocks.size())));
  const std::int32_t sites = t.sites.empty() ? 0 : *std::max_element(t.sites.begin(), t.sites.end());
  use_font(cr, st, true);
  return text_width(cr, status_text(t.last_step(), blocks, goal, t.robot_count, sites));
}

std::string panel_title(const Trace& t) {
  const nlohmann::json& s = t.info.contains("summary") ? t.info["summary"] : nlohmann::json::object();
  const std::string name = t.info.value("name", std::string("run"));
  const std::string algorithm = s.value("algorithm", std::string());
  const std::string outcome =
      s.value("completed", false) ? "completed" : (s.value("stuck", false) ? "stuck" : "stopped");
  return fmt::format("{}  \u00b7  {} robots  \u00b7  {} blocks  \u00b7  {} after {} steps", name, t.robot_count,
                     algorithm.empty() ? "?" : algorithm, outcome, t.last_step());
}

// --- surfaces to bytes

cairo_status_t append_bytes(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

/// Draws with `paint` on a new surface of the given size and returns it as PNG or SVG bytes.
template <typename Paint>
std::string render_to_bytes(int width, int height, ImageFormat format, Paint paint) {
  std::string out;
  Surface surface;
  if (format == ImageFormat::svg) {
    surface.reset(cairo_svg_surface_create_for_stream(append_bytes, &out, width, height));
    cairo_svg_surface_set_document_unit(surface.get(), CAIRO_SVG_UNIT_PX);
  } else {
    surface.reset(cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height));
  }
  if (cairo_surface_status(surface.get()) != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error(fmt::format("cannot make a {}x{} image", width, height));
  {
    Context cr(cairo_create(surface.get()));
    set_colour(cr.get(), palette::kPage);
    cairo_paint(cr.get());
    paint(cr.get());
  }
  if (format == ImageFormat::png) {
    cairo_surface_flush(surface.get());
    if (cairo_surface_write_to_png_stream(surface.get(), append_bytes, &out) != CAIRO_STATUS_SUCCESS)
      throw std::runtime_error("cannot encode PNG");
  } else {
    cairo_surface_finish(surface.get());
  }
  return out;
}

}  // namespace

SnapshotLayout snapshot_layout(const Trace& t, const ImageStyle& style) {
  Scratch s;
  const int m = margin_px(style);
  SnapshotLayout l;
  l.cell_px = style.cell_px;
  l.view = t.view;
  l.map_width = map_width(t, style);
  l.map_height = map_height(t, style);
  const int content = std::max({l.map_width, static_cast<int>(std::ceil(widest_status(s.cr.get(), t, style))),
                                static_cast<int>(font_size(style) * 20)});
  l.map_x = m + (content - l.map_width) / 2;
  l.map_y = m;
  const double lh = legend(s.cr.get(), t, style, "status", m, 0, content, false);
  l.width = content + 2 * m;
  l.height = m + l.map_height + m + static_cast<int>(std::ceil(lh)) + m / 2;
  return l;
}

std::string snapshot_image(const Trace& t, const Frame& f, const ImageStyle& style, ImageFormat format) {
  const SnapshotLayout l = snapshot_layout(t, style);
  const int m = margin_px(style);
  return render_to_bytes(l.width, l.height, format, [&](cairo_t* cr) {
    draw_map(cr, t, f, style, l.map_x, l.map_y);
    legend(cr, t, style, status_line(t, f), m, l.map_y + l.map_height + m, l.width - 2 * m, true);
  });
}

PanelLayout panel_layout(const Trace& t, std::size_t count, int columns, const ImageStyle& style) {
  Scratch s;
  PanelLayout p;
  const int n = static_cast<int>(std::max<std::size_t>(count, 1));
  p.columns = columns > 0 ? std::min(columns, n) : static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n))));
  p.rows = (n + p.columns - 1) / p.columns;
  p.map_width = map_width(t, style);
  p.map_height = map_height(t, style);
  const int m = margin_px(style);
  const int label = static_cast<int>(line_height(style));
  const int grid_w = p.columns * p.map_width + (p.columns - 1) * m;
  use_font(s.cr.get(), style, true);
  const int content = std::max({grid_w, static_cast<int>(std::ceil(text_width(s.cr.get(), panel_title(t)))),
                                static_cast<int>(font_size(style) * 20)});
  const int x0 = m + (content - grid_w) / 2;
  for (int i = 0; i < static_cast<int>(count); ++i) {
    const int col = i % p.columns, row = i / p.columns;
    p.tiles.emplace_back(x0 + col * (p.map_width + m), m + row * (p.map_height + label + m));
  }
  const int grid_h = p.rows * (p.map_height + label + m);
  const double lh = legend(s.cr.get(), t, style, "title", m, 0, content, false);
  p.width = content + 2 * m;
  p.height = m + grid_h + static_cast<int>(std::ceil(lh)) + m / 2;
  return p;
}

std::string panel_image(const Trace& t, std::span<const Frame> frames, int columns, const ImageStyle& style,
                        ImageFormat format) {
  if (frames.empty()) throw std::invalid_argument("panel_image: no frames");
  const PanelLayout p = panel_layout(t, frames.size(), columns, style);
  const int m = margin_px(style);
  const double fs = font_size(style);
  return render_to_bytes(p.width, p.height, format, [&](cairo_t* cr) {
    for (std::size_t i = 0; i < frames.size(); ++i) {
      const auto [x, y] = p.tiles[i];
      draw_map(cr, t, frames[i], style, x, y);
      // each tile's step and block count beneath it
      use_font(cr, style);
      set_colour(cr, palette::kInk);
      const std::string label = fmt::format("step {}  \u00b7  {} blocks", frames[i].step, frames[i].in_structure());
      cairo_move_to(cr, x, y + p.map_height + fs * 1.15);
      cairo_show_text(cr, label.c_str());
    }
    const int legend_y = m + p.rows * (p.map_height + static_cast<int>(line_height(style)) + m);
    legend(cr, t, style, panel_title(t), m, legend_y, p.width - 2 * m, true);
  });
}

Raster snapshot_raster(const Trace& t, const Frame& f, const ImageStyle& style) {
  const SnapshotLayout l = snapshot_layout(t, style);
  const int m = margin_px(style);
  Raster r;
  r.width = l.width + (l.width & 1);
  r.height = l.height + (l.height & 1);
  Surface surface(cairo_image_surface_create(CAIRO_FORMAT_RGB24, r.width, r.height));
  if (cairo_surface_status(surface.get()) != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error(fmt::format("cannot make a {}x{} image", r.width, r.height));
  {
    Context cr(cairo_create(surface.get()));
    set_colour(cr.get(), palette::kPage);
    cairo_paint(cr.get());
    draw_map(cr.get(), t, f, style, l.map_x, l.map_y);
    legend(cr.get(), t, style, status_line(t, f), m, l.map_y + l.map_height + m, l.width - 2 * m, true);
  }
  cairo_surface_flush(surface.get());
  // cairo's RGB24 is one native-endian 32-bit word per pixel, 0x00RRGGBB
  const unsigned char* data = cairo_image_surface_get_data(surface.get());
  const int stride = cairo_image_surface_get_stride(surface.get());
  r.rgb.resize(static_cast<std::size_t>(r.width) * static_cast<std::size_t>(r.height) * 3);
  std::size_t o = 0;
  for (int y = 0; y < r.height; ++y) {
    const auto* row = reinterpret_cast<const std::uint32_t*>(data + static_cast<std::ptrdiff_t>(y) * stride);
    for (int x = 0; x < r.width; ++x) {
      const std::uint32_t p = row[x];
      r.rgb[o++] = static_cast<std::uint8_t>((p >> 16) & 0xffU);
      r.rgb[o++] = static_cast<std::uint8_t>((p >> 8) & 0xffU);
      r.rgb[o++] = static_cast<std::uint8_t>(p & 0xffU);
    }
  }
  return r;
}

}  // namespace swarmbuild::render
