#pragma once
/// \file
/// A run's per-step data (experiments/series.hpp) computed from its recorded trace
/// (`swarmbuild replay TRACE --series FILE`). A trace holds every frame's blocks, available
/// sites and robots (cell, phase, block in hand), so step, blocks, sites, robots_carrying and
/// robots_waiting come out exactly as `run --series` writes them; it holds no messages and no
/// give-ups, so messages_in_flight and give_ups are left out.

#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "swarmbuild/experiments/series.hpp"
#include "swarmbuild/render/trace.hpp"

namespace swarmbuild::render {

/// The series columns a trace holds, in the table's order.
[[nodiscard]] std::span<const std::string_view> trace_series_columns();

/// The rows of frame 0, every `every`-th frame and the last frame, with the columns of
/// trace_series_columns() filled (the others 0). Precondition: every >= 1. Throws TraceError on
/// a corrupt robot stream.
[[nodiscard]] std::vector<experiments::SeriesRow> series_from_trace(const Trace& t, std::int64_t every);

}  // namespace swarmbuild::render
