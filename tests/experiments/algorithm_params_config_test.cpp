// An algorithm's own parameters in files: a run config's [params.NAME], a sweep's fixed values,
// [grid] and --set, the JSON summary that re-runs the run, and the resolved sweep.json.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "support/param_algorithm.hpp"
#include "swarmbuild/experiments/run.hpp"
#include "swarmbuild/experiments/run_config.hpp"
#include "swarmbuild/experiments/sweep_config.hpp"
#include "swarmbuild/io/summary_json.hpp"
#include "swarmbuild/sim/scenarios.hpp"
#include "swarmbuild/sim/step.hpp"

namespace swarmbuild {
namespace {

namespace fs = std::filesystem;
using world::ParamValue;

class AlgorithmParamFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    testing::register_hesitant();
    dir_ = fs::temp_directory_path() / ("swarmbuild-algparams-" + std::to_string(::getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) {
    const fs::path p = dir_ / name;
    std::ofstream(p) << text;
    return p.string();
  }
  /// The ConfigError's message of loading `text` as a sweep config, or "" when it loads.
  std::string sweep_error(const std::string& text, const std::vector<std::string>& overrides = {}) {
    try {
      (void)experiments::load_sweep_config(write("s.toml", text), no_shapes, overrides);
    } catch (const experiments::ConfigError& e) {
      return e.what();
    }
    return {};
  }
  static bool no_shapes(const std::string&, shape::Shape&, std::string& error) {
    error = "no shapes here";
    return false;
  }
  fs::path dir_;
};

TEST_F(AlgorithmParamFiles, ARunConfigTakesAnAlgorithmsTableOrItsDottedNames) {
  const experiments::RunConfig a = experiments::load_run_config(
      write("a.toml",
            "[target]\nsquare = 5\n[params]\nalgorithm = \"hesitant\"\n[params.hesitant]\np = 0.5\n"
            "tries = 4\n"));
  const experiments::RunConfig b = experiments::load_run_config(
      write("b.toml",
            "[target]\nsquare = 5\n[params]\nalgorithm = \"hesitant\"\n\"hesitant.p\" = 0.5\n"
            "hesitant.tries = 4\n"));
  ASSERT_NE(a.params.algorithm_params.find("hesitant.p"), nullptr);
  EXPECT_EQ(*a.params.algorithm_params.find("hesitant.p"), ParamValue{0.5});
  EXPECT_EQ(*a.params.algorithm_params.find("hesitant.tries"), ParamValue{std::int64_t{4}});
  EXPECT_EQ(a.params, b.params);
  // bad values name the file, line and column, with the table's message
  try {
    (void)experiments::load_run_config(write("c.toml", "[params.hesitant]\np = 2\n"));
    FAIL() << "no error";
  } catch (const experiments::ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), (dir_ / "c.toml").string() + ":2:5: hesitant.p: 2 is out of range 0..1");
  }
  try {
    (void)experiments::load_run_config(write("d.toml", "[params.inert]\ngive_up_scale = 2\n"));
    FAIL() << "no error";
  } catch (const experiments::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("inert.give_up_scale: unknown parameter 'give_up_scale' of inert"),
              std::string::npos)
        << e.what();
  }
}

TEST_F(AlgorithmParamFiles, TheSummaryListsEveryDeclaredParameterAndReRunsTheSameRun) {
  world::Params p;
  p.algorithm = "hesitant";
  p.robots = 6;
  p.seed = 9;
  ASSERT_EQ(algorithms::set_algorithm_param_text(p, "hesitant.threshold=0.25"), "");
  ASSERT_EQ(algorithms::set_algorithm_param_text(p, "hesitant.label=x y"), "");
  sim::TargetSpec spec;
  spec.square = 5;
  const world::Scenario sc = sim::square_scenario(5, p);
  world::World w = sim::make_world(sc);
  const experiments::Summary s = experiments::run(sc, w);
  const nlohmann::json j = io::summary_to_json(s, spec.name(), &spec);
  ASSERT_TRUE(j.contains("params"));
  EXPECT_EQ(j["params"], nlohmann::json::parse(R"({"hesitant": {"p": 1.0, "threshold": 0.25, "tries": 3,
                                                   "label": "x y", "loud": false}})"));
  const experiments::RunConfig back = experiments::load_run_config(write("summary.json", j.dump(2)));
  EXPECT_EQ(back.params, p) << "the same parameters, defaults not held";
  EXPECT_EQ(world::canonical_text(back.params), world::canonical_text(p));
  // a summary of a run whose algorithm declares none has no params key at all
  world::Params plain;
  plain.algorithm = "inert";
  nlohmann::json none;
  io::params_to_json(plain, none);
  EXPECT_FALSE(none.contains("params"));
  // a bad summary value is refused naming it
  nlohmann::json bad = j;
  bad["params"]["hesitant"]["tries"] = 11;
  try {
    (void)experiments::load_run_config(write("bad.json", bad.dump()));
    FAIL() << "no error";
  } catch (const experiments::ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), (dir_ / "bad.json").string() + ": hesitant.tries: 11 is out of range 1..10");
  }
}

