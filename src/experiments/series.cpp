#include "swarmbuild/experiments/series.hpp"

#include <algorithm>
#include <cassert>

#include "swarmbuild/algorithms/registry.hpp"

namespace swarmbuild::experiments {

namespace {

#define SWARMBUILD_SERIES_ROW(member, help) SeriesColumn{#member, help},
const SeriesColumn kColumns[] = {SWARMBUILD_SERIES_COLUMNS(SWARMBUILD_SERIES_ROW)};
#undef SWARMBUILD_SERIES_ROW

}  // namespace

std::span<const SeriesColumn> series_columns() { return kColumns; }

std::string series_csv(std::span<const SeriesRow> rows, std::span<const std::string_view> columns,
                       std::span<const std::string_view> blank) {
  const auto wanted = [&](std::string_view name) {
    return columns.empty() || std::find(columns.begin(), columns.end(), name) != columns.end();
  };
  const auto unknown = [&](std::string_view name) {
    return std::find(blank.begin(), blank.end(), name) != blank.end();
  };
  std::string out;
  std::string line;
  for (const SeriesColumn& c : kColumns) {
    if (!wanted(c.name)) continue;
    if (!line.empty()) line += ',';
    line.append(c.name);
  }
  out += line + '\n';
  for (const SeriesRow& row : rows) {
    line.clear();
    bool first = true;
    // a blank column's cells stay empty: a value the source does not hold, not a zero
    for_each_series_column(row, [&](const SeriesColumn& c, std::int64_t v) {
      if (!wanted(c.name)) return;
      if (!first) line += ',';
      first = false;
      if (!unknown(c.name)) line += std::to_string(v);
    });
    out += line + '\n';
  }
  return out;
}

bool series_moving_phase(world::RobotPhase p) {
  using world::RobotPhase;
  return p == RobotPhase::approach || p == RobotPhase::follow || p == RobotPhase::to_cache || p == RobotPhase::seek ||
         p == RobotPhase::returning;
}

SeriesRecorder::SeriesRecorder(std::int64_t every) : every_(every) { assert(every >= 1); }

void SeriesRecorder::remember(const world::World& w) {
  std::swap(before_, last_);
  last_.resize(w.robots.size());
  for (std::size_t i = 0; i < w.robots.size(); ++i) last_[i] = Spot{w.robots[i].pos, w.robots[i].on_grid};
}

SeriesRow SeriesRecorder::sample(const world::Scenario& sc, const world::World& w,
                                 const std::vector<Spot>& before) const {
  SeriesRow row;
  row.step = w.step;
  row.blocks = static_cast<std::int64_t>(w.block_count());
  // a structure taken apart has no sites to attach at (§7.1), as a trace records it
  if (!sc.disassemble)
    row.sites = static_cast<std::int64_t>(algorithms::algorithm_named(sc.params.algorithm).sites(sc, w).size());
  for (std::size_t i = 0; i < w.robots.size(); ++i) {
    const world::Robot& r = w.robots[i];
    if (r.carrying && r.phase != world::RobotPhase::idle) ++row.robots_carrying;
    // on its way, yet on the very cell it stood on a step before
    if (r.on_grid && series_moving_phase(r.phase) && i < before.size() && before[i] == Spot{r.pos, true})
      ++row.robots_waiting;
  }
  row.messages_in_flight = static_cast<std::int64_t>(w.messages.size() + w.immediate.size());
  row.give_ups = w.counters.give_ups;
  return row;
}

void SeriesRecorder::on_start(const world::Scenario& sc, const world::World& w) {
  rows_.clear();
  last_.clear();
  before_.clear();
  // nobody has stood anywhere a step before the first
  rows_.push_back(sample(sc, w, {}));
  remember(w);
}

void SeriesRecorder::on_step(const world::Scenario& sc, const world::World& w) {
  if (w.step % every_ == 0) rows_.push_back(sample(sc, w, last_));
  remember(w);
}

void SeriesRecorder::on_finish(const world::Scenario& sc, const world::World& w) {
  // the run may have changed robots after its last step (idle on completion): sample it again
  // against where they stood a step before it
  if (!rows_.empty() && rows_.back().step == w.step) rows_.pop_back();
  rows_.push_back(sample(sc, w, w.step == 0 ? std::vector<Spot>{} : before_));
}

}  // namespace swarmbuild::experiments
