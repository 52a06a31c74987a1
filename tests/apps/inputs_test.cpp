// What a hostile command line or input file must not do: read a number another way than it is
// written (021 as octal, 0x1f, NaN), overwrite or wait on an input, drop a list or part of one,
// or mean another command than the one run. Each is one `error:` line and exit status 2, with
// nothing written.

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "support/cli_fixture.hpp"
#include "support/test_support.hpp"

namespace {

namespace fs = std::filesystem;

using swarmbuild::testing::read_file;

class Inputs : public swarmbuild::testing::CliTest {
 protected:
  nlohmann::json summary(const std::string& args) {
    const swarmbuild::testing::CommandResult r = run(args + " --json out.json --quiet");
    EXPECT_EQ(r.status, 0) << args << ": " << r.err;
    return r.status == 0 ? nlohmann::json::parse(read_file(dir_ / "out.json")) : nlohmann::json();
  }
};

TEST_F(Inputs, AnIntegerWithLeadingZerosIsReadInDecimal) {
  write("m.txt", "M\n");
  const nlohmann::json s = summary("run --square 021 --max-steps 0700 --seed 010 --robots 007");
  EXPECT_EQ(s["square"], 21);
  EXPECT_EQ(s["max_steps"], 700);
  EXPECT_EQ(s["seed"], 10);
  EXPECT_EQ(s["robots"], 7);
  EXPECT_EQ(summary("run --blocks 010")["blocks"], 10);
  EXPECT_EQ(summary("run --square 9 --caches 02")["caches"], 2);
  EXPECT_EQ(summary("run --shape m.txt --scale 03")["scale"], 3);
}

TEST_F(Inputs, HexBinaryAndSignedIntegersAreRefused) {
  write("m.txt", "M\n");
  for (const char* args :
       {"run --square 0x1f", "run --blocks 0b1", "run --square 5 --max-steps 0X10", "run --square 5 --robots +5",
        "run --square 5 --seed -1", "run --square 5 --caches 1e2", "run --shape m.txt --scale 0x2",
        "disassemble --square 0x5", "replay t.trace --html h.html --cell-px 0x10", "sweep s.toml --threads 0x2",
        "faults --out f --runs 0x10", "reproduce --out r --runs 010e1"}) {
    const swarmbuild::testing::CommandResult r = run(args);
    expect_one_line_error(r, "decimal");
  }
  EXPECT_FALSE(fs::exists(dir_ / "h.html"));
  EXPECT_FALSE(fs::exists(dir_ / "f"));
  EXPECT_FALSE(fs::exists(dir_ / "r"));
}

TEST_F(Inputs, NanAndInfinitiesAreRefusedForEveryFloatingOption) {
  for (const char* args :
       {"run --square 5 --watch-fps nan", "run --square 5 --message-loss nan", "run --square 5 --entry-radius inf",
        "run --square 5 --give-up-steps -inf", "run --square 5 --robot-failure-rate NAN",
        "run --square 5 --video v.mp4 --video-fps infinity", "run --square 5 --repair-removers 0x1p-1"}) {
    const swarmbuild::testing::CommandResult r = run(args);
    expect_one_line_error(r, "--");
    EXPECT_TRUE(r.err.find("finite") != std::string::npos || r.err.find("decimal") != std::string::npos) << r.err;
  }
  EXPECT_FALSE(fs::exists(dir_ / "v.mp4"));
}

TEST_F(Inputs, AnOptionValueNeverTakesTheNextOption) {
  expect_one_line_error(run("run --square 5 --json --quiet"), "--json: expected a value, not the option '--quiet'");
  EXPECT_FALSE(fs::exists(dir_ / "--quiet"));
  expect_one_line_error(run("run --square 5 --replace --quiet"), "--replace: expected a value");
  // an empty item of a list is refused, and the next option stays an option
  for (const char* args : {"run --replace ';' --square 5", "run --square 5 --replace ';' --quiet",
                           "run --square 5 --replace '1,1@5;' --quiet", "run --square 5 --replace '' --replace 1,1@5",
                           "run --square 5 --then-shape ';' --quiet"}) {
    const swarmbuild::testing::CommandResult r = run(args);
    expect_one_line_error(r, "not ''");
  }
  // a file named like an option can still be written
  EXPECT_EQ(run("run --square 5 --json ./--quiet --quiet").status, 0);
  EXPECT_TRUE(fs::exists(dir_ / "--quiet"));
}

TEST_F(Inputs, ListsOverTheirBoundAreRefusedNotDropped) {
  std::string replace;
  for (int i = 1; i <= 10'001; ++i) {
    if (i > 1) replace += ';';
    replace += std::to_string(i);
    replace += ",1@5";
  }
  expect_one_line_error(run("run --square 9 --replace '" + replace + "' --json s.json"),
                        "--replace: more than 10000 replacements");
  write("b.txt", "M#\n");
  std::string shapes;
  for (int i = 1; i <= 1'001; ++i) {
    if (i > 1) shapes += ';';
    shapes += "b.txt@";
    shapes += std::to_string(i);
  }
  expect_one_line_error(run("run --square 3 --then-shape '" + shapes + "' --json s.json"),
                        "--then-shape: more than 1000 shapes");
  // repeated, not joined: the bound is the list's
  std::string repeated;
  for (int i = 1; i <= 1'001; ++i) {
    repeated += " --then-shape b.txt@";
    repeated += std::to_string(i);
  }
  expect_one_line_error(run("run --square 3" + repeated + " --json s.json"), "more than 1000 shapes");
  EXPECT_FALSE(fs::exists(dir_ / "s.json"));
}

TEST_F(Inputs, AnOutputThatIsAnInputIsRefusedAndTheInputKept) {
  write("a.txt", "M##\n###\n");
  write("b.txt", "M#\n##\n");
  fs::create_directory(dir_ / "sub");
  fs::create_symlink("b.txt", dir_ / "link.txt");
  fs::create_hard_link(dir_ / "b.txt", dir_ / "hard.txt");
  const std::string abs = (dir_ / "b.txt").string();
  for (const std::string& args :
       {std::string("run --shape a.txt --then-shape b.txt@50 --final b.txt"),
        std::string("run --shape a.txt --then-shape b.txt@50 --json sub/../b.txt"),
        std::string("run --shape a.txt --then-shape link.txt@50 --series b.txt"),
        std::string("run --shape a.txt --then-shape b.txt@50 --html ") + abs,
        std::string("run --square 3 --then-shape a.txt@9 --then-shape ./b.txt@50 --trace b.txt"),
        std::string("run --shape hard.txt --panel b.txt"),
        std::string("run --shape b.txt --video ../") + dir_.filename().string() + "/b.txt",
        std::string("disassemble --shape b.txt --final ./b.txt")}) {
    const swarmbuild::testing::CommandResult r = run(args);
    expect_one_line_error(r, "an output may not overwrite an input");
    EXPECT_TRUE(r.err.find("--shape reads") != std::string::npos ||
                r.err.find("--then-shape reads") != std::string::npos)
        << r.err;
    EXPECT_EQ(read_file(dir_ / "b.txt"), "M#\n##\n") << args;
  }
  // the trace replay reads
  ASSERT_EQ(run("run --square 3 --trace t.trace --quiet").status, 0);
  const std::string trace = read_file(dir_ / "t.trace");
  expect_one_line_error(run("replay t.trace --html ./t.trace"), "--html: ./t.trace is the file TRACE reads (t.trace)");
  expect_one_line_error(run("replay t.trace --series sub/../t.trace"), "an output may not overwrite an input");
  EXPECT_EQ(read_file(dir_ / "t.trace"), trace);
  // the config a run reads
  ASSERT_EQ(run("run --square 3 --json c.json --quiet").status, 0);
  const std::string config = read_file(dir_ / "c.json");
  expect_one_line_error(run("run --config c.json --json ./c.json"), "--json: ./c.json is the file --config reads");
  EXPECT_EQ(read_file(dir_ / "c.json"), config);
}

TEST_F(Inputs, AnInputThatIsNotARegularFileIsRefusedWithoutWaiting) {
  write("a.txt", "M#\n");
  write("s.toml", "runs = 1\n[target]\nsquare = 3\n");
  ASSERT_EQ(::mkfifo((dir_ / "f.fifo").c_str(), 0600), 0);
  fs::create_directory(dir_ / "folder");
  for (const std::string input : {"f.fifo", "folder", "/dev/zero"}) {
    for (const std::string& args :
         {"run --shape " + input + " --json out.json", "run --config " + input + " --json out.json",
          "sweep " + input + " --out o", "run --shape a.txt --then-shape " + input + "@5 --json out.json",
          "disassemble --shape " + input + " --json out.json", "shape check " + input}) {
      // `timeout 10` would end a read that waits, with status 124
      const swarmbuild::testing::CommandResult r = run(args, 10);
      EXPECT_EQ(r.status, 2) << args << ": " << r.err;
      EXPECT_EQ(r.err.rfind("error:", 0), 0U) << args << ": " << r.err;
      EXPECT_TRUE(r.err.find("not a regular file") != std::string::npos ||
                  r.err.find("Is a directory") != std::string::npos)
          << args << ": " << r.err;
      EXPECT_FALSE(fs::exists(dir_ / "out.json")) << args;
      EXPECT_FALSE(fs::exists(dir_ / "o")) << args;
    }
  }
}

TEST_F(Inputs, ASetValueIsOneKeyOnOneLine) {
  write("s.toml", "runs = 1\n[target]\nsquare = 3\n");
  for (const char* set : {"'robots=3\n[grid]\nseed=[1]'", "'robots=3\rseed=2'", "'robots=3\tx'"}) {
    const swarmbuild::testing::CommandResult r = run(std::string("sweep s.toml --out o --set ") + set);
    expect_one_line_error(r, "--set robots=3");
    EXPECT_NE(r.err.find("one KEY=VALUE on one line"), std::string::npos) << r.err;
  }
  EXPECT_FALSE(fs::exists(dir_ / "o"));
}

TEST_F(Inputs, ANumberBeyondADoubleNamesTheFileTheKeyAndWhereItStands) {
  ASSERT_EQ(run("run --square 5 --json s.json --quiet").status, 0);
  nlohmann::json j = nlohmann::json::parse(read_file(dir_ / "s.json"));
  for (const char* key : {"robots", "seed", "entry_radius", "steps", "message_loss"}) {
    std::string text = j.dump(2);
    const std::string shown = std::string("\"") + key + "\": ";
    const std::size_t at = text.find(shown);
    ASSERT_NE(at, std::string::npos) << key;
    text.replace(at + shown.size(), text.find_first_of(",\n", at) - at - shown.size(), "1e400");
    write("big.json", text);
    const swarmbuild::testing::CommandResult r = run("run --config big.json --json out.json");
    expect_one_line_error(r, std::string(key) + ": number overflow parsing '1e400'");
    EXPECT_EQ(r.err.rfind("error: big.json:", 0), 0U) << r.err;
    EXPECT_FALSE(fs::exists(dir_ / "out.json"));
  }
  write("big.toml", "[target]\nsquare = 5\n[params]\nrobots = -1e400\n");
  expect_one_line_error(run("run --config big.toml"), "big.toml:4:");
}

TEST_F(Inputs, ADisassemblySummaryRerunsOnlyAsADisassembly) {
  ASSERT_EQ(run("disassemble --square 5 --robots 4 --json d.json --quiet").status, 0);
  expect_one_line_error(run("run --config d.json --json r.json --final f.txt"),
                        "d.json: the summary of a disassembly (task: disassemble); re-run it with swarmbuild "
                        "disassemble --config d.json");
  EXPECT_FALSE(fs::exists(dir_ / "r.json"));
  EXPECT_FALSE(fs::exists(dir_ / "f.txt"));
  // re-run as it was, byte for byte, and options still override the file
  ASSERT_EQ(run("disassemble --config d.json --json d2.json --quiet").status, 0);
  EXPECT_EQ(read_file(dir_ / "d2.json"), read_file(dir_ / "d.json"));
  EXPECT_EQ(nlohmann::json::parse(read_file(dir_ / "d.json"))["robots"], 4);
  ASSERT_EQ(run("disassemble --config d.json --robots 2 --json d3.json --quiet").status, 0);
  EXPECT_EQ(nlohmann::json::parse(read_file(dir_ / "d3.json"))["robots"], 2);
  // a build's summary is not a disassembly; a TOML config serves both
  ASSERT_EQ(run("run --square 5 --json b.json --quiet").status, 0);
  expect_one_line_error(run("disassemble --config b.json"), "re-run it with swarmbuild run --config b.json");
  write("five.toml", "[target]\nsquare = 5\n[params]\nrobots = 3\n");
  EXPECT_EQ(run("disassemble --config five.toml --quiet").status, 0);
}

TEST_F(Inputs, ShardsOfOneConfigNamedByTwoRelativePathsMerge) {
  fs::create_directories(dir_ / "sweeps");
  write("sweeps/grid.toml", "runs = 2\nseed = 3\n[target]\nsquare = 5\n[grid]\nrobots = [1, 3]\n");
  ASSERT_EQ(run("sweep sweeps/grid.toml --out whole --quiet").status, 0);
  ASSERT_EQ(run("sweep sweeps/grid.toml --shard 1/2 --out s1 --quiet").status, 0);
  // the same file, named from its own folder and by a path through ..
  const swarmbuild::testing::CommandResult r2 =
      swarmbuild::testing::run_shell("cd '" + (dir_ / "sweeps").string() + "' && " + SWARMBUILD_BINARY +
                                         " sweep ../sweeps/./grid.toml --shard 2/2 --out ../s2 --quiet",
                                     dir_);
  ASSERT_EQ(r2.status, 0) << r2.err;
  const swarmbuild::testing::CommandResult m = run("merge merged s1 s2");
  ASSERT_EQ(m.status, 0) << m.err;
  EXPECT_EQ(read_file(dir_ / "merged" / "results.csv"), read_file(dir_ / "whole" / "results.csv"));
  // another config is still another sweep
  write("other.toml", "runs = 2\nseed = 4\n[target]\nsquare = 5\n[grid]\nrobots = [1, 3]\n");
  ASSERT_EQ(run("sweep other.toml --shard 2/2 --out o2 --quiet").status, 0);
  expect_one_line_error(run("merge merged2 s1 o2"), "is a shard of another sweep");
}

}  // namespace
