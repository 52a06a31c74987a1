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

/// Every option of `app` and its subcommands that takes a value, with the command names that
/// lead to it ("run", "shape check").
void options_with_values(CLI::App& app, const std::vector<std::string>& path,
                         std::vector<std::pair<std::vector<std::string>, CLI::Option*>>& out) {
  for (CLI::Option* opt : app.get_options())
    if (opt->get_expected_max() > 0 && opt->nonpositional()) out.emplace_back(path, opt);
  for (CLI::App* sub : app.get_subcommands({})) {
    std::vector<std::string> deeper = path;
    deeper.push_back(sub->get_name());
    options_with_values(*sub, deeper, out);
  }
}

/// The parse error of `args` (after the program name), or "" when CLI11 parses it.
std::string parse_error(swarmbuild::app::Cli& cli, std::vector<std::string> args) {
  args.insert(args.begin(), "swarmbuild");
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  try {
    cli.app().parse(static_cast<int>(args.size()), argv.data());
  } catch (const CLI::ParseError& e) {
    return e.what();
  }
  return {};
}

TEST(CliParse, EveryNumberOptionOfEveryCommandReadsDecimalAndFiniteOnly) {
  swarmbuild::app::Cli all;
  std::vector<std::pair<std::vector<std::string>, CLI::Option*>> options;
  options_with_values(all.app(), {}, options);
  int integers = 0;
  int reals = 0;
  for (const auto& [path, opt] : options) {
    const std::string type = opt->get_type_name();
    const std::string base = type.substr(0, type.find(':'));
    const std::string name = opt->get_name();
    const auto with = [&, p = path](const std::string& value) {
      std::vector<std::string> args = p;
      args.push_back(name);
      args.push_back(value);
      return args;
    };
    if (base == "INT" || base == "UINT") {
      ++integers;
      // 010 is ten, in every range an option has, and never octal 8
      swarmbuild::app::Cli cli;
      const std::string error = parse_error(cli, with("010"));
      EXPECT_EQ(error.find("decimal"), std::string::npos) << name << ": " << error;
      CLI::App* cmd = &cli.app();
      for (const std::string& sub : path) cmd = cmd->get_subcommand(sub);
      const CLI::Option* parsed = cmd->get_option_no_throw(name);
      ASSERT_NE(parsed, nullptr) << name;
      if (parsed->count() > 0) {
        EXPECT_EQ(parsed->as<std::int64_t>(), 10) << name;
      }
      for (const char* bad : {"0x1f", "0b1", "0o7", "1e3", "+5", " 5", "5 ", "1.0"}) {
        swarmbuild::app::Cli c;
        EXPECT_NE(parse_error(c, with(bad)).find("decimal"), std::string::npos) << name << " " << bad;
      }
    } else if (base == "FLOAT") {
      ++reals;
      for (const char* bad : {"nan", "NaN", "inf", "-inf", "infinity", "1e999"}) {
        swarmbuild::app::Cli c;
        EXPECT_NE(parse_error(c, with(bad)).find("finite"), std::string::npos) << name << " " << bad;
      }
      swarmbuild::app::Cli c;
      EXPECT_NE(parse_error(c, with("0x1p0")).find("decimal"), std::string::npos) << name;
    }
    // no option takes the option after it as its value
    swarmbuild::app::Cli c;
    EXPECT_NE(parse_error(c, with("--quiet")).find("expected a value, not the option '--quiet'"), std::string::npos)
        << name;
  }
  // the table's integers and reals are among them (robots, seed, max_steps; message_loss, ...)
  EXPECT_GT(integers, 40);
  EXPECT_GT(reals, 15);
}

}  // namespace
