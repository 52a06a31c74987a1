// `swarmbuild run --shape A --then-shape B@T` (docs/reuse.md) as a user meets it: the summary's
// keys, the exact last target at the end, the same bytes for the same seed, and one-line errors.

#include <gtest/gtest.h>

#include <filesystem>

#include <nlohmann/json.hpp>
#include <string>

#include "support/cli_fixture.hpp"

namespace swarmbuild {
namespace {

class ThenShapeCli : public testing::CliTest {
 protected:
  void SetUp() override {
    CliTest::SetUp();
    // a U, the U closed, a 5 x 5 square (each with the marker on the bottom bar's middle)
    write("u.txt", "##.....##\n##.....##\n##.....##\n##.....##\n##.....##\n#########\n####M####\n");
    write("closed.txt", "#########\n#########\n#########\n#########\n#########\n#########\n####M####\n");
    write("small.txt", "#####\n#####\n#####\n#####\n##M##\n");
    write("holed.txt", "###\n#.#\n#M#\n");
  }
};

TEST_F(ThenShapeCli, EndsWithExactlyTheLastShapeAndSaysWhatWentAway) {
  const testing::CommandResult r =
      run("run --shape u.txt --then-shape closed.txt@2000 --then-shape small.txt@2500 --robots 12 --seed 4 --json -");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  for (const char* key : {"then_shape_removed_blocks", "then_shape_kept_out_blocks", "then_shape_eroded_blocks",
                          "removed_blocks", "then_shape"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_TRUE(j["completed"].get<bool>());
  EXPECT_EQ(j["structure_blocks"].get<int>(), 25);
  EXPECT_EQ(j["target_blocks"].get<int>(), 25);
  EXPECT_GE(j["steps"].get<int>(), 2500);
  // the files as given, recorded resolved (so a re-run from elsewhere reads them), with their digests
  const std::string here = std::filesystem::absolute(dir_).lexically_normal().string();
  EXPECT_EQ(j["then_shape"].get<std::string>(), here + "/closed.txt@2000;" + here + "/small.txt@2500");
  EXPECT_EQ(j["then_shape_sha256"].size(), 2U);
  EXPECT_GE(j["then_shape_removed_blocks"].get<int>(), 63 - 25);
  EXPECT_EQ(j["removed_blocks"].get<int>(), j["then_shape_removed_blocks"].get<int>());
  // without --then-shape the summary has none of its keys
  const testing::CommandResult plain = run("run --square 5 --json -");
  ASSERT_EQ(plain.status, 0) << plain.err;
  EXPECT_FALSE(nlohmann::json::parse(plain.out).contains("then_shape_removed_blocks"));
}

TEST_F(ThenShapeCli, TheSameSeedGivesTheSameBytes) {
  const std::string cmd =
      "run --shape u.txt --then-shape closed.txt@100 --robots 9 --message-delay 2 --seed 8 --json -";
  const testing::CommandResult a = run(cmd);
  const testing::CommandResult b = run(cmd);
  ASSERT_EQ(a.status, 0) << a.err;
  EXPECT_EQ(a.out, b.out);
}

TEST_F(ThenShapeCli, RefusesWhatCannotBeReusedInOneLine) {
  expect_one_line_error(run("run --square 9 --then-shape small.txt"), "expected FILE@T");
  expect_one_line_error(run("run --square 9 --then-shape small.txt@-1"), "step");
  expect_one_line_error(run("run --square 9 --then-shape small.txt@ten"), "step");
  expect_one_line_error(run("run --square 9 --then-shape @5"), "expected FILE@T");
  expect_one_line_error(run("run --square 9 --then-shape missing.txt@5"), "missing.txt");
  expect_one_line_error(run("run --square 9 --then-shape holed.txt@5"), "holed.txt:2:2");
  expect_one_line_error(run("run --square 9 --algorithm inert --then-shape small.txt@5"), "communicative");
  expect_one_line_error(run("run --blocks 40 --then-shape small.txt@5"), "finite");
  expect_one_line_error(run("run --square 9 --replace 1,1@5 --then-shape small.txt@5"), "replace");
  expect_one_line_error(run("disassemble --square 5 --then-shape small.txt@5"), "then_shape is for run");
}

}  // namespace
}  // namespace swarmbuild
