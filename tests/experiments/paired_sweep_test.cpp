// Paired comparisons (common random numbers): a sweep leaves the parameters of its `pair` list out
// of its seeds, so every value of a paired parameter runs on the same seeds; `pair = []` gives the
// seeds of the sweeps made before the list existed. Also: the parameter text's leave-out, the
// list's refusals, a resumed or merged sweep of the older rule, and the pairing of reproduce and
// faults.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <memory>

#include <nlohmann/json.hpp>

#include "support/test_support.hpp"
#include "swarmbuild/algorithms/registry.hpp"
#include "swarmbuild/experiments/fault_sweep.hpp"
#include "swarmbuild/experiments/reproduce.hpp"
#include "swarmbuild/experiments/seeds.hpp"
#include "swarmbuild/experiments/sweep.hpp"
#include "swarmbuild/experiments/sweep_config.hpp"
#include "swarmbuild/world/params.hpp"

namespace swarmbuild {
namespace {

namespace fs = std::filesystem;
using algorithms::Algorithm;

fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("swarmbuild-paired-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

bool no_shapes(const std::string&, shape::Shape&, std::string& error) {
  error = "no shapes in this test";
  return false;
}

experiments::SweepConfig load(const fs::path& dir, const std::string& text, const std::vector<std::string>& set = {}) {
  std::ofstream(dir / "sweep.toml") << text;
  return experiments::load_sweep_config((dir / "sweep.toml").string(), no_shapes, set);
}

std::string error_of(const std::string& text, const std::vector<std::string>& set = {}) {
  const fs::path d = scratch("errors");
  try {
    (void)load(d, text, set);
  } catch (const experiments::ConfigError& e) {
    // the place, without the folder of the test's file
    const std::string what = e.what();
    const std::string file = (d / "sweep.toml").string();
    return what.rfind(file, 0) == 0 ? what.substr(file.size()) : what;
  }
  return "(no error)";
}

/// Algorithm 1 under another name: every rule forwarded to the registered `inert`.
class InertTwin final : public Algorithm {
 public:
  [[nodiscard]] std::string_view name() const override { return "test-inert-twin"; }
  [[nodiscard]] std::string_view description() const override { return "inert, under another name"; }
  [[nodiscard]] bool senses_target() const override { return inner().senses_target(); }
  [[nodiscard]] bool builds_shapes() const override { return inner().builds_shapes(); }
  [[nodiscard]] algorithms::MemoryLayout robot_memory() const override { return inner().robot_memory(); }
  [[nodiscard]] const algorithms::Disassembly* disassembly() const override { return inner().disassembly(); }
  [[nodiscard]] algorithms::Action at_perimeter(algorithms::RobotTurn& turn) const override {
    return inner().at_perimeter(turn);
  }
  void signal_attach(const world::Scenario& sc, world::World& w, const world::Robot& r) const override {
    inner().signal_attach(sc, w, r);
  }
  [[nodiscard]] std::vector<lattice::Cell> sites(const world::Scenario& sc, const world::World& w) const override {
    return inner().sites(sc, w);
  }
  [[nodiscard]] bool may_progress(const world::Scenario& sc, const world::World& w) const override {
    return inner().may_progress(sc, w);
  }

 private:
  static const Algorithm& inner() { return algorithms::algorithm_named("inert"); }
};

void register_twin() {
  if (algorithms::find_algorithm("test-inert-twin") == nullptr)
    algorithms::register_algorithm(std::make_shared<InertTwin>());
}

/// results.csv's rows by point, without their point and grid columns (`grid` of them).
std::map<std::size_t, std::vector<std::string>> rows_by_point(const std::vector<std::string>& rows, std::size_t grid) {
  std::map<std::size_t, std::vector<std::string>> out;
  for (const std::string& row : rows) {
    std::vector<std::string> f = experiments::split_csv(row.substr(0, row.size() - 1));
    const std::size_t point = std::stoul(f[0]);
    std::string rest;
    for (std::size_t i = 1 + grid; i < f.size(); ++i) rest += f[i] + ",";
    out[point].push_back(rest);
  }
  return out;
}

TEST(PairedSweep, TheLeaveOutDropsWholeItemsOfTheTableAndOfAlgorithms) {
  using world::without_params;
  const std::vector<std::string> pair{"algorithm", "hesitant.p"};
  EXPECT_EQ(without_params("algorithm=inert;robots=5;hesitant.p=0.5;hesitant.q=2;", pair), "robots=5;hesitant.q=2;");
  // replace's list holds ';': its pieces are not items, so it goes or stays whole
  const std::string with_list = "robots=5;replace=3,3@9;4,4@9;algorithm=inert;";
  EXPECT_EQ(without_params(with_list, pair), "robots=5;replace=3,3@9;4,4@9;");
  EXPECT_EQ(without_params(with_list, std::vector<std::string>{"replace"}), "robots=5;algorithm=inert;");
  EXPECT_EQ(without_params(with_list, {}), with_list);
  // a name is matched whole: "p" is not "hesitant.p", "algorithm" not "algorithm_x"
  EXPECT_EQ(without_params("hesitant.p=1;algorithm_x=2;", std::vector<std::string>{"p", "algorithm"}),
            "hesitant.p=1;algorithm_x=2;");
  world::Params p;
  p.algorithm = "inert";
  p.robots = 7;
  EXPECT_EQ(world::canonical_text(p, pair).find("algorithm"), std::string::npos);
  EXPECT_EQ(world::canonical_text(p, pair), without_params(world::canonical_text(p), pair));
  EXPECT_NE(world::canonical_text(p, pair).find("robots=7;"), std::string::npos);
}

TEST(PairedSweep, TwoNamesOfOneRuleGiveIdenticalRows) {
  register_twin();
  const fs::path d = scratch("twin");
  const std::string text =
      "runs = 4\nseed = 7\n[target]\nsquare = 11\n[grid]\nalgorithm = [\"inert\", \"test-inert-twin\"]\n"
      "robots = [1, 6]\n";
  const experiments::SweepConfig cfg = load(d, text);
  EXPECT_EQ(cfg.pair, std::vector<std::string>{"algorithm"});
  EXPECT_EQ(cfg.resolved["pair"], nlohmann::json::array({"algorithm"}));
  experiments::SweepOptions so;
  so.threads = 2;
  fs::create_directories(d / "paired");
  const auto rows = rows_by_point(experiments::run_config_sweep(cfg, (d / "paired").string(), so, "test"), 1);
  ASSERT_EQ(rows.size(), 4U);
  // points 0 and 1 are inert with 1 and 6 robots, 2 and 3 the twin: run for run the same, seeds too
  EXPECT_EQ(rows.at(0), rows.at(2));
  EXPECT_EQ(rows.at(1), rows.at(3));
  EXPECT_NE(rows.at(0), rows.at(1)) << "the robot count is not paired: its points have their own seeds";
  const nlohmann::json manifest = nlohmann::json::parse(testing::read_file(d / "paired" / "sweep.json"));
  EXPECT_EQ(manifest["config"]["pair"], nlohmann::json::array({"algorithm"}));
  EXPECT_EQ(manifest["seeds"][0], manifest["seeds"][2]);
  // without the pairing the two names draw their own seeds, and the rows part
  const experiments::SweepConfig unpaired = load(d, text, {"pair=[]"});
  fs::create_directories(d / "unpaired");
  const auto apart = rows_by_point(experiments::run_config_sweep(unpaired, (d / "unpaired").string(), so, "test"), 1);
  EXPECT_NE(apart.at(0), apart.at(2));
  fs::remove_all(d);
}

TEST(PairedSweep, SeedsChangeOnlyByLeavingThePairedParametersOut) {
  const fs::path d = scratch("seeds");
  const std::string text =
      "runs = 2\nseed = 3\n[target]\nsquare = 9\n[params]\nmessage_delay = 2\n[grid]\n"
      "algorithm = [\"communicative\", \"baseline\"]\nrobots = [2, 4]\n";
  const experiments::SweepConfig paired = load(d, text);
  const experiments::SweepConfig old = load(d, text, {"pair=[]"});
  ASSERT_EQ(paired.points.size(), 4U);
  for (std::size_t p = 0; p < 4; ++p) {
    // pair = [] hashes every parameter, as every sweep did before the list
    EXPECT_EQ(old.points[p].seed_text, old.points[p].canonical);
    // the default leaves the algorithm out and nothing else
    std::string expected = paired.points[p].canonical;
    const std::string alg = "algorithm=" + paired.points[p].params.algorithm + ";";
    expected.erase(expected.find(alg), alg.size());
    EXPECT_EQ(paired.points[p].seed_text, expected);
    EXPECT_NE(paired.points[p].seed_text.find("message_delay=2;"), std::string::npos);
  }
  EXPECT_EQ(paired.points[0].seed_text, paired.points[2].seed_text);
  EXPECT_NE(paired.points[0].seed_text, paired.points[1].seed_text);
  // a paired parameter that is fixed changes the seeds of every point alike, and is allowed
  const experiments::SweepConfig delay = load(d, text, {"pair=[\"algorithm\", \"message_delay\"]"});
  EXPECT_EQ(delay.points[0].seed_text.find("message_delay"), std::string::npos);
  // the committed gridlock sweep's first seed, as the program wrote it before pair (docs/results, 0.1.0)
  const experiments::SweepConfig gridlock = experiments::load_sweep_config(
      std::string(SWARMBUILD_SOURCE_DIR) + "/examples/sweeps/gridlock_give_up_scale.toml", no_shapes, {"pair=[]"});
  EXPECT_EQ(experiments::run_seed(gridlock.seed, "sweep", gridlock.points[0].seed_text, 0), 13555025116941096430ULL);
  fs::remove_all(d);
}

TEST(PairedSweep, BadPairListsAreRefusedWithTheFileLineAndColumn) {
  const std::string head = "[target]\nsquare = 9\n";
  EXPECT_EQ(error_of("pair = [\"algoritm\"]\n" + head),
            ":1:9: pair: unknown parameter 'algoritm' (a run parameter, like algorithm or robots, or an "
            "algorithm's own as NAME.KEY, like hesitant.p)");
  EXPECT_EQ(error_of("pair = [\"robots\", \"hesitant.\"]\n" + head).substr(0, 42),
            ":1:19: pair: unknown parameter 'hesitant.'");
  EXPECT_EQ(error_of("pair = [\".p\"]\n" + head).substr(0, 34), ":1:9: pair: unknown parameter '.p'");
  EXPECT_EQ(error_of("pair = [\"a.b.c\"]\n" + head).substr(0, 37), ":1:9: pair: unknown parameter 'a.b.c'");
  EXPECT_EQ(error_of("pair = [\"square\"]\n" + head),
            ":1:9: pair: 'square' is a target, not a run parameter: runs on two targets do not pair");
  EXPECT_EQ(error_of("pair = [\"seed\"]\n" + head),
            ":1:9: pair: 'seed' is the sweep's base seed, never part of a point; pair names run parameters");
  EXPECT_EQ(error_of("pair = [\"robots\", \"robots\"]\n" + head), ":1:19: pair: 'robots' is listed twice");
  EXPECT_EQ(error_of("pair = \"algorithm\"\n" + head),
            ":1:8: pair: expected a list of parameter names, like [\"algorithm\", \"hesitant.p\"]");
  EXPECT_EQ(error_of("pair = [1]\n" + head),
            ":1:9: pair: expected a list of parameter names, like [\"algorithm\", \"hesitant.p\"]");
  // the same checks for --set, which names itself as the place
  const std::string set = error_of(head, {"pair=[\"robts\"]"});
  EXPECT_EQ(set.rfind("--set pair=[\"robts\"]: pair: unknown parameter 'robts'", 0), 0U) << set;
  // accepted: run parameters, NAME.KEY names (an algorithm's own), an empty list, one name on --set
  const fs::path d = scratch("good");
  EXPECT_EQ(load(d, "pair = [\"algorithm\", \"hesitant.p\", \"give_up_steps\"]\n" + head).pair,
            (std::vector<std::string>{"algorithm", "hesitant.p", "give_up_steps"}));
  EXPECT_TRUE(load(d, "pair = []\n" + head).pair.empty());
  EXPECT_EQ(load(d, head, {"pair=robots"}).pair, std::vector<std::string>{"robots"});
  fs::remove_all(d);
}

/// Runs the swarmbuild binary with `args`, its stderr into `err`; returns its exit status.
int swarmbuild(const std::string& args, const fs::path& err) {
  const std::string cmd = std::string(SWARMBUILD_BINARY) + " " + args + " 2>" + err.string();
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(PairedSweep, AResumedSweepOfTheOlderSeedsIsRefusedUnlessItsSeedsAreAskedFor) {
  const fs::path d = scratch("resume");
  std::ofstream(d / "sweep.toml") << "runs = 3\nseed = 2\n[target]\nsquare = 7\n[grid]\nrobots = [1, 3]\n";
  const std::string config = (d / "sweep.toml").string();
  // a sweep as the program wrote it before pair: every parameter hashed, no pair in its config
  ASSERT_EQ(swarmbuild("sweep " + config + " --out " + (d / "old").string() + " --quiet --set pair=[]", d / "e"), 0);
  nlohmann::json manifest = nlohmann::json::parse(testing::read_file(d / "old" / "sweep.json"));
  manifest["config"].erase("pair");
  manifest["version"] = "0.2.0";
  std::ofstream(d / "old" / "sweep.json", std::ios::trunc) << manifest.dump(2) << "\n";
  const std::string rows = testing::read_file(d / "old" / "results.csv");
  EXPECT_EQ(swarmbuild("sweep " + config + " --out " + (d / "old").string() + " --quiet --resume", d / "e"), 2);
  const std::string err = testing::read_file(d / "e");
  EXPECT_NE(err.find("holds a sweep made by swarmbuild \"0.2.0\", whose seeds hashed every parameter"),
            std::string::npos)
      << err;
  EXPECT_NE(err.find("Add pair = [] to the config"), std::string::npos) << err;
  EXPECT_EQ(testing::read_file(d / "old" / "results.csv"), rows) << "a refused resume leaves the rows";
  // with its own seeds asked for, it is finished as the same sweep
  EXPECT_EQ(
      swarmbuild("sweep " + config + " --out " + (d / "old").string() + " --quiet --resume --set pair=[]", d / "e"), 0);
  EXPECT_EQ(testing::read_file(d / "old" / "results.csv"), rows);
  fs::remove_all(d);
}

TEST(PairedSweep, ShardsMadeWithAnotherPairListAreNotMerged) {
  const fs::path d = scratch("merge");
  std::ofstream(d / "sweep.toml")
      << "runs = 2\nseed = 2\n[target]\nsquare = 7\n[grid]\nalgorithm = [\"inert\", \"communicative\"]\n";
  const std::string config = (d / "sweep.toml").string();
  ASSERT_EQ(swarmbuild("sweep " + config + " --out " + (d / "a").string() + " --quiet --shard 1/2", d / "e"), 0);
  ASSERT_EQ(
      swarmbuild("sweep " + config + " --out " + (d / "b").string() + " --quiet --shard 2/2 --set pair=[]", d / "e"),
      0);
  EXPECT_EQ(swarmbuild("merge " + (d / "m").string() + " " + (d / "a").string() + " " + (d / "b").string(), d / "e"),
            2);
  EXPECT_NE(testing::read_file(d / "e").find("is a shard of another sweep"), std::string::npos)
      << testing::read_file(d / "e");
  ASSERT_EQ(swarmbuild("sweep " + config + " --out " + (d / "c").string() + " --quiet --shard 2/2", d / "e"), 0);
  EXPECT_EQ(swarmbuild("merge " + (d / "m").string() + " " + (d / "a").string() + " " + (d / "c").string(), d / "e"),
            0);
  fs::remove_all(d);
}

TEST(PairedSweep, ReproducesVariantsRunOnTheDefaultsSeeds) {
  experiments::ReproduceOptions o;
  o.out = scratch("reproduce").string();
  o.runs = 2;
  o.side = 7;
  o.robot_counts = {1, 3};
  o.sites_robots = {3};
  o.dn_max_blocks = 10;
  o.sensitivity = true;
  const std::vector<experiments::Table> tables = experiments::reproduce_tables(o);
  // robots.csv's rows name their seed (its fourth column): the default's and every variant's
  std::map<std::string, std::string> default_seed;
  int variants = 0;
  for (const experiments::Table& t : tables) {
    if (fs::path(t.path).filename() != "robots.csv") continue;
    const bool is_default = fs::path(t.path).parent_path() == fs::path(o.out);
    if (!is_default) ++variants;
    for (const experiments::Job& j : t.jobs) {
      if (j.key.rfind("inert,3,", 0) != 0 && j.key.rfind("communicative,3,", 0) != 0) continue;
      const std::string seed = experiments::split_csv(j.run())[3];
      if (is_default)
        default_seed[j.key] = seed;
      else
        EXPECT_EQ(seed, default_seed.at(j.key)) << t.path << " " << j.key;
    }
  }
  EXPECT_GT(variants, 3);
  // the two algorithms are not paired there: each has its own seeds (docs/reproduce.md)
  EXPECT_NE(default_seed.at("inert,3,0"), default_seed.at("communicative,3,0"));
  fs::remove_all(o.out);
}

}  // namespace
}  // namespace swarmbuild
