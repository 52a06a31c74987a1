// A plug-in's rule in a role of `reproduce` and as the rule of `faults` (docs/reproduce.md,
// docs/faults.md): a forwarder to a built-in rule gives the built-in's files byte for byte, a
// substituted rule runs on the role's seeds (its role's numbers change, the other's do not), the
// manifest and the summary record the substitution, --resume refuses other roles or parameters,
// and a rule that cannot do a role's job is refused in one line.

#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "support/cli_fixture.hpp"
#include "support/test_support.hpp"

namespace {

namespace fs = std::filesystem;

using swarmbuild::testing::read_file;

const std::string kPlugins = SWARMBUILD_TEST_PLUGIN_DIR;
const std::string kForwarder = " --plugin " + kPlugins + "/good/plugin_inert.so";
const std::string kForwarderCommunicative = " --plugin " + kPlugins + "/good/plugin_communicative.so";
const std::string kHesitant = " --plugin " + kPlugins + "/example/hesitant.so";
/// The smallest reproduction that still runs every experiment.
const std::string kSmall =
    " --runs 2 --dn-max-blocks 30 --large-n-max-blocks 100 --large-n-inert-max-blocks 50 --no-plots --quiet";
const char* const kTables[] = {"dn.csv", "dn_approach.csv", "large_n.csv", "robots.csv", "sites.csv"};

/// The lines of `csv` that begin with `prefix`.
std::string lines_of(const std::string& csv, const std::string& prefix) {
  std::istringstream in(csv);
  std::string out;
  for (std::string line; std::getline(in, line);)
    if (line.rfind(prefix, 0) == 0) out += line + "\n";
  return out;
}

class Roles : public swarmbuild::testing::CliTest {
 protected:
  nlohmann::json json(const std::string& name) { return nlohmann::json::parse(read_file(dir_ / name)); }
  std::string file(const std::string& name) { return read_file(dir_ / name); }
  void expect_refused(const std::string& line, const std::string& needle) {
    expect_one_line_error(run(line, 120), needle);
    EXPECT_FALSE(fs::exists(dir_ / "bad")) << line;
  }
};

TEST_F(Roles, AForwarderInEitherRoleGivesTheDefaultsCsvsByteForByte) {
  ASSERT_EQ(run("reproduce --out a" + kSmall, 300).status, 0);
  const auto r = run(kForwarder + kForwarderCommunicative + " reproduce --out b" + kSmall +
                         " --inert-algorithm plugin-inert --communicative-algorithm plugin-communicative",
                     300);
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* t : kTables) EXPECT_EQ(file(std::string("b/") + t), file(std::string("a/") + t)) << t;
  EXPECT_EQ(file("b/large_n_cells.csv"), file("a/large_n_cells.csv"));
  // the manifest and the summary name the substitutes, the defaults' name nothing
  for (const char* f : {"b/manifest.json", "b/summary.json"}) {
    const nlohmann::json c = json(f)["conditions"];
    EXPECT_EQ(c["inert_algorithm"], "plugin-inert") << f;
    EXPECT_EQ(c["communicative_algorithm"], "plugin-communicative") << f;
  }
  EXPECT_FALSE(json("a/manifest.json")["conditions"].contains("inert_algorithm"));
  EXPECT_FALSE(json("a/summary.json")["conditions"].contains("communicative_algorithm"));
  EXPECT_NE(file("b/REPORT.md")
                .find("The inert role (Algorithm 1's part in every figure and claim) is played by "
                      "`plugin-inert`"),
            std::string::npos);
  EXPECT_EQ(file("a/REPORT.md").find("role (Algorithm"), std::string::npos);
}

TEST_F(Roles, ASubstitutedRuleChangesItsRolesNumbersOnTheRolesSeedsAndLeavesTheOthersAlone) {
  ASSERT_EQ(run("reproduce --out a" + kSmall, 300).status, 0);
  const auto r =
      run(kHesitant + " reproduce --out h" + kSmall + " --inert-algorithm hesitant --param hesitant.p=0.5", 300);
  ASSERT_EQ(r.status, 0) << r.err;
  // the runs attach less eagerly: D(n) and Fig. 10 and 11 differ for the inert role only
  for (const char* t : {"dn.csv", "robots.csv", "sites.csv"}) {
    const std::string mine = file(std::string("h/") + t);
    const std::string theirs = file(std::string("a/") + t);
    EXPECT_NE(lines_of(mine, "inert,"), lines_of(theirs, "inert,")) << t;
    EXPECT_FALSE(lines_of(mine, "communicative,").empty()) << t;
    EXPECT_EQ(lines_of(mine, "communicative,"), lines_of(theirs, "communicative,")) << t;
  }
  // the same seeds, run for run
  EXPECT_EQ(json("h/manifest.json")["seeds"], json("a/manifest.json")["seeds"]);
  const nlohmann::json c = json("h/summary.json")["conditions"];
  EXPECT_EQ(c["inert_algorithm"], "hesitant");
  EXPECT_EQ(c["params"]["hesitant"]["p"], 0.5);
  EXPECT_NE(file("h/REPORT.md").find("`hesitant` (hesitant.p = 0.5)"), std::string::npos);
  // p = 1 is Algorithm 1 run for run
  ASSERT_EQ(
      run(kHesitant + " reproduce --out one" + kSmall + " --inert-algorithm hesitant --param hesitant.p=1", 300).status,
      0);
  for (const char* t : kTables) EXPECT_EQ(file(std::string("one/") + t), file(std::string("a/") + t)) << t;
}

