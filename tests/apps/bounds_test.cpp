// What must not take unbounded time or memory (docs/cli.md, "Limits"): a --then-shape step the
// run never reaches, targets too large together, a dry run that builds every target, a merge
// that sizes its tables from a shard count, and a results file or manifest that is a FIFO, a
// device or too large. Each is one `error:` line and exit status 2, with nothing written, and
// never a wait: every command runs under a short `timeout` (status 124 if it waits) and, where
// memory is at stake, under `ulimit -v`.

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "support/cli_fixture.hpp"
#include "support/test_support.hpp"

namespace {

namespace fs = std::filesystem;

using swarmbuild::testing::CommandResult;
using swarmbuild::testing::read_file;

class Bounds : public swarmbuild::testing::CliTest {
 protected:
  /// Runs `swarmbuild ARGS` with at most `megabytes` of address space, within `timeout` seconds.
  CommandResult run_within(const std::string& args, int megabytes, int timeout = 30) {
    return swarmbuild::testing::run_shell("cd '" + dir_.string() + "' && ulimit -v " +
                                              std::to_string(megabytes * 1024) + " && timeout " +
                                              std::to_string(timeout) + " " + SWARMBUILD_BINARY + " " + args,
                                          dir_);
  }
  /// The two shards of a small sweep, in s1 and s2.
  void make_shards() {
    write("grid.toml", "runs = 2\nseed = 3\n[target]\nsquare = 4\n[grid]\nrobots = [1, 3]\n");
    ASSERT_EQ(run("sweep grid.toml --shard 1/2 --out s1 --quiet").status, 0);
    ASSERT_EQ(run("sweep grid.toml --shard 2/2 --out s2 --quiet").status, 0);
  }
  /// Replaces `file` with a FIFO.
  void make_fifo(const fs::path& file) {
    fs::remove(file);
    ASSERT_EQ(::mkfifo(file.c_str(), 0600), 0);
  }
};

TEST_F(Bounds, AThenShapeStepTheRunNeverReachesIsRefusedUpFront) {
  write("b.txt", "M#\n##\n");
  // beyond the automatic bound of the targets before it (a 5-square's is about 200,000 steps)
  const CommandResult r = run("run --square 5 --then-shape b.txt@1000000000000 --json out.json", 10);
  expect_one_line_error(r, "--then-shape: b.txt@1000000000000 is never reached");
  EXPECT_NE(r.err.find("--max-steps 0: the automatic bound"), std::string::npos) << r.err;
  // at or past an explicit --max-steps, whose last step starts at max_steps - 1
  expect_one_line_error(run("run --square 5 --max-steps 300 --then-shape b.txt@300 --json out.json", 10),
                        "the run stops at step 300 (--max-steps)");
  // a step within the bound is taken, from the command line or a config
  EXPECT_FALSE(fs::exists(dir_ / "out.json"));
  EXPECT_EQ(run("run --square 5 --max-steps 300 --then-shape b.txt@299 --json out.json --quiet", 30).status, 0);
  write("run.toml", "[target]\nsquare = 5\n[params]\nmax_steps = 50\nthen_shape = \"b.txt@50\"\n");
  expect_one_line_error(run("run --config run.toml --json c.json", 10), "b.txt@50 is never reached");
  EXPECT_FALSE(fs::exists(dir_ / "c.json"));
}

TEST_F(Bounds, TheTargetsOfARunAreBoundedTogether) {
  // four 16 M-cell targets are the bound; a fifth is refused before the run allocates its world
  write("big.rects", "marker 0 0\nrect 0 0 4000 4000\n");
  const CommandResult r = run_within(
      "run --shape big.rects --then-shape big.rects@0 --then-shape big.rects@0 --then-shape big.rects@0 "
      "--then-shape big.rects@0 --max-steps 1 --json out.json",
      4000, 120);
  expect_one_line_error(r, "more than 64000000 cells together");
  EXPECT_FALSE(fs::exists(dir_ / "out.json"));
}

TEST_F(Bounds, ADryRunBuildsNoTargetToKeep) {
  // twenty 3000-squares held at once take 1.5 GB; a dry run lists them in far less
  std::string squares;
  for (int n = 3000; n > 2980; --n) squares += (squares.empty() ? "" : ", ") + std::to_string(n);
  write("squares.toml", "runs = 1\n[grid]\nsquare = [" + squares + "]\n");
  const CommandResult r = run_within("sweep squares.toml --dry-run", 600);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("point 19: square=2981 (square 2981)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("20 points x 1 runs = 20 runs"), std::string::npos) << r.out;
  // its targets are still checked: a bad shape file is refused
  write("bad.txt", "M.#\n");
  write("bad.toml", "runs = 1\n[target]\nshape = \"bad.txt\"\n");
  expect_one_line_error(run("sweep bad.toml --dry-run", 10), "bad.txt");
}

TEST_F(Bounds, MergeRefusesAShardCountBeyondTheBoundBeforeSizingItsTables) {
  make_shards();
  for (const std::string dir : {"s1", "s2"}) {
    nlohmann::json m = nlohmann::json::parse(read_file(dir_ / dir / "sweep.json"));
    m["shard"]["count"] = 2'000'000'000;
    write(dir + "/sweep.json", m.dump(2) + "\n");
  }
  // 2e9 slots would take 16 GB: refused within 1 GB of address space
  const CommandResult r = run_within("merge merged s1 s2", 1000, 30);
  expect_one_line_error(r, "sweep.json's shard is not I/K with 1 <= I <= K <= 100000");
  EXPECT_FALSE(fs::exists(dir_ / "merged"));
  // a count within the bound, but more than the folders given: a shard is missing
  for (const std::string dir : {"s1", "s2"}) {
    nlohmann::json m = nlohmann::json::parse(read_file(dir_ / dir / "sweep.json"));
    m["shard"]["count"] = 100'000;
    write(dir + "/sweep.json", m.dump(2) + "\n");
  }
  expect_one_line_error(run_within("merge merged s1 s2", 1000, 30), "merge: shard 3/100000 is missing");
  EXPECT_FALSE(fs::exists(dir_ / "merged"));
}

TEST_F(Bounds, MergeReadsOnlyRegularFilesOfBoundedSize) {
  make_shards();
  const std::string csv = read_file(dir_ / "s2" / "results.csv");
  const std::string manifest = read_file(dir_ / "s2" / "sweep.json");
  const auto restore = [&] {
    fs::remove(dir_ / "s2" / "results.csv");
    fs::remove(dir_ / "s2" / "sweep.json");
    write("s2/results.csv", csv);
    write("s2/sweep.json", manifest);
  };
  for (const std::string name : {"results.csv", "sweep.json"}) {
    // a FIFO with no writer: refused, not waited on
    make_fifo(dir_ / "s2" / name);
    expect_one_line_error(run("merge merged s1 s2", 10), "s2: cannot read " + name + ": not a regular file");
    // /dev/zero: refused, not read without end
    fs::remove(dir_ / "s2" / name);
    fs::create_symlink("/dev/zero", dir_ / "s2" / name);
    expect_one_line_error(run("merge merged s1 s2", 10), "s2: cannot read " + name + ": not a regular file");
    // a (sparse) file past the bound: refused from its size, before a byte is read
    fs::remove(dir_ / "s2" / name);
    write("s2/" + name, "");
    fs::resize_file(dir_ / "s2" / name, name == "results.csv" ? (std::uintmax_t{3} << 30) : (std::uintmax_t{1} << 30));
    expect_one_line_error(run_within("merge merged s1 s2", 1000, 10), "s2: " + name + ": file is larger than");
    EXPECT_FALSE(fs::exists(dir_ / "merged"));
    restore();
  }
  // the shards' results.csv together are bounded as the one results.csv they become: s1's and
  // a (sparse) s2 within the bound alone
  fs::resize_file(dir_ / "s2" / "results.csv", (std::uintmax_t{2} << 30) - 10);
  expect_one_line_error(run_within("merge merged s1 s2", 1000, 10), "the limit of one results.csv");
  EXPECT_FALSE(fs::exists(dir_ / "merged"));
}

TEST_F(Bounds, AResumedSweepReadsOnlyRegularFiles) {
  write("grid.toml", "runs = 2\nseed = 3\n[target]\nsquare = 4\n[grid]\nrobots = [1, 3]\n");
  ASSERT_EQ(run("sweep grid.toml --out o --quiet").status, 0);
  const std::string csv = read_file(dir_ / "o" / "results.csv");
  for (const std::string name : {"results.csv", "sweep.json"}) {
    const std::string before = read_file(dir_ / "o" / name);
    make_fifo(dir_ / "o" / name);
    expect_one_line_error(run("sweep grid.toml --out o --resume --quiet", 10),
                          name + ": cannot read: not a regular file");
    fs::remove(dir_ / "o" / name);
    write("o/" + name, before);
  }
  // a results.csv past the bound (sparse): refused before it is read
  fs::resize_file(dir_ / "o" / "results.csv", std::uintmax_t{3} << 30);
  expect_one_line_error(run_within("sweep grid.toml --out o --resume --quiet", 1000, 10),
                        "results.csv: file is larger than");
  fs::resize_file(dir_ / "o" / "results.csv", csv.size());
}

// a FIFO where a results table would be written: refused at once, not taken for results (nor
// written into, which would wait for a reader), with or without --force
TEST_F(Bounds, AResultsFileThatIsAFifoIsRefusedNotTakenForResults) {
  write("grid.toml", "runs = 1\nseed = 3\n[target]\nsquare = 4\n");
  fs::create_directories(dir_ / "o");
  make_fifo(dir_ / "o" / "results.csv");
  make_shards();
  for (const std::string force : {"", " --force"}) {
    expect_one_line_error(run("sweep grid.toml --out o --quiet" + force, 10),
                          "results.csv: cannot write: not a regular file");
    expect_one_line_error(run("merge o s1 s2" + force, 10), "results.csv: cannot write: not a regular file");
  }
  fs::create_directories(dir_ / "f");
  make_fifo(dir_ / "f" / "manifest.json");
  expect_one_line_error(run("faults --out f --runs 1 --no-plots --quiet", 10),
                        "manifest.json: cannot write: not a regular file");
}

}  // namespace
