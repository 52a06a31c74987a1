#include "swarmbuild/io/shape_file.hpp"

#include <gtest/gtest.h>
#include <png.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <string>
#include <vector>

namespace swarmbuild::io {
namespace {

namespace fs = std::filesystem;
using lattice::Cell;

/// The message of the ShapeFileError that `f` throws, or "" when it throws none.
template <typename F>
std::string error_of(F f) {
  try {
    (void)f();
  } catch (const ShapeFileError& e) {
    return e.what();
  }
  return "";
}

// ---- text grid ----------------------------------------------------------------------------

TEST(TextGrid, ParsesCellsIntoLatticeCoordinatesWithMarkerAtOriginAndYGrowingNorth) {
  const LoadedShape s = parse_text_grid("#..\n.M#\n##\n", "f.txt");
  // line 1 is the north edge: its block lies one row north of the marker, one column west
  const std::vector<Cell> expected = {Cell{-1, -1}, Cell{0, -1}, Cell{0, 0}, Cell{1, 0}, Cell{-1, 1}};
  EXPECT_EQ(s.shape.cells(), expected);
  EXPECT_TRUE(s.shape.contains(Cell{0, 0}));
  EXPECT_EQ(s.path, "f.txt");
}

TEST(TextGrid, LocateMapsLatticeCellsBackToLineAndColumn) {
  const LoadedShape s = parse_text_grid("#..\n.M#\n##\n", "f.txt");
  EXPECT_EQ(s.locate(Cell{0, 0}), "f.txt:2:2");
  EXPECT_EQ(s.locate(Cell{-1, 1}), "f.txt:1:1");
  EXPECT_EQ(s.locate(Cell{1, 0}), "f.txt:2:3");
  EXPECT_EQ(s.locate(Cell{0, -1}), "f.txt:3:2");
}

TEST(TextGrid, AcceptsSpacesCarriageReturnsAndLinesOfDifferentLength) {
  const LoadedShape s = parse_text_grid("  #\r\n\r\n#M##   \r\n#", "f.txt");
  // the marker is on line 3; line 2 is empty, so the block on line 1 is two rows north
  const std::vector<Cell> expected = {Cell{-1, -1}, Cell{-1, 0}, Cell{0, 0}, Cell{1, 0}, Cell{2, 0}, Cell{1, 2}};
  EXPECT_EQ(s.shape.cells(), expected);
  EXPECT_EQ(s.locate(Cell{1, 2}), "f.txt:1:3");
  EXPECT_EQ(s.locate(Cell{-1, -1}), "f.txt:4:1");
}

TEST(TextGrid, ReportsUnknownCharacterAtLineAndColumn) {
  EXPECT_EQ(error_of([] { return parse_text_grid("##\n#Mx#\n", "f.txt"); }), "f.txt:2:3: unknown character 'x'");
}

TEST(TextGrid, ReportsUnprintableCharactersEscaped) {
  EXPECT_EQ(error_of([] { return parse_text_grid("#M\n#\t#\n", "f.txt"); }), "f.txt:2:2: unknown character '\\t'");
  EXPECT_EQ(error_of([] { return parse_text_grid("#\rM\n", "f.txt"); }), "f.txt:1:2: unknown character '\\r'");
  EXPECT_EQ(error_of([] { return parse_text_grid("M\xc3\xa9", "f.txt"); }), "f.txt:1:2: unknown character '\\xC3'");
}

TEST(TextGrid, RejectsCommentLines) {
  EXPECT_EQ(error_of([] { return parse_text_grid("; a comment\nM\n", "f.txt"); }), "f.txt:1:1: unknown character ';'");
}

TEST(TextGrid, ReportsAMissingMarker) {
  EXPECT_EQ(error_of([] { return parse_text_grid("###\n###\n", "f.txt"); }), "f.txt: no marker 'M'");
}

TEST(TextGrid, ReportsAnEmptyFileAsHavingNoMarker) {
  EXPECT_EQ(error_of([] { return parse_text_grid("", "f.txt"); }), "f.txt: no marker 'M'");
  EXPECT_EQ(error_of([] { return parse_text_grid("...\n\n", "f.txt"); }), "f.txt: no marker 'M'");
}

TEST(TextGrid, ReportsASecondMarkerAtItsPositionMentioningTheFirst) {
  EXPECT_EQ(error_of([] { return parse_text_grid("#M#\n###\n##M\n", "f.txt"); }),
            "f.txt:3:3: second marker 'M' (the first is at 1:2)");
}

TEST(TextGrid, RefusesABoundingBoxWiderThanTheLimitAtTheCellThatWidensIt) {
  const std::string text = "M" + std::string(4095, '.') + "#\n";  // columns 1 and 4097
  EXPECT_EQ(error_of([&] { return parse_text_grid(text, "f.txt"); }),
            "f.txt:1:4097: the shape's bounding box grows to 4097 by 1 cells, more than the limit of 4096 in width or "
            "height");
  EXPECT_NO_THROW((void)parse_text_grid("M" + std::string(4094, '.') + "#\n", "f.txt"));
}

TEST(TextGrid, RefusesABoundingBoxTallerThanTheLimit) {
  std::string text = "M\n";
  for (int i = 0; i < 4095; ++i) text += "\n";
  text += "#\n";  // line 4097
  EXPECT_EQ(error_of([&] { return parse_text_grid(text, "f.txt"); }),
            "f.txt:4097:1: the shape's bounding box grows to 1 by 4097 cells, more than the limit of 4096 in width or "
            "height");
}

TEST(TextGrid, RefusesMoreCellsThanTheLimitAtTheFirstCellBeyondIt) {
  static_assert(shape::kMaxCells == 16'000'000);
  std::string text = "M" + std::string(3999, '#') + "\n";
  for (int i = 1; i < 4000; ++i) text += std::string(4000, '#') + "\n";
  text += "#\n";
  EXPECT_EQ(error_of([&] { return parse_text_grid(text, "f.txt"); }),
            "f.txt:4001:1: more than 16000000 target cells, the limit");
}

// ---- rectangles ---------------------------------------------------------------------------

TEST(Rectangles, ParseTheUnionTranslatedSoTheMarkerIsAtTheOrigin) {
  const LoadedShape s = parse_rectangles("marker 1 1\nrect 0 0 3 2\nrect 1 -1 1 4\n", "f.rects");
  // file cells: x 0..2, y 0..1, plus x 1, y -1..2; minus the marker (1, 1)
  const std::vector<Cell> expected = {Cell{0, -2}, Cell{-1, -1}, Cell{0, -1}, Cell{1, -1},
                                      Cell{-1, 0}, Cell{0, 0},   Cell{1, 0},  Cell{0, 1}};
  EXPECT_EQ(s.shape.cells(), expected);
}

TEST(Rectangles, LocateNamesTheCellInTheFilesCoordinates) {
  const LoadedShape s = parse_rectangles("marker 1 1\nrect 0 0 3 2\n", "f.rects");
  EXPECT_EQ(s.locate(Cell{0, 0}), "f.rects:cell 1,1");
  EXPECT_EQ(s.locate(Cell{-1, -1}), "f.rects:cell 0,0");
}

TEST(Rectangles, AcceptCommentsBlankLinesTabsAndCarriageReturns) {
  const LoadedShape s =
      parse_rectangles("# a cross\r\n\r\n   \n\tmarker\t0 0   # centre\r\nrect -1 0 3 1\nrect 0 -1 1 3 #\n", "f.rects");
  EXPECT_EQ(s.shape.size(), 5);
  EXPECT_TRUE(s.shape.contains(Cell{0, 1}));
  EXPECT_FALSE(s.shape.contains(Cell{1, 1}));
}

TEST(Rectangles, AcceptOverlappingRectanglesWhoseUnionIsWithinTheLimit) {
  // overlap is counted once: two copies of half the limit's worth of cells, and a third over both
  const LoadedShape s =
      parse_rectangles("marker 0 0\nrect 0 0 4000 2000\nrect 0 0 4000 2000\nrect 0 1000 4000 3000\n", "f.rects");
  EXPECT_EQ(s.shape.size(), 16'000'000);
}

TEST(Rectangles, ReportAnUnknownKeywordAtItsColumn) {
  EXPECT_EQ(error_of([] { return parse_rectangles("marker 0 0\n  box 0 0 1 1\n", "f.rects"); }),
            "f.rects:2:3: unknown keyword 'box' (expected 'rect' or 'marker')");
  EXPECT_EQ(error_of([] { return parse_rectangles("marker 0 0\nRECT 0 0 1 1\n", "f.rects"); }),
            "f.rects:2:1: unknown keyword 'RECT' (expected 'rect' or 'marker')");
}

TEST(Rectangles, ReportTooFewFieldsAtTheKeyword) {
  EXPECT_EQ(error_of([] { return parse_rectangles("marker 0 0\n rect 0 0 1\n", "f.rects"); }),
            "f.rects:2:2: 'rect' takes 4 numbers (X Y W H), got 3");
  EXPECT_EQ(error_of([] { return parse_rectangles("marker\n", "f.rects"); }),
            "f.rects:1:1: 'marker' takes 2 numbers (X Y), got 0");
}

TEST(Rectangles, ReportTooManyFieldsAtTheFirstExtraOne) {
  EXPECT_EQ(error_of([] { return parse_rectangles("marker 0 0 7\n", "f.rects"); }),
            "f.rects:1:12: 'marker' takes 2 numbers (X Y), got 3");
}

TEST(Rectangles, ReportANonIntegerAtItsColumn) {
  EXPECT_EQ(error_of([] { return parse_rectangles("marker 0 0\nrect 0 x 1 1\n", "f.rects"); }),
            "f.rects:2:8: expected an integer, got 'x'");
  EXPECT_EQ(error_of([] { return parse_rectangles("marker 0 0\nrect 0 0 1.5 1\n", "f.rects"); }),
            "f.rects:2:10: expected an integer, got '1.5'");
  EXPECT_EQ(error_of([] { return parse_rectangles("marker +1 0\n", "f.rects"); }),
            "f.rects:1:8: expected an integer, got '+1'");
}

TEST(Rectangles, ReportAWidthOrHeightBelowOne) {
  EXPECT_EQ(error_of([] { return parse_rectangles("marker 0 0\nrect 0 0 0 1\n", "f.rects"); }),
            "f.rects:2:10: width must be at least 1, got 0");
  EXPECT_EQ(error_of([] { return parse_rectangles("marker 0 0\nrect 0 0 1 -3\n", "f.rects"); }),
            "f.rects:2:12: height must be at least 1, got -3");
}

TEST(Rectangles, ReportAMissingMarker) {
  EXPECT_EQ(error_of([] { return parse_rectangles("rect 0 0 1 1\n", "f.rects"); }), "f.rects: no 'marker' line");
  EXPECT_EQ(error_of([] { return parse_rectangles("", "f.rects"); }), "f.rects: no 'marker' line");
}

TEST(Rectangles, ReportASecondMarkerAtItsKeywordMentioningTheFirst) {
  EXPECT_EQ(error_of([] { return parse_rectangles("rect 0 0 2 2\nmarker 0 0\n\n  marker 1 1\n", "f.rects"); }),
            "f.rects:4:3: second 'marker' line (the first is at 2:1)");
}

TEST(Rectangles, ReportAMarkerOutsideEveryRectangle) {
  EXPECT_EQ(error_of([] { return parse_rectangles("rect 0 0 2 2\nmarker 2 0\n", "f.rects"); }),
            "f.rects:2:1: marker (2, 0) is not inside any rectangle");
  EXPECT_EQ(error_of([] { return parse_rectangles("marker 0 0\n", "f.rects"); }),
            "f.rects:1:1: marker (0, 0) is not inside any rectangle");
}

TEST(Rectangles, RefuseAnAreaBeyondTheCellLimitBeforeAllocating) {
  EXPECT_EQ(error_of([] { return parse_rectangles("marker 0 0\nrect 0 0 4096 4000\n", "f.rects"); }),
            "f.rects:2:10: area 4096 x 4000 = 16384000 is more than the limit of 16000000 cells");
}

TEST(Rectangles, RefuseASideBeyondTheExtentLimit) {
  EXPECT_EQ(error_of([] { return parse_rectangles("marker 0 0\nrect 0 0 4097 1\n", "f.rects"); }),
            "f.rects:2:10: width 4097 is more than the limit of 4096");
  EXPECT_EQ(error_of([] { return parse_rectangles("marker 0 0\nrect 0 0 1 9000000000000\n", "f.rects"); }),
            "f.rects:2:12: height 9000000000000 is more than the limit of 4096");
}

TEST(Rectangles, RefuseIntegersAndCoordinatesOutOfRange) {
  EXPECT_EQ(error_of([] { return parse_rectangles("marker 0 0\nrect 0 0 99999999999999999999 1\n", "f.rects"); }),
            "f.rects:2:10: integer '99999999999999999999' is out of range");
  EXPECT_EQ(error_of([] { return parse_rectangles("marker 0 -2000000000\n", "f.rects"); }),
            "f.rects:1:10: coordinate -2000000000 is out of range (at most 1000000000 either way)");
}

TEST(Rectangles, RefuseABoundingBoxBeyondTheExtentLimitAtTheRectangleThatGrowsIt) {
  EXPECT_EQ(error_of([] { return parse_rectangles("marker 0 0\nrect 0 0 1 1\nrect 4000 -5 97 1\n", "f.rects"); }),
            "f.rects:3:1: the rectangles' bounding box grows to 4097 by 6 cells, more than the limit of 4096 in width "
            "or height");
}

TEST(Rectangles, RefuseAUnionBeyondTheCellLimit) {
  EXPECT_EQ(error_of([] { return parse_rectangles("marker 0 0\nrect 0 0 4000 4000\nrect 0 4000 1 1\n", "f.rects"); }),
            "f.rects: the rectangles cover more than 16000000 cells, the limit");
}

// ---- files, PNG images and format detection -----------------------------------------------

class ShapeFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ =
        fs::temp_directory_path() / ("swarmbuild_shape_file_test_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }

  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  std::string write(const std::string& name, const std::string& bytes) const {
    std::ofstream out(path(name), std::ios::binary);
    out << bytes;
    return path(name);
  }

  static std::string read(const std::string& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }

  /// Writes a PNG with libpng's simplified API; `pixels` holds `channels` bytes per pixel, row 0 first.
  std::string write_png(const std::string& name, png_uint_32 w, png_uint_32 h, png_uint_32 format,
                        const std::vector<png_byte>& pixels, const std::vector<png_byte>* colormap = nullptr) const {
    png_image image{};
    image.version = PNG_IMAGE_VERSION;
    image.width = w;
    image.height = h;
    image.format = format;
    if (colormap != nullptr) image.colormap_entries = static_cast<png_uint_32>(colormap->size() / 3);
    const std::string p = path(name);
    EXPECT_NE(png_image_write_to_file(&image, p.c_str(), 0, pixels.data(), 0,
                                      colormap != nullptr ? colormap->data() : nullptr),
              0)
        << image.message;
    return p;
  }

  /// An RGB picture: '#' black, 'R' red, 'Y' yellow, 'g' mid grey (127), 'G' grey (128), anything else white.
  std::string write_rgb_picture(const std::string& name, const std::vector<std::string>& rows) const {
    std::vector<png_byte> px;
    for (const std::string& row : rows)
      for (const char c : row) {
        switch (c) {
          case '#':
            px.insert(px.end(), {0, 0, 0});
            break;
          case 'R':
            px.insert(px.end(), {220, 0, 0});
            break;
          case 'Y':
            px.insert(px.end(), {255, 255, 0});
            break;
          case 'g':
            px.insert(px.end(), {127, 127, 127});
            break;
          case 'G':
            px.insert(px.end(), {128, 128, 128});
            break;
          default:
            px.insert(px.end(), {255, 255, 255});
            break;
        }
      }
    return write_png(name, static_cast<png_uint_32>(rows[0].size()), static_cast<png_uint_32>(rows.size()),
                     PNG_FORMAT_RGB, px);
  }

  fs::path dir_;
};

TEST_F(ShapeFiles, ReportsAMissingFileAsUnreadable) {
  const std::string p = path("nope.txt");
  EXPECT_EQ(error_of([&] { return load_shape_file(p); }), p + ": cannot read: No such file or directory");
}

TEST_F(ShapeFiles, ReportsADirectoryAsUnreadable) {
  fs::create_directories(path("d.txt"));
  EXPECT_EQ(error_of([&] { return load_shape_file(path("d.txt")); }), path("d.txt") + ": cannot read: Is a directory");
}

TEST_F(ShapeFiles, ReportsTheSystemsReasonWhenAPathCannotBeOpened) {
  const std::string p = write("plain.txt", "M\n") + "/inside.txt";
  EXPECT_EQ(error_of([&] { return load_shape_file(p); }), p + ": cannot read: Not a directory");
}

TEST_F(ShapeFiles, ReportsAFileWithoutReadPermissionAsUnreadable) {
  if (::geteuid() == 0) GTEST_SKIP() << "root reads every file";
  const std::string p = write("locked.txt", "M\n");
  fs::permissions(p, fs::perms::none);
  EXPECT_EQ(error_of([&] { return load_shape_file(p); }), p + ": cannot read: Permission denied");
}

TEST_F(ShapeFiles, LoadsATextGridFromAFile) {
  const std::string p = write("t.txt", "##\n#M\n");
  const LoadedShape s = load_shape_file(p);
  EXPECT_EQ(s.shape.size(), 4);
  EXPECT_EQ(s.locate(Cell{-1, 1}), p + ":1:1");
  EXPECT_EQ(s.path, p);
}

TEST_F(ShapeFiles, ChoosesRectanglesByExtension) {
  // as a text grid this would fail at 'f'; as rectangles it fails at the unknown keyword
  const std::string p = write("r.rects", "foo 1 2\n");
  EXPECT_EQ(error_of([&] { return load_shape_file(p); }),
            p + ":1:1: unknown keyword 'foo' (expected 'rect' or 'marker')");
}

TEST_F(ShapeFiles, ChoosesRectanglesByTheFirstLineThatIsNotAComment) {
  const std::string p = write("r.txt", "  # comment\n\nrect 0 0 2 2\nmarker 1 1\n");
  const LoadedShape s = load_shape_file(p);
  EXPECT_EQ(s.shape.size(), 4);
  EXPECT_EQ(s.locate(Cell{0, 0}), p + ":cell 1,1");
  const std::string m = write("m.txt", "marker 0 0\nrect 0 0 1 1\n");
  EXPECT_EQ(load_shape_file(m).shape.size(), 1);
}

TEST_F(ShapeFiles, ReadsAGridWhoseLinesStartWithBlocksAsATextGrid) {
  const std::string p = write("g.txt", "###\n#M#\n#..\n");
  EXPECT_EQ(load_shape_file(p).shape.size(), 7);
}

TEST_F(ShapeFiles, PngDarkPixelsAreBlocksAndTheChromaticPixelIsTheMarker) {
  const std::string p = write_rgb_picture("a.png", {
                                                       "#...",
                                                       "##R#",
                                                       "..#.",
                                                   });
  const LoadedShape s = load_shape_file(p);
  // the marker at row 2, column 3 (1-based); rows grow south, so y = marker row - row
  const std::vector<Cell> expected = {Cell{0, -1}, Cell{-2, 0}, Cell{-1, 0}, Cell{0, 0}, Cell{1, 0}, Cell{-2, 1}};
  EXPECT_EQ(s.shape.cells(), expected);
  EXPECT_EQ(s.locate(Cell{0, 0}), p + ":2:3");
  EXPECT_EQ(s.locate(Cell{-2, 1}), p + ":1:1");
}

TEST_F(ShapeFiles, PngMarkerMayBeBright) {
  const std::string p = write_rgb_picture("y.png", {"#Y#"});
  const LoadedShape s = load_shape_file(p);
  EXPECT_EQ(s.shape.cells(), (std::vector<Cell>{Cell{-1, 0}, Cell{0, 0}, Cell{1, 0}}));
}

TEST_F(ShapeFiles, PngLuminanceThresholdIs128) {
  const std::string p = write_rgb_picture("t.png", {"RgG"});
  const LoadedShape s = load_shape_file(p);
  EXPECT_EQ(s.shape.cells(), (std::vector<Cell>{Cell{0, 0}, Cell{1, 0}}));
}

TEST_F(ShapeFiles, PngChromaThresholdIs96) {
  // (160, 64, 64) has chroma 96: the marker; (160, 65, 65) has chroma 95: an ordinary dark block
  const std::vector<png_byte> px = {160, 65, 65, 160, 64, 64, 160, 65, 65};
  const LoadedShape s = load_shape_file(write_png("c.png", 3, 1, PNG_FORMAT_RGB, px));
  EXPECT_EQ(s.shape.cells(), (std::vector<Cell>{Cell{-1, 0}, Cell{0, 0}, Cell{1, 0}}));
  const std::string p = write_png("d.png", 1, 1, PNG_FORMAT_RGB, {160, 65, 65});
  EXPECT_NE(error_of([&] { return load_shape_file(p); }).find("no marker pixel"), std::string::npos);
}

TEST_F(ShapeFiles, PngTransparentPixelsAreEmptyWhateverTheirColour) {
  // black opaque, black transparent (alpha 127), red opaque, red transparent, black at alpha 128
  const std::vector<png_byte> px = {0, 0, 0, 255, 0, 0, 0, 127, 255, 0, 0, 255, 255, 0, 0, 0, 0, 0, 0, 128};
  const std::string p = write_png("a.png", 5, 1, PNG_FORMAT_RGBA, px);
  const LoadedShape s = load_shape_file(p);
  EXPECT_EQ(s.shape.cells(), (std::vector<Cell>{Cell{-2, 0}, Cell{0, 0}, Cell{2, 0}}));
}

TEST_F(ShapeFiles, PngWithAPaletteIsRead) {
  const std::vector<png_byte> colormap = {255, 255, 255, 0, 0, 0, 0, 0, 200};
  const std::vector<png_byte> px = {1, 1, 0, 2, 1, 0};  // 3 by 2: black black white / blue black white
  const std::string p = write_png("p.png", 3, 2, PNG_FORMAT_RGB_COLORMAP, px, &colormap);
  const LoadedShape s = load_shape_file(p);
  EXPECT_EQ(s.shape.cells(), (std::vector<Cell>{Cell{0, 0}, Cell{1, 0}, Cell{0, 1}, Cell{1, 1}}));
  EXPECT_EQ(s.locate(Cell{0, 0}), p + ":2:1");
}

TEST_F(ShapeFiles, PngInGreyHasNoMarker) {
  const std::string p = write_png("g.png", 2, 1, PNG_FORMAT_GRAY, {0, 0});
  EXPECT_EQ(error_of([&] { return load_shape_file(p); }),
            p + ": no marker pixel (one pixel must be chromatic: max(r,g,b) - min(r,g,b) >= 96)");
}

TEST_F(ShapeFiles, PngReportsASecondMarkerPixelWithBothPositions) {
  const std::string p = write_rgb_picture("two.png", {"##R", "R##"});
  EXPECT_EQ(error_of([&] { return load_shape_file(p); }),
            p + ":2:1: second marker pixel (the first is at 1:3); exactly one pixel may be chromatic");
}

TEST_F(ShapeFiles, PngLargerThanTheLimitIsRefused) {
  std::vector<png_byte> px(4097 * 3, 0);
  px[0] = 255;
  const std::string p = write_png("wide.png", 4097, 1, PNG_FORMAT_RGB, px);
  EXPECT_EQ(error_of([&] { return load_shape_file(p); }),
            p + ": image is 4097 by 1 pixels, more than the limit of 4096 in width or height");
}

/// The CRC-32 of PNG chunks (ISO 3309), bit by bit.
std::uint32_t crc32(const std::string& bytes) {
  std::uint32_t crc = 0xffffffffu;
  for (const char ch : bytes) {
    crc ^= static_cast<unsigned char>(ch);
    for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xedb88320u & (0u - (crc & 1u)));
  }
  return crc ^ 0xffffffffu;
}

std::string big_endian(std::uint32_t v) {
  return {static_cast<char>(v >> 24), static_cast<char>((v >> 16) & 0xff), static_cast<char>((v >> 8) & 0xff),
          static_cast<char>(v & 0xff)};
}

std::string png_chunk(const std::string& type, const std::string& data) {
  return big_endian(static_cast<std::uint32_t>(data.size())) + type + data + big_endian(crc32(type + data));
}

TEST_F(ShapeFiles, PngLargerThanTheLimitIsRefusedBeforeItsPixelsAreDecoded) {
  // a valid header claiming 100000 by 100000 pixels, then an IDAT chunk of garbage: decoding would fail
  const std::string ihdr = big_endian(100000) + big_endian(100000) + std::string("\x08\x02\x00\x00\x00", 5);
  const std::string bytes =
      std::string("\x89PNG\r\n\x1a\n", 8) + png_chunk("IHDR", ihdr) + png_chunk("IDAT", "garbage");
  const std::string p = write("huge.png", bytes);
  EXPECT_EQ(error_of([&] { return load_shape_file(p); }),
            p + ": image is 100000 by 100000 pixels, more than the limit of 4096 in width or height");
  // the same header at a size within the limit gets as far as decoding, and fails there
  const std::string small = big_endian(10) + big_endian(10) + std::string("\x08\x02\x00\x00\x00", 5);
  const std::string q =
      write("small.png", std::string("\x89PNG\r\n\x1a\n", 8) + png_chunk("IHDR", small) + png_chunk("IDAT", "garbage"));
  const std::string message = error_of([&] { return load_shape_file(q); });
  EXPECT_EQ(message.rfind(q + ": corrupt PNG image: ", 0), 0u) << message;
}

TEST_F(ShapeFiles, PngThatIsTruncatedIsReportedAsCorrupt) {
  std::vector<png_byte> px(64 * 64 * 3);
  for (std::size_t i = 0; i < px.size(); ++i) px[i] = static_cast<png_byte>((i * 7919) % 251);
  const std::string whole = read(write_png("whole.png", 64, 64, PNG_FORMAT_RGB, px));
  const std::string p = write("cut.png", whole.substr(0, whole.size() / 2));
  const std::string message = error_of([&] { return load_shape_file(p); });
  EXPECT_EQ(message.rfind(p + ": corrupt PNG image: ", 0), 0u) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos);
}

