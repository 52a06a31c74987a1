// --param NAME.KEY=VALUE on the command line: its bad values refused in one line (the built-in
// algorithms declare no parameters), and, in this process with a test algorithm that declares
// some, run, its summary re-run, sweep's grid over one, and the algorithms and params listings.

#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>

#include "cli.hpp"
#include "support/cli_fixture.hpp"
#include "support/param_algorithm.hpp"
#include "swarmbuild/render/trace.hpp"

namespace swarmbuild::testing {
namespace {

class AlgorithmParamCli : public CliTest {
 protected:
  struct Outcome {
    int status = -1;
    std::string out;
    std::string err;
  };
  /// Runs the CLI in this process (where "hesitant" is registered), in the scratch folder.
  Outcome in_process(std::vector<std::string> args) {
    register_hesitant();
    const std::filesystem::path was = std::filesystem::current_path();
    std::filesystem::current_path(dir_);
    app::Cli cli;
    std::vector<char*> argv;
    args.insert(args.begin(), "swarmbuild");
    for (std::string& a : args) argv.push_back(a.data());
    Outcome o;
    ::testing::internal::CaptureStdout();
    ::testing::internal::CaptureStderr();
    std::optional<int> status = cli.parse(static_cast<int>(argv.size()), argv.data());
    if (!status) status = cli.run();
    std::fflush(stdout);
    o.out = ::testing::internal::GetCapturedStdout();
    o.err = ::testing::internal::GetCapturedStderr();
    o.status = *status;
    std::filesystem::current_path(was);
    return o;
  }
};

TEST_F(AlgorithmParamCli, BadParamOptionsAreRefusedInOneLine) {
  CommandResult r = run("run --square 5 --param inert.nope=1");
  expect_one_line_error(r, "--param inert.nope: unknown parameter 'nope' of inert (it declares none)");
  r = run("run --square 5 --param nope.p=1");
  expect_one_line_error(r, "--param nope.p: unknown algorithm 'nope' (known: communicative, inert, baseline");
  r = run("run --square 5 --param inrt.p=1");
  expect_one_line_error(r, "--param inrt.p: unknown algorithm 'inrt'; did you mean inert.p?");
  r = run("run --square 5 --param x");
  expect_one_line_error(r, "--param x: expected ALGORITHM.KEY=VALUE, like hesitant.p=0.5");
  r = run("run --square 5 --param robots=3");
  expect_one_line_error(r, "--param robots: a run parameter, not an algorithm's (give it as --robots)");
  r = run("disassemble --square 5 --param inert.nope=1");
  expect_one_line_error(r, "--param inert.nope: unknown parameter 'nope' of inert");
  // an algorithm's parameter has no option of its own
  r = run("run --square 5 --inert.give-up-scale 2");
  expect_one_line_error(r, "--inert.give-up-scale: unknown option of run");
  write("grid.toml", "runs = 1\n[target]\nsquare = 5\n[grid]\nrobots = [1, 2]\n");
  r = run("sweep grid.toml --dry-run --param nope.p=1");
  expect_one_line_error(r, "--param nope.p=1: nope.p: unknown algorithm 'nope'");
  r = run("sweep grid.toml --dry-run --param robots=3");
  expect_one_line_error(r, "--param robots=3: expected ALGORITHM.KEY=VALUE, like hesitant.p=0.5");
  // a summary's params are checked like the option's
  write("s.json", R"({"square": 5, "params": {"inert": {"x": 1}}})");
  r = run("run --config s.json");
  expect_one_line_error(r, "s.json: inert.x: unknown parameter 'x' of inert (it declares none)");
}

TEST_F(AlgorithmParamCli, AlgorithmsWithoutParametersListAsBefore) {
  CommandResult r = run("params --algorithm inert");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "inert declares no parameters of its own\n");
  r = run("params --algorithm nope");
  expect_one_line_error(r, "--algorithm: unknown algorithm 'nope' (known: communicative, inert, baseline");
  r = run("params --algorithm inert --results");
  EXPECT_EQ(r.status, 2);
  r = run("algorithms");
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.out.find("--param"), std::string::npos) << "no built-in algorithm declares a parameter";
}

