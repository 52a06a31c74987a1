// `swarmbuild disassemble` (§7.1) as a user meets it: the summary's keys, the pictures and the
// trace of a structure coming apart, and one-line errors for what it cannot do.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "support/cli_fixture.hpp"
#include "swarmbuild/render/trace.hpp"

namespace swarmbuild {
namespace {

namespace fs = std::filesystem;

class Disassemble : public testing::CliTest {
 protected:
  static std::string examples(const std::string& name) {
    return std::string(SWARMBUILD_SOURCE_DIR) + "/examples/shapes/" + name;
  }
};

TEST_F(Disassemble, PrintsASummaryWithTheIssuesKeys) {
  for (const char* alg : {"communicative", "inert"}) {
    const testing::CommandResult r = run(
        std::string("disassemble --square 9 --robots 8 --seed 4 --message-delay 2 --algorithm ") + alg + " --json -");
    ASSERT_EQ(r.status, 0) << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    for (const char* key : {"completed", "stuck", "steps", "initial_blocks", "removed_blocks", "remaining_blocks",
                            "algorithm", "robots", "seed"})
      EXPECT_TRUE(j.contains(key)) << key;
    EXPECT_TRUE(j["completed"].get<bool>());
    EXPECT_FALSE(j["stuck"].get<bool>());
    EXPECT_EQ(j["initial_blocks"].get<int>(), 81);
    EXPECT_EQ(j["removed_blocks"].get<int>(), 81);
    EXPECT_EQ(j["remaining_blocks"].get<int>(), 0);
    EXPECT_EQ(j["algorithm"].get<std::string>(), alg);
    EXPECT_EQ(j["robots"].get<int>(), 8);
    EXPECT_EQ(j["seed"].get<int>(), 4);
    EXPECT_EQ(j["message_delay"].get<int>(), 2);
    EXPECT_GT(j["steps"].get<int>(), 0);
  }
}

TEST_F(Disassemble, TheSameSeedGivesTheSameSummary) {
  const std::string args = "disassemble --shape " + examples("mit.txt") + " --robots 20 --seed 7 --json -";
  const testing::CommandResult a = run(args);
  const testing::CommandResult b = run(args);
  ASSERT_EQ(a.status, 0) << a.err;
  EXPECT_EQ(a.out, b.out);
}

TEST_F(Disassemble, TheStepBoundStopsItWithTheBlocksLeft) {
  const testing::CommandResult r = run("disassemble --square 15 --robots 2 --max-steps 50 --final left.txt --json -");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_FALSE(j["completed"].get<bool>());
  EXPECT_EQ(j["steps"].get<int>(), 50);
  EXPECT_EQ(j["removed_blocks"].get<int>() + j["remaining_blocks"].get<int>(), 225);
  EXPECT_GT(j["remaining_blocks"].get<int>(), 0);
  // the text grid of what is left holds exactly the remaining blocks
  const std::string left = testing::read_file(dir_ / "left.txt");
  int blocks = 0;
  for (const char c : left) blocks += (c == '#' || c == 'M') ? 1 : 0;
  EXPECT_EQ(blocks, j["remaining_blocks"].get<int>());
}

TEST_F(Disassemble, DrawsThePicturesAndATraceThatReplays) {
  const testing::CommandResult r =
      run("disassemble --shape " + examples("mit.txt") +
          " --robots 30 --algorithm inert --caches 2 --html d.html --trace d.trace --panel d.png --snapshots snaps "
          "--every 200 --quiet");
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* f : {"d.html", "d.trace", "d.png"}) EXPECT_GT(fs::file_size(dir_ / f), 1000U) << f;
  EXPECT_FALSE(fs::is_empty(dir_ / "snaps"));
  // the trace: every block present at frame 0, each removed once, none left at the end
  const render::Trace t = render::read_trace_file((dir_ / "d.trace").string());
  EXPECT_TRUE(t.has_removals);
  EXPECT_FALSE(t.has_sides);
  ASSERT_FALSE(t.blocks.empty());
  for (std::size_t b = 0; b < t.blocks.size(); ++b) {
    EXPECT_EQ(t.blocks[b].frame, 0);
    EXPECT_GT(t.blocks[b].removed, 0);
    EXPECT_FALSE(t.shows(b, t.last_step()));
  }
  // the marker goes last
  for (std::size_t b = 1; b < t.blocks.size(); ++b) EXPECT_LE(t.blocks[b].removed, t.blocks[0].removed);
  const testing::CommandResult again = run("replay d.trace --panel again.png --quiet");
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_GT(fs::file_size(dir_ / "again.png"), 1000U);
}

TEST_F(Disassemble, RefusesWhatItCannotTakeApart) {
  expect_one_line_error(run("disassemble --robots 3"), "give exactly one of --shape FILE or --square N");
  expect_one_line_error(run("disassemble --square 5 --shape " + examples("mit.txt")), "exactly one");
  expect_one_line_error(run("disassemble --square 5 --algorithm baseline"), "cannot take a structure apart");
  expect_one_line_error(run("disassemble --blocks 10"), "--blocks");
  expect_one_line_error(run("disassemble --square 0"), "--square");
  expect_one_line_error(run("disassemble --square 5 --robots 0"), "--robots");
  expect_one_line_error(run("disassemble --square 5 --message-delay -1"), "--message-delay");
  expect_one_line_error(run("disassemble --shape nowhere.txt"), "nowhere.txt");
  expect_one_line_error(run("disassemble --square 5 --freeze-robots 1.5@10"), "--freeze-robots");
  expect_one_line_error(run("disassemble --square 5 --robot-failure-rate -0.1"), "--robot-failure-rate");
  EXPECT_TRUE(fs::is_empty(dir_));
}

TEST_F(Disassemble, GoesOnWhenRobotsFailAndSaysWhyWhenNoneIsLeft) {
  for (const char* alg : {"communicative", "inert"}) {
    // half the robots leave mid-way (with the blocks they carry); the rest finish
    const testing::CommandResult lost = run(std::string("disassemble --square 9 --robots 10 --seed 3 --attach-time 4 "
                                                        "--lose-robots 0.5@60 --json - --algorithm ") +
                                            alg);
    ASSERT_EQ(lost.status, 0) << lost.err;
    const nlohmann::json j = nlohmann::json::parse(lost.out);
    EXPECT_TRUE(j["completed"].get<bool>()) << j.dump();
    EXPECT_EQ(j["remaining_blocks"].get<int>(), 0);
    // every robot frozen: the run ends at once and says why
    const testing::CommandResult frozen =
        run(std::string("disassemble --square 9 --robots 4 --freeze-robots 1@30 --json - --algorithm ") + alg);
    ASSERT_EQ(frozen.status, 0) << frozen.err;
    const nlohmann::json k = nlohmann::json::parse(frozen.out);
    EXPECT_FALSE(k["completed"].get<bool>());
    EXPECT_TRUE(k["stuck"].get<bool>());
    EXPECT_EQ(k["stuck_reason"].get<std::string>(), "every robot has failed");
    EXPECT_GT(k["remaining_blocks"].get<int>(), 0);
  }
}

}  // namespace
}  // namespace swarmbuild
