// swarmbuild: the command-line front end. Thin by design: it parses arguments, builds a
// scenario through sim/scenarios.hpp, runs it, and writes what was asked for.

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "commands_experiments.hpp"
#include "swarmbuild/version.hpp"
#include "validators.hpp"

namespace {

/// Edit distance between two option names (for "did you mean").
std::size_t distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0U : 1U)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

/// The parse error as one line in the house style; an unknown option gets the nearest known one.
std::string parse_error_line(const CLI::App& app, const CLI::ParseError& e, int argc, char** argv) {
  std::string line = e.what();
  if (dynamic_cast<const CLI::ExtrasError*>(&e) == nullptr) return line;
  // the deepest subcommand named on the command line, and the first argument it did not expect
  const CLI::App* cmd = &app;
  std::string unknown;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    bool descended = false;
    for (const CLI::App* sub : cmd->get_subcommands({}))
      if (sub->get_name() == arg) {
        cmd = sub;
        descended = true;
      }
    if (descended) continue;
    if (arg.rfind("--", 0) == 0 && unknown.empty()) {
      const std::string name = arg.substr(0, arg.find('='));
      bool known = false;
      for (const CLI::Option* opt : cmd->get_options())
        for (const std::string& n : opt->get_lnames()) known = known || "--" + n == name;
      if (!known) unknown = name;
    }
  }
  if (unknown.empty()) return line;
  std::string best;
  std::size_t best_d = 4;  // suggest only what is close
  for (const CLI::Option* opt : cmd->get_options())
    for (const std::string& n : opt->get_lnames()) {
      const std::size_t d = distance(unknown, "--" + n);
      if (d < best_d) {
        best_d = d;
        best = "--" + n;
      }
    }
  line = unknown + ": unknown option" + (cmd != &app ? " of " + cmd->get_name() : std::string());
  if (!best.empty()) line += "; did you mean " + best + "?";
  return line;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace swarmbuild::app;
  CLI::App app{"swarmbuild: robot swarms building structures out of blocks (Werfel, Bar-Yam & Nagpal 2005)"};
  app.require_subcommand(0, 1);
  app.set_version_flag("--version",
                       std::string(swarmbuild::version()) + " (" + std::string(swarmbuild::git_commit()) + ")");

  RunOptions run_opts;
  CLI::App* run = app.add_subcommand("run", "Simulate a swarm building one target");
  add_run_options(*run, run_opts);

  RunOptions disassemble_opts;
  CLI::App* disassemble = app.add_subcommand(
      "disassemble", "Simulate a swarm taking a completed structure apart, block by block (paper §7.1)");
  add_disassemble_options(*disassemble, disassemble_opts);

  DemoOptions demo_opts;
  CLI::App* demo =
      app.add_subcommand("demo", "Build the MIT logo of the paper's Fig. 7 with 30 robots (no arguments needed)");
  demo->add_option("--out", demo_opts.out, "Folder for the demo's outputs")->check(non_empty())->capture_default_str();
  demo->add_option("--seed", demo_opts.seed, "Random seed")->check(decimal_u64())->capture_default_str();

  CLI::App* shape = app.add_subcommand("shape", "Work with shape files");
  shape->require_subcommand(1);
  std::string check_file;
  CLI::App* check =
      shape->add_subcommand("check", "Validate a shape file: prints 'valid' and the cell count, or each problem");
  check->add_option("FILE", check_file, "Shape file (text grid, rectangles, or PNG)")->required();

  CLI::App* algorithms = app.add_subcommand("algorithms", "List the registered construction algorithms, one line each");
  bool params_markdown = false;
  CLI::App* params = app.add_subcommand("params", "List every run parameter: option, default, range, unit and help");
  params->add_flag("--markdown", params_markdown, "As the Markdown table of docs/cli.md");
  bool params_results = false;
  params->add_flag("--results", params_results, "The results a summary and a sweep's results.csv hold, instead");

  ReproduceCliOptions reproduce_opts;
  CLI::App* reproduce =
      app.add_subcommand("reproduce", "Reproduce every figure and table of the paper's §6 into a folder");
  add_reproduce_options(*reproduce, reproduce_opts);
  FaultsCliOptions faults_opts;
  CLI::App* faults = app.add_subcommand(
      "faults", "Sweep each fault (lost, frozen, failing robots; lost, delayed messages) over its rate (§8)");
  add_faults_options(*faults, faults_opts);
  SweepCliOptions sweep_opts;
  CLI::App* sweep = app.add_subcommand("sweep", "Run a grid of parameters (a TOML file) times R runs into one CSV");
  add_sweep_options(*sweep, sweep_opts);
  const auto render_commands = register_render_commands(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    return fail(parse_error_line(app, e, argc, argv));
  }
  const auto run_command = [&]() -> int {
    if (run->parsed()) return command_run(run_opts);
    if (disassemble->parsed()) return command_run(disassemble_opts);
    if (demo->parsed()) return command_demo(demo_opts);
    if (check->parsed()) return command_shape_check(check_file);
    if (algorithms->parsed()) return command_algorithms();
    if (params->parsed()) return command_params(params_markdown, params_results);
    if (reproduce->parsed()) return command_reproduce(reproduce_opts);
    if (faults->parsed()) return command_faults(faults_opts);
    if (sweep->parsed()) return command_sweep(sweep_opts);
    if (render_commands->parsed()) return render_commands->run();
    // no command: the usage, on stderr, and the status of bad input
    std::fputs(app.help().c_str(), stderr);
    return 2;
  };
  const int status = run_command();
  // what went to standard output through stdio must have arrived too
  std::cout.flush();
  if (std::fflush(stdout) != 0 || std::ferror(stdout) != 0 || std::cout.fail()) {
    std::fprintf(stderr, "error: standard output: cannot write: %s\n", std::strerror(errno));
    return 2;
  }
  return status;
}
