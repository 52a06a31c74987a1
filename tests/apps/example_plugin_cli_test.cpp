// examples/plugin's hesitant rule, built in the tree (test-plugins/example/hesitant.so), through
// the command line: at p = 1 it is Algorithm 1 run for run, alone and in a paired sweep beside
// inert; its parameters reach the summary, which re-runs the run; bad values are refused in one
// line; its per-robot memory survives a run with caches and synchronous update.

#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "support/cli_fixture.hpp"
#include "support/test_support.hpp"
#include "swarmbuild/experiments/sweep.hpp"

namespace {

using Result = swarmbuild::testing::CommandResult;
using swarmbuild::testing::read_file;

const std::string kHesitant = std::string(SWARMBUILD_TEST_PLUGIN_DIR) + "/example/hesitant.so";

class ExamplePlugin : public swarmbuild::testing::CliTest {
 protected:
  nlohmann::json json(const std::string& name) { return nlohmann::json::parse(read_file(dir_ / name)); }
  Result hesitant(const std::string& line) { return run("--plugin " + kHesitant + " " + line); }
};

TEST_F(ExamplePlugin, AtPOneItIsAlgorithmOneRunForRun) {
  for (const std::string& extra :
       {std::string(), std::string(" --caches 2"), std::string(" --update-order synchronous")}) {
    const std::string args = " --square 15 --robots 8 --seed 4 --quiet" + extra;
    ASSERT_EQ(run("run --algorithm inert --json inert.json --final inert.txt" + args).status, 0) << extra;
    const Result r = hesitant("run --algorithm hesitant --json h.json --final h.txt" + args);
    ASSERT_EQ(r.status, 0) << r.err;
    const nlohmann::json a = json("inert.json");
    const nlohmann::json b = json("h.json");
    for (const char* key : {"completed", "steps", "robot_moves", "give_ups", "structure_blocks"})
      EXPECT_EQ(a[key], b[key]) << key << extra;
    EXPECT_EQ(read_file(dir_ / "inert.txt"), read_file(dir_ / "h.txt")) << extra;
    EXPECT_EQ(b["params"], nlohmann::json::parse(R"({"hesitant": {"p": 1.0, "patience": 0}})")) << b["params"].dump();
  }
}

TEST_F(ExamplePlugin, ItsParametersReachTheSummaryWhichRunsItAgain) {
  const Result r = hesitant(
      "run --square 15 --robots 8 --seed 4 --algorithm hesitant --param hesitant.p=0.3 "
      "--param hesitant.patience=2 --json a.json --quiet");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json a = json("a.json");
  EXPECT_TRUE(a["completed"].get<bool>());
  EXPECT_EQ(a["params"]["hesitant"]["p"], 0.3);
  EXPECT_EQ(a["params"]["hesitant"]["patience"], 2);
  ASSERT_EQ(run("run --algorithm inert --square 15 --robots 8 --seed 4 --json inert.json --quiet").status, 0);
  EXPECT_NE(a["steps"], json("inert.json")["steps"]) << "p = 0.3 should slow the build down";
  // the summary records the plug-in, so a re-run needs no --plugin
  const Result again = run("run --config a.json --json b.json --quiet");
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_EQ(json("b.json")["steps"], a["steps"]);
  EXPECT_EQ(json("b.json")["params"], a["params"]);
}

TEST_F(ExamplePlugin, BadValuesAreRefusedInOneLine) {
  const std::string base = "run --square 9 --algorithm hesitant --quiet --param ";
  expect_one_line_error(hesitant(base + "hesitant.p=2"), "hesitant.p: 2 is out of range 0..1");
  expect_one_line_error(hesitant(base + "hesitant.q=0.5"), "did you mean hesitant.p");
  expect_one_line_error(hesitant(base + "hesitant.patience=0.5"), "hesitant.patience");
  expect_one_line_error(hesitant(base + "hesitant.p=nan"), "hesitant.p");
  // another algorithm's run takes none of its parameters
  expect_one_line_error(hesitant("run --square 9 --algorithm inert --quiet --param hesitant.p=0.5"), "hesitant.p");
  const Result listed = hesitant("params --algorithm hesitant");
  ASSERT_EQ(listed.status, 0) << listed.err;
  EXPECT_NE(listed.out.find("hesitant.patience"), std::string::npos) << listed.out;
}

TEST_F(ExamplePlugin, APairedSweepGivesInertAndHesitantAtPOneTheSameRows) {
  std::ofstream(dir_ / "pair.toml") << "plugins = [\"" << kHesitant << "\"]\nruns = 3\nseed = 5\n"
                                    << "[target]\nsquare = 11\n[grid]\nalgorithm = [\"inert\", \"hesitant\"]\n"
                                    << "robots = [1, 6]\n";
  const Result r = run("sweep pair.toml --out out --quiet");
  ASSERT_EQ(r.status, 0) << r.err;
  std::vector<std::string> lines;
  std::istringstream csv(read_file(dir_ / "out" / "results.csv"));
  for (std::string line; std::getline(csv, line);) lines.push_back(line);
  ASSERT_EQ(lines.size(), 1U + 2 * 2 * 3) << read_file(dir_ / "out" / "results.csv");
  // each row without its point and algorithm columns, by algorithm
  std::multiset<std::string> by_alg[2];
  for (std::size_t i = 1; i < lines.size(); ++i) {
    std::vector<std::string> f = swarmbuild::experiments::split_csv(lines[i]);
    const int k = f[1] == "inert" ? 0 : 1;
    std::string rest;
    for (std::size_t j = 2; j < f.size(); ++j) rest += f[j] + ",";
    by_alg[k].insert(rest);
  }
  EXPECT_EQ(by_alg[0].size(), 6U);
  EXPECT_EQ(by_alg[0], by_alg[1]);
}

}  // namespace
