// A recorded trace plays back every frame of the run exactly: every robot's cell, phase and
// load, the blocks placed, every block side's state (Fig. 6) and the available-site count
// (Fig. 11), through the compact encoding and back. Corrupt trace bytes are refused.

#include <gtest/gtest.h>

#include <zlib.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <set>

#include "support/test_support.hpp"
#include "swarmbuild/algorithms/communicative.hpp"
#include "swarmbuild/algorithms/inert.hpp"
#include "swarmbuild/experiments/series.hpp"
#include "swarmbuild/io/shape_file.hpp"
#include "swarmbuild/render/trace_player.hpp"
#include "swarmbuild/render/trace_recorder.hpp"
#include "swarmbuild/render/trace_series.hpp"

namespace swarmbuild {
namespace {

using render::Frame;

/// The world as it really was at every frame, read straight from it (the ground truth).
class Truth final : public sim::Observer {
 public:
  void on_start(const world::Scenario& sc, const world::World& w) override { frames.push_back(capture(sc, w)); }
  void on_step(const world::Scenario& sc, const world::World& w) override { frames.push_back(capture(sc, w)); }
  void on_finish(const world::Scenario& sc, const world::World& w) override { frames.back() = capture(sc, w); }
  std::vector<Frame> frames;

 private:
  static Frame capture(const world::Scenario& sc, const world::World& w) {
    Frame f;
    f.step = w.step;
    f.blocks = w.block_count();
    f.robots = render::robot_marks(w);
    if (sc.disassemble) return f;  // no side states or sites to show
    if (sc.params.algorithm == "communicative") {
      for (const auto& s : w.sides) f.sides.push_back({s[0].state, s[1].state, s[2].state, s[3].state});
      f.available_sites = static_cast<std::int32_t>(algorithms::communicative::grantable_sites(sc, w).size());
    } else {
      f.available_sites = static_cast<std::int32_t>(algorithms::inert::permissible_sites(sc, w).size());
    }
    return f;
  }
};

struct Recorded {
  render::Trace trace;
  std::vector<Frame> truth;
  experiments::Summary summary;
};

Recorded record(const world::Scenario& sc) {
  world::World w = sim::make_world(sc);
  render::TraceRecorder recorder;
  Truth truth;
  sim::Observer* observers[] = {&recorder, &truth};
  Recorded r;
  r.summary = experiments::run(sc, w, observers);
  r.trace = recorder.finish("test", nlohmann::json::object());
  r.truth = std::move(truth.frames);
  return r;
}

/// Plays `t` frame by frame and compares each frame with the ground truth.
void expect_replays_exactly(const render::Trace& t, const std::vector<Frame>& truth, const std::string& what) {
  ASSERT_EQ(t.frames, static_cast<std::int64_t>(truth.size())) << what;
  render::TracePlayer player(t);
  for (std::size_t i = 0; i < truth.size(); ++i) {
    player.seek(static_cast<std::int64_t>(i));
    const Frame& got = player.frame();
    const Frame& want = truth[i];
    ASSERT_EQ(got.step, want.step) << what;
    ASSERT_EQ(got.in_structure(), want.blocks) << what << " frame " << i;
    ASSERT_EQ(got.available_sites, want.available_sites) << what << " frame " << i;
    ASSERT_EQ(got.robots.size(), want.robots.size()) << what;
    for (std::size_t r = 0; r < want.robots.size(); ++r) {
      const render::RobotMark& a = got.robots[r];
      const render::RobotMark& b = want.robots[r];
      ASSERT_EQ(a.on_grid, b.on_grid) << what << " frame " << i << " robot " << r;
      ASSERT_EQ(a.phase, b.phase) << what << " frame " << i << " robot " << r;
      ASSERT_EQ(a.carrying, b.carrying) << what << " frame " << i << " robot " << r;
      if (b.on_grid) {
        ASSERT_EQ(a.pos, b.pos) << what << " frame " << i << " robot " << r;
      }
    }
    ASSERT_EQ(got.sides.size(), want.sides.size()) << what << " frame " << i;
    for (std::size_t b = 0; b < want.sides.size(); ++b)
      for (int d = 0; d < 4; ++d)
        ASSERT_EQ(got.sides[b][d], want.sides[b][d]) << what << " frame " << i << " block " << b << " side " << d;
  }
}

world::Params params(const std::string& a, int robots, int delay, std::uint64_t seed) {
  world::Params p;
  p.algorithm = a;
  p.robots = robots;
  p.message_delay = delay;
  p.seed = seed;
  return p;
}

TEST(Trace, ReplaysEveryFrameOfCommunicativeRunsExactlyAtAnyMessageDelay) {
  for (const int delay : {0, 1, 3}) {
    for (const std::uint64_t seed : {1ULL, 7ULL}) {
      const world::Scenario sc = sim::square_scenario(11, params("communicative", 25, delay, seed));
      const Recorded r = record(sc);
      ASSERT_TRUE(r.summary.completed);
      const std::string what = "delay " + std::to_string(delay) + " seed " + std::to_string(seed);
      expect_replays_exactly(r.trace, r.truth, what + " (recorded)");
      expect_replays_exactly(render::decode_trace(render::encode_trace(r.trace)), r.truth, what + " (decoded)");
    }
  }
}

TEST(Trace, ReplaysACompoundShapeWithCachesAndSlowAttachment) {
  const io::LoadedShape mit = io::load_shape_file(std::string(SWARMBUILD_SOURCE_DIR) + "/examples/shapes/mit.txt");
  world::Params p = params("communicative", 30, 2, 5);
  p.caches = 3;
  p.attach_time = 3;
  const world::Scenario sc = sim::shape_scenario(mit.shape, p);
  const Recorded r = record(sc);
  ASSERT_TRUE(r.summary.completed);
  EXPECT_FALSE(r.trace.caches.empty());
  expect_replays_exactly(render::decode_trace(render::encode_trace(r.trace)), r.truth, "MIT with caches");
}

TEST(Trace, ReplaysInertBlocksInAFencedSquareAndUnboundedGrowth) {
  const Recorded fenced = record(sim::square_scenario(9, params("inert", 10, 1, 3)));
  EXPECT_FALSE(fenced.trace.has_sides);
  expect_replays_exactly(render::decode_trace(render::encode_trace(fenced.trace)), fenced.truth, "inert square");
  const Recorded sheet = record(sim::unbounded_scenario(150, params("inert", 10, 1, 4)));
  EXPECT_EQ(sheet.trace.goal_blocks, 150);
  expect_replays_exactly(render::decode_trace(render::encode_trace(sheet.trace)), sheet.truth, "unbounded");
}

TEST(Trace, KeepsTheRunsFactsAndTheBlocksRobots) {
  const world::Scenario sc = sim::square_scenario(7, params("communicative", 5, 1, 2));
  const Recorded r = record(sc);
  const render::Trace t = render::decode_trace(render::encode_trace(r.trace));
  EXPECT_EQ(t.last_step(), r.summary.steps);
  EXPECT_EQ(static_cast<std::int64_t>(t.blocks.size()), r.summary.structure_blocks);
  EXPECT_EQ(t.goal_blocks, 49);
  EXPECT_EQ(t.robot_count, 5);
  EXPECT_EQ(t.info["params"]["robots"], 5);
  EXPECT_EQ(t.info["name"], "test");
  EXPECT_EQ(t.blocks.front().cell, (lattice::Cell{0, 0}));
  EXPECT_EQ(t.blocks.front().robot, -1);
  for (std::size_t i = 1; i < t.blocks.size(); ++i) {
    EXPECT_GE(t.blocks[i].robot, 0);
    EXPECT_LT(t.blocks[i].robot, 5);
    EXPECT_GE(t.blocks[i].frame, t.blocks[i - 1].frame);
  }
  EXPECT_EQ(t.view.min, (lattice::Cell{-6, -6}));
  EXPECT_EQ(t.view.max, (lattice::Cell{6, 6}));
  EXPECT_EQ(t.blocks, r.trace.blocks);
  EXPECT_EQ(t.sides, r.trace.sides);
  EXPECT_EQ(t.sites, r.trace.sites);
  EXPECT_EQ(t.robot_stream, r.trace.robot_stream);
}

TEST(Trace, HundredRobotsOnTheTwentyOneSquareStayUnderAFewMegabytes) {
  const world::Scenario sc = sim::square_scenario(21, params("communicative", 100, 1, 1));
  const Recorded r = record(sc);
  const std::string bytes = render::encode_trace(r.trace);
  std::printf("[ measure ] 100 robots, 21x21, %lld steps: trace %zu bytes (robot stream %zu bytes raw)\n",
              static_cast<long long>(r.summary.steps), bytes.size(), r.trace.robot_stream.size());
  EXPECT_LT(bytes.size(), 1'000'000U);
}

TEST(Trace, RefusesBytesThatAreNotAValidTrace) {
  const world::Scenario sc = sim::square_scenario(5, params("communicative", 3, 1, 1));
  const std::string good = render::encode_trace(record(sc).trace);
  const auto refused = [](const std::string& bytes, const std::string& why) {
    try {
      (void)render::decode_trace(bytes, "t.swbtrace");
    } catch (const render::TraceError& e) {
      EXPECT_NE(std::string(e.what()).find("t.swbtrace"), std::string::npos) << e.what();
      return;
    }
    ADD_FAILURE() << "accepted: " << why;
  };
  refused("", "empty");
  refused("PNG.....", "wrong magic");
  refused(good.substr(0, good.size() / 2), "truncated body");
  refused(good.substr(0, 20), "truncated header");
  std::string version = good;
  version[8] = 9;
  refused(version, "future version");
  std::string body = good;
  body[body.size() - 5] = static_cast<char>(body[body.size() - 5] ^ 0x5a);
  refused(body, "flipped body byte");
  EXPECT_NO_THROW((void)render::decode_trace(good));
}

TEST(Trace, ReplaysADisassemblyFrameByFrame) {
  for (const char* alg : {"communicative", "inert"}) {
    world::Scenario sc = sim::square_scenario(7, params(alg, 6, 2, 11));
    sc.params.attach_time = 2;
    sc.disassemble = true;
    const Recorded r = record(sc);
    ASSERT_TRUE(r.summary.completed);
    EXPECT_TRUE(r.trace.has_removals);
    expect_replays_exactly(r.trace, r.truth, std::string("disassembly ") + alg);
    // and through the file format
    expect_replays_exactly(render::decode_trace(render::encode_trace(r.trace)), r.truth, "decoded disassembly");
  }
}

/// `t` without its message counts: what a trace of format version 1 or 2 holds.
render::Trace without_counts(render::Trace t) {
  t.messages_in_flight.clear();
  t.give_ups.clear();
  return t;
}

/// The little-endian 32-bit number at `at` of trace file bytes.
std::uint32_t u32_at(const std::string& bytes, std::size_t at) {
  std::uint32_t v = 0;
  for (int i = 0; i < 4; ++i) v |= std::uint32_t{static_cast<std::uint8_t>(bytes[at + i])} << (8 * i);
  return v;
}

/// `t` in format version 1 (before removals): the state bytes in the old layout, four sections.
std::string version_one_bytes(const render::Trace& t) {
  const std::string v2 = render::encode_trace(without_counts(t));
  // the header and body of version 2, as written
  const auto u32 = [&](std::size_t at) { return u32_at(v2, at); };
  const std::uint32_t header_len = u32(12);
  nlohmann::json h = nlohmann::json::parse(v2.substr(16, header_len));
  const std::uint32_t raw_len = u32(16 + header_len);
  std::string body(raw_len, '\0');
  uLongf size = raw_len;
  EXPECT_EQ(uncompress(reinterpret_cast<Bytef*>(body.data()), &size,
                       reinterpret_cast<const Bytef*>(v2.data() + 20 + header_len), v2.size() - 20 - header_len),
            Z_OK);
  // version 1 had no removals section, and phase | carrying << 3 | on_grid << 4
  const std::size_t removals = h["body"]["removals"].get<std::size_t>();
  body.resize(body.size() - removals);
  h["body"].erase("removals");
  h["version"] = 1;
  std::size_t pos = 0;
  for (std::int64_t f = 0; f < t.frames; ++f)
    for (std::int32_t r = 0; r < t.robot_count; ++r) {
      const auto code = static_cast<std::uint8_t>(body[pos++]);
      if ((code & render::robot_code::kMoveMask) == render::robot_code::kJump)
        for (int k = 0; k < 2; ++k)
          while ((static_cast<std::uint8_t>(body[pos++]) & 0x80U) != 0) {
          }
      if ((code & render::robot_code::kState) == 0) continue;
      const auto st = static_cast<std::uint8_t>(body[pos]);
      body[pos++] = static_cast<char>((st & 7U) | ((st & render::robot_state::kCarrying) != 0 ? 8U : 0U) |
                                      ((st & render::robot_state::kOnGrid) != 0 ? 16U : 0U));
    }
  const std::string header = h.dump();
  uLongf packed_size = compressBound(static_cast<uLong>(body.size()));
  std::string packed(packed_size, '\0');
  EXPECT_EQ(compress2(reinterpret_cast<Bytef*>(packed.data()), &packed_size,
                      reinterpret_cast<const Bytef*>(body.data()), body.size(), Z_DEFAULT_COMPRESSION),
            Z_OK);
  packed.resize(packed_size);
  std::string out = "SWBTRACE";
  for (const std::uint32_t v : {1U, static_cast<std::uint32_t>(header.size())})
    for (int i = 0; i < 4; ++i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xffU));
  out += header;
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<char>((body.size() >> (8 * i)) & 0xffU));
  return out + packed;
}

