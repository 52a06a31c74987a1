// The options of `swarmbuild reproduce` that make the paper's unstated choices (docs/reproduce.md):
// bad input is one line naming the option, exit status 2 and nothing written; good input is
// recorded in the manifest, and --sensitivity writes sensitivity.csv and its report section.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "support/cli_fixture.hpp"

namespace swarmbuild {
namespace {

namespace fs = std::filesystem;

class ReproduceChoices : public testing::CliTest {
 protected:
  /// Bad input for reproduce: the one-line error, and no --out folder made.
  void expect_refused(const std::string& options, const std::string& needle) {
    expect_one_line_error(run("reproduce --out out --no-plots --quiet " + options), needle);
    EXPECT_FALSE(fs::exists(dir_ / "out")) << options;
  }
  [[nodiscard]] std::string read(const std::string& name) const {
    std::ifstream in(dir_ / name);
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
  }
};

TEST_F(ReproduceChoices, BadChoicesAreRefusedInOneLineNamingTheOptionAndWriteNothing) {
  expect_refused("--dn-fit-range 5:2", "--dn-fit-range");
  expect_refused("--dn-fit-range 5", "--dn-fit-range");
  expect_refused("--dn-fit-range 0:10", "--dn-fit-range");
  expect_refused("--dn-max-blocks 100 --dn-fit-range 10:200", "--dn-fit-range");
  expect_refused("--dn-approach zigzag", "--dn-approach");
  expect_refused("--dn-target square:0", "--dn-target");
  expect_refused("--dn-target disc:", "--dn-target");
  expect_refused("--dn-target no-such-shape.txt", "--dn-target");
  expect_refused("--approach-path zigzag", "--approach-path");
  expect_refused("--approach-cost cheap", "--approach-cost");
  expect_refused("--give-up-rule never", "--give-up-rule");
  expect_refused("--inert-fence maybe", "--inert-fence");
  expect_refused("--reenter anywhere", "--reenter");
  expect_refused("--update-order parallel", "--update-order");
  expect_refused("--sites-definition all", "--sites-definition");
  expect_refused("--claim8-reading median", "--claim8-reading");
  expect_refused("--dn-sampling sometimes", "--dn-sampling");
}

TEST_F(ReproduceChoices, TheReentryAndUpdateOrderRunParametersAreRefusedInOneLineByRunToo) {
  expect_one_line_error(run("run --square 5 --reenter anywhere"), "--reenter: unknown rule 'anywhere'");
  expect_one_line_error(run("run --square 5 --update-order parallel"), "--update-order: unknown rule 'parallel'");
  const auto r = run("run --square 5 --robots 4 --reenter same_point --update-order synchronous --json out.json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto summary = nlohmann::json::parse(read("out.json"));
  EXPECT_EQ(summary["reenter"], "same_point");
  EXPECT_EQ(summary["update_order"], "synchronous");
}

TEST_F(ReproduceChoices, ABadShapeFileAsTheDnTargetIsRefusedWithTheFilesProblem) {
  std::ofstream(dir_ / "bad.txt") << "not a shape\n";
  expect_refused("--dn-target bad.txt", "bad.txt");
}

TEST_F(ReproduceChoices, TheChoicesAreRecordedInTheManifestAndTheSitesFileHoldsEveryDefinition) {
  const auto r =
      run("reproduce --out out --no-plots --quiet --runs 2 --dn-max-blocks 100 --large-n-max-blocks 200 "
          "--large-n-inert-max-blocks 100 --dn-target square:9 --dn-approach larger_first --dn-fit-range 5:50 "
          "--approach-path random_manhattan --approach-cost free --give-up-rule fixed --inert-fence ignored "
          "--sites-definition segments --claim8-reading mean_over_n --reenter same_point --update-order synchronous",
          300);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto manifest = nlohmann::json::parse(read("out/manifest.json"));
  const auto& c = manifest["conditions"];
  EXPECT_EQ(c["dn_target"], "square:9");
  EXPECT_EQ(c["dn_approach"], "larger_first");
  EXPECT_EQ(c["dn_fit_range"], "5:50");
  EXPECT_EQ(c["approach_path"], "random_manhattan");
  EXPECT_EQ(c["approach_cost"], "free");
  EXPECT_EQ(c["give_up_rule"], "fixed");
  EXPECT_EQ(c["inert_fence"], "ignored");
  EXPECT_EQ(c["reenter"], "same_point");
  EXPECT_EQ(c["update_order"], "synchronous");
  EXPECT_EQ(c["sites_definition"], "segments");
  EXPECT_EQ(c["claim8_reading"], "mean_over_n");
  EXPECT_EQ(
      read("out/sites.csv").rfind("algorithm,robots,run,step,scaled_time,sites,sites_occupied,sites_segments\n", 0),
      0U);
  // the communicative D(n) stops when the 9x9 square is complete, the inert one at --dn-max-blocks
  const auto summary = nlohmann::json::parse(read("out/summary.json"));
  EXPECT_TRUE(summary["dn_mean"]["communicative"].contains("80"));
  EXPECT_FALSE(summary["dn_mean"]["communicative"].contains("81"));
  EXPECT_TRUE(summary["dn_mean"]["inert"].contains("100"));
  EXPECT_TRUE(summary["dn_local_exponent"]["inert"].contains("16-32"));
  EXPECT_EQ(summary["dn_quartiles"]["inert"]["10"].size(), 3U);
}

TEST_F(ReproduceChoices, FiguresThatCannotBeDrawnAreAWarningAndExitStatusOneWithTheDataWritten) {
  // a Python that fails: the CSVs, summary and report are written, the figures are not
  const auto r = testing::run_shell("cd '" + dir_.string() + "' && SWARMBUILD_PYTHON=/bin/false timeout 300 " +
                                        std::string(SWARMBUILD_BINARY) +
                                        " reproduce --out out --quiet --runs 1 --dn-max-blocks 30 "
                                        "--large-n-max-blocks 100 --large-n-inert-max-blocks 50",
                                    dir_);
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_EQ(r.err.rfind("warning: figures not drawn: /bin/false", 0), 0U) << r.err;
  EXPECT_NE(r.err.find("failed (exit status 1)"), std::string::npos) << r.err;
  for (const char* f : {"dn.csv", "summary.json", "REPORT.md", "manifest.json"})
    EXPECT_TRUE(fs::exists(dir_ / "out" / f)) << f;
  EXPECT_FALSE(fs::exists(dir_ / "out" / "fig8_dn.png"));
}

TEST_F(ReproduceChoices, TheSensitivityStudyWritesOneRowPerVariantAndClaimAndItsReportSection) {
  const auto r =
      run("reproduce --out out --no-plots --quiet --runs 2 --dn-max-blocks 60 --large-n-max-blocks 200 "
          "--large-n-inert-max-blocks 100 --sensitivity",
          600);
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string csv = read("out/sensitivity.csv");
  ASSERT_EQ(csv.rfind("variant,choice,claim,measured,paper,verdict", 0), 0U);
  std::size_t rows = 0;
  for (const char c : csv) rows += c == '\n' ? 1 : 0;
  // the default and every variant, 16 claims each, after the header
  EXPECT_EQ((rows - 1) % 16, 0U);
  EXPECT_GT((rows - 1) / 16, 20U);
  EXPECT_NE(csv.find("\ndefault,default,1,"), std::string::npos);
  EXPECT_NE(csv.find("\ndn_approach=random_manhattan,dn_approach,1,"), std::string::npos);
  EXPECT_NE(csv.find("\ngive_up_rule=ahead_blocked,give_up_rule,13,"), std::string::npos);
  EXPECT_NE(csv.find("\nreenter=same_point,reenter,13,"), std::string::npos);
  EXPECT_NE(csv.find("\nupdate_order=synchronous,update_order,13,"), std::string::npos);
  const std::string report = read("out/REPORT.md");
  EXPECT_NE(report.find("## Sensitivity"), std::string::npos);
  EXPECT_NE(report.find("The paper model, by a rule fixed before the runs"), std::string::npos);
  EXPECT_TRUE(fs::exists(dir_ / "out/sensitivity/approach_cost-free/robots.csv"));
}

}  // namespace
}  // namespace swarmbuild
