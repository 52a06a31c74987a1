// Plug-ins through the command line as a user loads them (docs/plugins.md): --plugin before or
// after the command, SWARMBUILD_PLUGIN_PATH and a config's `plugins`; run, disassemble, sweep,
// faults and replay see their algorithms; the summary and the manifests record each plug-in
// with its digest and `run --config` loads it again; every broken plug-in is refused with one
// `error:` line naming it and status 2.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "support/cli_fixture.hpp"
#include "support/test_support.hpp"
#include "swarmbuild/output/digest.hpp"

namespace {

namespace fs = std::filesystem;

using Result = swarmbuild::testing::CommandResult;
using swarmbuild::testing::read_file;

const std::string kPlugins = SWARMBUILD_TEST_PLUGIN_DIR;
const std::string kInert = kPlugins + "/good/plugin_inert.so";
const std::string kCommunicative = kPlugins + "/good/plugin_communicative.so";

class Plugin : public swarmbuild::testing::CliTest {
 protected:
  nlohmann::json json(const std::string& name) { return nlohmann::json::parse(read_file(dir_ / name)); }
  /// Expects `j` to record exactly the plug-ins `files`, resolved, with their digests.
  static void expect_records(const nlohmann::json& j, const std::vector<std::string>& files) {
    ASSERT_TRUE(j.contains("plugins")) << j.dump();
    ASSERT_EQ(j["plugins"].size(), files.size()) << j["plugins"].dump();
    for (std::size_t i = 0; i < files.size(); ++i) {
      EXPECT_EQ(j["plugins"][i]["path"], fs::absolute(files[i]).lexically_normal().string());
      EXPECT_EQ(j["plugins"][i]["sha256"], swarmbuild::output::file_sha256(files[i]));
    }
  }
};

TEST_F(Plugin, APluginLoadedBeforeOrAfterTheCommandRunsItsAlgorithmAsTheRuleItForwardsTo) {
  const std::string args = " --square 11 --robots 6 --seed 3 --quiet";
  ASSERT_EQ(run("run --algorithm inert --json builtin.json" + args).status, 0);
  for (const std::string& line : {"--plugin " + kInert + " run --algorithm plugin-inert --json a.json" + args,
                                  "run --algorithm plugin-inert --json a.json" + args + " --plugin " + kInert,
                                  "run --plugin=" + kInert + " --algorithm plugin-inert --json a.json" + args}) {
    const Result r = run(line);
    ASSERT_EQ(r.status, 0) << line << ": " << r.err;
    const nlohmann::json a = json("a.json");
    EXPECT_EQ(a["algorithm"], "plugin-inert");
    EXPECT_EQ(a["steps"], json("builtin.json")["steps"]) << line;
    EXPECT_TRUE(a["completed"].get<bool>());
    expect_records(a, {kInert});
  }
  // without a plug-in, its algorithm is unknown and a summary has no plugins key
  expect_one_line_error(run("run --algorithm plugin-inert" + args), "unknown algorithm 'plugin-inert'");
  EXPECT_FALSE(json("builtin.json").contains("plugins"));
}

TEST_F(Plugin, ThePluginPathLoadsEverySharedLibraryOfItsFoldersInSortedOrder) {
  const Result listed = run("algorithms", 60);
  EXPECT_EQ(listed.out.find("plugin-inert"), std::string::npos);
  const std::string env = "SWARMBUILD_PLUGIN_PATH=':" + kPlugins + "/good' ";
  const Result r = swarmbuild::testing::run_shell(
      "cd '" + dir_.string() + "' && (" + env + SWARMBUILD_BINARY + " algorithms && " + env + SWARMBUILD_BINARY +
          " run --square 9 --algorithm plugin-communicative --json s.json --quiet)",
      dir_);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("plugin-communicative"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("plugin-inert"), std::string::npos) << r.out;
  // communicative before inert: the files' sorted order
  expect_records(json("s.json"), {kCommunicative, kInert});
  const Result bad = swarmbuild::testing::run_shell(
      "cd '" + dir_.string() + "' && SWARMBUILD_PLUGIN_PATH=nowhere " + SWARMBUILD_BINARY + " run --square 7", dir_);
  expect_one_line_error(bad, "SWARMBUILD_PLUGIN_PATH: nowhere: no such folder");
}

TEST_F(Plugin, ARunConfigsPluginsAreRelativeToItAndASummaryLoadsThemAgain) {
  fs::create_directories(dir_ / "rules");
  fs::copy_file(kInert, dir_ / "rules" / "mine.so");
  write("run.toml", "plugins = [\"rules/mine.so\"]\n[target]\nsquare = 9\n[params]\nalgorithm = \"plugin-inert\"\n");
  fs::create_directories(dir_ / "elsewhere");
  const Result r = swarmbuild::testing::run_shell("cd '" + (dir_ / "elsewhere").string() + "' && " + SWARMBUILD_BINARY +
                                                      " run --config ../run.toml --json ../first.json --quiet",
                                                  dir_);
  ASSERT_EQ(r.status, 0) << r.err;
  expect_records(json("first.json"), {(dir_ / "rules" / "mine.so").string()});
  // the summary alone loads the plug-in again and re-runs the run byte for byte
  ASSERT_EQ(run("run --config first.json --json second.json --quiet").status, 0);
  EXPECT_EQ(read_file(dir_ / "first.json"), read_file(dir_ / "second.json"));
  // a plug-in changed since is refused, named
  fs::copy_file(kCommunicative, dir_ / "rules" / "mine.so", fs::copy_options::overwrite_existing);
  expect_one_line_error(run("run --config first.json --quiet"), (dir_ / "rules" / "mine.so").string() + " has changed");
}

TEST_F(Plugin, SweepDisassembleFaultsAndReplaySeeAPluginsAlgorithm) {
  write("sweep.toml", "plugins = [\"" + kInert +
                          "\"]\nruns = 2\n[target]\nsquare = 7\n[grid]\nalgorithm = [\"inert\", \"plugin-inert\"]\n");
  const Result s = run("sweep sweep.toml --out sw --quiet");
  ASSERT_EQ(s.status, 0) << s.err;
  const std::string csv = read_file(dir_ / "sw" / "results.csv");
  EXPECT_NE(csv.find("plugin-inert"), std::string::npos) << csv;
  expect_records(json("sw/sweep.json"), {kInert});
  // a resume with the same plug-ins goes on; the sweep's shards record them too
  EXPECT_EQ(run("sweep sweep.toml --out sw --resume --quiet").status, 0);
  ASSERT_EQ(run("sweep sweep.toml --out shard --shard 1/2 --quiet").status, 0);
  expect_records(json("shard/sweep.json"), {kInert});

  const Result d =
      run("disassemble --plugin " + kInert + " --square 9 --robots 3 --algorithm plugin-inert --json d.json --quiet");
  ASSERT_EQ(d.status, 0) << d.err;
  EXPECT_EQ(json("d.json")["task"], "disassemble");
  expect_records(json("d.json"), {kInert});

  const Result f = run("--plugin " + kInert + " faults --out f --runs 1 --no-plots --quiet");
  ASSERT_EQ(f.status, 0) << f.err;
  expect_records(json("f/manifest.json"), {kInert});
  // a resume under other plug-ins is refused: its runs would not be the same runs
  expect_one_line_error(run("faults --out f --runs 1 --no-plots --quiet --resume"), "other plug-ins");

  ASSERT_EQ(run("run --plugin " + kInert + " --square 9 --algorithm plugin-inert --trace t.swbtrace --quiet").status,
            0);
  const Result replay = run("replay t.swbtrace --series s.csv --quiet --plugin " + kInert);
  ASSERT_EQ(replay.status, 0) << replay.err;
  EXPECT_FALSE(read_file(dir_ / "s.csv").empty());
}

TEST_F(Plugin, EveryBrokenPluginIsRefusedWithOneErrorLineNamingIt) {
  write("notes.so", "not a library\n");
  const std::string broken = kPlugins + "/broken/broken_";
  const std::vector<std::pair<std::string, std::string>> cases{
      {broken + "wrong_abi.so", "was built against plug-in ABI"},
      {broken + "no_entry.so", "has no entry point swarmbuild_plugin_entry"},
      {broken + "clash.so", "registers 'inert', which is already registered"},
      {broken + "throws.so", "threw while registering its algorithms"},
      {broken + "aborts.so", "died while loading (signal 6, SIGABRT)"},
      {broken + "empty.so", "registers no algorithm"},
      {(dir_ / "notes.so").string(), "is not a shared library"},
      {(dir_ / "missing.so").string(), "no such file"},
  };
  for (const auto& [file, says] : cases) {
    SCOPED_TRACE(file);
    expect_one_line_error(run("run --square 7 --quiet --plugin " + file), file + ": " + says);
    // the same from a config, which names itself too
    write("bad.toml", "plugins = [\"" + file + "\"]\nruns = 1\n[target]\nsquare = 7\n");
    expect_one_line_error(run("sweep bad.toml --out o --quiet"), "plugins: " + file + ": " + says);
  }
  // the same plug-in clashing with itself under two names of one file is loaded once
  fs::create_symlink(kInert, dir_ / "again.so");
  EXPECT_EQ(run("--plugin " + kInert + " --plugin again.so run --square 7 --algorithm plugin-inert --quiet").status, 0);
  expect_one_line_error(run("run --square 7 --plugin"), "--plugin: expected a plug-in's file");
  expect_one_line_error(run("run --square 7 --plugin="), "--plugin: expected a plug-in's file");
  write("list.toml", "plugins = \"rules.so\"\n[target]\nsquare = 7\n");
  expect_one_line_error(run("run --config list.toml"), "plugins: expected a list of plug-in files");
}

}  // namespace
