#include "swarmbuild/render/trace_series.hpp"

#include <cassert>

#include "swarmbuild/render/trace_player.hpp"

namespace swarmbuild::render {

std::vector<std::string_view> missing_series_columns(const Trace& t) {
  if (t.has_counts()) return {};
  return {"messages_in_flight", "give_ups"};
}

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
      if (static_cast<std::size_t>(f) < t.messages_in_flight.size() &&
          static_cast<std::size_t>(f) < t.give_ups.size()) {
        row.messages_in_flight = t.messages_in_flight[static_cast<std::size_t>(f)];
        row.give_ups = t.give_ups[static_cast<std::size_t>(f)];
      }
      rows.push_back(row);
    }
    before = frame.robots;
  }
  return rows;
}

}  // namespace swarmbuild::render
