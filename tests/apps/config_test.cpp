// One table, many faces: `run --config` re-runs a run from its JSON summary byte for byte, a TOML
// run config and the options over it, `sweep --set` and `--dry-run`, the CLI and the sweep engine
// agreeing on a run, and docs/cli.md's tables being the ones the program prints.

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "support/cli_fixture.hpp"
#include "support/test_support.hpp"
#include "swarmbuild/experiments/sweep.hpp"
#include "swarmbuild/world/params.hpp"

namespace {

namespace fs = std::filesystem;

using Result = swarmbuild::testing::CommandResult;
using swarmbuild::testing::read_file;

class Config : public swarmbuild::testing::CliTest {
 protected:
  static std::string example(const std::string& name) {
    return std::string(SWARMBUILD_SOURCE_DIR) + "/examples/shapes/" + name;
  }
};

TEST_F(Config, ASummaryReRunsItsRunByteForByte) {
  for (const std::string& args :
       std::vector<std::string>{"--square 11 --algorithm inert --robots 6 --seed 9 --attach-time 2",
                                "--shape " + example("u.txt") + " --robots 7 --message-delay 3",
                                "--blocks 150 --algorithm inert --robots 3 --give-up-steps 20",
                                "--square 9 --algorithm baseline --robots 4 --stall-steps 900",
                                "--square 7 --caches 2 --robots 5 --pickup-time 3 --entry-margin 6"}) {
    ASSERT_EQ(run("run " + args + " --json first.json --quiet").status, 0) << args;
    const Result again = run("run --config first.json --json second.json --quiet");
    ASSERT_EQ(again.status, 0) << again.err;
    EXPECT_EQ(read_file(dir_ / "first.json"), read_file(dir_ / "second.json")) << args;
  }
}

TEST_F(Config, TheSummaryHoldsEveryParameterTheVersionAndTheCommit) {
  ASSERT_EQ(run("run --square 7 --json s.json --quiet").status, 0);
  const auto j = nlohmann::json::parse(read_file(dir_ / "s.json"));
  for (const swarmbuild::world::ParamInfo& p : swarmbuild::world::param_table())
    EXPECT_TRUE(j.contains(std::string(p.name))) << p.name;
  for (const char* key : {"completed", "stuck", "steps", "structure_blocks", "target_blocks", "refused_attachments",
                          "algorithm", "robots", "seed", "version", "git_commit", "square", "target"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_FALSE(j.contains("wall_seconds")) << "only with --timing";
  ASSERT_EQ(run("run --square 7 --json t.json --quiet --timing").status, 0);
  EXPECT_TRUE(nlohmann::json::parse(read_file(dir_ / "t.json")).contains("wall_seconds"));
}

TEST_F(Config, ASummaryNamesItsShapeFilesResolvedWithTheirDigestAndRefusesAChangedOne) {
  // a relative shape, and a then_shape, in a folder of their own
  fs::create_directories(dir_ / "shapes");
  fs::create_directories(dir_ / "elsewhere");
  fs::copy_file(example("u.txt"), dir_ / "shapes" / "u.txt");
  std::ofstream(dir_ / "shapes" / "bar.txt") << "###############\n#######M#######\n###############\n";
  ASSERT_EQ(run("run --shape shapes/u.txt --robots 6 --then-shape shapes/bar.txt@200 --json s.json --quiet").status, 0);
  const auto j = nlohmann::json::parse(read_file(dir_ / "s.json"));
  EXPECT_EQ(j["shape"], (fs::absolute(dir_) / "shapes" / "u.txt").lexically_normal().string());
  EXPECT_EQ(j["shape_sha256"].get<std::string>().size(), 64U);
  EXPECT_EQ(j["then_shape"], (fs::absolute(dir_) / "shapes" / "bar.txt").lexically_normal().string() + "@200");
  ASSERT_EQ(j["then_shape_sha256"].size(), 1U);
  // from another folder, the same run: the same files, not others of those names
  std::ofstream(dir_ / "elsewhere" / "u.txt") << "M\n";
  const Result again =
      swarmbuild::testing::run_shell("cd '" + (dir_ / "elsewhere").string() + "' && " + std::string(SWARMBUILD_BINARY) +
                                         " run --config ../s.json --json ../again.json --quiet",
                                     dir_);
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_EQ(read_file(dir_ / "s.json"), read_file(dir_ / "again.json"));
  // a shape file changed since: refused, naming the file; another --shape given is built as it is
  std::ofstream(dir_ / "shapes" / "u.txt", std::ios::app) << "###############\n";
  const Result changed = run("run --config s.json --quiet");
  EXPECT_EQ(changed.status, 2);
  EXPECT_NE(changed.err.find("shape: "), std::string::npos) << changed.err;
  EXPECT_NE(changed.err.find("has changed since the summary was written"), std::string::npos) << changed.err;
  EXPECT_EQ(std::count(changed.err.begin(), changed.err.end(), '\n'), 1) << changed.err;
  EXPECT_EQ(run("run --config s.json --shape shapes/u.txt --then-shape shapes/bar.txt@200 --quiet").status, 0);
  // and a changed then_shape file too
  fs::copy_file(example("u.txt"), dir_ / "shapes" / "u.txt", fs::copy_options::overwrite_existing);
  std::ofstream(dir_ / "shapes" / "bar.txt") << "#######M#######\n";
  const Result later = run("run --config s.json --quiet");
  EXPECT_EQ(later.status, 2);
  EXPECT_NE(later.err.find("then_shape: "), std::string::npos) << later.err;
}

TEST_F(Config, OptionsOverrideTheConfigAndATomlConfigWorksToo) {
  write("run.toml", "[target]\nsquare = 9\n[params]\nrobots = 4\nalgorithm = \"inert\"\nseed = 3\n");
  ASSERT_EQ(run("run --config run.toml --json a.json --quiet").status, 0);
  auto a = nlohmann::json::parse(read_file(dir_ / "a.json"));
  EXPECT_EQ(a["robots"], 4);
  EXPECT_EQ(a["algorithm"], "inert");
  EXPECT_EQ(a["square"], 9);
  ASSERT_EQ(run("run --robots 6 --config run.toml --json b.json --quiet").status, 0);
  auto b = nlohmann::json::parse(read_file(dir_ / "b.json"));
  EXPECT_EQ(b["robots"], 6) << "an option before --config overrides it too";
  EXPECT_EQ(b["seed"], 3);
  ASSERT_EQ(run("run --config run.toml --square 5 --json c.json --quiet").status, 0);
  EXPECT_EQ(nlohmann::json::parse(read_file(dir_ / "c.json"))["square"], 5) << "the command line's target wins";
  // the same run as a direct command line
  ASSERT_EQ(run("run --square 9 --robots 4 --algorithm inert --seed 3 --json d.json --quiet").status, 0);
  EXPECT_EQ(read_file(dir_ / "a.json"), read_file(dir_ / "d.json"));
}

TEST_F(Config, BadConfigsNameTheFileAndThePlace) {
  write("bad.toml", "[target]\nsquare = 9\n[params]\nrobts = 4\n");
  Result r = run("run --config bad.toml");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "error: bad.toml:4:1: unknown parameter 'robts'\n");
  write("range.toml", "[target]\nsquare = 9\n[params]\nrobots = 0\n");
  r = run("run --config range.toml");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "error: range.toml:4:10: robots: 0 is out of range 1..100000\n");
  write("bad.json", "{\"square\": 9, \"robots\": \"many\"}");
  r = run("run --config bad.json");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "error: bad.json: robots: expected an integer\n");
  write("huge.json", "{\"square\": 99999}");
  r = run("run --config huge.json");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "error: huge.json: square: 99999 is out of range 1..4096\n");
  write("broken.json", "{\"square\": 9,\n \"robots\": }");
  r = run("run --config broken.json");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err.rfind("error: broken.json:2:", 0), 0U) << r.err;
  write("notarget.toml", "[params]\nrobots = 4\n");
  r = run("run --config notarget.toml");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("names no target"), std::string::npos) << r.err;
  r = run("run --config missing.toml");
  EXPECT_EQ(r.status, 2);
  EXPECT_FALSE(fs::exists(dir_ / "missing.toml"));
}

