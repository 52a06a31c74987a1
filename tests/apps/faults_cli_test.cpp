// The fault options of `run` and the keys of run and sweep configs (docs/faults.md): bad values
// refused with one `error:` line and exit 2, good ones reported in the JSON summary, and a run
// that faults leave unfinishable says why.

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include <nlohmann/json.hpp>

#include "support/cli_fixture.hpp"

namespace {

using Result = swarmbuild::testing::CommandResult;

class FaultsCli : public swarmbuild::testing::CliTest {
 protected:
  void expect_refused(const std::string& args, const std::string& starts) {
    const Result r = run(args);
    EXPECT_EQ(r.status, 2) << args << "\n" << r.err;
    EXPECT_EQ(r.err.rfind(starts, 0), 0U) << args << "\n" << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << "\n" << r.err;
  }
};

TEST_F(FaultsCli, BadValuesOfEveryFaultOptionAreRefusedWithTheirName) {
  for (const char* bad : {"0.5", "x@10", "0.5@", "@10", "1.5@10", "-0.5@10", "nan@10", "inf@10", "0.5@-3", "0.5@1.5"}) {
    expect_refused(std::string("run --square 5 --lose-robots '") + bad + "'", "error: --lose-robots: ");
    expect_refused(std::string("run --square 5 --freeze-robots '") + bad + "'", "error: --freeze-robots: ");
  }
  for (const char* bad : {"nan", "inf", "-inf", "-0.1", "1.01", "x", ""})
    expect_refused(std::string("run --square 5 --robot-failure-rate '") + bad + "'", "error: --robot-failure-rate: ");
  for (const char* bad : {"nan", "inf", "-0.1", "0.95", "1", "x"})
    expect_refused(std::string("run --square 5 --message-loss '") + bad + "'", "error: --message-loss: ");
  for (const char* bad : {"nan", "-1", "1.5", "100001", "x"})
    expect_refused(std::string("run --square 5 --message-jitter '") + bad + "'", "error: --message-jitter: ");
  for (const char* bad : {"-1", "nan", "2", "inf", "-0.001", "x", ""})
    expect_refused(std::string("run --square 5 --block-failure-rate '") + bad + "'", "error: --block-failure-rate: ");
  // silent blocks are replaced by error correction, which inert blocks cannot do (§7.2)
  expect_refused("run --square 5 --algorithm inert --block-failure-rate 0.001", "error: ");
  EXPECT_NE(run("run --square 5 --algorithm inert --block-failure-rate 0.001").err.find("communicative"),
            std::string::npos);
  expect_refused("run --blocks 20 --block-failure-rate 0.001", "error: ");
  expect_refused("disassemble --square 5 --block-failure-rate 0.001", "error: ");
  write("bf.toml", "[target]\nsquare = 5\n[grid]\nblock_failure_rate = [0.0, 2.0]\n");
  const Result r = run("sweep bf.toml --dry-run");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("bf.toml:4:"), std::string::npos) << r.err;
}

TEST_F(FaultsCli, SilentBlocksAreCountedAndReplacedAndTheRunEndsWithTheTarget) {
  const Result r = run("run --square 9 --block-failure-rate 0.0001 --seed 2 --json s.json --quiet");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(swarmbuild::testing::read_file(dir_ / "s.json"));
  EXPECT_TRUE(j["completed"].get<bool>());
  EXPECT_EQ(j["structure_blocks"], 81);
  EXPECT_GT(j["faults"]["failed_blocks"].get<int>(), 0);
  EXPECT_GT(j["replaced_blocks"].get<int>(), 0);
  EXPECT_LE(j["replaced_blocks"].get<int>(), j["faults"]["failed_blocks"].get<int>());
  EXPECT_EQ(j["rebuilt_blocks"], j["removed_blocks"]);
  // the summary (repair keys and all) runs again as a config, with the same result
  const Result again = run("run --config s.json --json t.json --quiet");
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_EQ(nlohmann::json::parse(swarmbuild::testing::read_file(dir_ / "t.json"))["steps"], j["steps"]);
}

TEST_F(FaultsCli, BadValuesInRunAndSweepConfigsAreRefusedWithTheirPlace) {
  write("run.toml", "[target]\nsquare = 5\n[params]\nfreeze_robots = \"half@10\"\n");
  expect_refused("run --config run.toml", "error: ");
  EXPECT_NE(run("run --config run.toml").err.find("run.toml:4:"), std::string::npos);
  write("sweep.toml", "[target]\nsquare = 5\n[grid]\nmessage_loss = [0.1, 0.95]\n");
  const Result r = run("sweep sweep.toml --dry-run");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("sweep.toml:4:"), std::string::npos) << r.err;
  write("ok.toml", "[target]\nsquare = 5\n[grid]\nlose_robots = [\"0.5@10\", \"1@0\"]\nmessage_jitter = [0, 3]\n");
  const Result ok = run("sweep ok.toml --dry-run");
  EXPECT_EQ(ok.status, 0) << ok.err;
  EXPECT_NE(ok.out.find("4 runs"), std::string::npos) << ok.out;
}

TEST_F(FaultsCli, TheSummaryCountsWhatFaultsDidAndAStuckRunSaysWhy) {
  const Result r =
      run("run --square 9 --lose-robots 0.5@20 --message-loss 0.2 --message-jitter 2 --json s.json --quiet");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(swarmbuild::testing::read_file(dir_ / "s.json"));
  EXPECT_TRUE(j["completed"].get<bool>());
  EXPECT_EQ(j["lose_robots"], "0.5@20");
  EXPECT_EQ(j["faults"]["robots_failed"], 5);
  EXPECT_GT(j["faults"]["messages_lost"].get<int>(), 0);
  EXPECT_GT(j["faults"]["retransmissions"].get<int>(), 0);
  // the summary runs again as a config, faults and all
  const Result again = run("run --config s.json --json t.json --quiet");
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_EQ(nlohmann::json::parse(swarmbuild::testing::read_file(dir_ / "t.json"))["steps"], j["steps"]);
  // every robot lost: stuck at once, and the reason in the summary
  const Result lost = run("run --square 9 --lose-robots 1@30 --json l.json");
  ASSERT_EQ(lost.status, 0) << lost.err;
  const auto l = nlohmann::json::parse(swarmbuild::testing::read_file(dir_ / "l.json"));
  EXPECT_TRUE(l["stuck"].get<bool>());
  EXPECT_EQ(l["stuck_reason"], "every robot has failed");
  EXPECT_EQ(l["steps"], 31);
  EXPECT_NE(lost.out.find("(every robot has failed)"), std::string::npos) << lost.out;
}

TEST_F(FaultsCli, WithoutFaultsTheSummaryHasNoFaultCounts) {
  const Result r = run("run --square 5 --json s.json --quiet");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(swarmbuild::testing::read_file(dir_ / "s.json"));
  EXPECT_FALSE(j.contains("faults"));
  EXPECT_EQ(j["lose_robots"], "");
  EXPECT_EQ(j["message_loss"], 0.0);
}

}  // namespace
