#pragma once
/// \file
/// A one-line progress display of a long run, for a terminal: the step, the blocks placed (or,
/// taking a structure apart, still standing) of the goal, steps a second, and the time left
/// estimated from the rate of the run so far. `run` shows it on stderr when stderr is a
/// terminal and neither --quiet nor --watch is given; it never writes to standard output.

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <string>

#include "swarmbuild/sim/step.hpp"

namespace swarmbuild::render {

class RunProgress final : public sim::Observer {
 public:
  /// Draws on `out` when `enabled`: nothing in the first `delay_seconds` (a short run never
  /// shows it), then at most `per_second` times a second, and clears its line at the end.
  RunProgress(std::FILE* out, bool enabled, double delay_seconds = 1.0, double per_second = 4.0)
      : out_(out), enabled_(enabled), delay_(delay_seconds), period_(1.0 / per_second) {}
  [[nodiscard]] bool enabled() const { return enabled_; }
  void on_start(const world::Scenario& sc, const world::World& w) override;
  void on_step(const world::Scenario& sc, const world::World& w) override;
  void on_finish(const world::Scenario& sc, const world::World& w) override;

  /// The line drawn for a run at `step` with `done` of `goal` blocks after `seconds` (public for tests).
  [[nodiscard]] static std::string line(std::int64_t step, std::int64_t done, std::int64_t goal, double seconds,
                                        bool removing);

 private:
  std::FILE* out_;
  bool enabled_;
  double delay_;
  double period_;
  bool drawn_ = false;
  std::int64_t start_blocks_ = 0;
  std::chrono::steady_clock::time_point start_{};
  std::chrono::steady_clock::time_point last_{};
};

}  // namespace swarmbuild::render