TEST_F(Config, TheCliAndTheSweepEngineAgreeOnARun) {
  write("one.toml", "runs = 2\nseed = 4\n[target]\nsquare = 11\n[params]\nrobots = 8\nmessage_delay = 2\n");
  ASSERT_EQ(run("sweep one.toml --out out --quiet").status, 0);
  const std::string csv = read_file(dir_ / "out" / "results.csv");
  std::istringstream lines(csv);
  std::string header;
  std::getline(lines, header);
  const auto names = swarmbuild::experiments::split_csv(header);
  std::string row;
  int rows = 0;
  while (std::getline(lines, row)) {
    const auto fields = swarmbuild::experiments::split_csv(row);
    std::map<std::string, std::string> at;
    for (std::size_t i = 0; i < names.size(); ++i) at[names[i]] = fields[i];
    ASSERT_EQ(
        run("run --square 11 --robots 8 --message-delay 2 --seed " + at["seed"] + " --json s.json --quiet").status, 0);
    const auto j = nlohmann::json::parse(read_file(dir_ / "s.json"));
    for (const char* key : {"steps", "structure_blocks", "messages_sent", "give_ups", "robot_moves", "robot_steps"})
      EXPECT_EQ(std::to_string(j[key].get<long long>()), at[key]) << key;
    EXPECT_EQ(j["completed"].get<bool>() ? "1" : "0", at["completed"]);
    ++rows;
  }
  EXPECT_EQ(rows, 2);
}

