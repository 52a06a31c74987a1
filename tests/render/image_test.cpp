// Snapshots and panels are checked by their real pixels: the paper's colour at a block's cell,
// a robot's, an attaching robot's, a cell still to build and one never to build (Figs. 5, 7);
// each block side in its Fig. 6 grey; the image size; the panel's left-to-right, top-to-bottom
// layout.

#include <cairo.h>
#include <gtest/gtest.h>

#include <cstring>

#include "swarmbuild/render/image.hpp"

namespace swarmbuild {
namespace {

using lattice::Cell;
using render::Rgb;
using world::SideState;

/// A decoded PNG.
struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint32_t> pixels;
  [[nodiscard]] Rgb at(int x, int y) const {
    const std::uint32_t p =
        pixels[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)];
    return Rgb{static_cast<std::uint8_t>(p >> 16), static_cast<std::uint8_t>(p >> 8), static_cast<std::uint8_t>(p)};
  }
};

struct PngSource {
  const std::string* bytes;
  std::size_t pos = 0;
};

cairo_status_t read_png(void* closure, unsigned char* data, unsigned int length) {
  auto* s = static_cast<PngSource*>(closure);
  if (s->pos + length > s->bytes->size()) return CAIRO_STATUS_READ_ERROR;
  std::memcpy(data, s->bytes->data() + s->pos, length);
  s->pos += length;
  return CAIRO_STATUS_SUCCESS;
}

Image decode_png(const std::string& png) {
  PngSource src{&png};
  cairo_surface_t* s = cairo_image_surface_create_from_png_stream(read_png, &src);
  EXPECT_EQ(cairo_surface_status(s), CAIRO_STATUS_SUCCESS);
  Image img;
  img.width = cairo_image_surface_get_width(s);
  img.height = cairo_image_surface_get_height(s);
  const int stride = cairo_image_surface_get_stride(s);
  const unsigned char* data = cairo_image_surface_get_data(s);
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x)
      img.pixels.push_back(reinterpret_cast<const std::uint32_t*>(data + static_cast<std::ptrdiff_t>(y) * stride)[x] &
                           0xffffffU);
  cairo_surface_destroy(s);
  return img;
}

/// A 5x5 target (marker at its centre) with three blocks, in an 11x11 view.
render::Trace small_trace() {
  render::Trace t;
  t.target = shape::Shape::square(5);
  t.view = t.target.bounds().grown(3);
  t.goal_blocks = 25;
  t.has_sides = true;
  t.robot_count = 4;
  t.frames = 41;
  t.sites.assign(41, 3);
  t.blocks = {{0, {0, 0}, -1}, {10, {1, 0}, 0}, {20, {1, 1}, 1}};
  t.info = {{"name", "test square"}, {"summary", {{"algorithm", "communicative"}, {"completed", false}}}};
  return t;
}

render::Frame small_frame() {
  render::Frame f;
  f.step = 20;
  f.blocks = 3;
  f.available_sites = 3;
  f.robots = {{{-1, 0}, world::RobotPhase::follow, true, true},
              {{2, 1}, world::RobotPhase::attaching, true, true},
              {{4, 4}, world::RobotPhase::approach, true, true},
              {{-2, 2}, world::RobotPhase::outside, true, false}};
  f.sides = {{SideState::done, SideState::open, SideState::open, SideState::open},
             {SideState::open, SideState::done, SideState::done, SideState::corner},
             {SideState::closed, SideState::open, SideState::corner, SideState::done}};
  return f;
}

/// The pixel at the centre of cell `c`, offset by (dx, dy) cells (dy up the screen).
Rgb cell_pixel(const Image& img, const render::SnapshotLayout& l, Cell c, double dx = 0, double dy = 0) {
  const auto [x, y] = l.cell_origin(c);
  return img.at(x + static_cast<int>(l.cell_px * (0.5 + dx)), y + static_cast<int>(l.cell_px * (0.5 - dy)));
}

