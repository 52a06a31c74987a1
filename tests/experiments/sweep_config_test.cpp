// Sweep configs: the grid a researcher writes, and the clear errors a bad one gets (file, line
// and column, exit status 2, nothing written).

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>

#include "swarmbuild/experiments/sweep_config.hpp"

namespace swarmbuild {
namespace {

namespace fs = std::filesystem;

fs::path write_config(const std::string& name, const std::string& text) {
  const fs::path d = fs::temp_directory_path() / ("swarmbuild-config-test-" + std::to_string(::getpid()));
  fs::create_directories(d);
  const fs::path p = d / name;
  std::ofstream(p) << text;
  return p;
}

bool no_shapes(const std::string&, shape::Shape&, std::string& error) {
  error = "no shapes in this test";
  return false;
}

std::string error_of(const std::string& text) {
  const fs::path p = write_config("bad.toml", text);
  try {
    (void)experiments::load_sweep_config(p.string(), no_shapes);
  } catch (const experiments::ConfigError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(SweepConfig, TheGridIsTheCartesianProductFirstKeySlowest) {
  const fs::path p = write_config("grid.toml",
                                  "runs = 3\nseed = 5\n[target]\nsquare = 11\n[params]\nalgorithm = \"inert\"\n"
                                  "[grid]\nrobots = [1, 2]\nmessage_delay = [0, 1, 2]\n");
  const auto cfg = experiments::load_sweep_config(p.string(), no_shapes);
  EXPECT_EQ(cfg.runs, 3);
  EXPECT_EQ(cfg.seed, 5U);
  ASSERT_EQ(cfg.points.size(), 6U);
  EXPECT_EQ(cfg.points[0].values, (std::vector<std::string>{"1", "0"}));
  EXPECT_EQ(cfg.points[1].values, (std::vector<std::string>{"1", "1"}));
  EXPECT_EQ(cfg.points[5].values, (std::vector<std::string>{"2", "2"}));
  EXPECT_EQ(cfg.points[5].params.robots, 2);
  EXPECT_EQ(cfg.points[5].params.message_delay, 2);
  EXPECT_EQ(cfg.points[5].params.algorithm, "inert");
  EXPECT_EQ(cfg.points[5].target->size(), 121);
  EXPECT_NE(cfg.points[0].canonical, cfg.points[1].canonical);
  // the resolved config lists every parameter with its default filled in
  EXPECT_EQ(cfg.resolved["points"][0]["parameters"]["stall_steps"], 12000);
}

TEST(SweepConfig, ATargetCanBeSweptToo) {
  const fs::path p = write_config("targets.toml", "[grid]\nsquare = [5, 7, 9]\n");
  const auto cfg = experiments::load_sweep_config(p.string(), no_shapes);
  ASSERT_EQ(cfg.points.size(), 3U);
  EXPECT_EQ(cfg.points[2].target->size(), 81);
  EXPECT_EQ(cfg.points[2].target_name, "square 9");
}

TEST(SweepConfig, BadConfigsAreRefusedWithTheFileLineAndColumn) {
  const std::string file =
      (fs::temp_directory_path() / ("swarmbuild-config-test-" + std::to_string(::getpid())) / "bad.toml").string();
  EXPECT_EQ(error_of("[target]\nsquare = 21\n[params]\nrobts = 3\n"),
            file +
                ":4:1: unknown parameter 'robts' (known: square, blocks, shape, algorithm, robots, max_steps, "
                "message_delay, attach_time, pickup_time, entry_radius, entry_margin, caches, give_up_steps, "
                "stall_steps, literal_rules, lose_robots, freeze_robots, robot_failure_rate, message_loss, "
                "message_jitter, replace, repair_removers, approach_path, give_up_rule, inert_fence, "
                "block_failure_rate, reenter, update_order, then_shape)");
  EXPECT_EQ(
      error_of("[target]\nsquare = 21\n[params]\nthen_shape = \"b.txt@5\"\n"),
      file + ":4:14: then_shape: a sweep does not take a structure over for another shape yet; use swarmbuild run");
  EXPECT_EQ(error_of("[target]\nsquare = 21\n[params]\nrobots = \"ten\"\n"),
            file + ":4:10: robots: expected an integer");
  EXPECT_EQ(error_of("[target]\nsquare = 21\n[grid]\nrobots = [1, 0]\n"),
            file + ":4:14: robots: 0 is out of range 1..100000");
  EXPECT_EQ(error_of("[target]\nsquare = 21\n[params]\nalgorithm = \"lazy\"\n"),
            file + ":4:13: algorithm: unknown algorithm 'lazy' (known: communicative, inert, baseline)");
  EXPECT_EQ(error_of("[params]\nrobots = 3\n"),
            file + ": no target: give one of square = N, blocks = N or shape = \"FILE\" under [target]");
  EXPECT_EQ(error_of("[target]\nsquare = 21\n[grid]\nrobots = 3\n"),
            file + ":4:10: grid.robots: expected a non-empty list of values, like [1, 2, 3]");
  EXPECT_EQ(error_of("[target]\nsquare = 21\nblocks = 9\n"),
            file + ":3:10: give exactly one kind of target (square, blocks or shape)");
  EXPECT_EQ(error_of("[target]\nshape = \"x.txt\"\n[params]\nalgorithm = \"inert\"\n").substr(0, file.size() + 24),
            file + ":4:13: algorithm inert: ");
  EXPECT_EQ(error_of("[target]\nshape = \"x.txt\"\n"), file + ":2:9: shape: no shapes in this test");
  // a TOML syntax error, positioned by toml++
  const std::string syntax = error_of("[target]\nsquare = = 21\n");
  EXPECT_EQ(syntax.rfind(file + ":2:", 0), 0U) << syntax;
}

TEST(SweepConfig, AnErrorThatQuotesAValueStaysOneLine) {
  // TOML strings may hold any control character; the message quotes them escaped (a fuzzer's find)
  const std::string file =
      (fs::temp_directory_path() / ("swarmbuild-config-test-" + std::to_string(::getpid())) / "bad.toml").string();
  EXPECT_EQ(error_of("[target]\nsquare = 5\n[params]\nreplace = \"1,\\n2@3\"\n"),
            file +
                ":4:11: replace: expected X,Y@T, a lattice cell (marker at 0,0) and a step, like 3,-2@500, not "
                "'1,\\n2@3'");
  EXPECT_EQ(error_of("[target]\nsquare = 5\n[params]\nlose_robots = \"0.5@\\t\\u001b1\"\n"),
            file +
                ":4:15: lose_robots: expected F@T, a fraction of the robots in 0..1 and a step, like 0.5@1000, "
                "not '0.5@\\t\\x1b1'");
}

TEST(SweepConfig, TheCliRefusesABadConfigWithStatusTwoAndWritesNothing) {
  const fs::path p = write_config("cli.toml", "[target]\nsquare = 21\n[params]\nrobts = 3\n");
  const fs::path out = p.parent_path() / "never-made";
  fs::remove_all(out);
  const std::string cmd = std::string(SWARMBUILD_BINARY) + " sweep " + p.string() + " --out " + out.string() + " 2>" +
                          (p.parent_path() / "stderr.txt").string();
  const int status = std::system(cmd.c_str());
  EXPECT_EQ(WEXITSTATUS(status), 2);
  EXPECT_FALSE(fs::exists(out));
  std::ifstream err(p.parent_path() / "stderr.txt");
  std::string line;
  std::getline(err, line);
  EXPECT_EQ(line.rfind("error: " + p.string() + ":4:1: unknown parameter 'robts'", 0), 0U) << line;
}

TEST(SweepConfig, TheExamplesAreValid) {
  int seen = 0;
  for (const auto& entry : fs::directory_iterator(std::string(SWARMBUILD_SOURCE_DIR) + "/examples/sweeps")) {
    if (entry.path().extension() != ".toml") continue;
    ++seen;
    const std::string name = entry.path().filename().string();
    const auto loader = [](const std::string& path, shape::Shape& out, std::string& error) {
      if (!fs::exists(path)) {
        error = path + ": missing";
        return false;
      }
      out = shape::Shape::square(3);
      return true;
    };
    EXPECT_NO_THROW(
        (void)experiments::load_sweep_config(std::string(SWARMBUILD_SOURCE_DIR) + "/examples/sweeps/" + name, loader))
        << name;
  }
  EXPECT_GE(seen, 4);
}

// found while bounding fuzz/sweep_config_fuzz.cpp's inputs to 4 GB: 1152 bytes asking for a
// million points (the old limit) took minutes and more than 4 GB to load, before any run
TEST(SweepConfig, AGridOfMoreThanAHundredThousandPointsIsRefusedBeforeAnyIsBuilt) {
  const auto list = [](int from, int to) {
    std::string s = "[";
    for (int i = from; i <= to; ++i) {
      if (i > from) s += ',';
      s += std::to_string(i);
    }
    return s + "]";
  };
  const std::string head =
      "[target]\nsquare = 5\n[grid]\nrobots = " + list(1, 100) + "\nattach_time = " + list(1, 100) + "\nstall_steps = ";
  const auto t0 = std::chrono::steady_clock::now();
  const std::string e = error_of(head + list(1000, 1099) + "\n");
  EXPECT_NE(e.find("bad.toml:6:16: the grid has more than 100000 points"), std::string::npos) << e;
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 5.0);
}

}  // namespace
}  // namespace swarmbuild
