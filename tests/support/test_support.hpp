#pragma once
// Shared test helpers: running a scenario under the invariant checker.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "swarmbuild/experiments/invariants.hpp"
#include "swarmbuild/experiments/run.hpp"
#include "swarmbuild/sim/scenarios.hpp"
#include "swarmbuild/sim/step.hpp"

namespace swarmbuild::testing {

/// The outcome of a checked run.
struct CheckedRun {
  experiments::Summary summary;
  std::vector<std::string> violations;
  world::World world;
};

/// Runs `sc` to its end with the invariants checked at every attachment and, every
/// `full_every` steps, over the whole structure.
CheckedRun run_checked(const world::Scenario& sc, std::int64_t full_every = 0);

/// A text description of a target for failure messages (the shape as a text grid).
std::string describe(const world::Scenario& sc);

/// An integer from the environment, or `fallback` (lets a developer run a test harder).
int env_int(const char* name, int fallback);

/// How the combination checks treat a repair's parameters `p` (block failures or replacements;
/// its algorithm is set here): "" when they are refused for inert blocks with a reason naming
/// communicative blocks, refused on an unbounded target and in a disassembly, and accepted for
/// communicative blocks on an 11 x 11 square; else what went wrong.
std::string repair_combination_mistake(world::Params p);

}  // namespace swarmbuild::testing

namespace swarmbuild::testing {

/// A world holding only the marker, with no robots, for driving the block protocol by hand.
world::World bare_world(const world::Scenario& sc);

/// Attaches a block at `c` as the world would (no rule checked) and runs the blocks' part.
world::BlockId place(const world::Scenario& sc, world::World& w, lattice::Cell c);

/// Advances the clock one step and delivers the messages due; returns how many were delivered.
std::int64_t deliver_one_step(const world::Scenario& sc, world::World& w);

/// Delivers messages step by step until none is in flight; returns the steps taken.
int deliver_until_idle(const world::Scenario& sc, world::World& w, int max_steps = 100000);

/// The state of side `d` of the block at `c`.
world::SideState side(const world::World& w, lattice::Cell c, lattice::Dir d);

}  // namespace swarmbuild::testing

namespace swarmbuild::testing {

/// The whole content of a file ("" when it cannot be read).
std::string read_file(const std::filesystem::path& p);

/// What a shell command did: its exit status (-1 if it did not exit) and what it printed.
struct CommandResult {
  int status = -1;
  std::string out;
  std::string err;
};

/// Runs `command` through the shell, capturing stdout and stderr through files in `scratch`.
CommandResult run_shell(const std::string& command, const std::filesystem::path& scratch);

/// A fresh folder under the system's temporary folder, removed with what it holds on destruction.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  [[nodiscard]] const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace swarmbuild::testing
