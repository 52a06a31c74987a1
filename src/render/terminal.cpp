#include "swarmbuild/render/terminal.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <thread>

#include "swarmbuild/sim/step.hpp"

namespace swarmbuild::render {

using lattice::Cell;

namespace {

/// The box to draw: the target (or the structure) with the robots near it.
lattice::Box view_box(const world::Scenario& sc, const world::World& w) {
  lattice::Box b = sc.target.bounded() ? sc.target.bounds() : w.structure_bounds();
  return b.grown(3);
}

}  // namespace

std::string terminal_frame(const world::Scenario& sc, const world::World& w, bool color) {
  const lattice::Box b = view_box(sc, w);
  std::string out;
  out.reserve(static_cast<std::size_t>((b.width() * (color ? 12 : 1) + 1) * b.height() + 128));
  const char* reset = color ? "\x1b[0m" : "";
  std::int64_t carrying = 0;
  // working robots holding a block, as the series' robots_carrying counts them (not idle ones)
  for (const world::Robot& r : w.robots) carrying += r.carrying && r.phase != world::RobotPhase::idle ? 1 : 0;
  for (std::int32_t y = b.max.y; y >= b.min.y; --y) {
    for (std::int32_t x = b.min.x; x <= b.max.x; ++x) {
      const Cell c{x, y};
      char ch = sc.target.bounded() && !sc.target.contains(c) ? ' ' : '.';
      const char* col = "\x1b[90m";
      if (w.has_block(c)) {
        ch = (c == Cell{0, 0}) ? 'M' : '#';
        col = (c == Cell{0, 0}) ? "\x1b[1;33m" : "\x1b[97m";
      } else if (w.is_cache(c)) {
        ch = 'C';
        col = "\x1b[36m";
      } else if (w.has_robot(c)) {
        const world::Robot& r = w.robots[w.robot_at(c).value];
        ch = r.phase == world::RobotPhase::attaching ? 'a' : (r.carrying ? 'R' : 'r');
        col = "\x1b[1;32m";
      }
      if (color) out += col;
      out += ch;
      if (color) out += reset;
    }
    out += '\n';
  }
  out += fmt::format("step {}  blocks {}/{}  robots {} ({} carrying)  messages in flight {}\n", w.step, w.block_count(),
                     sc.goal_blocks(), w.robots.size(), carrying, w.messages.size());
  return out;
}

void TerminalWatch::on_start(const world::Scenario& sc, const world::World& w) {
  std::fputs("\x1b[2J", out_);
  draw(sim::current(sc, w), w);
}

void TerminalWatch::on_step(const world::Scenario& sc, const world::World& w) {
  // pace the animation to at most fps frames a second
  const auto now = std::chrono::steady_clock::now();
  const auto frame = std::chrono::duration<double>(1.0 / std::max(1.0, fps_));
  if (now - last_ < frame) std::this_thread::sleep_for(frame - (now - last_));
  draw(sc, w);
}

void TerminalWatch::on_finish(const world::Scenario& sc, const world::World& w) { draw(sc, w); }

void TerminalWatch::draw(const world::Scenario& sc, const world::World& w) {
  last_ = std::chrono::steady_clock::now();
  const std::string frame = terminal_frame(sc, w, color_);
  std::fputs("\x1b[H", out_);
  std::fputs(frame.c_str(), out_);
  std::fflush(out_);
}

}  // namespace swarmbuild::render