TEST_F(ShapeFiles, PngWithAGarbageHeaderIsReportedAsUnreadable) {
  const std::string p = write("bad.txt", std::string("\x89PNG\r\n\x1a\n", 8) + "this is no IHDR chunk at all");
  const std::string message = error_of([&] { return load_shape_file(p); });
  EXPECT_EQ(message.rfind(p + ": not a readable PNG image: ", 0), 0u) << message;
}

TEST_F(ShapeFiles, FileNamedPngWithoutTheSignatureIsAnError) {
  const std::string p = write("fake.png", "#M\n");
  EXPECT_EQ(error_of([&] { return load_shape_file(p); }),
            p + ": not a PNG image (the file does not start with the PNG signature)");
}

// ---- check_shape and to_text_grid ---------------------------------------------------------

TEST(CheckShape, FormatsEachProblemAtItsPositionInTheTextGrid) {
  const LoadedShape s = parse_text_grid("###..#\n#.#...\nM##...\n", "f.txt");
  const std::vector<std::string> expected = {
      "f.txt:1:6: target is not connected: cell is cut off from the marker",
      "f.txt:2:2: hole: 1 empty cell enclosed by the target, unreachable by robots",
      "f.txt:2:2: gap one cell wide: empty cell between target cells along its row and its column",
  };
  EXPECT_EQ(check_shape(s), expected);
}

