#include "swarmbuild/render/trace_series.hpp"

#include <array>
#include <cassert>

#include "swarmbuild/render/trace_player.hpp"

namespace swarmbuild::render {

namespace {

constexpr std::array<std::string_view, 5> kColumns = {"step", "blocks", "sites", "robots_carrying", "robots_waiting"};

}  // namespace

std::span<const std::string_view> trace_series_columns() { return kColumns; }

std::vector<experiments::SeriesRow> series_from_trace(const Trace& t, std::int64_t every) {
  assert(every >= 1);
  std::vector<experiments::SeriesRow> rows;
  TracePlayer player(t);
  std::vector<RobotMark> before;
  for (std::int64_t f = 0; f < t.frames; ++f) {
    player.seek(f);
    const Frame& frame = player.frame();
    if (f == 0 || f % every == 0 || f == t.last_step()) {
      experiments::SeriesRow row;
      row.step = f;
      row.blocks = static_cast<std::int64_t>(frame.in_structure());
      row.sites = frame.available_sites;
      for (std::size_t i = 0; i < frame.robots.size(); ++i) {
        const RobotMark& r = frame.robots[i];
        if (r.carrying && r.phase != world::RobotPhase::idle) ++row.robots_carrying;
        // on its way, yet on the very cell it stood on a frame before (as the live observer counts)
        if (r.on_grid && experiments::series_moving_phase(r.phase) && f > 0 && before[i].on_grid &&
            before[i].pos == r.pos)
          ++row.robots_waiting;
      }
      rows.push_back(row);
    }
    before = frame.robots;
  }
  return rows;
}

}  // namespace swarmbuild::render