TEST_F(Roles, ResumeRefusesAFolderMadeWithOtherRolesOrParameters) {
  ASSERT_EQ(run(kForwarder + " reproduce --out a" + kSmall, 300).status, 0);
  expect_one_line_error(run(kForwarder + " reproduce --out a --resume --inert-algorithm plugin-inert" + kSmall, 120),
                        "inert_algorithm");
  ASSERT_EQ(
      run(kHesitant + " reproduce --out h" + kSmall + " --inert-algorithm hesitant --param hesitant.p=0.5", 300).status,
      0);
  expect_one_line_error(
      run(kHesitant + " reproduce --out h --resume" + kSmall + " --inert-algorithm hesitant --param hesitant.p=0.4",
          120),
      "params");
  const auto same = run(
      kHesitant + " reproduce --out h --resume" + kSmall + " --inert-algorithm hesitant --param hesitant.p=0.5", 120);
  EXPECT_EQ(same.status, 0) << same.err;
}

TEST_F(Roles, ReproduceRefusesUnknownRulesRulesThatCannotDoTheRolesJobAndStrayParameters) {
  const std::string base = kHesitant + " reproduce --out bad" + kSmall;
  expect_refused(base + " --inert-algorithm inret",
                 "--inert-algorithm: unknown algorithm 'inret'; did you mean inert?");
  expect_refused(base + " --communicative-algorithm zzzzzzzz", "(known: communicative, inert");
  expect_refused(base + " --communicative-algorithm hesitant --dn-target disc:5",
                 "--communicative-algorithm hesitant: cannot play the communicative role with --dn-target disc:5");
  expect_refused(base + " --communicative-algorithm inert --sensitivity", "--sensitivity's D(n) target");
  expect_refused(base + " --param hesitant.p=0.5", "--param hesitant.p: a parameter of hesitant, which plays no role");
  expect_refused(base + " --inert-algorithm hesitant --param hesitant.p=2", "--param hesitant.p: 2 is out of range");
  expect_refused(base + " --inert-algorithm hesitant --param hesitant.q=1", "--param hesitant.q: unknown parameter");
  expect_refused(base + " --param junk", "--param junk: expected ALGORITHM.KEY=VALUE");
  expect_refused("reproduce --out bad --inert-algorithm plugin-inert" + kSmall, "unknown algorithm 'plugin-inert'");
}

TEST_F(Roles, FaultsWithAForwarderGivesTheDefaultsRunsOnTheSameSeedsAndRecordsTheRule) {
  const std::string small = " --runs 2 --no-plots --quiet";
  ASSERT_EQ(run("faults --out a" + small, 300).status, 0);
  const auto r = run(kForwarderCommunicative + " faults --out b --algorithm plugin-communicative" + small, 300);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(file("b/faults.csv"), file("a/faults.csv"));
  EXPECT_EQ(json("b/manifest.json")["seeds"], json("a/manifest.json")["seeds"]);
  EXPECT_EQ(json("b/manifest.json")["conditions"]["algorithm"], "plugin-communicative");
  EXPECT_EQ(json("b/summary.json")["conditions"]["algorithm"], "plugin-communicative");
  EXPECT_FALSE(json("a/manifest.json")["conditions"].contains("algorithm"));
  EXPECT_NE(file("b/REPORT.md").find("`plugin-communicative` in place of communicative blocks (Algorithm 2)"),
            std::string::npos);
  // a resume with another rule is refused
  expect_one_line_error(run(kForwarderCommunicative + " faults --out a --resume" + small, 120), "plug-ins");
  expect_one_line_error(run(kForwarderCommunicative + " faults --out b --resume" + small, 120), "algorithm");
}

TEST_F(Roles, FaultsRefusesARuleWithoutTheCapabilitiesItsFaultsNeedNamingThem) {
  const std::string base = kHesitant + " faults --out bad --runs 1 --no-plots --quiet";
  expect_refused(base + " --algorithm comunicative", "--algorithm: unknown algorithm 'comunicative'; did you mean");
  expect_refused(base + " --algorithm hesitant", "--algorithm hesitant: its blocks cannot build a given shape");
  expect_refused(base + " --algorithm baseline",
                 "--algorithm baseline: cannot run the block_failure_rate fault on square21 (block_failure_rate: "
                 "algorithm baseline cannot replace a silent block");
  expect_refused(base + " --param hesitant.p=0.5", "--param hesitant.p: a parameter of hesitant, but the algorithm is");
  expect_refused(base + " --param junk", "--param junk: expected ALGORITHM.KEY=VALUE");
}

}  // namespace
