#pragma once
/// \file
/// Per-step data of a run (`run --series`, a sweep's `series = true`, Python's World.series()):
/// an observer that samples the world every K steps (and at the last step) into rows of the
/// columns below. The same columns come from a recorded trace (`replay --series`), as far as
/// the trace holds them (series_from_trace in render/: all of them from format version 3 on).

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "swarmbuild/lattice/cell.hpp"
#include "swarmbuild/sim/observer.hpp"

namespace swarmbuild::experiments {

// clang-format off
// The columns of a series, one row each: X(member, help). The SeriesRow members, the CSV
// header and the keys of Python's World.series() are made from this list, in this order.
#define SWARMBUILD_SERIES_COLUMNS(X)                                                                        \
  X(step, "the step the row describes (0: before the first step)")                                        \
  X(blocks, "blocks in the structure, marker included")                                                    \
  X(sites, "available attachment sites as Fig. 11 counts them (the algorithm's sites(); 0 in a disassembly)") \
  X(robots_carrying, "working robots holding a block (not idle)")                                          \
  X(robots_waiting, "robots on the grid, still on their way (approach, follow, to_cache, seek, returning), "  \
                    "standing on the cell they stood on a step before: blocked, or waiting for an answer")  \
  X(messages_in_flight, "block-to-block messages not yet delivered")                                       \
  X(give_ups, "times a robot gave up and left so far (§4.1)")
// clang-format on

/// One sample of a run.
struct SeriesRow {
#define SWARMBUILD_SERIES_MEMBER(member, help) std::int64_t member = 0;
  SWARMBUILD_SERIES_COLUMNS(SWARMBUILD_SERIES_MEMBER)
#undef SWARMBUILD_SERIES_MEMBER
  friend bool operator==(const SeriesRow&, const SeriesRow&) = default;
};

/// One column: its name (CSV header, Python key) and meaning.
struct SeriesColumn {
  std::string_view name;
  std::string_view help;
};
[[nodiscard]] std::span<const SeriesColumn> series_columns();

/// Calls `f(column, member)` for every column of `row`, in order.
template <class R, class F>
void for_each_series_column(R& row, F&& f) {
  std::size_t i = 0;
  const auto columns = series_columns();
#define SWARMBUILD_SERIES_VISIT(member, help) f(columns[i++], row.member);
  SWARMBUILD_SERIES_COLUMNS(SWARMBUILD_SERIES_VISIT)
#undef SWARMBUILD_SERIES_VISIT
}

/// The rows as CSV: a header, then one line a row. `columns` picks columns by name, in the
/// order of the table (empty: all); the cells of the columns named in `blank` are left empty
/// (the source does not hold them: pandas reads NaN, R reads NA).
[[nodiscard]] std::string series_csv(std::span<const SeriesRow> rows, std::span<const std::string_view> columns = {},
                                     std::span<const std::string_view> blank = {});

/// Whether the robot phase counts as still on its way for robots_waiting.
[[nodiscard]] bool series_moving_phase(world::RobotPhase p);

/// The observer: a row at step 0, every `every` steps, and at the last step (once the run has
/// finished; a completed run's robots are idle by then, as a trace's last frame shows them).
class SeriesRecorder final : public sim::Observer {
 public:
  /// Precondition: every >= 1.
  explicit SeriesRecorder(std::int64_t every = 1);
  void on_start(const world::Scenario& sc, const world::World& w) override;
  void on_step(const world::Scenario& sc, const world::World& w) override;
  void on_finish(const world::Scenario& sc, const world::World& w) override;
  [[nodiscard]] const std::vector<SeriesRow>& rows() const { return rows_; }
  [[nodiscard]] std::int64_t every() const { return every_; }

 private:
  /// Where a robot stood, as robots_waiting compares it.
  struct Spot {
    lattice::Cell pos{0, 0};
    bool on_grid = false;
    friend bool operator==(const Spot&, const Spot&) = default;
  };
  [[nodiscard]] SeriesRow sample(const world::Scenario& sc, const world::World& w,
                                 const std::vector<Spot>& before) const;
  void remember(const world::World& w);
  std::int64_t every_;
  std::vector<SeriesRow> rows_;
  std::vector<Spot> last_;    ///< the robots at the end of the previous step
  std::vector<Spot> before_;  ///< and a step before that (for the re-sampled last row)
};

}  // namespace swarmbuild::experiments