TEST_F(AlgorithmParamFiles, ASweepGridOverAnAlgorithmParameterGivesEachPointItsOwnValue) {
  const experiments::SweepConfig cfg = experiments::load_sweep_config(
      write("s.toml",
            "runs = 1\n[target]\nsquare = 5\n[params.hesitant]\ntries = 5\n[grid]\nalgorithm = [\"inert\", "
            "\"hesitant\"]\n\"hesitant.p\" = [0.5, 1.0]\n"),
      no_shapes);
  ASSERT_EQ(cfg.points.size(), 4U);
  EXPECT_EQ(cfg.grid_keys, (std::vector<std::string>{"algorithm", "hesitant.p"}));
  EXPECT_EQ(cfg.points[0].values, (std::vector<std::string>{"inert", "0.5"}));
  EXPECT_EQ(cfg.points[3].values, (std::vector<std::string>{"hesitant", "1"}));
  // inert's points hold none of hesitant's parameters: the same runs, the same seeds
  EXPECT_TRUE(cfg.points[0].params.algorithm_params.empty());
  EXPECT_EQ(cfg.points[0].canonical, cfg.points[1].canonical);
  // hesitant's hold what differs from the defaults (p = 1 is one)
  const world::AlgorithmParams& half = cfg.points[2].params.algorithm_params;
  ASSERT_EQ(half.size(), 2U);
  EXPECT_EQ(*half.find("hesitant.p"), ParamValue{0.5});
  EXPECT_EQ(*half.find("hesitant.tries"), ParamValue{std::int64_t{5}});
  EXPECT_EQ(cfg.points[3].params.algorithm_params.size(), 1U);
  EXPECT_NE(cfg.points[2].canonical.find("hesitant.p=0.5;hesitant.tries=5;"), std::string::npos);
  EXPECT_NE(cfg.points[2].canonical, cfg.points[3].canonical);
  // sweep.json's points list every declared parameter of hesitant's points, none of inert's
  const nlohmann::json& points = cfg.resolved["points"];
  EXPECT_FALSE(points[0]["parameters"].contains("params"));
  EXPECT_EQ(points[2]["parameters"]["params"]["hesitant"]["p"], 0.5);
  EXPECT_EQ(points[3]["parameters"]["params"]["hesitant"]["tries"], 5);
  EXPECT_EQ(cfg.resolved["fixed"]["hesitant.tries"], 5);
}

TEST_F(AlgorithmParamFiles, SetSweepsOrFixesAnAlgorithmParameter) {
  const std::string base = "runs = 1\n[target]\nsquare = 5\n[params]\nalgorithm = \"hesitant\"\n";
  const experiments::SweepConfig cfg = experiments::load_sweep_config(
      write("s.toml", base), no_shapes, {"hesitant.p=[0.25, 0.75]", "hesitant.label=\"odd\""});
  ASSERT_EQ(cfg.points.size(), 2U);
  EXPECT_EQ(cfg.grid_keys, std::vector<std::string>{"hesitant.p"});
  EXPECT_EQ(*cfg.points[1].params.algorithm_params.find("hesitant.p"), ParamValue{0.75});
  EXPECT_EQ(*cfg.points[1].params.algorithm_params.find("hesitant.label"), ParamValue{std::string("odd")});
  EXPECT_EQ(sweep_error(base, {"hesitant.p=2"}), "--set hesitant.p=2: hesitant.p: 2 is out of range 0..1");
  EXPECT_EQ(sweep_error(base, {"hesitant.q=1"}),
            "--set hesitant.q=1: hesitant.q: unknown parameter 'q' of hesitant; did you mean hesitant.p?");
}

TEST_F(AlgorithmParamFiles, ASweepRefusesBadAlgorithmParametersWhereTheyAreWritten) {
  const std::string path = (dir_ / "s.toml").string();
  EXPECT_EQ(sweep_error("[target]\nsquare = 5\n[grid]\n\"hesitant.p\" = [0.5, 2.0]\n"),
            path + ":4:22: hesitant.p: 2 is out of range 0..1");
  EXPECT_EQ(sweep_error("[target]\nsquare = 5\n[params.nope]\np = 1\n"),
            path + ":4:5: nope.p: unknown algorithm 'nope' (known: " + algorithms::algorithm_names() + ")");
  // a parameter of an algorithm no point runs is a mistake, not a silent no-op
  EXPECT_EQ(sweep_error("[target]\nsquare = 5\n[params]\nalgorithm = \"inert\"\n[params.hesitant]\np = 0.5\n"),
            path + ":6:5: hesitant.p: no point of the sweep runs hesitant");
}

}  // namespace
}  // namespace swarmbuild
