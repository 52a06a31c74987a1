#pragma once
// The experiment commands: `reproduce` (every figure and table of §6) and `sweep` (a
// researcher's own grid from a TOML file). Each returns the exit status: 0 done, 1 the data
// were written but a figure could not be drawn, 2 bad input.

#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>

namespace swarmbuild::app {

struct ReproduceCliOptions {
  std::string out;
  int runs = 100;
  int threads = 0;
  bool resume = false;
  bool quiet = false;
  bool no_plots = false;
  std::uint64_t seed = 1;
  std::int64_t dn_max_blocks = 2000;
  double dn_radius = 1e6;
  std::string dn_approach = "line";
  int dn_approach_runs = 20;
  std::int64_t large_n_max_blocks = 20000;
  std::int64_t large_n_inert_max_blocks = 4000;
  int large_n_runs = 10;
  double give_up_steps = 50.0;
};

struct SweepCliOptions {
  std::string config;
  std::string out;
  int threads = 0;
  bool resume = false;
  bool quiet = false;
};

void add_reproduce_options(CLI::App& cmd, ReproduceCliOptions& o);
void add_sweep_options(CLI::App& cmd, SweepCliOptions& o);
int command_reproduce(const ReproduceCliOptions& o);
int command_sweep(const SweepCliOptions& o);

}  // namespace swarmbuild::app
