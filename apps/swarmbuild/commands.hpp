#pragma once
// The CLI's commands. Each returns the process exit status: 0 done, 2 bad input.

#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>

#include "commands_render.hpp"
#include "swarmbuild/world/scenario.hpp"

namespace swarmbuild::app {

inline constexpr const char* kVersion = "0.1.0";

struct RunOptions {
  std::string shape_file;
  int square = 0;
  std::int64_t blocks = 0;
  std::string algorithm = "communicative";
  /// The run parameters, bound to their options directly (the algorithm from `algorithm`).
  world::Params params;
  std::string json_file;
  std::string final_file;
  bool watch = false;
  double watch_fps = 30.0;
  bool quiet = false;
  render::RenderOptions render;
};

struct DemoOptions {
  std::string out = "swarmbuild-demo";
  std::uint64_t seed = 1;
};

void add_run_options(CLI::App& run, RunOptions& o);
int command_run(const RunOptions& o);
int command_demo(const DemoOptions& o);
int command_shape_check(const std::string& file);

}  // namespace swarmbuild::app
