// libFuzzer entry point that runs, not only parses (docs/testing.md, "The run fuzzer"): the input
// draws a small random run — an algorithm, a target (a square, a random valid shape or unbounded
// growth; built or taken apart), any of the run parameters of the table within small bounds
// (faults, repairs, targets that take over, caches, delays, rules) — and runs it in-process with
// every recorder attached (render::check_recordings): the construction invariants after every
// step, the trace replayed frame by frame against the world, its series against the live one,
// the terminal view, the summary, and now and then the pictures. A combination the program
// refuses (sim::combination_problem) is skipped, as `run` would refuse it; a recording that
// disagrees with the world, a crash or a sanitizer report is a bug.
//   build-fuzz/bin/run_fuzz -max_total_time=3600 -rss_limit_mb=4096 -malloc_limit_mb=4096 \
//     build-fuzz/corpus/run fuzz/corpus/run

#include <fuzzer/FuzzedDataProvider.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "swarmbuild/algorithms/registry.hpp"
#include "swarmbuild/render/recording_check.hpp"
#include "swarmbuild/sim/random_shape.hpp"
#include "swarmbuild/sim/scenarios.hpp"
#include "swarmbuild/sim/step.hpp"
#include "swarmbuild/world/params.hpp"

namespace {

using namespace swarmbuild;

/// The largest value drawn for a numeric parameter (its table range caps it too): runs stay
/// small, so that a fuzz input costs milliseconds.
const std::map<std::string, double> kCaps = {{"robots", 12},
                                             {"max_steps", 1500},
                                             {"message_delay", 4},
                                             {"attach_time", 4},
                                             {"pickup_time", 4},
                                             {"entry_radius", 30},
                                             {"entry_margin", 8},
                                             {"caches", 3},
                                             {"give_up_steps", 200},
                                             {"stall_steps", 2000},
                                             {"message_jitter", 4},
                                             {"robot_failure_rate", 1e-3},
                                             {"block_failure_rate", 5e-4},
                                             {"message_loss", 0.6},
                                             {"repair_removers", 1.0}};

/// The values drawn for a text parameter that names one of several choices.
const std::map<std::string, std::vector<std::string>> kChoices = {
    {"approach_path", {"line", "axis_first", "larger_first", "random_manhattan"}},
    {"give_up_rule", {"linear", "fixed", "ahead_blocked"}},
    {"inert_fence", {"passed", "ignored"}},
    {"reenter", {"new_point", "same_point"}},
    {"update_order", {"sequential_random", "synchronous"}},
    {"lose_robots", {"0.5@50", "0.3@10", "1@100"}},
    {"freeze_robots", {"0.2@40", "0.5@5"}},
};

/// A cell of `s` other than the marker, or the marker.
lattice::Cell some_cell(FuzzedDataProvider& in, const shape::Shape& s) {
  const std::vector<lattice::Cell>& cells = s.cells();
  return cells[in.ConsumeIntegralInRange<std::size_t>(0, cells.size() - 1)];
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzedDataProvider in(data, size);
  world::Params p;
  // the algorithm, from the registry
  const auto algorithms = algorithms::all_algorithms();
  p.algorithm = std::string(algorithms[in.ConsumeIntegralInRange<std::size_t>(0, algorithms.size() - 1)]->name());
  // any parameter of the table, within its range and the caps above
  for (const world::ParamInfo& info : world::param_table()) {
    const std::string name(info.name);
    if (name == "algorithm" || name == "replace" || name == "then_shape" || !in.ConsumeBool()) continue;
    std::string problem;
    switch (info.kind) {
      case world::ParamKind::boolean:
        problem = world::set_param(p, name, in.ConsumeBool());
        break;
      case world::ParamKind::text: {
        const auto c = kChoices.find(name);
        if (c == kChoices.end()) continue;
        problem = world::set_param(p, name, c->second[in.ConsumeIntegralInRange<std::size_t>(0, c->second.size() - 1)]);
        break;
      }
      case world::ParamKind::integer:
      case world::ParamKind::unsigned_integer: {
        const auto cap = kCaps.find(name);
        const double hi = std::min(info.highest, cap == kCaps.end() ? 1e6 : cap->second);
        problem = world::set_param(p, name,
                                   in.ConsumeIntegralInRange<std::int64_t>(static_cast<std::int64_t>(info.lowest),
                                                                           static_cast<std::int64_t>(hi)));
        break;
      }
      case world::ParamKind::real: {
        const auto cap = kCaps.find(name);
        const double hi = std::min(info.highest, cap == kCaps.end() ? 1e3 : cap->second);
        problem = world::set_param(p, name, in.ConsumeFloatingPointInRange<double>(info.lowest, hi));
        break;
      }
    }
    (void)problem;  // a value the table refuses leaves the default
  }
  // every run is bounded
  if (p.max_steps <= 0 || p.max_steps > 1500) p.max_steps = 1500;
  // the target
  world::Rng rng(in.ConsumeIntegral<std::uint64_t>());
  const int kind = in.ConsumeIntegralInRange<int>(0, 2);
  sim::TargetSpec t;
  shape::Shape target = shape::Shape::unbounded();
  if (kind == 0) {
    t.square = in.ConsumeIntegralInRange<int>(1, 9);
  } else if (kind == 1) {
    t.shape = "fuzz.txt";
    target = sim::random_shape(rng, in.ConsumeIntegralInRange<int>(1, 60));
  } else {
    t.blocks = in.ConsumeIntegralInRange<std::int64_t>(1, 60);
  }
  const bool apart = kind != 2 && in.ConsumeBool();
  // repairs and targets that take over, at cells and steps of their own
  const shape::Shape first = kind == 0 ? sim::square_scenario(t.square, p).target : target;
  if (kind != 2 && in.ConsumeBool()) {
    const lattice::Cell c = some_cell(in, first);
    p.replace =
        std::to_string(c.x) + "," + std::to_string(c.y) + "@" + std::to_string(in.ConsumeIntegralInRange<int>(0, 600));
  }
  std::vector<std::pair<shape::Shape, std::int64_t>> later;
  if (kind != 2 && in.ConsumeBool()) {
    for (int i = in.ConsumeIntegralInRange<int>(1, 2); i > 0; --i) {
      // every target's marker is the origin (Shape::marker), as a then_shape's must be
      shape::Shape s = sim::random_shape(rng, in.ConsumeIntegralInRange<int>(1, 50));
      later.emplace_back(std::move(s), in.ConsumeIntegralInRange<int>(0, 800));
      p.then_shape +=
          std::string(p.then_shape.empty() ? "" : ";") + "fuzz-later.txt@" + std::to_string(later.back().second);
    }
  }
  // what `run` and `disassemble` refuse is not run
  if (!(apart ? sim::disassembly_problem(t, p) : sim::combination_problem(t, p)).empty()) return 0;
  world::Scenario sc = kind == 0   ? sim::square_scenario(t.square, p)
                       : kind == 1 ? sim::shape_scenario(target, p)
                                   : sim::unbounded_scenario(t.blocks, p);
  sc.disassemble = apart;
  for (auto& [s, step] : later) sc = sim::then_shape_scenario(std::move(sc), std::move(s), step);
  if (!sim::workspace_problem(sc).empty()) return 0;
  // now and then the pictures too, into a folder of the fuzzer's own
  render::RecordingCheck check;
  const bool pictures = in.ConsumeIntegralInRange<int>(0, 15) == 0;
  std::filesystem::path dir;
  if (pictures) {
    dir = std::filesystem::temp_directory_path() / ("swarmbuild-run-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    check.folder = dir.string();
    check.panel = check.html = check.snapshots = true;
  }
  render::RecordingResult r;
  try {
    r = render::check_recordings(sc, check);
  } catch (const std::invalid_argument&) {
    return 0;  // a world that cannot be built, as make_world says
  }
  if (pictures) std::filesystem::remove_all(dir);
  if (!r.problems.empty()) {
    std::fprintf(stderr, "run_fuzz: %s, %d robots, seed %llu, %s: %zu problems, first: %s\nrun_fuzz: target %s, %s\n",
                 p.algorithm.c_str(), p.robots, static_cast<unsigned long long>(p.seed),
                 apart ? "disassembly" : "build", r.problems.size(), r.problems.front().c_str(),
                 kind == 0   ? ("square " + std::to_string(t.square)).c_str()
                 : kind == 1 ? ("a random shape of " + std::to_string(target.size()) + " cells").c_str()
                             : ("unbounded, " + std::to_string(t.blocks) + " blocks").c_str(),
                 world::canonical_text(p).c_str());
    std::abort();
  }
  return 0;
}