TEST(Trace, ReadsTracesOfFormatVersionOne) {
  world::Scenario sc = sim::square_scenario(9, params("communicative", 12, 1, 5));
  sc.params.caches = 2;  // robots with and without blocks, on and off the grid
  const Recorded r = record(sc);
  const render::Trace old = render::decode_trace(version_one_bytes(r.trace), "old.trace");
  EXPECT_FALSE(old.has_removals);
  EXPECT_FALSE(old.has_counts());
  expect_replays_exactly(old, r.truth, "version 1");
}

TEST(Trace, WritesVersionThreeAndReadsAndRewritesVersionTwo) {
  world::Scenario sc = sim::square_scenario(7, params("communicative", 6, 2, 3));
  sc.disassemble = true;  // removals: version 2's addition
  const Recorded r = record(sc);
  const std::string v3 = render::encode_trace(r.trace);
  EXPECT_EQ(v3[8], 3);
  // a trace without the counts is version 2: it reads back the same, still without them
  const std::string v2 = render::encode_trace(without_counts(r.trace));
  EXPECT_EQ(v2[8], 2);
  const render::Trace old = render::decode_trace(v2, "old.trace");
  EXPECT_FALSE(old.has_counts());
  EXPECT_TRUE(old.has_removals);
  expect_replays_exactly(old, r.truth, "version 2");
  EXPECT_EQ(render::encode_trace(old), v2);
  // its series lacks the two columns, which the CSV leaves empty
  const std::vector<std::string_view> missing = render::missing_series_columns(old);
  EXPECT_EQ(missing, (std::vector<std::string_view>{"messages_in_flight", "give_ups"}));
  EXPECT_TRUE(render::missing_series_columns(render::decode_trace(v3)).empty());
  const std::string csv = experiments::series_csv(render::series_from_trace(old, 1000), {}, missing);
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "step,blocks,sites,robots_carrying,robots_waiting,messages_in_flight,give_ups");
  const std::size_t first = csv.find('\n') + 1;
  const std::string row0 = csv.substr(first, csv.find('\n', first) - first);
  EXPECT_EQ(std::count(row0.begin(), row0.end(), ','), 6) << row0;
  EXPECT_EQ(row0.substr(row0.size() - 2), ",,") << row0;
}

