// The swarmbuild command line as a user meets it: outputs, and for bad input one line on
// stderr beginning "error:" that names the place, exit status 2, and no partial output.

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "swarmbuild/io/shape_file.hpp"

#include "support/test_support.hpp"

namespace {

namespace fs = std::filesystem;

using Result = swarmbuild::testing::CommandResult;

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("swarmbuild-cli-" + std::to_string(::getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  Result run(const std::string& args) {
    return swarmbuild::testing::run_shell(std::string(SWARMBUILD_BINARY) + " " + args, dir_);
  }
  fs::path write(const std::string& name, const std::string& content) {
    const fs::path p = dir_ / name;
    std::ofstream(p) << content;
    return p;
  }
  static std::string examples(const std::string& name) {
    return std::string(SWARMBUILD_SOURCE_DIR) + "/examples/shapes/" + name;
  }
  /// Bad input: status 2, stderr's first line begins "error:" and mentions `needle`.
  static void expect_error(const Result& r, const std::string& needle) {
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_EQ(r.err.rfind("error:", 0), 0U) << r.err;
    EXPECT_NE(r.err.find(needle), std::string::npos) << "wanted '" << needle << "' in: " << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
  }
  fs::path dir_;
};

TEST_F(Cli, RunPrintsAJsonSummaryWithTheDocumentedKeys) {
  const Result r = run("run --square 11 --robots 20 --seed 3 --json -");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  for (const char* key : {"completed", "stuck", "steps", "structure_blocks", "target_blocks", "refused_attachments",
                          "algorithm", "robots", "seed"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_TRUE(j["completed"].get<bool>());
  EXPECT_FALSE(j["stuck"].get<bool>());
  EXPECT_EQ(j["structure_blocks"].get<int>(), 121);
  EXPECT_EQ(j["target_blocks"].get<int>(), 121);
  EXPECT_EQ(j["refused_attachments"].get<int>(), 0);
  EXPECT_EQ(j["algorithm"].get<std::string>(), "communicative");
  EXPECT_EQ(j["robots"].get<int>(), 20);
  EXPECT_EQ(j["seed"].get<int>(), 3);
  EXPECT_GT(j["steps"].get<int>(), 0);
}

TEST_F(Cli, TheFinalStructureOfACompletedRunIsTheTarget) {
  const fs::path final = dir_ / "final.txt";
  const Result r =
      run("run --shape " + examples("comb.txt") + " --robots 25 --message-delay 2 --final " + final.string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("completed"), std::string::npos);
  EXPECT_EQ(swarmbuild::testing::read_file(final), swarmbuild::testing::read_file(examples("comb.txt")));
}

TEST_F(Cli, InertBlocksGrowAnUnboundedSheetAndTheDefaultsAreTheIssuesOnes) {
  const Result r = run("run --blocks 50 --algorithm inert --json -");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["structure_blocks"].get<int>(), 50);
  EXPECT_EQ(j["robots"].get<int>(), 10);
  EXPECT_EQ(j["seed"].get<int>(), 1);
  EXPECT_EQ(j["algorithm"].get<std::string>(), "inert");
}

TEST_F(Cli, ShapeCheckSaysValidWithTheCellCount) {
  const Result r = run("shape check " + examples("u.txt"));
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out,
            "valid: " + std::to_string(swarmbuild::io::load_shape_file(examples("u.txt")).shape.size()) + " cells\n");
}

TEST_F(Cli, ShapeCheckListsEveryProblemWithItsLineAndColumn) {
  const fs::path p = write("holes.txt", "#####\n#.#.#\n##M##\n#####\n");
  const Result r = run("shape check " + p.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find(p.string() + ":2:2"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(p.string() + ":2:4"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("hole"), std::string::npos) << r.err;
}

TEST_F(Cli, AnUnknownCharacterIsNamedWithItsLineAndColumnAndNothingIsWritten) {
  const fs::path p = write("bad.txt", "###\n#x#\n#M#\n");
  const fs::path json = dir_ / "summary.json";
  const fs::path final = dir_ / "final.txt";
  const Result r = run("run --shape " + p.string() + " --json " + json.string() + " --final " + final.string());
  expect_error(r, p.string() + ":2:2");
  EXPECT_FALSE(fs::exists(json));
  EXPECT_FALSE(fs::exists(final));
}

TEST_F(Cli, InvalidShapesAreRefusedWithTheirReasonAndPlace) {
  expect_error(run("run --shape " + write("gap.txt", "#.#\n#M#\n").string()), "gap.txt:1:2");
  expect_error(run("run --shape " + write("none.txt", "###\n").string()), "no marker");
  expect_error(run("run --shape " + write("two.txt", "#M#M\n").string()), "two.txt:1:4");
  expect_error(run("run --shape " + write("split.txt", "M#..##\n").string()), "not connected");
  expect_error(run("run --shape " + (dir_ / "missing.txt").string()), "cannot read");
}

TEST_F(Cli, NonsenseParametersAreRefusedNamingTheParameter) {
  expect_error(run("run --square 5 --robots 0"), "--robots");
  expect_error(run("run --square 5 --message-delay -1"), "--message-delay");
  expect_error(run("run --square 5 --algorithm clever"), "--algorithm");
  expect_error(run("run --square 0"), "--square");
  expect_error(run("run --square 5 --blocks 9"), "exactly one");
  expect_error(run("run"), "exactly one");
  expect_error(run("run --square 5 --robots many"), "--robots");
  expect_error(run("run --shape " + examples("u.txt") + " --algorithm inert"), "inert");
  expect_error(run("run --blocks 20 --caches 2"), "--caches");
  expect_error(run("run --square 5 --frobnicate"), "frobnicate");
}

TEST_F(Cli, AnUnwritableOutputIsRefusedBeforeTheRun) {
  expect_error(run("run --square 5 --final " + (dir_ / "no" / "such" / "f.txt").string()), "cannot write");
  expect_error(run("run --square 5 --json " + dir_.string()), "cannot write");
}

TEST_F(Cli, TheDemoNeedsNoArgumentsAndWritesItsOutputs) {
  const Result r = run("demo --out " + (dir_ / "demo").string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir_ / "demo" / "final.txt"));
  const nlohmann::json j = nlohmann::json::parse(swarmbuild::testing::read_file(dir_ / "demo" / "summary.json"));
  EXPECT_TRUE(j["completed"].get<bool>());
  EXPECT_EQ(j["structure_blocks"], j["target_blocks"]);
}

}  // namespace
