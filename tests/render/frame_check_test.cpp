// trace_mismatches() finds what a picture would get wrong: a block drawn at the wrong cell, a
// removal missed, a target that took over drawn as the old one, a robot, a side state or a
// counter recorded otherwise than the world held it. And a run of each feature that removes
// blocks records its frames truly (the bug of the trace recorder that counted the blocks in the
// structure where it needed those ever placed: wrong cells, a heap overflow with silent blocks).

#include <gtest/gtest.h>

#include "swarmbuild/experiments/run.hpp"
#include "swarmbuild/io/shape_file.hpp"
#include "swarmbuild/render/frame_check.hpp"
#include "swarmbuild/render/recording_check.hpp"
#include "swarmbuild/render/trace_recorder.hpp"
#include "swarmbuild/sim/scenarios.hpp"
#include "swarmbuild/sim/step.hpp"

namespace swarmbuild {
namespace {

struct Taped {
  render::Trace trace;
  std::vector<render::WorldFrame> truth;
};

Taped tape(const world::Scenario& sc) {
  world::World w = sim::make_world(sc);
  render::TraceRecorder recorder;
  render::FrameTape truth;
  sim::Observer* observers[] = {&recorder, &truth};
  (void)experiments::run(sc, w, observers);
  return {render::decode_trace(render::encode_trace(recorder.finish("t", nlohmann::json::object()))), truth.frames()};
}

world::Scenario replaced_square() {
  world::Params p;
  p.robots = 10;
  p.seed = 4;
  p.replace = "1,1@100";
  return sim::square_scenario(7, p);
}

TEST(FrameCheck, AgreesWithATrueTraceOfARepair) {
  const Taped t = tape(replaced_square());
  ASSERT_TRUE(t.trace.has_removals);
  EXPECT_EQ(render::trace_mismatches(t.trace, t.truth), std::vector<std::string>{});
}

TEST(FrameCheck, NamesTheFrameOfABlockDrawnAtTheWrongCell) {
  Taped t = tape(replaced_square());
  // the last block placed, shifted a cell east
  render::BlockEvent& b = t.trace.blocks.back();
  ++b.cell.x;
  const std::vector<std::string> m = render::trace_mismatches(t.trace, t.truth);
  ASSERT_FALSE(m.empty());
  EXPECT_NE(m.front().find("frame " + std::to_string(b.frame)), std::string::npos) << m.front();
}

TEST(FrameCheck, NamesARemovalTheTraceMissed) {
  Taped t = tape(replaced_square());
  for (render::BlockEvent& b : t.trace.blocks)
    if (b.removed >= 0) {
      b.removed = -1;
      break;
    }
  EXPECT_FALSE(render::trace_mismatches(t.trace, t.truth).empty());
}

TEST(FrameCheck, NamesATargetThatTookOverButIsDrawnAsTheOldOne) {
  world::Params p;
  p.robots = 10;
  p.seed = 2;
  p.then_shape = "bar.txt@100";
  const shape::Shape bar = io::parse_text_grid("#######\n###M###\n#######\n", "bar.txt").shape;
  const world::Scenario sc = sim::then_shape_scenario(sim::square_scenario(7, p), bar, 100);
  Taped t = tape(sc);
  ASSERT_EQ(t.trace.retargets.size(), 1U);
  EXPECT_EQ(t.trace.retargets.front().frame, 101);
  EXPECT_EQ(t.trace.goal_at(100), 49);
  EXPECT_EQ(t.trace.goal_at(101), 21);
  EXPECT_EQ(render::trace_mismatches(t.trace, t.truth), std::vector<std::string>{});
  t.trace.retargets.clear();
  const std::vector<std::string> m = render::trace_mismatches(t.trace, t.truth);
  ASSERT_FALSE(m.empty());
  EXPECT_NE(m.front().find("frame 101"), std::string::npos) << m.front();
}

TEST(FrameCheck, NamesARobotAndACounterRecordedWrong) {
  Taped t = tape(replaced_square());
  t.trace.give_ups[5] += 1;
  EXPECT_FALSE(render::trace_mismatches(t.trace, t.truth).empty());
  Taped u = tape(replaced_square());
  u.truth[3].robots[0].carrying = !u.truth[3].robots[0].carrying;
  const std::vector<std::string> m = render::trace_mismatches(u.trace, u.truth);
  ASSERT_FALSE(m.empty());
  EXPECT_NE(m.front().find("frame 3: robot 0"), std::string::npos) << m.front();
}

TEST(FrameCheck, SilentBlocksAndTheirRepairsRecordTrulyUnderEveryRecorder) {
  // the first report of the issue: silent blocks with --trace crashed (block ids past the count)
  for (const std::uint64_t seed : {1ULL, 2ULL, 3ULL}) {
    world::Params p;
    p.robots = 10;
    p.seed = seed;
    p.block_failure_rate = 3e-5;
    p.max_steps = 6000;
    const render::RecordingResult r = render::check_recordings(sim::square_scenario(15, p));
    EXPECT_GT(r.summary.blocks_failed, 0) << "seed " << seed;
    for (const std::string& m : r.problems) ADD_FAILURE() << "seed " << seed << ": " << m;
  }
}

}  // namespace
}  // namespace swarmbuild