/// The run's own series (experiments::SeriesRecorder) beside its trace's, through the file format.
void expect_series_of_trace_is_the_runs(const world::Scenario& sc, const std::string& what, bool& messages,
                                        bool& give_ups) {
  world::World w = sim::make_world(sc);
  render::TraceRecorder recorder;
  experiments::SeriesRecorder series(1);
  sim::Observer* observers[] = {&recorder, &series};
  (void)experiments::run(sc, w, observers);
  const render::Trace t = render::decode_trace(render::encode_trace(recorder.finish("test", {})));
  ASSERT_TRUE(t.has_counts()) << what;
  const std::vector<experiments::SeriesRow> got = render::series_from_trace(t, 1);
  ASSERT_EQ(got.size(), series.rows().size()) << what;
  for (std::size_t i = 0; i < got.size(); ++i) {
    ASSERT_EQ(got[i], series.rows()[i]) << what << " row " << i;
    messages = messages || got[i].messages_in_flight > 0;
    give_ups = give_ups || got[i].give_ups > 0;
  }
}

TEST(Trace, HoldsMessagesInFlightAndGiveUpsAtEveryFrameAsTheRunCountsThem) {
  bool messages = false;
  bool give_ups = false;
  // messages delivered at once and a few steps on, crowds that give up, inert blocks, caches,
  // slow attachment and a disassembly
  for (const int delay : {0, 1, 3}) {
    world::Scenario sc = sim::square_scenario(11, params("communicative", 40, delay, 4));
    sc.params.give_up_steps = 8;
    expect_series_of_trace_is_the_runs(sc, "delay " + std::to_string(delay), messages, give_ups);
  }
  world::Scenario inert = sim::square_scenario(9, params("inert", 20, 1, 2));
  expect_series_of_trace_is_the_runs(inert, "inert", messages, give_ups);
  world::Scenario caches = sim::square_scenario(9, params("communicative", 12, 1, 5));
  caches.params.caches = 2;
  caches.params.attach_time = 2;
  expect_series_of_trace_is_the_runs(caches, "caches", messages, give_ups);
  world::Scenario apart = sim::square_scenario(7, params("communicative", 6, 2, 11));
  apart.disassemble = true;
  expect_series_of_trace_is_the_runs(apart, "disassembly", messages, give_ups);
  // the comparison says something
  EXPECT_TRUE(messages);
  EXPECT_TRUE(give_ups);
}

