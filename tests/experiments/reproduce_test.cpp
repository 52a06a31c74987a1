// `swarmbuild reproduce` at small sizes: every output, the public summary keys, the same bytes
// whatever the thread count, and a resumed reproduction equal to an uninterrupted one.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "swarmbuild/experiments/reproduce.hpp"
#include "swarmbuild/experiments/sweep.hpp"

#include "support/test_support.hpp"

namespace swarmbuild {
namespace {

namespace fs = std::filesystem;

experiments::ReproduceOptions small(const fs::path& out, int threads) {
  experiments::ReproduceOptions o;
  o.out = out.string();
  o.runs = 3;
  o.threads = threads;
  o.version = "test";
  o.dn_max_blocks = 40;
  o.large_n_max_blocks = 300;
  o.large_n_inert_max_blocks = 200;
  o.side = 9;
  o.robot_counts = {1, 3, 10};
  o.sites_robots = {3, 10};
  fs::remove_all(out);
  fs::create_directories(out);
  return o;
}

const char* kTables[] = {"dn.csv", "large_n.csv", "robots.csv", "sites.csv"};

TEST(Reproduce, WritesEveryTableTheSummaryAndTheReportTheSameWithOneAndTwoThreads) {
  const fs::path base = fs::temp_directory_path() / ("swarmbuild-reproduce-test-" + std::to_string(::getpid()));
  const auto one = experiments::reproduce(small(base / "one", 1));
  (void)experiments::reproduce(small(base / "two", 2));
  for (const char* t : kTables) {
    const std::string a = testing::read_file(base / "one" / t);
    EXPECT_FALSE(a.empty()) << t;
    EXPECT_EQ(a, testing::read_file(base / "two" / t)) << t;
  }
  EXPECT_EQ(testing::read_file(base / "one" / "REPORT.md").size(),
            testing::read_file(base / "two" / "REPORT.md").size());
  EXPECT_EQ(testing::read_file(base / "one" / "large_n_cells.csv"),
            testing::read_file(base / "two" / "large_n_cells.csv"));
  EXPECT_EQ(testing::read_file(base / "one" / "large_n_cells.csv").rfind("algorithm,x,y,step\ninert,0,0,0\n", 0), 0U);
  // the public keys of summary.json
  const auto& s = one.summary;
  for (const char* k : {"dn_exponent", "dn_exponent_stderr", "large_n_exponent"})
    for (const char* a : {"inert", "communicative"}) EXPECT_TRUE(s[k][a].is_number()) << k << " " << a;
  for (const char* a : {"inert", "communicative"})
    for (const char* n : {"1", "3", "10"}) {
      EXPECT_TRUE(s["completion_time"][a][n].is_number()) << a << " " << n;
      EXPECT_TRUE(s["gridlocked_runs"][a][n].is_number_integer()) << a << " " << n;
    }
  // the local exponents over half-decades of n: of D(n) from n = 1, each window whole within the n
  // measured (up to 40); of the large-N t(n) over the fit's steps (from step 10: inert n = 37 .. 200)
  for (const char* a : {"inert", "communicative"}) {
    EXPECT_TRUE(s["dn_local_exponent_half_decade"][a]["3-10"].is_number()) << a;
    EXPECT_FALSE(s["dn_local_exponent_half_decade"][a].contains("32-100")) << a;
    EXPECT_TRUE(s["large_n_local_exponent"][a].is_object()) << a;
    // with their spread between runs (3 runs)
    EXPECT_TRUE(s["dn_local_exponent_half_decade_bootstrap_stderr"][a]["3-10"].is_number()) << a;
  }
  EXPECT_TRUE(s["large_n_local_exponent_stderr"]["inert"]["32-100"].is_number());
  EXPECT_FALSE(s["large_n_local_exponent"]["inert"].contains("10-32"));
  EXPECT_FALSE(s["large_n_local_exponent"]["inert"].contains("100-316"));
  // inert large-N growth attaches four blocks a step: t ~ n
  EXPECT_NEAR(s["large_n_local_exponent"]["inert"]["32-100"].get<double>(), 1.0, 0.1);
  EXPECT_EQ(testing::read_file(base / "one" / "robots.csv").substr(0, 10), "algorithm,");
  const std::string report = testing::read_file(base / "one" / "REPORT.md");
  EXPECT_NE(report.find("| 1 | D(n) for inert blocks"), std::string::npos);
  EXPECT_NE(report.find("## The curvature of t(n) in the large-N limit"), std::string::npos);
  EXPECT_NE(report.find("| 32-100 | "), std::string::npos);
  // the sizes other than the defaults are named up front
  EXPECT_NE(
      report.find("Conditions other than the defaults (manifest.json): dn_fit_range = \"1:40\", dn_max_blocks = 40"),
      std::string::npos);
  fs::remove_all(base);
}

TEST(Reproduce, AResumedReproductionEndsWithTheRowsOfAnUninterruptedOne) {
  const fs::path base = fs::temp_directory_path() / ("swarmbuild-reproduce-resume-" + std::to_string(::getpid()));
  (void)experiments::reproduce(small(base / "whole", 2));
  auto o = small(base / "cut", 2);
  (void)experiments::reproduce(o);
  // as if killed: each table keeps its header and its first rows, the last one cut mid-line
  for (const char* t : kTables) {
    const std::string full = testing::read_file(base / "cut" / t);
    std::ofstream(base / "cut" / t, std::ios::trunc) << full.substr(0, full.size() / 3);
  }
  o.resume = true;
  const auto r = experiments::reproduce(o);
  for (const char* t : kTables)
    EXPECT_EQ(testing::read_file(base / "cut" / t), testing::read_file(base / "whole" / t)) << t;
  EXPECT_GT(r.summary["jobs_resumed"].get<int>(), 0);
  // a resume under other conditions is refused
  o.seed = 2;
  EXPECT_THROW((void)experiments::reproduce(o), experiments::SweepError);
  fs::remove_all(base);
}

TEST(Reproduce, TheCommandWritesTheFiguresWhenMatplotlibIsThere) {
  if (std::system("/usr/bin/python3 -c 'import matplotlib, numpy' 2>/dev/null") != 0) GTEST_SKIP() << "no matplotlib";
  const fs::path out = fs::temp_directory_path() / ("swarmbuild-reproduce-cli-" + std::to_string(::getpid()));
  fs::remove_all(out);
  const std::string cmd =
      std::string(SWARMBUILD_BINARY) + " reproduce --out " + out.string() +
      " --runs 2 --dn-max-blocks 30 --large-n-max-blocks 200 --large-n-inert-max-blocks 100 --quiet";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  for (const char* f : {"fig8_dn.png", "fig9_large_n.png", "fig10_robots.png", "fig11_sites.png", "summary.json",
                        "REPORT.md", "manifest.json"})
    EXPECT_GT(fs::file_size(out / f), 1000U) << f;
  fs::remove_all(out);
}

TEST(Reproduce, ABadOptionIsRefusedWithStatusTwoAndNoFolder) {
  const fs::path out = fs::temp_directory_path() / ("swarmbuild-reproduce-bad-" + std::to_string(::getpid()));
  fs::remove_all(out);
  const std::string cmd =
      std::string(SWARMBUILD_BINARY) + " reproduce --out " + out.string() + " --dn-approach spiral 2>/dev/null";
  EXPECT_EQ(WEXITSTATUS(std::system(cmd.c_str())), 2);
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace swarmbuild
