// `run --shape FILE --scale K` magnifies a shape file within the shape limits (refused before
// anything is allocated beyond them), and its summary re-runs it; `run` shows its progress on a
// terminal only, and clears it at the end.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "support/cli_fixture.hpp"
#include "support/test_support.hpp"
#include "swarmbuild/io/shape_file.hpp"
#include "swarmbuild/render/progress.hpp"
#include "swarmbuild/shape/validate.hpp"

namespace {

namespace fs = std::filesystem;

using Result = swarmbuild::testing::CommandResult;
using swarmbuild::testing::read_file;

class ScaleAndProgress : public swarmbuild::testing::CliTest {
 protected:
  static std::string example(const std::string& name) {
    return std::string(SWARMBUILD_SOURCE_DIR) + "/examples/shapes/" + name;
  }
  void expect_error(const std::string& args, const std::string& needle) {
    const Result r = run(args);
    EXPECT_EQ(r.status, 2) << args;
    EXPECT_EQ(r.err.rfind("error: ", 0), 0U) << args << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << ": " << r.err;
    EXPECT_NE(r.err.find(needle), std::string::npos) << args << ": " << r.err;
  }
};

TEST_F(ScaleAndProgress, EachCellBecomesAKByKBlockAndTheMarkerStaysAtTheOrigin) {
  const swarmbuild::io::LoadedShape u = swarmbuild::io::load_shape_file(example("u.txt"));
  const swarmbuild::io::LoadedShape u3 = swarmbuild::io::scale_shape(u, 3);
  EXPECT_EQ(u3.shape.size(), 9 * u.shape.size());
  EXPECT_EQ(u3.shape.bounds().width(), 3 * u.shape.bounds().width());
  EXPECT_EQ(u3.shape.bounds().height(), 3 * u.shape.bounds().height());
  for (const swarmbuild::lattice::Cell c : u.shape.cells())
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 3; ++i) EXPECT_TRUE(u3.shape.contains({c.x * 3 + i, c.y * 3 + j}));
  EXPECT_TRUE(u3.shape.contains({0, 0}));
  EXPECT_TRUE(swarmbuild::shape::validate(u3.shape).empty());
  // a scaled cell is located at the file's cell it came from
  const swarmbuild::lattice::Cell c = u.shape.cells().back();
  EXPECT_EQ(u3.locate({c.x * 3 + 2, c.y * 3 + 1}), u.locate(c) + " (x3)");
  EXPECT_EQ(swarmbuild::io::scale_shape(u, 1).shape.size(), u.shape.size());
}

TEST_F(ScaleAndProgress, AScaledShapeBuildsAndItsSummaryReRunsIt) {
  const Result r = run("run --shape " + example("mit.txt") + " --scale 2 --robots 20 --seed 3 --json s.json --quiet");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(read_file(dir_ / "s.json"));
  EXPECT_EQ(j["scale"], 2);
  EXPECT_EQ(j["structure_blocks"], 4 * 299);
  EXPECT_TRUE(j["completed"].get<bool>());
  EXPECT_EQ(j["target"], example("mit.txt") + " x2");
  ASSERT_EQ(run("run --config s.json --json again.json --quiet").status, 0);
  EXPECT_EQ(read_file(dir_ / "again.json"), read_file(dir_ / "s.json"));
}

TEST_F(ScaleAndProgress, ScalesOutOfRangeOrBeyondTheShapeLimitsAreRefused) {
  const std::string mit = "run --quiet --shape " + example("mit.txt");
  expect_error(mit + " --scale 0", "--scale");
  expect_error(mit + " --scale -2", "--scale");
  expect_error(mit + " --scale x", "--scale");
  expect_error(mit + " --scale 99999", "--scale");
  // 299 cells x 232^2 = 16,093,376 > shape::kMaxCells
  static_assert(swarmbuild::shape::kMaxCells == 16'000'000);
  expect_error(mit + " --scale 232",
               "--scale 232: the shape's 299 cells become 16093376, more than the limit of 16000000 "
               "(at most --scale 231)");
  // 100 cells in a row x 41 = 4100 wide > shape::kMaxExtent, though only 168,100 cells
  write("line.txt", "M" + std::string(99, '#') + "\n");
  expect_error("run --quiet --shape line.txt --scale 41", "become 4100 by 41, more than the limit of 4096");
  expect_error("run --quiet --square 9 --scale 2", "scale: magnifies a shape file only");
  // the file's own problems come first, at its own lines
  write("gap.txt", "M#.#\n");
  expect_error("run --quiet --shape gap.txt --scale 2", "gap.txt:1:");
}

TEST_F(ScaleAndProgress, TheProgressLineSaysStepsBlocksRateAndTimeLeft) {
  using swarmbuild::render::RunProgress;
  EXPECT_EQ(RunProgress::line(12345, 250, 1000, 10.0, false),
            "step 12,345  blocks placed 250/1,000 (25.0%)  1,235 steps/s  about 0:30 left");
  EXPECT_EQ(RunProgress::line(7200, 100, 400, 3600.0, true),
            "step 7,200  blocks left 100/400 (25.0%)  2 steps/s  about 20:00 left");
  EXPECT_EQ(RunProgress::line(10, 5, 0, 1.0, false), "step 10  blocks placed 5  10 steps/s");
}

TEST_F(ScaleAndProgress, ProgressIsShownOnATerminalOnlyAndClearedAtTheEnd) {
  // a run of a few seconds: longer than the second before the first line
  const std::string args = "run --square 320 --robots 1500 --seed 2";
  Result r = run(args);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err, "") << "no terminal, no progress";
  EXPECT_EQ(r.out.find("blocks placed"), std::string::npos);
  // on a terminal (script(1) gives the program one): lines redrawn in place, then cleared
  if (!fs::exists("/usr/bin/script")) GTEST_SKIP() << "script(1) (util-linux) is needed to fake a terminal";
  r = swarmbuild::testing::run_shell(
      "cd '" + dir_.string() + "' && script -qec '" + std::string(SWARMBUILD_BINARY) + " " + args + "' /dev/null",
      dir_);
  ASSERT_EQ(r.status, 0) << r.err;
  const std::size_t first = r.out.find("\rstep ");
  ASSERT_NE(first, std::string::npos) << r.out;
  EXPECT_NE(r.out.find("blocks placed ", first), std::string::npos);
  EXPECT_NE(r.out.find("steps/s", first), std::string::npos);
  EXPECT_NE(r.out.find(" left\033[K", first), std::string::npos);
  // cleared before the closing report, which stands alone on its line
  const std::size_t report = r.out.find("square 320: completed");
  ASSERT_NE(report, std::string::npos) << r.out;
  EXPECT_EQ(r.out.substr(report - 4, 4), "\r\033[K");
  // and --quiet stays quiet on a terminal too
  r = swarmbuild::testing::run_shell("cd '" + dir_.string() + "' && script -qec '" + std::string(SWARMBUILD_BINARY) +
                                         " " + args + " --quiet' /dev/null",
                                     dir_);
  EXPECT_EQ(r.out.find("step "), std::string::npos) << r.out;
}

}  // namespace