TEST(Trace, RefusesMessageAndGiveUpCountsOutOfRange) {
  const world::Scenario sc = sim::square_scenario(5, params("communicative", 3, 1, 1));
  render::Trace t = record(sc).trace;
  for (const std::int64_t bad : {std::int64_t{-1}, (std::int64_t{1} << 53) + 1}) {
    render::Trace m = t;
    m.messages_in_flight.back() = bad;
    EXPECT_THROW((void)render::decode_trace(render::encode_trace(m)), render::TraceError) << bad;
    render::Trace g = t;
    g.give_ups.back() = bad;
    EXPECT_THROW((void)render::decode_trace(render::encode_trace(g)), render::TraceError) << bad;
  }
}

/// The format version a trace file names (the four bytes after SWBTRACE).
int trace_file_version(const std::filesystem::path& path) {
  const std::string bytes = swarmbuild::testing::read_file(path);
  return bytes.size() < 12 ? -1 : static_cast<std::uint8_t>(bytes[8]) | static_cast<std::uint8_t>(bytes[9]) << 8;
}

/// `bytes` (a trace file) with its header JSON changed by `edit`.
std::string with_header(const std::string& bytes, const std::function<void(nlohmann::json&)>& edit) {
  const std::uint32_t len = u32_at(bytes, 12);
  nlohmann::json h = nlohmann::json::parse(bytes.substr(16, len));
  edit(h);
  const std::string header = h.dump();
  std::string out = bytes.substr(0, 12);
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<char>((header.size() >> (8 * i)) & 0xffU));
  return out + header + bytes.substr(16 + len);
}

