// Every recorder with every feature that changes the structure or the robots (issue: "every
// recording true, every combination tested"). Each run has every recorder attached at once —
// the trace (through its file bytes, replayed frame by frame against the world), the series
// (live against the trace's), the terminal view, the final grid, the summary, and in the
// singles the snapshots, panel, HTML replay and video — so one run covers each recorder with
// its features; all pairs of features run the same way, on both algorithms where they apply.
// sim::combination_problem() decides which pairs a run may hold: the refused ones are checked
// to be refused with a reason. The sanitizer stage runs this file too.

#include <gtest/gtest.h>

#include <filesystem>
#include <functional>

#include "support/test_support.hpp"
#include "swarmbuild/io/shape_file.hpp"
#include "swarmbuild/render/recording_check.hpp"
#include "swarmbuild/sim/scenarios.hpp"

namespace swarmbuild {
namespace {

/// A feature: its name, what it sets, and whether it needs communicative blocks.
struct Feature {
  const char* name;
  std::function<void(world::Params&, sim::TargetSpec&)> set;
};

const shape::Shape& bar() {
  static const shape::Shape s = io::parse_text_grid("#########\n####M####\n#########\n", "bar.txt").shape;
  return s;
}
const shape::Shape& cross() {
  static const shape::Shape s = io::parse_text_grid("..#..\n..#..\n##M##\n..#..\n..#..\n", "cross.txt").shape;
  return s;
}

const std::vector<Feature>& features() {
  static const std::vector<Feature> f = {
      {"disassemble", [](world::Params&, sim::TargetSpec&) {}},
      {"replace", [](world::Params& p, sim::TargetSpec&) { p.replace = "2,1@120;-1,-2@200"; }},
      {"block_failure_rate", [](world::Params& p, sim::TargetSpec&) { p.block_failure_rate = 2e-4; }},
      {"then_shape", [](world::Params& p, sim::TargetSpec&) { p.then_shape = "bar.txt@150"; }},
      {"then_shape_chain", [](world::Params& p, sim::TargetSpec&) { p.then_shape = "bar.txt@120;cross.txt@400"; }},
      {"lose_robots", [](world::Params& p, sim::TargetSpec&) { p.lose_robots = "0.5@80"; }},
      {"freeze_robots", [](world::Params& p, sim::TargetSpec&) { p.freeze_robots = "0.2@60"; }},
      {"robot_failure_rate", [](world::Params& p, sim::TargetSpec&) { p.robot_failure_rate = 2e-4; }},
      {"message_faults",
       [](world::Params& p, sim::TargetSpec&) {
         p.message_loss = 0.2;
         p.message_jitter = 2;
       }},
      {"caches", [](world::Params& p, sim::TargetSpec&) { p.caches = 2; }},
      {"scale", [](world::Params&, sim::TargetSpec& t) { t.scale = 2; }},
  };
  return f;
}

bool is_disassembly(const std::vector<const Feature*>& fs) {
  for (const Feature* f : fs)
    if (std::string(f->name) == "disassemble") return true;
  return false;
}

/// The scenario of `fs` on `algorithm`, or the reason the combination is refused.
std::string build(const std::vector<const Feature*>& fs, const std::string& algorithm, std::uint64_t seed,
                  world::Scenario& sc) {
  world::Params p;
  p.algorithm = algorithm;
  p.robots = 8;
  p.seed = seed;
  p.max_steps = 1500;
  p.stall_steps = 600;
  sim::TargetSpec t;
  t.square = 7;
  for (const Feature* f : fs) f->set(p, t);
  const bool apart = is_disassembly(fs);
  if (t.scale > 1) {
    // a shape file magnified: the cross, twice (inert blocks cannot build a shape: then the
    // square, magnified as the CLI refuses --scale without --shape)
    t.square = 0;
    t.shape = "cross.txt";
  }
  if (std::string why = apart ? sim::disassembly_problem(t, p) : sim::combination_problem(t, p); !why.empty())
    return why;
  if (t.scale > 1) {
    io::LoadedShape s;
    s.shape = cross();
    sc = sim::shape_scenario(io::scale_shape(s, t.scale).shape, p);
  } else {
    sc = sim::square_scenario(t.square, p);
  }
  sc.disassemble = apart;
  // the targets that take over, as the CLI adds them
  if (p.then_shape == "bar.txt@150") sc = sim::then_shape_scenario(std::move(sc), bar(), 150);
  if (p.then_shape == "bar.txt@120;cross.txt@400") {
    sc = sim::then_shape_scenario(std::move(sc), bar(), 120);
    sc = sim::then_shape_scenario(std::move(sc), cross(), 400);
  }
  return sim::workspace_problem(sc);
}

std::string describe(const std::vector<const Feature*>& fs, const std::string& algorithm) {
  std::string out = algorithm;
  for (const Feature* f : fs) out += std::string(" + ") + f->name;
  return out;
}

void expect_true_recordings(const std::vector<const Feature*>& fs, const std::string& algorithm, bool pictures,
                            int& ran, int& refused, std::uint64_t seed = 5) {
  world::Scenario sc;
  const std::string what = describe(fs, algorithm) + " (seed " + std::to_string(seed) + ")";
  if (const std::string why = build(fs, algorithm, seed, sc); !why.empty()) {
    // a refused combination says why, in words
    EXPECT_GT(why.size(), 10U) << what;
    ++refused;
    return;
  }
  render::RecordingCheck check;
  testing::TempDir dir;
  if (pictures) {
    check.folder = dir.path().string();
    check.snapshots = check.panel = check.html = check.video = true;
  }
  const render::RecordingResult r = render::check_recordings(sc, check);
  ++ran;
  EXPECT_GT(r.summary.steps, 0) << what;
  for (const std::string& p : r.problems) ADD_FAILURE() << what << ": " << p;
}

TEST(RecordingCombinations, EveryRecorderAgreesWithTheWorldUnderEachFeature) {
  int ran = 0, refused = 0;
  for (const char* algorithm : {"communicative", "inert"}) {
    // a plain build first, then each feature
    expect_true_recordings({}, algorithm, true, ran, refused);
    for (const Feature& f : features()) expect_true_recordings({&f}, algorithm, true, ran, refused);
  }
  std::printf("[ measure ] single features: %d runs checked, %d combinations refused with a reason\n", ran, refused);
  EXPECT_GE(ran, 16);
}

TEST(RecordingCombinations, EveryRecorderAgreesWithTheWorldUnderEveryPairOfFeatures) {
  int ran = 0, refused = 0;
  const std::vector<Feature>& fs = features();
  for (const char* algorithm : {"communicative", "inert"})
    for (std::size_t i = 0; i < fs.size(); ++i)
      for (std::size_t j = i + 1; j < fs.size(); ++j)
        for (const std::uint64_t seed : {5ULL, 6ULL, 7ULL})
          expect_true_recordings({&fs[i], &fs[j]}, algorithm, false, ran, refused, seed);
  std::printf("[ measure ] pairs of features: %d runs checked, %d combinations refused with a reason\n", ran, refused);
  EXPECT_GE(ran, 180);
}

}  // namespace
}  // namespace swarmbuild
