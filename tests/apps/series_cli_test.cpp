// Per-step data on the command line: `run --series`, `replay --series` from the run's trace,
// and a sweep's `series = true`.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "swarmbuild/experiments/sweep.hpp"
#include "swarmbuild/render/trace.hpp"

#include "support/test_support.hpp"

namespace {

namespace fs = std::filesystem;

namespace render = swarmbuild::render;
using Result = swarmbuild::testing::CommandResult;
using Table = std::vector<std::vector<std::string>>;

class SeriesCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("swarmbuild-series-" + std::to_string(::getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  Result run(const std::string& args) {
    // in the scratch folder, where the relative file names of `args` land
    return swarmbuild::testing::run_shell("cd '" + dir_.string() + "' && " + SWARMBUILD_BINARY + " " + args, dir_);
  }
  Table csv(const std::string& name) {
    Table t;
    std::istringstream in(swarmbuild::testing::read_file(dir_ / name));
    for (std::string line; std::getline(in, line);) t.push_back(swarmbuild::experiments::split_csv(line));
    return t;
  }
  static void expect_error(const Result& r, const std::string& needle) {
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_EQ(r.err.rfind("error:", 0), 0U) << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "one line: " << r.err;
    EXPECT_NE(r.err.find(needle), std::string::npos) << "wanted '" << needle << "' in: " << r.err;
  }
  /// The column named `name` of table `t` (header first).
  static std::vector<std::string> column(const Table& t, const std::string& name) {
    std::vector<std::string> out;
    if (t.empty()) return out;
    const auto& header = t.front();
    const auto at = std::find(header.begin(), header.end(), name) - header.begin();
    for (std::size_t i = 1; i < t.size(); ++i) out.push_back(t[i].at(static_cast<std::size_t>(at)));
    return out;
  }
  fs::path dir_;
};

TEST_F(SeriesCli, RunWritesARowEveryKStepsAndAtTheLastStep) {
  const Result r = run("run --square 9 --robots 6 --seed 2 --series s.csv --series-every 25 --json j.json --quiet");
  ASSERT_EQ(r.status, 0) << r.err;
  const Table t = csv("s.csv");
  ASSERT_GE(t.size(), 4U);
  EXPECT_EQ(t.front(), (std::vector<std::string>{"step", "blocks", "sites", "robots_carrying", "robots_waiting",
                                                 "messages_in_flight", "give_ups"}));
  const nlohmann::json j = nlohmann::json::parse(swarmbuild::testing::read_file(dir_ / "j.json"));
  const std::vector<std::string> steps = column(t, "step");
  for (std::size_t i = 0; i + 1 < steps.size(); ++i) EXPECT_EQ(steps[i], std::to_string(25 * i));
  EXPECT_EQ(steps.back(), std::to_string(j["steps"].get<std::int64_t>()));
  EXPECT_EQ(column(t, "blocks").back(), std::to_string(j["structure_blocks"].get<std::int64_t>()));
  EXPECT_EQ(column(t, "give_ups").back(), std::to_string(j["give_ups"].get<std::int64_t>()));
}

TEST_F(SeriesCli, SeriesEveryBelowOneIsRefusedInOneLine) {
  expect_error(run("run --square 9 --series s.csv --series-every 0"), "--series-every");
  expect_error(run("run --square 9 --series s.csv --series-every -3"), "--series-every");
  expect_error(run("run --square 9 --series-every 5"), "--series");
  EXPECT_FALSE(fs::exists(dir_ / "s.csv"));
}

TEST_F(SeriesCli, SeriesMayNotShareAFileWithAnotherOutput) {
  expect_error(run("run --square 9 --series out.txt --json out.txt"), "out.txt");
  expect_error(run("run --square 9 --series out.txt --final out.txt"), "out.txt");
  EXPECT_FALSE(fs::exists(dir_ / "out.txt"));
}

TEST_F(SeriesCli, ReplayOfTheTraceGivesTheRunsSeriesRowForRowInAllSevenColumns) {
  // communicative blocks (sites granted by the blocks, messages) with robots crowding and giving
  // up, and inert ones
  for (const std::string algorithm : {"communicative", "inert"}) {
    SCOPED_TRACE(algorithm);
    const Result r = run("run --square 11 --robots 40 --seed 4 --give-up-steps 8 --algorithm " + algorithm +
                         " --series live.csv --series-every 7 --trace t.swbtrace --quiet");
    ASSERT_EQ(r.status, 0) << r.err;
    const Result p = run("replay t.swbtrace --series replayed.csv --series-every 7 --quiet");
    ASSERT_EQ(p.status, 0) << p.err;
    EXPECT_EQ(p.err, "");
    const Table live = csv("live.csv");
    const Table replayed = csv("replayed.csv");
    EXPECT_EQ(replayed.front(), (std::vector<std::string>{"step", "blocks", "sites", "robots_carrying",
                                                          "robots_waiting", "messages_in_flight", "give_ups"}));
    ASSERT_EQ(live.size(), replayed.size());
    for (std::size_t i = 0; i < live.size(); ++i) EXPECT_EQ(live[i], replayed[i]) << "row " << i;
    EXPECT_EQ(swarmbuild::testing::read_file(dir_ / "live.csv"), swarmbuild::testing::read_file(dir_ / "replayed.csv"));
    // the comparison says something: robots carried, waited and gave up, sites came and went,
    // and communicative blocks talked
    std::vector<const char*> busy = {"robots_carrying", "robots_waiting", "sites", "give_ups"};
    if (algorithm == "communicative") busy.push_back("messages_in_flight");
    for (const char* c : busy) {
      const std::vector<std::string> v = column(live, c);
      EXPECT_TRUE(std::any_of(v.begin(), v.end(), [](const std::string& x) { return x != "0"; })) << c;
    }
  }
}

TEST_F(SeriesCli, ReplayOfAnOlderTraceLeavesMessagesAndGiveUpsEmptyAndSaysSo) {
  ASSERT_EQ(
      run("run --square 9 --robots 20 --seed 4 --series live.csv --series-every 5 --trace t.swbtrace --quiet").status,
      0);
  // the same trace as format version 2 wrote it: without the two counts
  render::Trace t = render::read_trace_file((dir_ / "t.swbtrace").string());
  t.messages_in_flight.clear();
  t.give_ups.clear();
  std::ofstream(dir_ / "old.swbtrace", std::ios::binary) << render::encode_trace(t);
  const Result p = run("replay old.swbtrace --series replayed.csv --series-every 5");
  ASSERT_EQ(p.status, 0) << p.err;
  EXPECT_EQ(p.err,
            "note: --series: old.swbtrace is a trace of format version 1 or 2, which holds no messages or give-ups: "
            "messages_in_flight and give_ups are left empty\n");
  const Table live = csv("live.csv");
  const Table replayed = csv("replayed.csv");
  ASSERT_EQ(live.size(), replayed.size());
  EXPECT_EQ(replayed.front(), live.front());
  for (std::size_t i = 1; i < live.size(); ++i) {
    ASSERT_EQ(replayed[i].size(), 7U) << "row " << i;
    EXPECT_EQ(std::vector<std::string>(replayed[i].begin(), replayed[i].begin() + 5),
              std::vector<std::string>(live[i].begin(), live[i].begin() + 5))
        << "row " << i;
    EXPECT_EQ(replayed[i][5], "") << "row " << i;
    EXPECT_EQ(replayed[i][6], "") << "row " << i;
  }
  // --quiet silences the note
  const Result q = run("replay old.swbtrace --series quiet.csv --series-every 5 --quiet");
  ASSERT_EQ(q.status, 0) << q.err;
  EXPECT_EQ(q.err, "");
}

TEST_F(SeriesCli, ReplayRefusesSeriesEveryBelowOneAndTheTraceAsItsOutput) {
  ASSERT_EQ(run("run --square 5 --robots 2 --trace t.swbtrace --quiet").status, 0);
  expect_error(run("replay t.swbtrace --series s.csv --series-every 0"), "--series-every");
  expect_error(run("replay t.swbtrace --series t.swbtrace"), "t.swbtrace");
  EXPECT_FALSE(fs::exists(dir_ / "s.csv"));
}

TEST_F(SeriesCli, ASweepWithSeriesWritesAFilePerRunAndTheSameResults) {
  const std::string config = "runs = 2\nseed = 3\n[target]\nsquare = 7\n[grid]\nrobots = [1, 4]\n";
  std::ofstream(dir_ / "plain.toml") << config;
  std::ofstream(dir_ / "series.toml") << "series = true\nseries_every = 10\n" << config;
  ASSERT_EQ(run("sweep plain.toml --out plain --threads 2 --quiet").status, 0);
  ASSERT_EQ(run("sweep series.toml --out with --threads 2 --quiet").status, 0);
  EXPECT_EQ(swarmbuild::testing::read_file(dir_ / "plain" / "results.csv"),
            swarmbuild::testing::read_file(dir_ / "with" / "results.csv"));
  EXPECT_FALSE(fs::exists(dir_ / "plain" / "series-0-0.csv"));
  const Table results = csv("with/results.csv");
  ASSERT_EQ(results.size(), 5U);
  for (std::size_t i = 1; i < results.size(); ++i) {
    const std::string name =
        "with/series-" + column(results, "point")[i - 1] + "-" + column(results, "run")[i - 1] + ".csv";
    ASSERT_TRUE(fs::exists(dir_ / name)) << name;
    const Table s = csv(name);
    EXPECT_EQ(column(s, "step").back(), column(results, "steps")[i - 1]) << name;
    EXPECT_EQ(column(s, "blocks").back(), column(results, "structure_blocks")[i - 1]) << name;
  }
}

TEST_F(SeriesCli, SetSeriesOnTheCommandLineIsTheConfigsSeries) {
  const std::string config = "runs = 2\nseed = 3\n[target]\nsquare = 7\n[grid]\nrobots = [1, 4]\n";
  std::ofstream(dir_ / "plain.toml") << config;
  std::ofstream(dir_ / "series.toml") << "series = true\nseries_every = 10\n" << config;
  ASSERT_EQ(run("sweep series.toml --out file --threads 2 --quiet").status, 0);
  const Result r = run("sweep plain.toml --out set --set series=true --set series_every=10 --threads 2 --quiet");
  ASSERT_EQ(r.status, 0) << r.err;
  // the same files, byte for byte: results, the manifest's series keys and every run's series
  EXPECT_EQ(swarmbuild::testing::read_file(dir_ / "file" / "results.csv"),
            swarmbuild::testing::read_file(dir_ / "set" / "results.csv"));
  const nlohmann::json manifest = nlohmann::json::parse(swarmbuild::testing::read_file(dir_ / "set" / "sweep.json"));
  EXPECT_EQ(manifest["config"]["series"], true);
  EXPECT_EQ(manifest["config"]["series_every"], 10);
  int files = 0;
  for (const auto& entry : fs::directory_iterator(dir_ / "file")) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("series-", 0) != 0) continue;
    ++files;
    EXPECT_EQ(swarmbuild::testing::read_file(entry.path()), swarmbuild::testing::read_file(dir_ / "set" / name))
        << name;
  }
  EXPECT_EQ(files, 4);
  // and off again: --set series=false over the file's series = true
  ASSERT_EQ(run("sweep series.toml --out off --set series=false --threads 2 --quiet").status, 0);
  EXPECT_FALSE(fs::exists(dir_ / "off" / "series-0-0.csv"));
}

TEST_F(SeriesCli, SetSeriesRefusesValuesThatAreNotOnesInOneLine) {
  std::ofstream(dir_ / "plain.toml") << "runs = 1\n[target]\nsquare = 5\n";
  expect_error(run("sweep plain.toml --out o --set series=3 --quiet"), "series: expected true or false");
  expect_error(run("sweep plain.toml --out o --set series=yes --quiet"), "series: expected true or false");
  expect_error(run("sweep plain.toml --out o --set series=true --set series_every=0 --quiet"),
               "series_every: 0 is out of range");
  expect_error(run("sweep plain.toml --out o --set series_every=two --quiet"), "series_every: expected an integer");
  EXPECT_FALSE(fs::exists(dir_ / "o" / "results.csv"));
}

}  // namespace
