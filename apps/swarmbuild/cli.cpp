#include "cli.hpp"

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "swarmbuild/algorithms/plugin_loader.hpp"
#include "swarmbuild/algorithms/registry.hpp"
#include "swarmbuild/version.hpp"
#include "swarmbuild/world/params.hpp"
#include "validators.hpp"

namespace swarmbuild::app {

namespace {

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
      const std::size_t d = world::edit_distance(unknown, "--" + n);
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

std::string load_command_line_plugins(int& argc, char** argv) {
  if (std::string problem = algorithms::load_plugin_path_from_environment(); !problem.empty()) return problem;
  int kept = argc > 0 ? 1 : 0;
  for (int i = kept; i < argc; ++i) {
    const std::string arg = argv[i];
    std::string file;
    if (arg == "--plugin") {
      if (i + 1 >= argc || std::string(argv[i + 1]).rfind("--", 0) == 0)
        return "--plugin: expected a plug-in's file (a shared library) after it";
      file = argv[++i];
    } else if (arg.rfind("--plugin=", 0) == 0) {
      file = arg.substr(9);
    } else {
      argv[kept++] = argv[i];
      continue;
    }
    if (file.empty()) return "--plugin: expected a plug-in's file (a shared library), not an empty name";
    if (std::string problem = algorithms::load_plugin(file); !problem.empty()) return "--plugin: " + problem;
  }
  argc = kept;
  if (argc >= 0) argv[argc] = nullptr;
  return {};
}

Cli::Cli() : app_{"swarmbuild: robot swarms building structures out of blocks (Werfel, Bar-Yam & Nagpal 2005)"} {
  app_.require_subcommand(0, 1);
  // loaded by load_command_line_plugins before the parse, wherever it stands; listed for --help
  app_.add_option("--plugin", plugin_files_,
                  "Load a plug-in's algorithms from a shared library (repeatable, before or after the command; "
                  "SWARMBUILD_PLUGIN_PATH loads every .so of its folders; docs/plugins.md)")
      ->type_name("FILE.so");
  app_.set_version_flag("--version",
                        std::string(swarmbuild::version()) + " (" + std::string(swarmbuild::git_commit()) + ")");

  run_ = app_.add_subcommand("run", "Simulate a swarm building one target");
  add_run_options(*run_, run_opts_);
  disassemble_ = app_.add_subcommand(
      "disassemble", "Simulate a swarm taking a completed structure apart, block by block (paper §7.1)");
  add_disassemble_options(*disassemble_, disassemble_opts_);

  demo_ = app_.add_subcommand("demo", "Build the MIT logo of the paper's Fig. 7 with 30 robots (no arguments needed)");
  demo_->add_option("--out", demo_opts_.out, "Folder for the demo's outputs")
      ->check(non_empty())
      ->capture_default_str();
  demo_->add_option("--seed", demo_opts_.seed, "Random seed")->check(decimal_u64())->capture_default_str();

  CLI::App* shape = app_.add_subcommand("shape", "Work with shape files");
  shape->require_subcommand(1);
  check_ = shape->add_subcommand("check", "Validate a shape file: prints 'valid' and the cell count, or each problem");
  check_->add_option("FILE", check_file_, "Shape file (text grid, rectangles, or PNG)")->required();

  algorithms_ = app_.add_subcommand("algorithms", "List the registered construction algorithms, one line each");
  params_ = app_.add_subcommand("params", "List every run parameter: option, default, range, unit and help");
  params_->add_flag("--markdown", params_markdown_, "As the Markdown table of docs/cli.md");
  CLI::Option* results =
      params_->add_flag("--results", params_results_, "The results a summary and a sweep's results.csv hold, instead");
  params_
      ->add_option("--algorithm", params_algorithm_,
                   "The parameters algorithm NAME declares itself (--param NAME.KEY=VALUE), instead")
      ->check(CLI::Validator(
          [](std::string& name) {
            // the shared message, less its "algorithm: " (CLI11 names the option)
            const std::string problem = algorithms::algorithm_problem(name);
            return problem.empty() ? problem : problem.substr(problem.find(": ") + 2);
          },
          "NAME", "registered algorithm"))
      ->excludes(results);

  reproduce_ = app_.add_subcommand("reproduce", "Reproduce every figure and table of the paper's §6 into a folder");
  add_reproduce_options(*reproduce_, reproduce_opts_);
  faults_ = app_.add_subcommand(
      "faults", "Sweep each fault (lost, frozen, failing robots; lost, delayed messages) over its rate (§8)");
  add_faults_options(*faults_, faults_opts_);
  sweep_ = app_.add_subcommand("sweep", "Run a grid of parameters (a TOML file) times R runs into one CSV");
  add_sweep_options(*sweep_, sweep_opts_);
  merge_ = app_.add_subcommand(
      "merge", "Join the shards of a sweep (sweep --shard I/K) into one results.csv, as one process writes it");
  add_merge_options(*merge_, merge_opts_);
  render_commands_ = register_render_commands(app_);
  // every value of every command: not the next option; numbers in decimal and finite
  check_every_value(app_);
}

std::optional<int> Cli::parse(int argc, char** argv) {
  try {
    app_.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app_.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app_.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app_.exit(e);
  } catch (const CLI::ParseError& e) {
    return fail(error_line(e, argc, argv));
  }
  return std::nullopt;
}

std::string Cli::error_line(const CLI::ParseError& e, int argc, char** argv) const {
  return parse_error_line(app_, e, argc, argv);
}

int Cli::run() {
  // only sweep and reproduce share their runs over the ranks of an MPI job; any other command
  // would run once a rank, over the same files
  if (launcher_size() > 1 && !sweep_->parsed() && !reproduce_->parsed()) {
    const std::vector<CLI::App*> chosen = app_.get_subcommands();
    const std::string name = chosen.empty() ? std::string("swarmbuild") : chosen.front()->get_name();
    return launcher_rank() == 0 ? fail(name +
                                       ": only sweep and reproduce run under mpirun, over its ranks "
                                       "(docs/cluster.md); start it without mpirun")
                                : 2;
  }
  if (run_->parsed()) return command_run(run_opts_);
  if (disassemble_->parsed()) return command_run(disassemble_opts_);
  if (demo_->parsed()) return command_demo(demo_opts_);
  if (check_->parsed()) return command_shape_check(check_file_);
  if (algorithms_->parsed()) return command_algorithms();
  if (params_->parsed()) return command_params(params_markdown_, params_results_, params_algorithm_);
  if (reproduce_->parsed()) return command_reproduce(reproduce_opts_, cluster_factory_);
  if (faults_->parsed()) return command_faults(faults_opts_);
  if (sweep_->parsed()) return command_sweep(sweep_opts_, cluster_factory_);
  if (merge_->parsed()) return command_merge(merge_opts_);
  if (render_commands_->parsed()) return render_commands_->run();
  // no command: the usage, on stderr, and the status of bad input
  std::fputs(app_.help().c_str(), stderr);
  return 2;
}

std::string Cli::check_without_files() const {
  if (run_->parsed()) return run_problem_without_files(run_opts_);
  if (disassemble_->parsed()) return run_problem_without_files(disassemble_opts_);
  if (reproduce_->parsed()) return reproduce_problem(reproduce_opts_);
  if (sweep_->parsed()) return sweep_problem(sweep_opts_);
  if (render_commands_->parsed()) return render_commands_->problem_without_files();
  return {};
}

}  // namespace swarmbuild::app
