#pragma once
// The CLI's commands. Each returns the process exit status: 0 done, 2 bad input.

#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>

#include "commands_render.hpp"

namespace swarmbuild::app {

inline constexpr const char* kVersion = "0.1.0";

struct RunOptions {
  std::string shape_file;
  int square = 0;
  std::int64_t blocks = 0;
  std::string algorithm = "communicative";
  int robots = 10;
  std::uint64_t seed = 1;
  std::int64_t max_steps = 0;
  int message_delay = 1;
  int caches = 0;
  int attach_time = 1;
  int pickup_time = 1;
  double entry_radius = 0.0;
  double give_up_steps = 50.0;
  std::int64_t stall_steps = 12000;
  std::string json_file;
  std::string final_file;
  bool watch = false;
  double watch_fps = 30.0;
  bool quiet = false;
  bool literal_rules = false;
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