TEST(Snapshot, UsesThePapersColoursForBlocksRobotsAndCells) {
  const render::Trace t = small_trace();
  const render::ImageStyle style{16, false};
  const Image img = decode_png(render::snapshot_image(t, small_frame(), style, render::ImageFormat::png));
  const render::SnapshotLayout l = render::snapshot_layout(t, style);
  EXPECT_EQ(cell_pixel(img, l, {1, 0}), render::palette::kBlock);
  EXPECT_EQ(cell_pixel(img, l, {1, 1}), render::palette::kBlock);
  EXPECT_EQ(cell_pixel(img, l, {-1, 0}), render::palette::kRobot);
  EXPECT_EQ(cell_pixel(img, l, {2, 1}), render::palette::kAttaching);
  EXPECT_EQ(cell_pixel(img, l, {4, 4}), render::palette::kRobot);
  EXPECT_EQ(cell_pixel(img, l, {-2, -2}), render::palette::kToBuild);
  EXPECT_EQ(cell_pixel(img, l, {-4, -4}), render::palette::kNever);
  EXPECT_EQ(cell_pixel(img, l, {3, 0}), render::palette::kNever);
  // a robot off the grid is not drawn: its last cell shows the target
  EXPECT_EQ(cell_pixel(img, l, {-2, 2}), render::palette::kToBuild);
  // the marker is a white block with a dark dot
  EXPECT_EQ(cell_pixel(img, l, {0, 0}), render::palette::kInk);
  EXPECT_EQ(cell_pixel(img, l, {0, 0}, 0.35, 0.35), render::palette::kBlock);
  // blocks not yet placed by this frame are not drawn
  render::Frame early = small_frame();
  early.blocks = 2;
  const Image before = decode_png(render::snapshot_image(t, early, style, render::ImageFormat::png));
  EXPECT_EQ(cell_pixel(before, l, {1, 1}), render::palette::kToBuild);
  // the dark edge between two neighbouring blocks
  const auto [x, y] = l.cell_origin({1, 1});
  EXPECT_EQ(img.at(x + 8, y + 15), render::palette::kBlockEdge);
  EXPECT_EQ(img.at(x + 8, y + 16), render::palette::kBlockEdge);
}

TEST(Snapshot, ColoursEachBlockSideByItsStateAsInFigureSix) {
  const render::Trace t = small_trace();
  const render::ImageStyle style{24, true};
  const Image img = decode_png(render::snapshot_image(t, small_frame(), style, render::ImageFormat::png));
  const render::SnapshotLayout l = render::snapshot_layout(t, style);
  const auto side = [](SideState s) { return render::palette::kSide[static_cast<int>(s)]; };
  const render::Frame f = small_frame();
  for (std::size_t b = 1; b < 3; ++b) {
    const Cell c = t.blocks[b].cell;
    EXPECT_EQ(cell_pixel(img, l, c, 0.3, 0), side(f.sides[b][0])) << "east of block " << b;
    EXPECT_EQ(cell_pixel(img, l, c, 0, 0.3), side(f.sides[b][1])) << "north of block " << b;
    EXPECT_EQ(cell_pixel(img, l, c, -0.3, 0), side(f.sides[b][2])) << "west of block " << b;
    EXPECT_EQ(cell_pixel(img, l, c, 0, -0.3), side(f.sides[b][3])) << "south of block " << b;
  }
  // the four greys are told apart
  EXPECT_NE(render::palette::kSide[1], render::palette::kSide[2]);
  EXPECT_NE(render::palette::kSide[2], render::palette::kSide[3]);
}

TEST(Snapshot, HasTheSizeItsLayoutPromisesAtAnyCellSize) {
  const render::Trace t = small_trace();
  for (const int px : {4, 10, 32}) {
    const render::ImageStyle style{px, false};
    const render::SnapshotLayout l = render::snapshot_layout(t, style);
    const Image img = decode_png(render::snapshot_image(t, small_frame(), style, render::ImageFormat::png));
    EXPECT_EQ(img.width, l.width);
    EXPECT_EQ(img.height, l.height);
    EXPECT_EQ(l.map_width, 11 * px);
    EXPECT_EQ(l.map_height, 11 * px);
    // the legend sits below the map
    EXPECT_GT(l.height, l.map_y + l.map_height + px);
    EXPECT_EQ(cell_pixel(img, l, {1, 0}), render::palette::kBlock) << px;
  }
}

