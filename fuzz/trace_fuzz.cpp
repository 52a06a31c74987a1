// libFuzzer entry point for the trace decoder (`swarmbuild replay TRACE`, docs/visualisation.md):
// the bytes are decoded; a trace that decodes is played back the way `replay` draws it (the
// snapshot frames in order, then back to the first and on to the last), its per-step data is
// computed as `replay --series` writes it, and it is written again, which must give the same trace. Every input must
// either decode or throw render::TraceError, one line; anything else (a crash, a sanitizer report, another exception)
// is a bug.
//   build-fuzz/bin/trace_fuzz -max_total_time=60 -rss_limit_mb=4096 -malloc_limit_mb=4096 \
//     build-fuzz/corpus/trace fuzz/corpus/trace

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include "swarmbuild/render/outputs.hpp"
#include "swarmbuild/render/trace.hpp"
#include "swarmbuild/render/trace_player.hpp"
#include "swarmbuild/render/trace_series.hpp"

namespace {

namespace render = swarmbuild::render;

void one_line(const std::exception& e) {
  if (std::string_view(e.what()).find('\n') != std::string_view::npos) std::abort();
}

bool same(const render::Trace& a, const render::Trace& b) {
  return a.info == b.info && a.target.bounded() == b.target.bounded() && a.target.cells() == b.target.cells() &&
         a.caches == b.caches && a.robot_count == b.robot_count && a.frames == b.frames && a.view.min == b.view.min &&
         a.view.max == b.view.max && a.goal_blocks == b.goal_blocks && a.has_sides == b.has_sides &&
         a.blocks == b.blocks && a.sides == b.sides && a.sites == b.sites && a.robot_stream == b.robot_stream &&
         a.messages_in_flight == b.messages_in_flight && a.give_ups == b.give_ups;
}

void play(const render::Trace& t) {
  render::TracePlayer player(t);
  for (const std::int64_t step : render::snapshot_steps(t.last_step(), 0)) {
    player.seek(step);
    const render::Frame& f = player.frame();
    if (f.step != std::min(step, t.last_step()) || f.blocks > t.blocks.size()) std::abort();
    if (f.robots.size() != static_cast<std::size_t>(t.robot_count)) std::abort();
    if (t.has_sides && f.sides.size() < f.blocks) std::abort();
  }
  player.seek(0);
  player.seek(t.last_step());
  if (player.frame().step != t.last_step()) std::abort();
  // and its per-step data, as `replay --series` writes it
  const std::vector<swarmbuild::experiments::SeriesRow> rows = render::series_from_trace(t, 7);
  if (rows.empty() || rows.front().step != 0 || rows.back().step != t.last_step()) std::abort();
  if (t.has_counts() && rows.back().give_ups != t.give_ups.back()) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  render::Trace t;
  try {
    t = render::decode_trace(bytes, "fuzz.trace");
  } catch (const render::TraceError& e) {
    one_line(e);
    return 0;
  }
  try {
    play(t);
  } catch (const render::TraceError& e) {
    // a trace that decodes plays back: the decoder checked the robot stream
    std::abort();
  }
  if (!same(render::decode_trace(render::encode_trace(t), "again"), t)) std::abort();
  return 0;
}
