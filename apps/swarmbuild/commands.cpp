#include "commands.hpp"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <vector>

#include "demo_shape.hpp"
#include "swarmbuild/experiments/run.hpp"
#include "swarmbuild/io/files.hpp"
#include "swarmbuild/io/shape_file.hpp"
#include "swarmbuild/io/summary_json.hpp"
#include "swarmbuild/render/terminal.hpp"
#include "swarmbuild/sim/scenarios.hpp"
#include "swarmbuild/sim/step.hpp"

namespace swarmbuild::app {

namespace {

/// Bad input: one line on stderr beginning "error:", exit status 2.
int fail(const std::string& message) {
  std::fprintf(stderr, "error: %s\n", message.c_str());
  return 2;
}

/// A target read from a file, refused with every problem when it is not buildable.
struct TargetOrError {
  shape::Shape shape;
  std::string name;
  std::vector<std::string> problems;
};

TargetOrError load_target(const std::string& file) {
  TargetOrError t;
  t.name = file;
  try {
    io::LoadedShape loaded = io::load_shape_file(file);
    t.problems = io::check_shape(loaded);
    t.shape = std::move(loaded.shape);
  } catch (const io::ShapeFileError& e) {
    t.problems.emplace_back(e.what());
  }
  return t;
}

/// The scenario the options describe, or a message saying what is wrong with them.
bool build_scenario(const RunOptions& o, world::Scenario& sc, std::string& name, std::string& error) {
  world::Params p = o.params;
  if (!world::parse_algorithm(o.algorithm, p.algorithm)) {
    error = "--algorithm: must be 'communicative' or 'inert', not '" + o.algorithm + "'";
    return false;
  }
  const int given = (o.shape_file.empty() ? 0 : 1) + (o.square > 0 ? 1 : 0) + (o.blocks > 0 ? 1 : 0);
  if (given != 1) {
    error = "run: give exactly one of --shape FILE, --square N or --blocks N";
    return false;
  }
  if (o.blocks > 0) {
    if (p.caches > 0) {
      error = "--caches: caches need a finite target (--shape or --square); unbounded growth (--blocks) would engulf them";
      return false;
    }
    sc = sim::unbounded_scenario(o.blocks, p);
    name = "unbounded, " + std::to_string(o.blocks) + " blocks";
    return true;
  }
  if (o.square > 0) {
    sc = sim::square_scenario(o.square, p);
    name = "square " + std::to_string(o.square);
    return true;
  }
  if (p.algorithm == world::Algorithm::inert) {
    error = "--algorithm inert: inert blocks cannot build a user-specified shape (paper §4.1); use --blocks N for an "
            "unbounded sheet or --square N for the fenced square, or --algorithm communicative";
    return false;
  }
  TargetOrError t = load_target(o.shape_file);
  if (!t.problems.empty()) {
    error = t.problems.front();
    // one line: the first problem, and how many more `shape check` would list
    if (t.problems.size() > 1)
      error += " (and " + std::to_string(t.problems.size() - 1) + " more problems: swarmbuild shape check " + o.shape_file + ")";
    return false;
  }
  sc = sim::shape_scenario(std::move(t.shape), p);
  name = t.name;
  return true;
}

}  // namespace

void add_run_options(CLI::App& run, RunOptions& o) {
  run.add_option("--shape", o.shape_file, "Target shape file (text grid, rectangles or PNG; docs/shape-files.md)");
  run.add_option("--square", o.square, "An N x N square target, marker at its centre (fenced square for inert blocks)")
      ->check(CLI::Range(1, 4096));
  run.add_option("--blocks", o.blocks, "Unbounded growth until N blocks (marker included) are placed")
      ->check(CLI::Range(std::int64_t{1}, std::int64_t{10'000'000}));
  run.add_option("--algorithm", o.algorithm, "communicative (Algorithm 2) or inert (Algorithm 1)")->capture_default_str();
  run.add_option("--robots", o.params.robots, "Number of robots")->check(CLI::Range(1, 100'000))->capture_default_str();
  run.add_option("--seed", o.params.seed, "Random seed")->capture_default_str();
  run.add_option("--max-steps", o.params.max_steps, "Stop unfinished after this many steps (default: a bound from the target size)")
      ->check(CLI::Range(std::int64_t{1}, std::int64_t{1'000'000'000'000}));
  run.add_option("--message-delay", o.params.message_delay, "Steps per block-to-block hop; 0 is instantaneous")
      ->check(CLI::Range(0, 100'000))
      ->capture_default_str();
  run.add_option("--caches", o.params.caches, "Caches placed at random in the workspace (0: robots enter from a circle, L = 0)")
      ->check(CLI::Range(0, 10'000))
      ->capture_default_str();
  run.add_option("--attach-time", o.params.attach_time, "A: steps to attach a block")->check(CLI::Range(1, 100'000))->capture_default_str();
  run.add_option("--pickup-time", o.params.pickup_time, "Steps to pick a block up at a cache")->check(CLI::Range(0, 100'000))->capture_default_str();
  run.add_option("--entry-radius", o.params.entry_radius, "Radius of the entry circle (0: a margin beyond the target)")
      ->check(CLI::Range(0.0, 100'000.0));
  run.add_option("--give-up-steps", o.params.give_up_steps,
                 "A robot stuck k steps leaves with probability min(1, k/this) each step; 0 never gives up")
      ->check(CLI::Range(0.0, 1e12))
      ->capture_default_str();
  run.add_option("--stall-steps", o.params.stall_steps, "Report the run stuck after this many steps without an attachment")
      ->check(CLI::Range(std::int64_t{1}, std::int64_t{1'000'000'000'000}))
      ->capture_default_str();
  run.add_option("--json", o.json_file, "Write the summary as JSON to FILE, or '-' for standard output");
  run.add_option("--final", o.final_file, "Write the final structure as a text grid ('M' at the marker)");
  run.add_flag("--watch", o.watch, "Animate the run in the terminal");
  run.add_option("--watch-fps", o.watch_fps, "Frames a second for --watch")->check(CLI::Range(1.0, 1000.0))->capture_default_str();
  run.add_flag("--quiet", o.quiet, "Print nothing but what --json asks for");
  add_render_options(run, o.render);
  run.add_flag("--literal-rules", o.params.literal_rules,
               "Communicative blocks exactly as the paper states them (whole rows; fails on many compound shapes)");
}

int command_run(const RunOptions& o) {
  world::Scenario sc;
  std::string name;
  std::string error;
  if (!build_scenario(o, sc, name, error)) return fail(error);
  // outputs must be writable before a long run starts
  try {
    render::check_outputs(o.render, sc.params.algorithm == world::Algorithm::communicative);
    if (!o.json_file.empty()) io::check_writable(o.json_file);
    if (!o.final_file.empty()) io::check_writable(o.final_file);
  } catch (const io::OutputError& e) {
    return fail(e.what());
  }
  world::World w = sim::make_world(sc);
  std::FILE* watch_out = o.json_file == "-" ? stderr : stdout;
  render::TerminalWatch watch(watch_out, o.watch_fps, ::isatty(::fileno(watch_out)) != 0);
  std::vector<sim::Observer*> observers;
  if (o.watch) observers.push_back(&watch);
  render::TraceRecorder recorder;
  if (o.render.any()) observers.push_back(&recorder);
  const auto start = std::chrono::steady_clock::now();
  const experiments::Summary s = experiments::run(sc, w, observers);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  nlohmann::json j = io::summary_to_json(s, name);
  j["wall_seconds"] = seconds;
  try {
    if (!o.final_file.empty()) io::write_file_atomic(o.final_file, io::to_text_grid(w.block_cells()));
    if (!o.json_file.empty()) io::write_file_atomic(o.json_file, j.dump(2) + "\n");
    if (o.render.any()) render::write_outputs(recorder.finish(name, j), o.render, o.quiet);
  } catch (const io::OutputError& e) {
    return fail(e.what());
  }
  if (!o.quiet && o.json_file != "-") {
    std::printf("%s: %s after %lld steps, %lld of %lld blocks, %d robots, %s blocks%s\n", name.c_str(),
                s.completed ? "completed" : (s.stuck ? "stuck" : "stopped at the step bound"),
                static_cast<long long>(s.steps), static_cast<long long>(s.structure_blocks),
                static_cast<long long>(s.target_blocks), s.params.robots, world::to_string(s.params.algorithm),
                s.stuck ? (" (" + s.stuck_reason + ")").c_str() : "");
  }
  return 0;
}

int command_demo(const DemoOptions& o) {
  // the MIT logo of Fig. 7, built by 30 robots with communicative blocks
  std::error_code ec;
  std::filesystem::create_directories(o.out, ec);
  if (ec) return fail(o.out + ": cannot create folder: " + ec.message());
  io::LoadedShape loaded;
  try {
    loaded = io::parse_text_grid(kDemoShape, "mit.txt (built in)");
  } catch (const io::ShapeFileError& e) {
    return fail(e.what());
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
  try {
    io::write_file_atomic(final_path, io::to_text_grid(w.block_cells()));
    io::write_file_atomic(json_path, j.dump(2) + "\n");
  } catch (const io::OutputError& e) {
    return fail(e.what());
  }
  std::cout << "swarmbuild demo: 30 robots with communicative blocks build the MIT logo (paper Fig. 7)\n\n"
            << render::terminal_frame(sc, w, false) << "\n"
            << j.dump(2) << "\n\nwrote " << final_path << " and " << json_path << "\n";
  return s.completed ? 0 : 1;
}

int command_shape_check(const std::string& file) {
  TargetOrError t = load_target(file);
  if (!t.problems.empty()) {
    for (const std::string& p : t.problems) std::fprintf(stderr, "error: %s\n", p.c_str());
    return 2;
  }
  std::printf("valid: %lld cells\n", static_cast<long long>(t.shape.size()));
  return 0;
}

}  // namespace swarmbuild::app
