#include "commands.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <type_traits>
#include <vector>

#include <fmt/format.h>

#include "demo_shape.hpp"
#include "swarmbuild/algorithms/parameters.hpp"
#include "swarmbuild/algorithms/registry.hpp"
#include "swarmbuild/experiments/run.hpp"
#include "swarmbuild/experiments/run_config.hpp"
#include "swarmbuild/experiments/series.hpp"
#include "swarmbuild/io/shape_file.hpp"
#include "swarmbuild/io/summary_json.hpp"
#include "swarmbuild/io/targets.hpp"
#include "swarmbuild/output/files.hpp"
#include "swarmbuild/output/text.hpp"
#include "swarmbuild/render/outputs.hpp"
#include "swarmbuild/render/progress.hpp"
#include "swarmbuild/render/terminal.hpp"
#include "swarmbuild/sim/scenarios.hpp"
#include "swarmbuild/sim/step.hpp"
#include "swarmbuild/world/faults.hpp"
#include "validators.hpp"

namespace swarmbuild::app {

namespace {

/// A target read from a file, refused with every problem when it is not buildable.
struct TargetOrError {
  shape::Shape shape;
  std::string name;
  std::vector<std::string> problems;
};

TargetOrError load_target(const std::string& file, int scale) {
  io::LoadedTarget loaded = io::load_target(file, scale);
  return {std::move(loaded.shape), file, std::move(loaded.problems)};
}

/// A problem that begins with a parameter's table name ("entry_radius: ...", "algorithm inert:
/// ..."), named by its option instead ("--entry-radius: ...").
std::string as_option_message(const std::string& problem) {
  const std::size_t end = problem.find_first_of(": ");
  if (const world::ParamInfo* p = world::find_param(problem.substr(0, end))) return p->option() + problem.substr(end);
  return problem;
}

/// The --param values over `p`, and the check that every algorithm parameter `p` holds is one of
/// its algorithm's (`from`: where the others came from, when not from --param).
std::string apply_param_options(const RunOptions& o, world::Params& p, const std::string& from) {
  for (const std::string& assignment : o.param_assignments)
    if (std::string problem = algorithms::set_algorithm_param_text(p, assignment); !problem.empty())
      return "--param " + output::one_line(problem);
  if (std::string problem = algorithms::foreign_param_problem(p); !problem.empty()) {
    // named by the option or the file that gave it
    const std::string name = problem.substr(0, problem.find(':'));
    bool given = false;
    for (const std::string& assignment : o.param_assignments) given = given || assignment.rfind(name + "=", 0) == 0;
    return (given || from.empty() ? "--param " : from + ": ") + output::one_line(problem);
  }
  return {};
}

/// The run parameters and target: the config file's, then what the command line gave.
bool resolve_options(const RunOptions& o, sim::TargetSpec& target, world::Params& p, std::string& error) {
  target = o.target;
  p = o.params;
  if (o.config.empty()) {
    error = apply_param_options(o, p, "");
    return error.empty();
  }
  experiments::RunConfig c;
  try {
    c = experiments::load_run_config(o.config);
  } catch (const experiments::ConfigError& e) {
    error = e.what();
    return false;
  }
  // a disassembly's summary re-runs as one, and a build's as a build (a TOML config serves both)
  if (c.summary && c.disassembly != o.disassemble) {
    error = c.disassembly ? o.config +
                                ": the summary of a disassembly (task: disassemble); re-run it with swarmbuild "
                                "disassemble --config " +
                                o.config
                          : "disassemble --config: " + o.config +
                                " is the summary of a build, not of a disassembly; re-run it with swarmbuild run "
                                "--config " +
                                o.config;
    return false;
  }
  // an option given on the command line wins over the file
  for (const world::ParamInfo& info : world::param_table()) {
    const auto it = o.param_options.find(std::string(info.name));
    if (it != o.param_options.end() && it->second->count() > 0) continue;
    (void)world::set_param(p, info.name, world::get_param(c.params, info.name));
  }
  // the algorithms' own parameters of the file, then --param's over them
  for (const auto& [name, v] : c.params.algorithm_params) p.algorithm_params.set(name, v);
  if (error = apply_param_options(o, p, o.config); !error.empty()) return false;
  // the files the summary names must be the ones it was built from (unless others are given)
  const auto then_option = o.param_options.find("then_shape");
  const bool then_given = then_option != o.param_options.end() && then_option->second->count() > 0;
  if (std::string changed = c.changed_input(target.given() == 0, !then_given); !changed.empty()) {
    error = o.config + ": " + changed;
    return false;
  }
  if (target.given() == 0) target = c.target;
  return true;
}

/// What is wrong with the resolved target and parameters without reading the shape: not exactly
/// one target, or a combination `run` refuses; "" when nothing is.
std::string target_problem(const RunOptions& o, const sim::TargetSpec& target, const world::Params& p) {
  // the lists as a whole (CLI11 checks a repeated option's items one by one, so a list over its
  // bound or with an empty item would pass)
  for (const char* list : {"replace", "then_shape"})
    if (std::string problem = world::text_param_problem(list, std::get<std::string>(world::get_param(p, list)));
        !problem.empty())
      return as_option_message(problem);
  if (o.disassemble) {
    if (target.given() != 1) return "disassemble: give exactly one of --shape FILE or --square N";
    if (std::string problem = sim::disassembly_problem(target, p); !problem.empty()) return as_option_message(problem);
    return {};
  }
  if (target.given() != 1)
    return target.given() == 0 && !o.config.empty()
               ? "run: " + o.config + " names no target; give one of --shape FILE, --square N or --blocks N"
               : "run: give exactly one of --shape FILE, --square N or --blocks N";
  if (std::string problem = sim::combination_problem(target, p); !problem.empty()) return as_option_message(problem);
  return {};
}

/// The targets of --then-shape (docs/reuse.md), read and checked like --shape's (at the same
/// --scale), added to `sc`.
bool add_then_shapes(const sim::TargetSpec& target, world::Scenario& sc, std::string& error) {
  error = io::add_then_shapes(target, sc);
  return error.empty();
}

/// The scenario the options describe, or a message saying what is wrong with them.
bool build_scenario(const RunOptions& o, world::Scenario& sc, sim::TargetSpec& target, std::string& error) {
  world::Params p;
  if (!resolve_options(o, target, p, error)) return false;
  if (error = target_problem(o, target, p); !error.empty()) return false;
  if (target.blocks > 0) {
    sc = sim::unbounded_scenario(target.blocks, p);
    return true;
  }
  if (target.square > 0) {
    sc = sim::square_scenario(target.square, p);
    return add_then_shapes(target, sc, error);
  }
  TargetOrError t = load_target(target.shape, target.scale);
  if (!t.problems.empty()) {
    error = io::one_line(t.problems, target.shape);
    return false;
  }
  sc = sim::shape_scenario(std::move(t.shape), p);
  return add_then_shapes(target, sc, error);
}

/// Every output of a run distinct from the others and from its inputs (the --config file, the
/// --shape file and each --then-shape file of `then_shape`), and the pictures' options sound
/// (throws output::OutputError).
void check_run_outputs(const RunOptions& o, const std::string& shape, const std::string& then_shape,
                       const algorithms::Algorithm& alg) {
  const std::vector<std::pair<std::string, std::string>> outputs = {
      {"--json", o.json_file},         {"--final", o.final_file},        {"--series", o.series_file},
      {"--html", o.render.html_file},  {"--trace", o.render.trace_file}, {"--panel", o.render.panel_file},
      {"--video", o.render.video_file}};
  std::vector<std::pair<std::string, std::string>> inputs = {{"--config", o.config}, {"--shape", shape}};
  std::vector<world::ThenShapeAt> then_shapes;
  if (world::parse_then_shapes(then_shape, &then_shapes).empty())
    for (const world::ThenShapeAt& at : then_shapes) inputs.emplace_back("--then-shape", at.file);
  if (const std::string problem = output_overwrites_input(outputs, inputs); !problem.empty())
    throw output::OutputError(problem);
  std::vector<std::pair<std::string, std::string>> distinct = outputs;
  distinct.emplace_back("--snapshots", o.render.snapshots_dir);
  output::check_distinct(distinct);
  // a structure taken apart shows no side states
  render::check_outputs(o.render, algorithms::has_side_states(alg) && !o.disassemble);
}

/// The one-line report of a run (not with --quiet or --json -).

void print_report(const std::string& name, const experiments::Summary& s, double seconds) {
  const char* outcome =
      s.completed ? (s.disassembly ? "disassembled" : "completed") : (s.stuck ? "stuck" : "stopped at the step bound");
  const std::string blocks = s.disassembly ? fmt::format("{} of {} blocks removed", s.removed_blocks, s.initial_blocks)
                                           : fmt::format("{} of {} blocks", s.structure_blocks, s.target_blocks);
  std::printf("%s: %s after %lld steps, %s, %d robots, %s blocks, %.2f s%s\n", name.c_str(), outcome,
              static_cast<long long>(s.steps), blocks.c_str(), s.params.robots, s.params.algorithm.c_str(), seconds,
              s.stuck ? (" (" + s.stuck_reason + ")").c_str() : "");
}

}  // namespace

void add_param_options(CLI::App& cmd, world::Params& params, std::map<std::string, CLI::Option*>& options) {
  world::for_each_param(params, [&](const world::ParamInfo& info, auto& member) {
    using T = std::decay_t<decltype(member)>;
    std::string help(info.help);
    if (!info.unit.empty()) help += " [" + std::string(info.unit) + "]";
    CLI::Option* opt = nullptr;
    if constexpr (std::is_same_v<T, bool>) {
      opt = cmd.add_flag(info.option(), member, help);
    } else {
      const bool list = info.name == "replace" || info.name == "then_shape";
      if constexpr (std::is_same_v<T, std::string>) {
        // replacements (§7.2) and shapes (reuse) come one an option: repeat it, they are joined
        // with ';' (not split by CLI11, which drops an empty item and takes the next argument
        // in its place)
        if (list)
          opt = cmd.add_option_function<std::vector<std::string>>(
                       info.option(),
                       [&member](const std::vector<std::string>& items) {
                         member.clear();
                         for (std::size_t i = 0; i < items.size(); ++i) member += (i > 0 ? ";" : "") + items[i];
                       },
                       help)
                    ->expected(1)
                    ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
      }
      if (opt == nullptr) opt = cmd.add_option(info.option(), member, help)->capture_default_str();
      if constexpr (std::is_same_v<T, std::string>) {
        if (info.name == "algorithm")
          opt->check(CLI::Validator(
              [](std::string& name) {
                // the shared message, less its "algorithm: " (CLI11 names the option)
                const std::string problem = algorithms::algorithm_problem(name);
                return problem.empty() ? problem : problem.substr(problem.find(": ") + 2);
              },
              "NAME", "registered algorithm"));
        else
          opt->check(CLI::Validator(
              [name = std::string(info.name)](std::string& text) {
                // the shared message, less its "name: " (CLI11 names the option)
                const std::string problem = world::text_param_problem(name, text);
                return problem.empty() ? problem : problem.substr(problem.find(": ") + 2);
              },
              std::string(info.unit), "text parameter"));
      } else if constexpr (std::is_same_v<T, std::uint64_t>) {
        opt->check(decimal_u64());
      } else if constexpr (std::is_floating_point_v<T>) {
        opt->check(finite_range(info.lowest, info.highest));
      } else {
        opt->check(CLI::Range(static_cast<T>(info.lowest), static_cast<T>(info.highest)));
      }
    }
    options[std::string(info.name)] = opt;
  });
}

void add_algorithm_param_option(CLI::App& cmd, std::vector<std::string>& assignments) {
  cmd.add_option("--param", assignments,
                 "An algorithm's own parameter, NAME.KEY=VALUE (hesitant.p=0.5); repeatable (swarmbuild params "
                 "--algorithm NAME lists them)")
      ->type_name("NAME.KEY=VALUE")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
}

namespace {

/// The options every run-like command shares, after its target options.
void add_common_run_options(CLI::App& run, RunOptions& o) {
  add_param_options(run, o.params, o.param_options);
  add_algorithm_param_option(run, o.param_assignments);
  run.add_option("--json", o.json_file, "Write the summary as JSON to FILE, or '-' for standard output")
      ->check(non_empty());
  run.add_flag("--timing", o.timing, "Add the run's wall time (wall_seconds) to the JSON summary");
  run.add_option("--final", o.final_file, "Write the final structure as a text grid ('M' at the marker)")
      ->check(non_empty());
  CLI::Option* series =
      run.add_option("--series", o.series_file,
                     "Write per-step data as CSV: step, blocks, sites, robots_carrying, robots_waiting, "
                     "messages_in_flight, give_ups (docs/cli.md, \"Per-step data\")")
          ->check(non_empty());
  run.add_option("--series-every", o.series_every, "A --series row every K steps (and at the last step)")
      ->check(CLI::Range(std::int64_t{1}, std::int64_t{1'000'000'000'000}))
      ->capture_default_str()
      ->needs(series);
  run.add_flag("--watch", o.watch, "Animate the run in the terminal");
  run.add_option("--watch-fps", o.watch_fps, "Frames a second for --watch")
      ->check(CLI::Range(1.0, 1000.0))
      ->capture_default_str();
  run.add_flag("--quiet", o.quiet, "Print nothing but what --json asks for");
  add_render_options(run, o.render);
}

}  // namespace

void add_run_options(CLI::App& run, RunOptions& o) {
  run.add_option("--shape", o.target.shape, "Target shape file (text grid, rectangles or PNG; docs/shape-files.md)")
      ->check(non_empty());
  run.add_option("--scale", o.target.scale,
                 "Magnify the --shape file K times: each cell becomes K x K cells (within the shape limits)")
      ->check(CLI::Range(1, sim::TargetSpec::kMaxScale))
      ->capture_default_str();
  run.add_option("--square", o.target.square,
                 "An N x N square target, marker at its centre (fenced square for inert blocks)")
      ->check(CLI::Range(1, sim::TargetSpec::kMaxSquare));
  run.add_option("--blocks", o.target.blocks, "Unbounded growth until N blocks (marker included) are placed")
      ->check(CLI::Range(std::int64_t{1}, sim::TargetSpec::kMaxBlocks));
  run.add_option("--config", o.config,
                 "Read the target and parameters from FILE: a TOML run config or a JSON summary written by --json "
                 "(options given here override it)")
      ->check(non_empty());
  add_common_run_options(run, o);
}

void add_disassemble_options(CLI::App& cmd, RunOptions& o) {
  o.disassemble = true;
  cmd.add_option("--shape", o.target.shape, "The completed structure to take apart: a shape file (docs/shape-files.md)")
      ->check(non_empty());
  cmd.add_option("--square", o.target.square, "An N x N square structure, marker at its centre")
      ->check(CLI::Range(1, sim::TargetSpec::kMaxSquare));
  cmd.add_option("--config", o.config,
                 "Read the structure and parameters from FILE: a TOML run config or a JSON summary written by "
                 "disassemble --json (options given here override it)")
      ->check(non_empty());
  add_common_run_options(cmd, o);
}

int command_run(const RunOptions& o) {
  world::Scenario sc;
  sim::TargetSpec target;
  std::string error;
  if (!build_scenario(o, sc, target, error)) return fail(error);
  if (const std::string problem = sim::workspace_problem(sc); !problem.empty()) return fail(as_option_message(problem));
  const std::string name = target.name();
  const std::string title = render::run_title(name, sc.params);
  const algorithms::Algorithm& alg = algorithms::algorithm_named(sc.params.algorithm);
  // outputs must be writable before a long run starts
  try {
    check_run_outputs(o, target.shape, sc.params.then_shape, alg);
    if (!o.json_file.empty()) output::check_writable(o.json_file);
    if (!o.final_file.empty()) output::check_writable(o.final_file);
    if (!o.series_file.empty()) output::check_writable(o.series_file);
  } catch (const output::OutputError& e) {
    return fail(e.what());
  }
  sc.disassemble = o.disassemble;
  world::World w = sim::make_world(sc);
  // pictures of a finite target have their size before the run: refuse one too large now
  if (o.render.any() && sc.target.bounded()) {
    lattice::Box view = sc.target.bounds();
    for (const lattice::Cell c : w.caches) view.include(c);
    try {
      render::check_image_size(o.render, view.grown(3));
    } catch (const output::OutputError& e) {
      return fail(e.what());
    }
  }
  // an output on standard output keeps it for itself: the view and the report go elsewhere or not at all
  const bool to_stdout = output::own_descriptor(o.json_file) == STDOUT_FILENO ||
                         output::own_descriptor(o.final_file) == STDOUT_FILENO ||
                         output::own_descriptor(o.series_file) == STDOUT_FILENO;
  std::FILE* watch_out = to_stdout ? stderr : stdout;
  render::TerminalWatch watch(watch_out, o.watch_fps, ::isatty(::fileno(watch_out)) != 0);
  std::vector<sim::Observer*> observers;
  if (o.watch) observers.push_back(&watch);
  render::TraceRecorder recorder;
  if (o.render.any()) observers.push_back(&recorder);
  experiments::SeriesRecorder series(o.series_every);
  if (!o.series_file.empty()) observers.push_back(&series);
  // progress on a terminal only, and not over the terminal view
  render::RunProgress progress(stderr, !o.quiet && !o.watch && ::isatty(STDERR_FILENO) != 0);
  if (progress.enabled()) observers.push_back(&progress);
  const auto start = std::chrono::steady_clock::now();
  const experiments::Summary s = experiments::run(sc, w, observers);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  nlohmann::json j = io::summary_to_json(s, name, &target);
  if (o.timing) j["wall_seconds"] = seconds;
  // all the outputs or none: each is staged beside its target, then all are renamed into place
  try {
    output::Transaction outputs;
    if (!o.final_file.empty()) output::write_file_atomic(o.final_file, io::to_text_grid(w.structure_cells()));
    if (!o.json_file.empty()) output::write_file_atomic(o.json_file, j.dump(2) + "\n");
    if (!o.series_file.empty()) output::write_file_atomic(o.series_file, experiments::series_csv(series.rows()));
    if (o.render.any()) render::write_outputs(recorder.finish(title, j), o.render, o.quiet);
    outputs.commit();
  } catch (const output::OutputError& e) {
    return fail(e.what());
  }
  if (!o.quiet && !to_stdout) print_report(title, s, seconds);
  return 0;
}

std::string run_problem_without_files(const RunOptions& o) {
  // a config file would have to be read first: only the command line's own checks apply
  if (!o.config.empty()) return {};
  world::Params params = o.params;
  if (std::string problem = apply_param_options(o, params, ""); !problem.empty()) return problem;
  if (std::string problem = target_problem(o, o.target, o.params); !problem.empty()) return problem;
  // the scenarios that cost little to build (no file, no 16-million-cell square)
  if (o.target.blocks > 0 || (o.target.square > 0 && o.target.square <= 256)) {
    const world::Scenario sc = o.target.blocks > 0 ? sim::unbounded_scenario(o.target.blocks, o.params)
                                                   : sim::square_scenario(o.target.square, o.params);
    if (const std::string problem = sim::workspace_problem(sc); !problem.empty()) return as_option_message(problem);
  }
  const algorithms::Algorithm& alg = algorithms::algorithm_named(o.params.algorithm);
  try {
    check_run_outputs(o, o.target.shape, o.params.then_shape, alg);
  } catch (const output::OutputError& e) {
    return e.what();
  }
  return {};
}

int command_demo(const DemoOptions& o) {
  // the MIT logo of Fig. 7, built by 30 robots with communicative blocks
  std::error_code ec;
  const bool had_folder = std::filesystem::exists(o.out, ec);
  std::filesystem::create_directories(o.out, ec);
  if (ec) return fail(o.out + ": cannot create folder: " + ec.message());
  // a folder made for files that are then not written is taken back (when still empty)
  const auto give_up = [&](const std::string& message) {
    std::error_code rm;
    if (!had_folder) std::filesystem::remove(o.out, rm);
    return fail(message);
  };
  io::LoadedShape loaded;
  try {
    loaded = io::parse_text_grid(kDemoShape, "mit.txt (built in)");
  } catch (const io::ShapeFileError& e) {
    return give_up(e.what());
  }
  world::Params p;
  p.robots = 30;
  p.seed = o.seed;
  const world::Scenario sc = sim::shape_scenario(loaded.shape, p);
  world::World w = sim::make_world(sc);
  const experiments::Summary s = experiments::run(sc, w);
  const nlohmann::json j = io::summary_to_json(s, "MIT logo (Fig. 7)");
  const std::string final_path = (std::filesystem::path(o.out) / "final.txt").string();
  const std::string json_path = (std::filesystem::path(o.out) / "summary.json").string();
  // the files are staged, the report printed, and the files kept only when it arrived
  std::string why;
  try {
    output::Transaction outputs;
    output::write_file_atomic(final_path, io::to_text_grid(w.structure_cells()));
    output::write_file_atomic(json_path, j.dump(2) + "\n");
    std::cout << "swarmbuild demo: 30 robots with communicative blocks build the MIT logo (paper Fig. 7)\n\n"
              << render::terminal_frame(sc, w, false) << "\n"
              << j.dump(2) << "\n\nwrote " << final_path << " and " << json_path << "\n";
    if (output::flush_stdout(why)) outputs.commit();
  } catch (const output::OutputError& e) {
    return give_up(e.what());
  }
  // (the staged files are gone by now, and the folder with them)
  if (!why.empty()) {
    // said once, here: what stdio still holds for it is dropped
    std::cout.clear();
    std::clearerr(stdout);
    (void)std::freopen("/dev/null", "w", stdout);
    return give_up("standard output: cannot write: " + why);
  }
  return s.completed ? 0 : 1;
}

int command_shape_check(const std::string& file) {
  TargetOrError t = load_target(file, 1);
  if (!t.problems.empty()) {
    for (const std::string& p : t.problems) (void)fail(p);
    return 2;
  }
  std::printf("valid: %lld cells\n", static_cast<long long>(t.shape.size()));
  return 0;
}

namespace {

/// "a number", "true or false"...: a parameter's kind as `params` and `algorithms` say it.
const char* kind_text(world::ParamKind k) {
  switch (k) {
    case world::ParamKind::integer:
      return "integer";
    case world::ParamKind::unsigned_integer:
      return "non-negative integer";
    case world::ParamKind::real:
      return "number";
    case world::ParamKind::boolean:
      return "true or false";
    case world::ParamKind::text:
      return "text";
  }
  return "?";
}

/// "hesitant.p": an algorithm parameter's full name.
std::string full_name(const algorithms::Algorithm& a, const world::ParamInfo& info) {
  return fmt::format("{}.{}", a.name(), info.name);
}

}  // namespace

int command_algorithms() {
  std::size_t width = 0;
  for (const algorithms::Algorithm* a : algorithms::all_algorithms()) width = std::max(width, a->name().size());
  for (const algorithms::Algorithm* a : algorithms::all_algorithms()) {
    std::printf("%-*s  %s\n", static_cast<int>(width), std::string(a->name()).c_str(),
                std::string(a->description()).c_str());
    // the parameters it declares, one line each, under it
    for (const world::ParamInfo& info : a->parameters())
      std::fputs(fmt::format("{:{}}  --param {}=V  {}, default {}{}{}: {}\n", "", width, full_name(*a, info),
                             kind_text(info.kind), info.default_text,
                             info.ranged() ? fmt::format(", range {}", info.range_text()) : std::string(),
                             info.unit.empty() ? std::string() : fmt::format(" {}", info.unit), info.help)
                     .c_str(),
                 stdout);
  }
  return 0;
}

std::string algorithm_params_markdown(const algorithms::Algorithm& a) {
  std::string out = "| option | TOML / JSON key | default | range | unit | what it is |\n|---|---|---|---|---|---|\n";
  for (const world::ParamInfo& p : a.parameters())
    out += fmt::format("| `--param {}=V` | `{}` in `[params.{}]` | {} | {} | {} | {} |\n", full_name(a, p), p.name,
                       a.name(), p.default_text, p.range_text(), p.unit, p.help);
  return out;
}

std::string params_markdown() {
  std::string out = "| option | TOML / JSON key | default | range | unit | what it is |\n|---|---|---|---|---|---|\n";
  for (const world::ParamInfo& p : world::param_table()) {
    const std::string range = p.range_text();
    out +=
        fmt::format("| `{}` | `{}` | {} | {} | {} | {} |\n", p.option(), p.name, p.default_text, range, p.unit, p.help);
  }
  return out;
}

std::string results_markdown() {
  std::string out = "| key | type | meaning |\n|---|---|---|\n";
  for (const experiments::ResultInfo& r : experiments::result_table())
    out += fmt::format("| `{}` | {} | {} |\n", r.name, r.type, r.help);
  return out;
}

int command_params(bool markdown, bool results, const std::string& algorithm) {
  if (!algorithm.empty()) {
    const algorithms::Algorithm& a = algorithms::algorithm_named(algorithm);
    if (a.parameters().empty()) {
      std::printf("%s declares no parameters of its own\n", std::string(a.name()).c_str());
      return 0;
    }
    if (markdown) {
      std::fputs(algorithm_params_markdown(a).c_str(), stdout);
      return 0;
    }
    for (const world::ParamInfo& p : a.parameters())
      std::fputs(fmt::format("{:<18} default {}{}{} ({})\n    {}\n", fmt::format("--param {}=V", full_name(a, p)),
                             p.default_text, p.ranged() ? fmt::format(" [{}]", p.range_text()) : std::string(),
                             p.unit.empty() ? std::string() : fmt::format(" {}", p.unit), kind_text(p.kind), p.help)
                     .c_str(),
                 stdout);
    return 0;
  }
  if (results) {
    if (markdown) {
      std::fputs(results_markdown().c_str(), stdout);
      return 0;
    }
    for (const experiments::ResultInfo& r : experiments::result_table())
      std::printf("%-24s %-8s %s\n", std::string(r.name).c_str(), std::string(r.type).c_str(),
                  std::string(r.help).c_str());
    return 0;
  }
  if (markdown) {
    std::fputs(params_markdown().c_str(), stdout);
    return 0;
  }
  for (const world::ParamInfo& p : world::param_table()) {
    const std::string range = p.ranged() ? " [" + p.range_text() + "]" : "";
    std::printf("%-18s default %s%s%s\n    %s\n", p.option().c_str(), std::string(p.default_text).c_str(),
                range.c_str(), p.unit.empty() ? "" : (" " + std::string(p.unit)).c_str(), std::string(p.help).c_str());
  }
  return 0;
}

}  // namespace swarmbuild::app
