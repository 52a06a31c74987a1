// Hostile input to the command line (issue 10, first part): placements that cannot succeed are
// refused at once instead of spinning, numbers the option parser would take silently (a negative
// seed wrapping round, NaN passing every range, an empty file name) are refused, and two identical
// runs write identical files.

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "support/cli_fixture.hpp"
#include "support/test_support.hpp"

namespace {

namespace fs = std::filesystem;

using Result = swarmbuild::testing::CommandResult;
using swarmbuild::testing::read_file;

class Hardening : public swarmbuild::testing::CliTest {
 protected:
  /// Exit 2, one line beginning with `starts`, within a few seconds, nothing written.
  void expect_refused(const std::string& args, const std::string& starts) {
    const auto t0 = std::chrono::steady_clock::now();
    const Result r = run(args + " --json out.json");
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_EQ(r.status, 2) << args << "\n" << r.err;
    EXPECT_EQ(r.err.rfind(starts, 0), 0U) << args << "\n" << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << "\n" << r.err;
    EXPECT_LT(seconds, 10.0) << args;
    EXPECT_FALSE(fs::exists(dir_ / "out.json")) << args;
  }
};

TEST_F(Hardening, CachesAndRobotsThatCannotBePlacedAreRefusedAtOnce) {
  expect_refused("run --square 5 --caches 1000", "error: --caches: 1000 caches and 10 robots do not fit");
  expect_refused("run --square 5 --robots 1000 --caches 1", "error: --caches: 1 caches and 1000 robots do not fit");
  expect_refused("run --square 21 --caches 10000", "error: --caches: 10000 caches and 10 robots do not fit");
  // what fits still runs
  const Result ok = run("run --square 5 --caches 3 --robots 10 --json ok.json --quiet");
  EXPECT_EQ(ok.status, 0) << ok.err;
}

TEST_F(Hardening, ASweepPointWhoseCachesCannotBePlacedIsRefusedWithItsPlace) {
  std::ofstream(dir_ / "s.toml") << "[target]\nsquare = 5\n[grid]\ncaches = [1, 5000]\n";
  const Result r = run("sweep s.toml --dry-run");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err.rfind("error: --set", 0), std::string::npos);
  EXPECT_NE(r.err.find("s.toml:4:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("do not fit in the workspace"), std::string::npos) << r.err;
}

TEST_F(Hardening, NumbersTheParserWouldTakeSilentlyAreRefused) {
  expect_refused("run --square 5 --seed -1", "error: --seed: expected a decimal number");
  expect_refused("run --square 5 --seed ''", "error: --seed: expected a decimal number");
  expect_refused("run --square 5 --seed 18446744073709551616", "error: --seed: '18446744073709551616' is out of range");
  expect_refused("run --square 5 --seed 0x10", "error: --seed: expected a decimal number");
  expect_refused("run --square 5 --give-up-steps nan", "error: --give-up-steps: expected a finite number");
  expect_refused("run --square 5 --entry-radius inf", "error: --entry-radius: expected a finite number");
  expect_refused("run --square 5 --entry-radius -1", "error: --entry-radius: -1 is out of range");
  // the largest seed is a seed
  EXPECT_EQ(run("run --square 5 --seed 18446744073709551615 --json s.json --quiet").status, 0);
  EXPECT_NE(read_file(dir_ / "s.json").find("\"seed\": 18446744073709551615"), std::string::npos);
}

TEST_F(Hardening, NaNInAConfigIsRefusedWithItsPlace) {
  std::ofstream(dir_ / "r.toml") << "[target]\nsquare = 5\n[params]\ngive_up_steps = nan\n";
  const Result r = run("run --config r.toml");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err.rfind("error: r.toml:4:17: give_up_steps: nan is out of range", 0), 0U) << r.err;
}

TEST_F(Hardening, EmptyOutputNamesAreRefusedNotIgnored) {
  for (const char* option : {"--json", "--final", "--trace", "--snapshots", "--panel", "--html", "--video"}) {
    const Result r = run(std::string("run --square 5 ") + option + " ''");
    EXPECT_EQ(r.status, 2) << option;
    EXPECT_EQ(r.err, std::string("error: ") + option + ": expected a name, not an empty string\n") << option;
  }
  EXPECT_EQ(run("sweep x.toml --out ''").status, 2);
  EXPECT_EQ(run("reproduce --out ''").status, 2);
  EXPECT_EQ(run("demo --out ''").status, 2);
}

TEST_F(Hardening, IdenticalRunsWriteIdenticalFiles) {
  const std::string args = "run --square 9 --robots 6 --seed 4 --quiet";
  ASSERT_EQ(run(args + " --json a.json --trace a.trace --html a.html").status, 0);
  ASSERT_EQ(run(args + " --json b.json --trace b.trace --html b.html").status, 0);
  EXPECT_EQ(read_file(dir_ / "a.json"), read_file(dir_ / "b.json"));
  EXPECT_EQ(read_file(dir_ / "a.trace"), read_file(dir_ / "b.trace"));
  EXPECT_EQ(read_file(dir_ / "a.html"), read_file(dir_ / "b.html"));
}

TEST_F(Hardening, LongMessageDelaysAreNotMistakenForAStall) {
  // 500 steps a hop: rows of the MIT logo take thousands of steps to consult, with nothing
  // attached meanwhile; that is waiting, not a stall (before, this stopped at 22 of 299 blocks)
  const Result r = run("run --shape " + std::string(SWARMBUILD_SOURCE_DIR) +
                       "/examples/shapes/mit.txt --robots 30 --message-delay 500 --seed 1 --json - --quiet");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("\"completed\": true"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"steps\": 45029"), std::string::npos) << r.out;
}