TEST(Snapshot, WritesSvgOfTheSameSize) {
  const render::Trace t = small_trace();
  const render::ImageStyle style{16, false};
  const std::string svg = render::snapshot_image(t, small_frame(), style, render::ImageFormat::svg);
  const render::SnapshotLayout l = render::snapshot_layout(t, style);
  EXPECT_EQ(svg.rfind("<?xml", 0), 0U);
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_NE(svg.find("width=\"" + std::to_string(l.width) + "px\""), std::string::npos) << svg.substr(0, 300);
  EXPECT_NE(svg.find("fill:rgb(100%,100%,100%)"), std::string::npos);
}

TEST(Panel, LaysTilesOutLeftToRightThenTopToBottom) {
  const render::Trace t = small_trace();
  const render::ImageStyle style{8, false};
  std::vector<render::Frame> frames;
  for (int i = 0; i < 5; ++i) {
    render::Frame f = small_frame();
    f.step = i * 10;
    f.blocks = static_cast<std::size_t>(std::min(i + 1, 3));
    f.robots.clear();
    frames.push_back(f);
  }
  const render::PanelLayout p = render::panel_layout(t, frames.size(), 3, style);
  ASSERT_EQ(p.tiles.size(), 5U);
  EXPECT_EQ(p.columns, 3);
  EXPECT_EQ(p.rows, 2);
  EXPECT_GT(p.tiles[1].first, p.tiles[0].first);
  EXPECT_EQ(p.tiles[1].second, p.tiles[0].second);
  EXPECT_GT(p.tiles[2].first, p.tiles[1].first);
  EXPECT_EQ(p.tiles[3].first, p.tiles[0].first);
  EXPECT_GT(p.tiles[3].second, p.tiles[0].second + p.map_height);
  const Image img = decode_png(render::panel_image(t, frames, 3, style, render::ImageFormat::png));
  EXPECT_EQ(img.width, p.width);
  EXPECT_EQ(img.height, p.height);
  // block (1, 1) arrives in the third snapshot: dark grey before, white from then on
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const auto [x, y] = p.tiles[i];
    const Rgb c = img.at(x + (1 - t.view.min.x) * 8 + 4, y + (t.view.max.y - 1) * 8 + 4);
    EXPECT_EQ(c, i >= 2 ? render::palette::kBlock : render::palette::kToBuild) << "tile " << i;
  }
  // an about-square sheet when no column count is given
  EXPECT_EQ(render::panel_layout(t, 12, 0, style).columns, 4);
  EXPECT_EQ(render::panel_layout(t, 9, 0, style).columns, 3);
}

TEST(Raster, IsEvenSizedRgbOfTheSnapshot) {
  const render::Trace t = small_trace();
  const render::ImageStyle style{7, false};
  const render::Raster r = render::snapshot_raster(t, small_frame(), style);
  EXPECT_EQ(r.width % 2, 0);
  EXPECT_EQ(r.height % 2, 0);
  ASSERT_EQ(r.rgb.size(), static_cast<std::size_t>(r.width) * static_cast<std::size_t>(r.height) * 3U);
  const render::SnapshotLayout l = render::snapshot_layout(t, style);
  const auto [x, y] = l.cell_origin({1, 0});
  const std::size_t o =
      (static_cast<std::size_t>(y + 3) * static_cast<std::size_t>(r.width) + static_cast<std::size_t>(x + 3)) * 3;
  EXPECT_EQ((Rgb{r.rgb[o], r.rgb[o + 1], r.rgb[o + 2]}), render::palette::kBlock);
}

}  // namespace
}  // namespace swarmbuild
