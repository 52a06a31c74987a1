// `swarmbuild run --replace X,Y@T` (§7.2) as a user meets it: the summary's keys, repeated
// options, the exact target at the end, the same bytes for the same seed, and one-line errors.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "support/cli_fixture.hpp"

namespace swarmbuild {
namespace {

class Replace : public testing::CliTest {};

TEST_F(Replace, ReplacesEveryBlockAskedForAndEndsWithTheExactTarget) {
  const testing::CommandResult r =
      run("run --shape " + std::string(SWARMBUILD_SOURCE_DIR) +
          "/examples/shapes/mit.txt --robots 20 --seed 3 --replace -5,1@300 --replace -26,5@900 --json -");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  for (const char* key : {"replaced_blocks", "removed_blocks", "rebuilt_blocks", "replace"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_TRUE(j["completed"].get<bool>());
  EXPECT_EQ(j["replaced_blocks"].get<int>(), 2);
  EXPECT_GE(j["removed_blocks"].get<int>(), 2);
  EXPECT_EQ(j["rebuilt_blocks"].get<int>(), j["removed_blocks"].get<int>());
  EXPECT_EQ(j["structure_blocks"].get<int>(), j["target_blocks"].get<int>());
  EXPECT_EQ(j["replace"].get<std::string>(), "-5,1@300;-26,5@900");
  // without --replace the summary has none of the repair's keys
  const testing::CommandResult plain = run("run --square 5 --json -");
  ASSERT_EQ(plain.status, 0) << plain.err;
  EXPECT_FALSE(nlohmann::json::parse(plain.out).contains("replaced_blocks"));
}

TEST_F(Replace, TheSameSeedGivesTheSameBytes) {
  const std::string cmd = "run --square 13 --robots 15 --message-delay 2 --seed 8 --replace 3,-2@100 --json -";
  const testing::CommandResult a = run(cmd);
  const testing::CommandResult b = run(cmd);
  ASSERT_EQ(a.status, 0) << a.err;
  EXPECT_EQ(a.out, b.out);
}

TEST_F(Replace, RefusesWhatCannotBeReplacedInOneLine) {
  expect_one_line_error(run("run --square 11 --replace 0,0@5"), "marker");
  expect_one_line_error(run("run --square 11 --replace 9,9@5"), "not a cell of the target");
  expect_one_line_error(run("run --square 11 --replace 1,2"), "expected X,Y@T");
  expect_one_line_error(run("run --square 11 --replace 1,2@-1"), "step");
  expect_one_line_error(run("run --square 11 --algorithm inert --replace 1,1@5"), "communicative");
  expect_one_line_error(run("run --blocks 40 --replace 1,1@5"), "finite target");
  expect_one_line_error(run("run --square 11 --literal-rules --replace 1,1@5"), "literal_rules");
  expect_one_line_error(run("disassemble --square 5 --replace 1,1@5"), "replace is for run");
  expect_one_line_error(run("run --square 11 --repair-removers 2"), "repair-removers");
}

}  // namespace
}  // namespace swarmbuild