TEST_F(Hardening, AGridlockThatNoStepCanUndoIsStillCalledStuck) {
  // inert robots that never give up gridlock; nothing is in flight, so the stall clock runs
  const Result r =
      run("run --square 21 --algorithm inert --robots 60 --give-up-steps 0 --stall-steps 2000 --seed 2 "
          "--json - --quiet");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("\"stuck\": true"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("with no message in flight"), std::string::npos) << r.out;
}

TEST_F(Hardening, ADeviceIsWrittenToNeverReplaced) {
  ASSERT_EQ(run("run --square 5 --json /dev/null --quiet").status, 0);
  struct stat st {};
  ASSERT_EQ(::stat("/dev/null", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode)) << "/dev/null was replaced by a regular file";
  const Result full = run("run --square 5 --json /dev/full --quiet");
  EXPECT_EQ(full.status, 2);
  EXPECT_EQ(full.err, "error: /dev/full: cannot write: No space left on device\n");
}

TEST_F(Hardening, WriteErrorsOnStandardOutputAreReported) {
  for (const std::string& args :
       {std::string("run --square 5 --json -"), std::string("run --square 5 --final - --quiet"),
        "shape check " + std::string(SWARMBUILD_SOURCE_DIR) + "/examples/shapes/u.txt", std::string("algorithms")}) {
    const Result r = swarmbuild::testing::run_shell(
        "cd '" + dir_.string() + "' && (" + std::string(SWARMBUILD_BINARY) + " " + args + " > /dev/full)", dir_);
    EXPECT_EQ(r.status, 2) << args;
    EXPECT_NE(r.err.find("cannot write: No space left on device"), std::string::npos) << args << ": " << r.err;
  }
}

TEST_F(Hardening, ReplacingAFileKeepsItsModeFollowsLinksAndLeavesNoTemporary) {
  std::ofstream(dir_ / "private.json") << "old";
  fs::permissions(dir_ / "private.json", fs::perms::owner_read | fs::perms::owner_write);
  ASSERT_EQ(run("run --square 5 --json private.json --quiet").status, 0);
  EXPECT_EQ(fs::status(dir_ / "private.json").permissions() & fs::perms::all,
            fs::perms::owner_read | fs::perms::owner_write);
  EXPECT_NE(read_file(dir_ / "private.json").find("\"completed\""), std::string::npos);
  // a link is followed: the file it names gets the summary, the link stays a link
  fs::create_symlink("target.json", dir_ / "link.json");
  ASSERT_EQ(run("run --square 5 --json link.json --quiet").status, 0);
  EXPECT_TRUE(fs::is_symlink(dir_ / "link.json"));
  EXPECT_NE(read_file(dir_ / "target.json").find("\"completed\""), std::string::npos);
  // a legal 250-byte name is not made too long by a temporary's suffix
  const std::string long_name(250, 'a');
  EXPECT_EQ(run("run --square 5 --json " + long_name + " --quiet").status, 0);
  EXPECT_TRUE(fs::exists(dir_ / long_name));
  for (const auto& e : fs::directory_iterator(dir_))
    EXPECT_EQ(e.path().filename().string().rfind(".swarmbuild-", 0), std::string::npos) << e.path();
}

