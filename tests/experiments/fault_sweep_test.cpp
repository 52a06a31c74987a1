// `swarmbuild faults` at one run a point: every output, the same bytes whatever the thread
// count, a resumed sweep equal to an uninterrupted one, no invariant broken by any fault, and
// the command's figures and refusals.

#include "swarmbuild/experiments/fault_sweep.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "support/test_support.hpp"
#include "swarmbuild/experiments/sweep.hpp"

namespace swarmbuild {
namespace {

namespace fs = std::filesystem;
using testing::read_file;

experiments::FaultSweepOptions small(const fs::path& out, int threads) {
  experiments::FaultSweepOptions o;
  o.out = out.string();
  o.runs = 1;
  o.threads = threads;
  o.version = "test";
  fs::remove_all(out);
  fs::create_directories(out);
  return o;
}

fs::path scratch(const char* name) {
  return fs::temp_directory_path() / ("swarmbuild-faults-" + std::string(name) + "-" + std::to_string(::getpid()));
}

TEST(FaultSweep, TheCompoundShapeIsTheUOfTheExamples) {
  const shape::Shape u = experiments::fault_sweep_compound();
  EXPECT_EQ(u.size(), 124);
  EXPECT_TRUE(u.contains({0, 0}));
  EXPECT_TRUE(u.contains({-7, 10}));
  EXPECT_FALSE(u.contains({0, 10})) << "the gap between the arms";
}

TEST(FaultSweep, WritesTheRunsTheSummaryAndTheReportTheSameWithOneAndTwoThreads) {
  const fs::path a = scratch("one");
  const fs::path b = scratch("two");
  const auto ra = experiments::run_fault_sweep(small(a, 1));
  const auto rb = experiments::run_fault_sweep(small(b, 2));
  EXPECT_EQ(read_file(a / "faults.csv"), read_file(b / "faults.csv"));
  EXPECT_EQ(ra.summary["points"], rb.summary["points"]);
  std::size_t points = 0;
  for (const auto& axis : experiments::fault_axes()) points += 2 * axis.rates.size();
  EXPECT_EQ(ra.summary["points"].size(), points);
  EXPECT_EQ(ra.summary["violations"], 0) << "no fault may corrupt the structure";
  // the fault-free runs finish, and losing every robot never does
  for (const auto& p : ra.summary["points"]) {
    if (p["rate"] == 0.0) {
      EXPECT_EQ(p["completed"], 1) << p.dump();
    }
    if (p["fault"] == "lose_robots" && p["rate"] == 1.0) {
      EXPECT_EQ(p["completed"], 0) << p.dump();
    }
    // silent blocks are counted, and none is replaced that did not fall silent
    if (p["fault"] == "block_failure_rate") {
      if (p["rate"] == 0.0) {
        EXPECT_EQ(p["mean_failed_blocks"], 0.0) << p.dump();
      }
      if (p["rate"] == 1e-4) {
        EXPECT_GT(p["mean_failed_blocks"].get<double>(), 0.0) << p.dump();
      }
      EXPECT_LE(p["mean_replaced_blocks"].get<double>(), p["mean_failed_blocks"].get<double>()) << p.dump();
    } else {
      EXPECT_EQ(p["mean_failed_blocks"], 0.0) << p.dump();
    }
  }
  EXPECT_TRUE(read_file(a / "faults.csv").starts_with("fault,shape,rate,run,seed,") &&
              read_file(a / "faults.csv").find(",stuck_reason,failed_blocks,replaced_blocks\n") != std::string::npos);
  const std::string report = read_file(a / "REPORT.md");
  for (const char* s :
       {"## Findings", "**losing robots** mid-build", "completion time doubles", "## message_loss",
        "fig_message_jitter.png", "**silent blocks**", "## block_failure_rate", "fig_block_failure_rate.png"})
    EXPECT_NE(report.find(s), std::string::npos) << s;
  EXPECT_FALSE(read_file(a / "manifest.json").empty());
  // paired: run r on a shape has one seed whatever the fault and its rate (common random numbers)
  std::map<std::string, std::set<std::string>> seeds;
  std::istringstream csv(read_file(a / "faults.csv"));
  std::string line;
  std::getline(csv, line);
  while (std::getline(csv, line)) {
    const std::vector<std::string> f = experiments::split_csv(line);
    seeds[f[1] + "," + f[3]].insert(f[4]);
  }
  EXPECT_EQ(seeds.size(), 2U) << "two shapes, one run each";
  for (const auto& [shape_run, used] : seeds) EXPECT_EQ(used.size(), 1U) << shape_run;
  fs::remove_all(a);
  fs::remove_all(b);
}

TEST(FaultSweep, AResumedSweepRunsNothingAgainAndRefusesOtherConditions) {
  const fs::path out = scratch("resume");
  experiments::FaultSweepOptions o = small(out, 2);
  (void)experiments::run_fault_sweep(o);
  const std::string before = read_file(out / "faults.csv");
  o.resume = true;
  const auto again = experiments::run_fault_sweep(o);
  EXPECT_EQ(again.summary["jobs_run"], 0);
  EXPECT_EQ(read_file(out / "faults.csv"), before);
  o.seed = 2;
  try {
    (void)experiments::run_fault_sweep(o);
    ADD_FAILURE() << "a resume under another seed was taken";
  } catch (const experiments::SweepError& e) {
    // the refusal names what differs, as it was and as it is asked for
    EXPECT_NE(std::string(e.what()).find("seed 1 there, 2 now"), std::string::npos) << e.what();
  }
  // a manifest that is not one is named
  std::ofstream(out / "manifest.json") << "{ not json";
  try {
    (void)experiments::run_fault_sweep(o);
    ADD_FAILURE() << "a broken manifest was taken";
  } catch (const experiments::SweepError& e) {
    EXPECT_NE(std::string(e.what()).find("manifest.json: not a swarmbuild manifest"), std::string::npos) << e.what();
  }
  fs::remove_all(out);
}

TEST(FaultSweep, TheCommandWritesAFigurePerFaultWhenMatplotlibIsThere) {
  if (std::system("/usr/bin/python3 -c 'import matplotlib' 2>/dev/null") != 0) GTEST_SKIP() << "no matplotlib";
  const fs::path out = scratch("cli");
  fs::remove_all(out);
  const std::string cmd = std::string(SWARMBUILD_BINARY) + " faults --out " + out.string() + " --runs 1 --quiet";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  for (const auto& axis : experiments::fault_axes())
    EXPECT_GT(fs::file_size(out / ("fig_" + axis.name + ".png")), 1000U) << axis.name;
  for (const char* f : {"faults.csv", "summary.json", "REPORT.md"}) EXPECT_GT(fs::file_size(out / f), 100U) << f;
  fs::remove_all(out);
}

TEST(FaultSweep, TheCommandRefusesBadOptionsWithStatusTwo) {
  for (const char* bad : {"--runs 0", "--runs x", "--threads -1", "--seed -1", ""}) {
    const fs::path out = scratch("bad");
    const std::string cmd = std::string(SWARMBUILD_BINARY) + " faults " +
                            (std::string(bad).empty() ? std::string() : "--out " + out.string() + " ") + bad +
                            " --quiet 2>/dev/null";
    EXPECT_EQ(WEXITSTATUS(std::system(cmd.c_str())), 2) << bad;
    fs::remove_all(out);
  }
}

}  // namespace
}  // namespace swarmbuild