TEST(CheckShape, FormatsProblemsOfARectanglesFileByCellInTheFilesCoordinates) {
  const LoadedShape s =
      parse_rectangles("marker 5 5\nrect 5 5 3 1\nrect 5 7 3 1\nrect 5 5 1 3\nrect 7 5 1 3\n", "f.rects");
  EXPECT_EQ(check_shape(s), (std::vector<std::string>{
                                "f.rects:cell 6,6: hole: 1 empty cell enclosed by the target, unreachable by robots",
                                "f.rects:cell 6,6: gap one cell wide: empty cell between target cells along its row "
                                "and its column"}));
}

TEST(CheckShape, GivesOneLinePerCutOffComponent) {
  const LoadedShape s = parse_text_grid("#.#.M\n", "f.txt");
  EXPECT_EQ(check_shape(s),
            (std::vector<std::string>{"f.txt:1:1: target is not connected: cell is cut off from the marker",
                                      "f.txt:1:3: target is not connected: cell is cut off from the marker",
                                      "f.txt:1:2: gap one cell wide: empty cell between target cells along its row",
                                      "f.txt:1:4: gap one cell wide: empty cell between target cells along its row"}));
}

TEST(CheckShape, IsEmptyForAValidShape) { EXPECT_TRUE(check_shape(parse_text_grid("##\n#M\n", "f.txt")).empty()); }