TEST_F(Hardening, TwoOutputsOfOneCommandCannotBeTheSameFile) {
  Result r = run("run --square 11 --json a.json --final a.json");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "error: --final: a.json is also where --json writes\n");
  EXPECT_FALSE(fs::exists(dir_ / "a.json"));
  fs::create_directories(dir_ / "sub");
  r = run("run --square 11 --json sub/../b.json --trace b.json");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "error: --trace: b.json is also where --json writes\n");
}

TEST_F(Hardening, ASweepDoesNotReplaceAnotherSweepsResultsUnasked) {
  std::ofstream(dir_ / "a.toml") << "[target]\nsquare = 5\n";
  std::ofstream(dir_ / "b.toml") << "[target]\nsquare = 7\n";
  ASSERT_EQ(run("sweep a.toml --out out --quiet").status, 0);
  const std::string first = read_file(dir_ / "out" / "results.csv");
  Result r = run("sweep b.toml --out out --quiet");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("already holds a sweep's results"), std::string::npos) << r.err;
  EXPECT_EQ(read_file(dir_ / "out" / "results.csv"), first);
  EXPECT_EQ(run("sweep a.toml --out out --resume --quiet").status, 0);
  EXPECT_EQ(run("sweep b.toml --out out --force --quiet").status, 0);
  EXPECT_NE(read_file(dir_ / "out" / "results.csv"), first);
}

TEST_F(Hardening, TheCommandLineSpeaksInOneLineAndSuggests) {
  Result r = run("run --square 5 --robot 3");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "error: --robot: unknown option of run; did you mean --robots?\n");
  r = run("");
  EXPECT_EQ(r.status, 2) << "no command";
  EXPECT_TRUE(r.out.empty());
  EXPECT_NE(r.err.find("Usage:"), std::string::npos);
}

TEST_F(Hardening, ThePlottingScriptIsNeverTakenFromTheCurrentFolder) {
  fs::create_directories(dir_ / "scripts");
  std::ofstream(dir_ / "scripts" / "plot_reproduce.py") << "open('planted-ran', 'w').write('x')\n";
  const Result r =
      run("reproduce --out out --runs 1 --dn-max-blocks 20 --large-n-max-blocks 40 "
          "--large-n-inert-max-blocks 40 --quiet");
  EXPECT_FALSE(fs::exists(dir_ / "planted-ran")) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "out" / "planted-ran"));
}

TEST_F(Hardening, NoPartialOutputsAreLeftBehindOnExitTwo) {
  // the panel's size is known before the run for a finite target: refused at once
  const auto t0 = std::chrono::steady_clock::now();
  Result r = run("run --square 100 --cell-px 256 --panel p.png --json j.json --final f.txt --trace t.bin");
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 5.0);
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err.rfind("error: --panel: a 106-cell view at --cell-px 256", 0), 0U) << r.err;
  // an unbounded structure's only after it: what was written before is taken back
  r =
      run("run --blocks 400 --algorithm inert --robots 20 --cell-px 256 --panel p.png --json j.json --final f.txt "
          "--trace t.bin");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err.rfind("error: --panel: ", 0), 0U) << r.err;
  for (const char* f : {"p.png", "j.json", "f.txt", "t.bin"}) EXPECT_FALSE(fs::exists(dir_ / f)) << f;
}

