// The command line parsed in-process by the program's own Cli (apps/swarmbuild/cli.hpp), as
// fuzz/cli_fuzz.cpp does: a parse and the checks that touch no file give the messages the
// program prints, and read or write nothing.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "cli.hpp"

namespace {

namespace fs = std::filesystem;

/// The problem `args` (after the program name) has: CLI11's parse error as the program words it,
/// else what the command's checks without files say ("" for none).
std::string problem(const std::vector<std::string>& args) {
  std::vector<std::string> all = {"swarmbuild"};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  swarmbuild::app::Cli cli;
  try {
    cli.app().parse(static_cast<int>(all.size()), argv.data());
  } catch (const CLI::ParseError& e) {
    return cli.error_line(e, static_cast<int>(all.size()), argv.data());
  }
  return cli.check_without_files();
}

TEST(CliParse, AGoodCommandLineHasNoProblem) {
  EXPECT_EQ(problem({"run", "--square", "21", "--robots", "10"}), "");
  EXPECT_EQ(problem({"sweep", "examples/sweeps/mit_logo.toml", "--dry-run"}), "");
  EXPECT_EQ(problem({"replay", "t.trace", "--panel", "p.png", "--panel-columns", "3"}), "");
}

TEST(CliParse, ProblemsAreWordedAsTheProgramWordsThem) {
  EXPECT_EQ(problem({"run", "--sqare", "5"}), "--sqare: unknown option of run; did you mean --square?");
  EXPECT_EQ(problem({"run"}), "run: give exactly one of --shape FILE, --square N or --blocks N");
  EXPECT_EQ(problem({"run", "--square", "5", "--svg"}),
            "--svg: needs --snapshots DIR (a panel's format follows its file name)");
  EXPECT_EQ(problem({"reproduce", "--out", "o", "--dn-approach", "zigzag"}),
            "--dn-approach: unknown approach 'zigzag' (known: line, axis_first, larger_first, random_manhattan)");
  EXPECT_EQ(problem({"replay", "t.trace"}),
            "replay: give at least one of --html, --snapshots, --panel, --video or --series");
  EXPECT_NE(
      problem({"run", "--square", "5", "--caches", "1000"}).find("--caches: 1000 caches and 10 robots do not fit"),
      std::string::npos);
}

TEST(CliParse, ParsingAndCheckingWriteNothing) {
  const fs::path dir = fs::temp_directory_path() / "swarmbuild-cli-parse-test";
  fs::remove_all(dir);
  (void)problem({"demo", "--out", dir.string()});
  (void)problem({"run", "--square", "5", "--snapshots", (dir / "s").string(), "--json", (dir / "j").string()});
  (void)problem({"reproduce", "--out", dir.string(), "--runs", "1"});
  EXPECT_FALSE(fs::exists(dir));
}

}  // namespace
