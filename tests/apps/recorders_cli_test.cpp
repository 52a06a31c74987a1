// Every recorder of `swarmbuild run` at once, under each feature that changes the structure or
// the robots, through the command line as a user types it: --trace, --series, --html, --panel,
// --snapshots, --final, --json, --watch (to a file) and --video where ffmpeg is present. The
// trace replays to the same series and the same panel, byte for byte; the final grid holds the
// summary's blocks; the last --watch frame counts them against the target that holds at the end.
// (The library-level test of every pair of features is tests/render/recording_combinations_test.cpp.)

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "support/cli_fixture.hpp"
#include "swarmbuild/render/video.hpp"

namespace {

namespace fs = std::filesystem;
using swarmbuild::testing::CommandResult;
using swarmbuild::testing::read_file;

class RecordersCli : public swarmbuild::testing::CliTest {};

struct Case {
  const char* name;
  std::string command;  // the command and its target, then the feature's options
};

TEST_F(RecordersCli, EveryRecorderAtOnceAgreesWithTheRunUnderEachFeature) {
  write("bar.txt", "#########\n####M####\n#########\n");
  write("cross.txt", "..#..\n..#..\n##M##\n..#..\n..#..\n");
  const std::vector<Case> cases = {
      {"plain", "run --square 7"},
      {"disassemble", "disassemble --square 7 --attach-time 2"},
      {"replace", "run --square 7 --replace 2,1@120"},
      {"block_failure_rate", "run --square 7 --block-failure-rate 0.0002 --max-steps 1500"},
      {"then_shape", "run --square 7 --then-shape bar.txt@150"},
      {"then_shape chain", "run --square 7 --then-shape bar.txt@120 --then-shape cross.txt@400"},
      {"lose_robots", "run --square 7 --lose-robots 0.5@80"},
      {"freeze_robots", "run --square 7 --freeze-robots 0.2@60 --max-steps 3000"},
      {"robot_failure_rate", "run --square 7 --robot-failure-rate 0.0002 --max-steps 3000"},
      {"message faults", "run --square 7 --message-loss 0.2 --message-jitter 2"},
      {"caches", "run --square 7 --caches 2"},
      {"scale", "run --shape cross.txt --scale 2"},
  };
  const bool video = !swarmbuild::render::find_program("ffmpeg").empty();
  int ran = 0;
  for (const char* algorithm : {"communicative", "inert"}) {
    for (const Case& c : cases) {
      const std::string what = std::string(algorithm) + " + " + c.name;
      std::error_code ec;
      for (const char* f : {"t.swbtrace", "s.csv", "r.html", "p.png", "f.txt", "j.json", "v.mp4", "s2.csv", "p2.png"})
        fs::remove(dir_ / f, ec);
      fs::remove_all(dir_ / "snaps", ec);
      const std::string recorders =
          " --trace t.swbtrace --series s.csv --html r.html --panel p.png --snapshots snaps --final f.txt --json "
          "j.json "
          "--watch --watch-fps 1000" +
          std::string(video && ran % 6 == 0 ? " --video v.mp4" : "");
      const CommandResult r = run(c.command + " --algorithm " + algorithm + " --robots 8 --seed 5" + recorders, 120);
      if (r.status == 2) {
        // a combination the program refuses: one line that says why
        expect_one_line_error(r, "");
        continue;
      }
      ++ran;
      ASSERT_TRUE(r.status == 0 || r.status == 1) << what << ": " << r.err;
      const nlohmann::json j = nlohmann::json::parse(read_file(dir_ / "j.json"));
      const std::int64_t blocks = j["structure_blocks"];
      // the trace replays to the very series and panel the run wrote
      const CommandResult again = run("replay t.swbtrace --series s2.csv --panel p2.png --quiet");
      ASSERT_EQ(again.status, 0) << what << ": " << again.err;
      EXPECT_EQ(read_file(dir_ / "s.csv"), read_file(dir_ / "s2.csv")) << what;
      EXPECT_EQ(read_file(dir_ / "p.png"), read_file(dir_ / "p2.png")) << what;
      // the series' last row and the final grid hold the summary's blocks
      const std::string series = read_file(dir_ / "s.csv");
      const std::string last = series.substr(series.rfind('\n', series.size() - 2) + 1);
      EXPECT_EQ(last.substr(0, last.find(',')), std::to_string(j["steps"].get<std::int64_t>())) << what;
      EXPECT_EQ(last.substr(last.find(',') + 1, last.find(',', last.find(',') + 1) - last.find(',') - 1),
                std::to_string(blocks))
          << what;
      const std::string grid = read_file(dir_ / "f.txt");
      EXPECT_EQ(std::count(grid.begin(), grid.end(), '#') + std::count(grid.begin(), grid.end(), 'M'), blocks) << what;
      // the last --watch frame: the blocks against the goal of the target that holds at the end
      const std::string& watch = r.out;  // --watch draws on standard output
      const std::string goal = std::to_string(j["disassembly"].is_boolean() && j["disassembly"].get<bool>()
                                                  ? j["initial_blocks"].get<std::int64_t>()
                                                  : j["target_blocks"].get<std::int64_t>());
      EXPECT_NE(watch.rfind("blocks " + std::to_string(blocks) + "/"), std::string::npos) << what;
      if (std::string(c.command).rfind("run", 0) == 0) {
        EXPECT_NE(watch.rfind("blocks " + std::to_string(blocks) + "/" + goal), std::string::npos) << what;
      }
      // and every picture is there
      EXPECT_GT(fs::file_size(dir_ / "r.html", ec), 1000U) << what;
      EXPECT_TRUE(fs::is_directory(dir_ / "snaps")) << what;
      EXPECT_TRUE(fs::exists(dir_ / "snaps" / "step-000000.png")) << what;
    }
  }
  EXPECT_GE(ran, 16);
}

}  // namespace