TEST_F(Hardening, EveryErrorIsOneLineEvenForStrangeFileNames) {
  Result r = run("run --shape \"$(printf 'bad\\nname\\033[31m.txt')\"");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "error: bad\\nname\\x1b[31m.txt: cannot read: No such file or directory\n");
  // a sweep's shape with several problems: one line, as run says it
  std::ofstream(dir_ / "holes.txt") << "#####\n#.#.#\n##M##\n#.#.#\n#####\n";
  std::ofstream(dir_ / "s.toml") << "[target]\nshape = \"holes.txt\"\n";
  r = run("sweep s.toml --dry-run");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find("more problems: swarmbuild shape check"), std::string::npos) << r.err;
}

TEST_F(Hardening, ResumingASweepWhoseShapeNameHoldsANewlineReadsTheCsvByItsQuotes) {
  fs::copy_file(std::string(SWARMBUILD_SOURCE_DIR) + "/examples/shapes/u.txt", dir_ / "u.txt");
  fs::copy_file(std::string(SWARMBUILD_SOURCE_DIR) + "/examples/shapes/u.txt", dir_ / "u\nv.txt");
  std::ofstream(dir_ / "s.toml") << "runs = 2\n[grid]\nshape = [\"u.txt\", \"u\\nv.txt\"]\n";
  ASSERT_EQ(run("sweep s.toml --out o --quiet").status, 0);
  const std::string first = read_file(dir_ / "o" / "results.csv");
  const Result r = run("sweep s.toml --out o --resume --quiet");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(read_file(dir_ / "o" / "results.csv"), first);
}

/// A trace's parts: magic and version (12 bytes), the header's length and text, the body.
struct TraceParts {
  std::string head;
  nlohmann::json header;
  std::string rest;  // the raw size (4 bytes) and the packed body
};
TraceParts split_trace(const std::string& bytes) {
  TraceParts t;
  t.head = bytes.substr(0, 12);
  std::uint32_t n = 0;
  for (int i = 0; i < 4; ++i) n |= std::uint32_t{static_cast<unsigned char>(bytes[12 + i])} << (8 * i);
  t.header = nlohmann::json::parse(bytes.substr(16, n));
  t.rest = bytes.substr(16 + n);
  return t;
}
std::string join_trace(const TraceParts& t) {
  const std::string h = t.header.dump();
  std::string out = t.head;
  for (int i = 0; i < 4; ++i) out += static_cast<char>((h.size() >> (8 * i)) & 0xffU);
  return out + h + t.rest;
}

// found while writing fuzz/trace_fuzz.cpp: section sizes near 2^64 whose sum wraps round to the
// body's size passed the check and aborted `replay` (std::length_error); and a header claiming a
// billion frames or robots over a few bytes of body was believed until the sections ran out
TEST_F(Hardening, TraceHeadersClaimingMoreThanTheBodyHoldsAreRefused) {
  ASSERT_EQ(run("run --square 5 --robots 2 --trace t.bin --quiet").status, 0);
  const TraceParts t = split_trace(read_file(dir_ / "t.bin"));
  const auto refused = [&](const TraceParts& bad, const std::string& name, const std::string& why) {
    std::ofstream(dir_ / name, std::ios::binary) << join_trace(bad);
    const Result r = run("replay " + name + " --html x.html");
    EXPECT_EQ(r.status, 2) << name << "\n" << r.err;
    EXPECT_NE(r.err.find(why), std::string::npos) << name << "\n" << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  };
  // robots 2^64 - 1 (that is, -1) and blocks larger by the robot stream's size and 1: the same sum
  TraceParts wrap = t;
  wrap.header["body"]["robots"] = std::numeric_limits<std::uint64_t>::max();
  wrap.header["body"]["blocks"] =
      t.header["body"]["blocks"].get<std::uint64_t>() + t.header["body"]["robots"].get<std::uint64_t>() + 1;
  refused(wrap, "wrap.bin", "section sizes do not add up");
  TraceParts frames = t;
  frames.header["frames"] = 1'000'000'000;
  refused(frames, "frames.bin", "more frames than the sites section holds");
  TraceParts robots = t;
  robots.header["robots"] = 1'000'000'000;
  refused(robots, "robots.bin", "more robots and frames than the robot stream holds");
  EXPECT_FALSE(fs::exists(dir_ / "x.html"));
}