TEST(Trace, RefusesNumbersBeyondThirtyTwoBitsInTheHeaderAndTheRobotStream) {
  const render::Trace t = record(sim::square_scenario(5, params("communicative", 3, 1, 1))).trace;
  const std::string good = render::encode_trace(t);
  ASSERT_NO_THROW((void)render::decode_trace(good));
  const auto refused = [](const std::string& bytes, const std::string& why) {
    EXPECT_THROW((void)render::decode_trace(bytes, "t.swbtrace"), render::TraceError) << why;
  };
  // a cache at x = 2^40 was read as 0 (cut to 32 bits) without a word
  refused(with_header(good, [](nlohmann::json& h) { h["caches"] = {{std::int64_t{1} << 40, 0}}; }), "cache at 2^40");
  refused(with_header(good, [](nlohmann::json& h) { h["robots"] = (std::int64_t{1} << 32) + 3; }), "2^32 + 3 robots");
  refused(with_header(good, [](nlohmann::json& h) { h["view"][2] = std::int64_t{1} << 40; }), "view to 2^40");
  refused(with_header(good,
                      [](nlohmann::json& h) {
                        h["target"]["runs"].push_back({0, std::int64_t{1} << 33, (std::int64_t{1} << 33) + 1});
                      }),
          "a target run at 2^33");
  // a robot's jump to x = 2^33: refused by the decoder, as the player refuses it (it was taken by
  // replay --html, refused by --panel and --series)
  render::Trace far = t;
  std::vector<std::uint8_t> stream;
  const auto zigzag = [&](std::int64_t v) {
    std::uint64_t u = (static_cast<std::uint64_t>(v) << 1) ^ static_cast<std::uint64_t>(v >> 63);
    while (u >= 0x80U) {
      stream.push_back(static_cast<std::uint8_t>((u & 0x7fU) | 0x80U));
      u >>= 7;
    }
    stream.push_back(static_cast<std::uint8_t>(u));
  };
  far.robot_stream.clear();
  for (std::int64_t f = 0; f < far.frames; ++f)
    for (std::int32_t r = 0; r < far.robot_count; ++r) {
      stream.push_back(f == 1 && r == 0 ? render::robot_code::kJump : render::robot_code::kStay);
      if (f == 1 && r == 0) {
        zigzag(std::int64_t{1} << 33);
        zigzag(0);
      }
    }
  far.robot_stream = stream;
  refused(render::encode_trace(far), "a robot jump to 2^33");
}

