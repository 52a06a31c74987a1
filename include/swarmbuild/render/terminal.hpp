#pragma once
/// \file
/// The terminal view of a run (the CLI's --watch): one character a cell, redrawn in place.
/// '#' block, 'M' marker, '.' target cell still to build, 'R' robot carrying a block,
/// 'a' robot attaching, 'r' robot without a block, 'C' cache, ' ' never to be built.

#include <chrono>
#include <cstdio>
#include <string>

#include "swarmbuild/sim/observer.hpp"

namespace swarmbuild::render {

/// One frame of the world as text, with a status line; ANSI colours when `color`.
[[nodiscard]] std::string terminal_frame(const world::Scenario& sc, const world::World& w, bool color);

/// Redraws the world in the terminal after each step, at most `fps` frames a second.
class TerminalWatch final : public sim::Observer {
 public:
  TerminalWatch(std::FILE* out, double fps, bool color) : out_(out), fps_(fps), color_(color) {}
  void on_start(const world::Scenario& sc, const world::World& w) override;
  void on_step(const world::Scenario& sc, const world::World& w) override;
  void on_finish(const world::Scenario& sc, const world::World& w) override;

 private:
  void draw(const world::Scenario& sc, const world::World& w);
  std::FILE* out_;
  double fps_;
  bool color_;
  std::chrono::steady_clock::time_point last_{};
};

}  // namespace swarmbuild::render