TEST(ToTextGrid, RendersBlocksNorthFirstWithTheMarker) {
  EXPECT_EQ(to_text_grid({Cell{0, 0}, Cell{1, 0}, Cell{-1, 1}}), "#..\n.M#\n");
}

TEST(ToTextGrid, RendersNoMarkerWhenTheOriginIsEmpty) {
  EXPECT_EQ(to_text_grid({Cell{3, 4}, Cell{4, 3}, Cell{4, 3}}), "#.\n.#\n");
}

TEST(ToTextGrid, RendersNothingForNoBlocks) { EXPECT_EQ(to_text_grid({}), ""); }

TEST(ToTextGrid, RoundTripsAParsedGrid) {
  const std::string text = "..##.\n#M..#\n#####\n";
  const LoadedShape s = parse_text_grid(text, "f.txt");
  EXPECT_EQ(to_text_grid(s.shape.cells()), text);
  EXPECT_EQ(parse_text_grid(to_text_grid(s.shape.cells()), "g.txt").shape.cells(), s.shape.cells());
}

// ---- the sample shapes --------------------------------------------------------------------

std::string read_whole_file(const std::string& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

TEST(ExampleShapes, EveryExampleLoadsAndIsValid) {
  const fs::path dir = fs::path(SWARMBUILD_SOURCE_DIR) / "examples" / "shapes";
  std::set<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (!entry.is_regular_file()) continue;
    const std::string p = entry.path().string();
    names.insert(entry.path().filename().string());
    SCOPED_TRACE(p);
    LoadedShape s;
    ASSERT_NO_THROW(s = load_shape_file(p));
    EXPECT_GT(s.shape.size(), 1);
    EXPECT_EQ(check_shape(s), std::vector<std::string>{});
    // the text rendering holds the same cells; a text example is its own rendering
    const std::string text = to_text_grid(s.shape.cells());
    EXPECT_EQ(parse_text_grid(text, p).shape.cells(), s.shape.cells());
    if (entry.path().extension() == ".txt") {
      EXPECT_EQ(text, read_whole_file(p));
    }
  }
  for (const char* expected :
       {"square21.txt", "u.txt", "comb.txt", "spiral.txt", "ring_c.txt", "mit.txt", "cross.rects", "arrow.png"})
    EXPECT_EQ(names.count(expected), 1u) << expected;
}

TEST(ExampleShapes, SquareHasTheMarkerAtItsCentre) {
  const LoadedShape s = load_shape_file(std::string(SWARMBUILD_SOURCE_DIR) + "/examples/shapes/square21.txt");
  EXPECT_EQ(s.shape.size(), 441);
  EXPECT_EQ(s.shape.bounds().min, (Cell{-10, -10}));
  EXPECT_EQ(s.shape.bounds().max, (Cell{10, 10}));
}

}  // namespace
}  // namespace swarmbuild::io