TEST_F(Config, SweepOverridesAndDryRun) {
  write("grid.toml", "runs = 3\n[target]\nsquare = 9\n[grid]\nrobots = [1, 5]\n");
  Result r = run("sweep grid.toml --dry-run");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("2 points x 3 runs = 6 runs"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir_ / "out"));
  r = run("sweep grid.toml --set runs=1 --set robots=[2,3,4] --set algorithm=inert --dry-run");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("3 points x 1 runs = 3 runs"), std::string::npos) << r.out;
  ASSERT_EQ(run("sweep grid.toml --set runs=1 --set robots=2 --out out --quiet").status, 0);
  const std::string csv = read_file(dir_ / "out" / "results.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 2) << csv;
  r = run("sweep grid.toml --set robots=0 --dry-run");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "error: --set robots=0: robots: 0 is out of range 1..100000\n");
  r = run("sweep grid.toml --set nonsense=1 --dry-run");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--set nonsense=1: unknown parameter 'nonsense'"), std::string::npos) << r.err;
  r = run("sweep grid.toml");
  EXPECT_EQ(r.status, 2) << "no --out and no --dry-run";
}

TEST_F(Config, AlgorithmsAreListedOneLineEach) {
  const Result r = run("algorithms");
  ASSERT_EQ(r.status, 0);
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 3);
  for (const char* name : {"communicative ", "inert ", "baseline "}) EXPECT_NE(r.out.find(name), std::string::npos);
}

/// The text between two markers of docs/cli.md.
std::string doc_block(const std::string& doc, const std::string& name) {
  const std::string begin = "<!-- " + name + ":begin -->\n";
  const std::size_t b = doc.find(begin);
  const std::size_t e = doc.find("<!-- " + name + ":end -->");
  if (b == std::string::npos || e == std::string::npos) return "(markers missing)";
  return doc.substr(b + begin.size(), e - b - begin.size());
}

TEST_F(Config, TheDocsTablesAreTheOnesTheProgramPrints) {
  const std::string doc = read_file(fs::path(SWARMBUILD_SOURCE_DIR) / "docs" / "cli.md");
  EXPECT_EQ(doc_block(doc, "params"), run("params --markdown").out)
      << "docs/cli.md is stale: regenerate with scripts/update-cli-doc.sh";
  EXPECT_EQ(doc_block(doc, "results"), run("params --markdown --results").out)
      << "docs/cli.md is stale: regenerate with scripts/update-cli-doc.sh";
  // and every parameter is an option of run
  const std::string help = run("run --help").out;
  for (const swarmbuild::world::ParamInfo& p : swarmbuild::world::param_table())
    EXPECT_NE(help.find(p.option()), std::string::npos) << p.option();
}

}  // namespace