TEST_F(Hardening, HostileTracesAreRefusedWithoutEatingMemory) {
  ASSERT_EQ(run("run --square 9 --robots 4 --trace t.bin --quiet").status, 0);
  const std::string good = read_file(dir_ / "t.bin");
  ASSERT_EQ(run("replay t.bin --html ok.html --quiet").status, 0);
  // a body that claims 4 GB
  TraceParts t = split_trace(good);
  std::string claim = t.rest;
  for (int i = 0; i < 4; ++i) claim[i] = static_cast<char>(0xf0);
  TraceParts big = t;
  big.rest = claim;
  // with section sizes that add up to the claim, so that only the claim itself is wrong
  std::uint64_t raw = 0;
  for (int i = 0; i < 4; ++i) raw |= std::uint64_t{static_cast<unsigned char>(t.rest[i])} << (8 * i);
  big.header["body"]["robots"] = big.header["body"]["robots"].get<std::uint64_t>() + (0xf0f0f0f0ULL - raw);
  std::ofstream(dir_ / "big.bin", std::ios::binary) << join_trace(big);
  Result r = run("replay big.bin --html x.html");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("body claims more than it can hold"), std::string::npos) << r.err;
  // target runs four billion rows apart
  TraceParts far = t;
  far.header["target"]["runs"] = nlohmann::json::array({{0, 0, 0}, {2000000000, 0, 0}});
  std::ofstream(dir_ / "far.bin", std::ios::binary) << join_trace(far);
  r = run("replay far.bin --html x.html");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("beyond the largest target"), std::string::npos) << r.err;
  // a folder and an endless device
  EXPECT_EQ(run("replay . --html x.html").status, 2);
  r = run("replay /dev/zero --html x.html");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("not a regular file"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "x.html"));
}

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kSanitized = true;  // ASan reserves terabytes of address space: no ulimit -v then
#else
constexpr bool kSanitized = false;
#endif

TEST_F(Hardening, WhatAnInputMayMakeTheProgramAllocateIsBoundedFirst) {
  const std::string limit = kSanitized ? "" : "ulimit -v 1500000; ";
  // the largest entry circle: the world's memory follows what it holds (25 blocks, 10 robots),
  // not the circle (it took 1.9 GB at a tenth of this radius), and the robots' long walk in is
  // not taken for a stall: the run completes
  Result r = swarmbuild::testing::run_shell("cd '" + dir_.string() + "' && (" + limit + std::string(SWARMBUILD_BINARY) +
                                                " run --square 5 --entry-radius 100000 --json out.json)",
                                            dir_);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(read_file(dir_ / "out.json").find("\"completed\": true"), std::string::npos) << r.err;
  // 400 points of a million-cell square share one copy of it
  std::ofstream(dir_ / "big.toml") << "[target]\nsquare = 1000\n[grid]\nrobots = [" << [] {
    std::string list;
    for (int i = 1; i <= 400; ++i) list += (i > 1 ? ", " : "") + std::to_string(i);
    return list;
  }() << "]\n";
  r = swarmbuild::testing::run_shell(
      "cd '" + dir_.string() + "' && (" + limit + std::string(SWARMBUILD_BINARY) + " sweep big.toml --dry-run)", dir_);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("400 points x 1 runs = 400 runs"), std::string::npos);
  // a million points times a million runs is never enumerated
  std::ofstream(dir_ / "many.toml")
      << "runs = 1000000\n[target]\nsquare = 5\n[grid]\nrobots = [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11]\n";
  r = run("sweep many.toml --dry-run");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("is more than 10000000 runs"), std::string::npos) << r.err;
  // a rectangles file of more rectangles than the largest shape has cells
  {
    std::ofstream rects(dir_ / "many.rects");
    rects << "marker 0 0\n";
    for (int i = 0; i <= 1'000'000; ++i) rects << "rect 0 0 1 1\n";
  }
  r = run("shape check many.rects");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("more than 1000000 rectangles, the limit"), std::string::npos) << r.err;
}

}  // namespace