TEST_F(AlgorithmParamCli, ARunWithParamsReRunsFromItsSummary) {
  Outcome o = in_process({"run", "--square", "5", "--robots", "4", "--algorithm", "hesitant", "--param",
                          "hesitant.threshold=0.25", "--param", "hesitant.tries=2", "--quiet", "--json", "a.json"});
  ASSERT_EQ(o.status, 0) << o.err;
  const nlohmann::json a = nlohmann::json::parse(read_file(dir_ / "a.json"));
  EXPECT_EQ(a["params"]["hesitant"]["threshold"], 0.25);
  EXPECT_EQ(a["params"]["hesitant"]["tries"], 2);
  EXPECT_EQ(a["params"]["hesitant"]["p"], 1.0) << "defaults too";
  // a trace's parameter table lists them one row each, by full name
  o = in_process({"run", "--config", "a.json", "--quiet", "--trace", "a.trace"});
  ASSERT_EQ(o.status, 0) << o.err;
  const nlohmann::json traced = render::read_trace_file((dir_ / "a.trace").string()).info["params"];
  EXPECT_EQ(traced["hesitant.threshold"], 0.25);
  EXPECT_FALSE(traced.contains("params"));
  o = in_process({"run", "--config", "a.json", "--quiet", "--json", "b.json"});
  ASSERT_EQ(o.status, 0) << o.err;
  nlohmann::json b = nlohmann::json::parse(read_file(dir_ / "b.json"));
  EXPECT_EQ(a, b);
  // --param over the summary's value, and the value changes the run (p below threshold never attaches)
  o = in_process({"run", "--config", "a.json", "--param", "hesitant.p=0.1", "--stall-steps", "200", "--quiet", "--json",
                  "c.json"});
  ASSERT_EQ(o.status, 0) << o.err;
  const nlohmann::json c = nlohmann::json::parse(read_file(dir_ / "c.json"));
  EXPECT_EQ(c["params"]["hesitant"]["p"], 0.1);
  EXPECT_EQ(c["params"]["hesitant"]["tries"], 2);
  EXPECT_EQ(c["structure_blocks"], 1);
  // another algorithm's parameter is refused once the algorithm is settled
  o = in_process({"run", "--config", "a.json", "--algorithm", "inert", "--quiet"});
  EXPECT_EQ(o.status, 2);
  EXPECT_EQ(o.err, "error: a.json: hesitant.threshold: a parameter of hesitant, but the algorithm is inert\n");
  o = in_process({"run", "--square", "5", "--param", "hesitant.p=0.5", "--quiet"});
  EXPECT_EQ(o.err, "error: --param hesitant.p: a parameter of hesitant, but the algorithm is communicative\n");
  o = in_process({"run", "--square", "5", "--algorithm", "hesitant", "--param", "hesitant.p=2"});
  EXPECT_EQ(o.err, "error: --param hesitant.p: 2 is out of range 0..1\n");
}

TEST_F(AlgorithmParamCli, ASweepOverAParameterShowsItAsAGridColumn) {
  write("s.toml",
        "runs = 1\n[target]\nsquare = 5\n[params]\nalgorithm = \"hesitant\"\nrobots = 3\n"
        "stall_steps = 200\n[grid]\n\"hesitant.p\" = [0.1, 1.0]\n");
  Outcome o = in_process({"sweep", "s.toml", "--out", "out", "--quiet", "--param", "hesitant.threshold=0.2"});
  ASSERT_EQ(o.status, 0) << o.err;
  const std::string csv = read_file(dir_ / "out" / "results.csv");
  const std::string header = csv.substr(0, csv.find('\n'));
  EXPECT_NE(header.find(",hesitant.p"), std::string::npos) << header;
  const nlohmann::json manifest = nlohmann::json::parse(read_file(dir_ / "out" / "sweep.json"));
  EXPECT_NE(manifest.dump().find("\"hesitant.threshold\":0.2"), std::string::npos) << "the --param value is fixed";
  o = in_process({"sweep", "s.toml", "--dry-run", "--param", "hesitant.p=5"});
  EXPECT_EQ(o.err, "error: --param hesitant.p=5: hesitant.p: 5 is out of range 0..1\n");
}

TEST_F(AlgorithmParamCli, AlgorithmsAndParamsListADeclaredParameter) {
  Outcome o = in_process({"algorithms"});
  ASSERT_EQ(o.status, 0);
  EXPECT_NE(
      o.out.find("--param hesitant.p=V  number, default 1, range 0..1: Willingness to attach at an allowed site\n"),
      std::string::npos)
      << o.out;
  o = in_process({"params", "--algorithm", "hesitant"});
  ASSERT_EQ(o.status, 0);
  EXPECT_NE(o.out.find("--param hesitant.tries=V default 3 [1..10] tries (integer)\n    An integer parameter\n"),
            std::string::npos)
      << o.out;
  o = in_process({"params", "--algorithm", "hesitant", "--markdown"});
  ASSERT_EQ(o.status, 0);
  EXPECT_EQ(o.out.rfind("| option | TOML / JSON key | default | range | unit | what it is |\n|---|", 0), 0U) << o.out;
  EXPECT_NE(o.out.find("| `--param hesitant.p=V` | `p` in `[params.hesitant]` | 1 | 0..1 |  | Willingness"),
            std::string::npos)
      << o.out;
}

}  // namespace
}  // namespace swarmbuild::testing
