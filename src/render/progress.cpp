#include "swarmbuild/render/progress.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace swarmbuild::render {

namespace {

/// 1234567 as "1,234,567".
std::string grouped(std::int64_t v) {
  const std::string digits = std::to_string(v < 0 ? -v : v);
  std::string out = v < 0 ? "-" : "";
  for (std::size_t i = 0; i < digits.size(); ++i) {
    if (i > 0 && (digits.size() - i) % 3 == 0) out += ',';
    out += digits[i];
  }
  return out;
}

/// Seconds as "1:05:07" or "5:07".
std::string clock_text(double seconds) {
  const auto s = static_cast<std::int64_t>(seconds + 0.5);
  if (s >= 3600) return fmt::format("{}:{:02}:{:02}", s / 3600, s / 60 % 60, s % 60);
  return fmt::format("{}:{:02}", s / 60, s % 60);
}

}  // namespace

std::string RunProgress::line(std::int64_t step, std::int64_t done, std::int64_t goal, double seconds, bool removing) {
  const double rate = seconds > 0.0 ? static_cast<double>(step) / seconds : 0.0;
  std::string text = fmt::format("step {}  blocks {} {}", grouped(step), removing ? "left" : "placed", grouped(done));
  if (goal > 0) {
    text += fmt::format("/{} ({:.1f}%)", grouped(goal), 100.0 * static_cast<double>(done) / static_cast<double>(goal));
  }
  text += fmt::format("  {} steps/s", grouped(static_cast<std::int64_t>(rate + 0.5)));
  // the time left at the rate of the run so far: blocks still to place (or take out) over blocks a second
  const std::int64_t moved = removing ? goal - done : done;
  const std::int64_t left = removing ? done : goal - done;
  if (goal > 0 && moved > 0 && seconds > 0.0)
    text += "  about " + clock_text(seconds * static_cast<double>(left) / static_cast<double>(moved)) + " left";
  return text;
}

void RunProgress::on_start(const world::Scenario& /*sc*/, const world::World& w) {
  start_ = std::chrono::steady_clock::now();
  start_blocks_ = static_cast<std::int64_t>(w.block_count());
}

void RunProgress::on_step(const world::Scenario& sc, const world::World& w) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  const double seconds = std::chrono::duration<double>(now - start_).count();
  if (seconds < delay_ || std::chrono::duration<double>(now - last_).count() < period_) return;
  last_ = now;
  const auto blocks = static_cast<std::int64_t>(w.block_count());
  const std::string text = sc.disassemble ? line(w.step, blocks, start_blocks_, seconds, true)
                                          : line(w.step, blocks, sc.goal_blocks(), seconds, false);
  // over the line before, which it clears to its end
  std::fprintf(out_, "\r%s\033[K", text.c_str());
  std::fflush(out_);
  drawn_ = true;
}

void RunProgress::on_finish(const world::Scenario& /*sc*/, const world::World& /*w*/) {
  if (!drawn_) return;
  std::fputs("\r\033[K", out_);
  std::fflush(out_);
  drawn_ = false;
}

}  // namespace swarmbuild::render
