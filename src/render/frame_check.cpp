#include "swarmbuild/render/frame_check.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "swarmbuild/algorithms/registry.hpp"
#include "swarmbuild/render/trace_player.hpp"
#include "swarmbuild/sim/step.hpp"

namespace swarmbuild::render {

WorldFrame FrameTape::capture(const world::Scenario& sc, const world::World& w) {
  WorldFrame f;
  f.step = w.step;
  const algorithms::Algorithm& alg = algorithms::algorithm_named(sc.params.algorithm);
  const bool sides = algorithms::has_side_states(alg) && !sc.disassemble;
  for (std::uint32_t b = 0; b < w.block_cells().size(); ++b) {
    if (w.removed(world::BlockId{b})) continue;
    f.blocks.emplace_back(b, w.block_cells()[b]);
    if (sides) {
      const auto& s = w.sides[b];
      f.sides.push_back({s[0].state, s[1].state, s[2].state, s[3].state});
    }
  }
  f.robots = robot_marks(w);
  if (!sc.disassemble) f.sites = static_cast<std::int32_t>(alg.sites(sc, w).size());
  f.messages_in_flight = static_cast<std::int64_t>(w.messages.size() + w.immediate.size());
  f.give_ups = w.counters.give_ups;
  f.target_cells = sc.target.bounded() ? sc.target.size() : 0;
  f.goal_blocks = sc.goal_blocks();
  return f;
}

void FrameTape::on_start(const world::Scenario& sc, const world::World& w) {
  frames_.clear();
  frames_.push_back(capture(sim::current(sc, w), w));
}

void FrameTape::on_step(const world::Scenario& sc, const world::World& w) {
  frames_.push_back(capture(sim::current(sc, w), w));
}

void FrameTape::on_finish(const world::Scenario& sc, const world::World& w) {
  // the run may change robots after its last step (idle on completion), as the trace re-records
  frames_.back() = capture(sim::current(sc, w), w);
}

namespace {

/// Collects reports up to a bound.
class Reports {
 public:
  explicit Reports(std::size_t max) : max_(max) {}
  template <class... A>
  void add(fmt::format_string<A...> f, A&&... a) {
    if (out_.size() < max_) out_.push_back(fmt::format(f, std::forward<A>(a)...));
  }
  [[nodiscard]] bool full() const { return out_.size() >= max_; }
  std::vector<std::string> take() { return std::move(out_); }

 private:
  std::size_t max_;
  std::vector<std::string> out_;
};

void compare_frame(const Trace& t, const Frame& got, const WorldFrame& want, std::int64_t f, Reports& out) {
  if (got.step != want.step) out.add("frame {}: step {} recorded, the world was at step {}", f, got.step, want.step);
  // the blocks shown, by id and cell
  std::vector<std::pair<std::uint32_t, lattice::Cell>> shown;
  for (std::size_t b = 0; b < got.blocks && b < t.blocks.size(); ++b)
    if (t.shows(b, f)) shown.emplace_back(static_cast<std::uint32_t>(b), t.blocks[b].cell);
  if (shown != want.blocks) {
    out.add("frame {}: {} blocks shown, {} in the world", f, shown.size(), want.blocks.size());
    for (std::size_t i = 0; i < std::max(shown.size(), want.blocks.size()) && !out.full(); ++i) {
      const bool a = i < shown.size();
      const bool b = i < want.blocks.size();
      if (a && b && shown[i] == want.blocks[i]) continue;
      if (a)
        out.add("frame {}: first difference: block {} shown at ({}, {})", f, shown[i].first, shown[i].second.x,
                shown[i].second.y);
      if (b)
        out.add("frame {}: first difference: block {} in the world at ({}, {})", f, want.blocks[i].first,
                want.blocks[i].second.x, want.blocks[i].second.y);
      break;
    }
  }
  if (got.in_structure() != want.blocks.size())
    out.add("frame {}: the counter says {} blocks, the world holds {}", f, got.in_structure(), want.blocks.size());
  if (got.available_sites != want.sites)
    out.add("frame {}: {} sites recorded, the world has {}", f, got.available_sites, want.sites);
  // the target and goal the picture uses
  const shape::Shape& target = t.target_at(f);
  const std::int64_t cells = target.bounded() ? target.size() : 0;
  if (cells != want.target_cells)
    out.add("frame {}: a target of {} cells drawn, the world's has {}", f, cells, want.target_cells);
  if (t.goal_at(f) != want.goal_blocks)
    out.add("frame {}: the goal drawn is {} blocks, the world's is {}", f, t.goal_at(f), want.goal_blocks);
  // robots: the cell counts only on the grid
  if (got.robots.size() != want.robots.size()) {
    out.add("frame {}: {} robots recorded, {} in the world", f, got.robots.size(), want.robots.size());
  } else {
    for (std::size_t r = 0; r < want.robots.size(); ++r) {
      const RobotMark& a = got.robots[r];
      const RobotMark& b = want.robots[r];
      if (a.on_grid != b.on_grid || a.phase != b.phase || a.carrying != b.carrying || (b.on_grid && a.pos != b.pos))
        out.add("frame {}: robot {} recorded {} at ({}, {}){}{}, the world has it {} at ({}, {}){}{}", f, r,
                world::to_string(a.phase), a.pos.x, a.pos.y, a.carrying ? " carrying" : "",
                a.on_grid ? "" : " off the grid", world::to_string(b.phase), b.pos.x, b.pos.y,
                b.carrying ? " carrying" : "", b.on_grid ? "" : " off the grid");
    }
  }
  // side states of the blocks in the structure
  if (t.has_sides) {
    for (std::size_t i = 0; i < want.blocks.size() && i < want.sides.size(); ++i) {
      const std::uint32_t b = want.blocks[i].first;
      if (b >= got.sides.size()) {
        out.add("frame {}: block {} has no side states recorded", f, b);
        continue;
      }
      for (int d = 0; d < 4; ++d)
        if (got.sides[b][d] != want.sides[i][d])
          out.add("frame {}: block {} side {} recorded {}, the world has {}", f, b, d,
                  world::to_string(got.sides[b][d]), world::to_string(want.sides[i][d]));
    }
  }
  // counters, from format version 3 on
  if (t.has_counts()) {
    const auto i = static_cast<std::size_t>(f);
    if (t.messages_in_flight[i] != want.messages_in_flight)
      out.add("frame {}: {} messages in flight recorded, the world has {}", f, t.messages_in_flight[i],
              want.messages_in_flight);
    if (t.give_ups[i] != want.give_ups)
      out.add("frame {}: {} give-ups recorded, the world counts {}", f, t.give_ups[i], want.give_ups);
  }
}

}  // namespace

std::vector<std::string> trace_mismatches(const Trace& t, std::span<const WorldFrame> truth, std::size_t max_reports) {
  Reports out(max_reports);
  if (t.frames != static_cast<std::int64_t>(truth.size())) {
    out.add("the trace has {} frames, the world went through {}", t.frames, truth.size());
    return out.take();
  }
  TracePlayer player(t);
  for (std::int64_t f = 0; f < t.frames && !out.full(); ++f) {
    player.seek(f);
    compare_frame(t, player.frame(), truth[static_cast<std::size_t>(f)], f, out);
  }
  return out.take();
}

}  // namespace swarmbuild::render
