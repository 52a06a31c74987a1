// The sweep engine: the same rows whatever the thread count, streamed as runs finish, and a
// killed sweep resumed to exactly the rows of an uninterrupted one.

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "swarmbuild/experiments/sweep.hpp"

#include "support/test_support.hpp"

namespace swarmbuild {
namespace {

namespace fs = std::filesystem;

void spit(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out << text;
}

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("swarmbuild-sweep-test-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

/// Runs the swarmbuild binary with `args`; returns its exit status.
int swarmbuild(const std::vector<std::string>& args, pid_t* started = nullptr) {
  std::vector<std::string> all = {SWARMBUILD_BINARY};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  if (started) {
    *started = pid;
    return 0;
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::size_t count_lines(const std::string& text) {
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

/// A table of `n` jobs whose rows are a function of the key alone.
experiments::Table toy_table(const fs::path& dir, int n) {
  experiments::Table t{(dir / "toy.csv").string(), "a,run,value", 2, {}};
  for (int i = 0; i < n; ++i) {
    experiments::Job j;
    j.key = "x," + std::to_string(i);
    j.cost = static_cast<double>(i % 7);
    j.run = [i, key = j.key] {
      std::string rows;
      for (int k = 0; k < 1 + i % 3; ++k) rows += key + "," + std::to_string(i * 1000 + k) + "\n";
      return rows;
    };
    t.jobs.push_back(std::move(j));
  }
  return t;
}

const char* kConfig = R"(runs = 120
seed = 3
[target]
square = 25
[params]
algorithm = "inert"
[grid]
robots = [1, 2]
)";

TEST(Sweep, TheCsvIsIdenticalWithOneAndTwoThreads) {
  const fs::path d = fresh_dir("threads");
  spit(d / "config.toml",
       "runs = 6\nseed = 9\n[target]\nsquare = 15\n[grid]\nrobots = [1, 4, 20]\nalgorithm = [\"inert\", "
       "\"communicative\"]\n");
  ASSERT_EQ(
      swarmbuild({"sweep", (d / "config.toml").string(), "--out", (d / "one").string(), "--threads", "1", "--quiet"}),
      0);
  ASSERT_EQ(
      swarmbuild({"sweep", (d / "config.toml").string(), "--out", (d / "two").string(), "--threads", "2", "--quiet"}),
      0);
  const std::string one = testing::read_file(d / "one" / "results.csv");
  EXPECT_EQ(count_lines(one), 1U + 3 * 2 * 6);
  EXPECT_EQ(one, testing::read_file(d / "two" / "results.csv"));
  // the version, the resolved config and the seeds are written beside the results
  const std::string manifest = testing::read_file(d / "one" / "sweep.json");
  EXPECT_NE(manifest.find("\"version\""), std::string::npos);
  EXPECT_NE(manifest.find("\"seeds\""), std::string::npos);
  EXPECT_NE(manifest.find("\"give_up_steps\""), std::string::npos);
  fs::remove_all(d);
}

TEST(Sweep, AKilledSweepResumesToTheRowsOfAnUninterruptedOne) {
  const fs::path d = fresh_dir("kill");
  spit(d / "config.toml", kConfig);
  ASSERT_EQ(swarmbuild({"sweep", (d / "config.toml").string(), "--out", (d / "whole").string(), "--quiet"}), 0);
  const std::string whole = testing::read_file(d / "whole" / "results.csv");
  ASSERT_EQ(count_lines(whole), 1U + 2 * 120);
  // start again with one thread, and kill it once some runs are recorded
  pid_t pid = 0;
  (void)swarmbuild(
      {"sweep", (d / "config.toml").string(), "--out", (d / "killed").string(), "--threads", "1", "--quiet"}, &pid);
  const fs::path csv = d / "killed" / "results.csv";
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (std::chrono::steady_clock::now() < deadline && count_lines(testing::read_file(csv)) < 12)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  const std::string partial = testing::read_file(csv);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the sweep finished before it could be killed";
  ASSERT_LT(count_lines(partial), count_lines(whole));
  // the partial file holds whole rows, each also a row of the uninterrupted sweep
  std::istringstream rows(partial);
  std::string line;
  while (std::getline(rows, line)) EXPECT_NE(whole.find(line + "\n"), std::string::npos) << line;
  ASSERT_EQ(
      swarmbuild({"sweep", (d / "config.toml").string(), "--out", (d / "killed").string(), "--resume", "--quiet"}), 0);
  EXPECT_EQ(testing::read_file(csv), whole);
  fs::remove_all(d);
}

TEST(Sweep, ResumingDropsARunWhoseRowsWereCutShortAndRunsItAgain) {
  const fs::path d = fresh_dir("cut");
  std::vector<experiments::Table> tables{toy_table(d, 40)};
  experiments::SweepOptions o;
  o.threads = 2;
  (void)experiments::run_sweep(tables, o);
  const std::string whole = testing::read_file(d / "toy.csv");
  // a file killed mid-write: a few whole jobs, then half a row
  const std::size_t cut = whole.find("x,5,");
  spit(d / "toy.csv", whole.substr(0, cut + 6));
  o.resume = true;
  const auto result = experiments::run_sweep(tables, o);
  EXPECT_EQ(testing::read_file(d / "toy.csv"), whole);
  EXPECT_EQ(result[0].resumed, 5U);
  EXPECT_EQ(result[0].ran, 35U);
  fs::remove_all(d);
}

TEST(Sweep, ResumingRefusesAFileWrittenByAnotherSweep) {
  const fs::path d = fresh_dir("other");
  spit(d / "toy.csv", "a,run,value\ny,0,1\n");
  std::vector<experiments::Table> tables{toy_table(d, 3)};
  experiments::SweepOptions o;
  o.resume = true;
  try {
    (void)experiments::run_sweep(tables, o);
    FAIL() << "expected a SweepError";
  } catch (const experiments::SweepError& e) {
    EXPECT_NE(std::string(e.what()).find("toy.csv:2:"), std::string::npos) << e.what();
  }
  spit(d / "toy.csv", "other,header\n");
  EXPECT_THROW((void)experiments::run_sweep(tables, o), experiments::SweepError);
  fs::remove_all(d);
}

TEST(Sweep, RowsAreStreamedToTheFileBeforeTheSweepEnds) {
  const fs::path d = fresh_dir("stream");
  std::vector<experiments::Table> tables{toy_table(d, 4)};
  const std::string path = tables[0].path;
  // the last job to run reads the file: the jobs before it are already there
  std::size_t seen = 0;
  tables[0].jobs[0].cost = -1.0;
  tables[0].jobs[0].run = [&] {
    seen = count_lines(testing::read_file(path));
    return std::string("x,0,0\n");
  };
  experiments::SweepOptions o;
  o.threads = 1;
  (void)experiments::run_sweep(tables, o);
  EXPECT_GE(seen, 1U + 3U);
  fs::remove_all(d);
}

TEST(Sweep, TheFinishedFileIsTheHeaderAndEveryJobsRowsInJobOrderByteForByte) {
  const fs::path d = fresh_dir("rewrite");
  // costs that start the jobs out of their order, on two threads, so they also finish out of it
  std::vector<experiments::Table> tables{toy_table(d, 40)};
  std::string expected = tables[0].header + "\n";
  for (const experiments::Job& j : tables[0].jobs) expected += j.run();
  experiments::SweepOptions o;
  o.threads = 2;
  const std::vector<experiments::TableRows> done = experiments::run_sweep(tables, o);
  EXPECT_EQ(testing::read_file(tables[0].path), expected);
  std::string rows = tables[0].header + "\n";
  for (const std::string& r : done[0].rows_by_job) rows += r;
  EXPECT_EQ(rows, expected);
  // no temporary file is left beside it
  std::size_t files = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(d)) ++files;
  EXPECT_EQ(files, 1U);
  fs::remove_all(d);
}

TEST(Sweep, CsvFieldsWithCommasAndQuotesRoundTrip) {
  const std::string f = experiments::csv_field("a \"b\", c");
  EXPECT_EQ(f, "\"a \"\"b\"\", c\"");
  const auto fields = experiments::split_csv("1," + f + ",z");
  ASSERT_EQ(fields.size(), 3U);
  EXPECT_EQ(fields[1], "a \"b\", c");
  EXPECT_EQ(experiments::csv_prefix("1," + f + ",z", 2), "1," + f);
}

}  // namespace
}  // namespace swarmbuild
