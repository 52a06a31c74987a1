#pragma once
/// \file
/// A run's per-step data (experiments/series.hpp) computed from its recorded trace
/// (`swarmbuild replay TRACE --series FILE`). A trace holds every frame's blocks, available
/// sites and robots (cell, phase, block in hand), and from format version 3 on its messages in
/// flight and give-ups, so every column comes out exactly as `run --series` writes it. A trace of
/// version 1 or 2 holds no messages and no give-ups: those two columns are missing from it.

#include <cstdint>
#include <string_view>
#include <vector>

#include "swarmbuild/experiments/series.hpp"
#include "swarmbuild/render/trace.hpp"

namespace swarmbuild::render {

/// The series columns `t` does not hold, in the table's order: none for a version 3 trace,
/// messages_in_flight and give_ups for one read from version 1 or 2.
[[nodiscard]] std::vector<std::string_view> missing_series_columns(const Trace& t);

/// The rows of frame 0, every `every`-th frame and the last frame (the missing columns 0).
/// Precondition: every >= 1. Throws TraceError on a corrupt robot stream.
[[nodiscard]] std::vector<experiments::SeriesRow> series_from_trace(const Trace& t, std::int64_t every);

}  // namespace swarmbuild::render