TEST(Trace, ATargetThatTakesOverIsWrittenAsVersionFourAndReadBack) {
  world::Params p = params("communicative", 6, 1, 3);
  p.then_shape = "bar.txt@60";
  const shape::Shape bar = io::parse_text_grid("#####\n##M##\n#####\n", "bar.txt").shape;
  const world::Scenario sc = sim::then_shape_scenario(sim::square_scenario(5, p), bar, 60);
  const Recorded r = record(sc);
  ASSERT_EQ(r.trace.retargets.size(), 1U);
  const std::string bytes = render::encode_trace(r.trace);
  EXPECT_EQ(static_cast<std::uint8_t>(bytes[8]), render::kTraceVersion);
  const render::Trace back = render::decode_trace(bytes);
  ASSERT_EQ(back.retargets.size(), 1U);
  EXPECT_EQ(back.retargets[0].frame, 61);
  EXPECT_EQ(back.retargets[0].goal_blocks, 15);
  EXPECT_EQ(back.retargets[0].target.cells(), bar.cells());
  EXPECT_EQ(&back.target_at(60), &back.target);
  EXPECT_EQ(back.goal_at(61), 15);
  // a run of one target stays version 3, byte for byte what it was
  const std::string one = render::encode_trace(record(sim::square_scenario(5, params("communicative", 3, 1, 1))).trace);
  EXPECT_EQ(static_cast<std::uint8_t>(one[8]), 3);
  // and a retarget out of order or after the run is refused
  const auto refused = [&](const std::function<void(nlohmann::json&)>& edit, const char* why) {
    EXPECT_THROW((void)render::decode_trace(with_header(bytes, edit)), render::TraceError) << why;
  };
  refused([](nlohmann::json& h) { h["retargets"][0]["frame"] = h["frames"]; }, "after the run");
  refused([](nlohmann::json& h) { h["retargets"][0]["frame"] = 0; }, "at frame 0");
  refused([](nlohmann::json& h) { h["retargets"][0]["goal_blocks"] = 0; }, "a goal of nothing");
}

// the trace fuzzer's seeds (fuzz/corpus/trace/) are valid traces, so that it starts past the
// header checks, of every format version read (v1-*, v2-*: older ones; v4-*: a target taking over); after a change of
// the format, record new ones with `swarmbuild run --trace` and keep the old
TEST(Trace, TheFuzzersSeedTracesDecodeAndPlay) {
  int seen = 0;
  std::set<int> versions;
  for (const auto& entry :
       std::filesystem::directory_iterator(std::string(SWARMBUILD_SOURCE_DIR) + "/fuzz/corpus/trace")) {
    ++seen;
    versions.insert(trace_file_version(entry.path()));
    const render::Trace t = render::read_trace_file(entry.path().string());
    render::TracePlayer player(t);
    EXPECT_NO_THROW(player.seek(t.last_step())) << entry.path();
    EXPECT_LT(std::filesystem::file_size(entry.path()), 8192U) << entry.path();
  }
  EXPECT_GE(seen, 3);
  EXPECT_EQ(versions, (std::set<int>{1, 2, 3, render::kTraceVersion}));
}

}  // namespace
}  // namespace swarmbuild
