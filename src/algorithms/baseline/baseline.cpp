#include "swarmbuild/algorithms/baseline.hpp"

#include <algorithm>

#include "swarmbuild/algorithms/engine.hpp"

namespace swarmbuild::algorithms::baseline {

bool attachable(const LocalView& view) {
  const unsigned sides = view.side_blocks();
  // two adjacent sides free: some side and the next one counter-clockwise hold no block
  const unsigned free = ~sides & 15U;
  const unsigned next_free = ((free >> 1) | (free << 3)) & 15U;
  return sides != 0 && (free & next_free) != 0;
}

std::vector<Cell> open_sites(const Scenario& sc, const World& w) {
  std::vector<Cell> out;
  for (const Cell c : w.structure_cells())
    for (const Dir d : lattice::kAllDirs) {
      const Cell site = lattice::neighbour(c, d);
      if (w.has_block(site) || !sc.target.contains(site)) continue;
      if (attachable(look(sc, w, site, false))) out.push_back(site);
    }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

namespace {

class Baseline final : public Algorithm, public LocalSites {
 public:
  void step(const Scenario& sc, World& w, std::span<world::Observer* const> observers) const override {
    engine_step(*this, sc, w, observers);
  }
  [[nodiscard]] std::string_view name() const override { return "baseline"; }
  [[nodiscard]] std::string_view description() const override {
    return "No rules (a baseline, not in the paper): attach wherever Fig. 2 allows inside the target; no corner rule, "
           "no messages; leaves most shapes unfinished";
  }
  [[nodiscard]] bool senses_target() const override { return true; }
  // no rule but Fig. 2's: gaps arise, which is the point of the control
  [[nodiscard]] bool keeps_construction_invariants() const override { return false; }

  [[nodiscard]] Action at_perimeter(RobotTurn& turn) const override {
    const LocalView& view = turn.view;
    if (view.here_fenced_out() || !attachable(view)) return Action::follow;
    return Action::attach;
  }

  [[nodiscard]] std::vector<Cell> sites(const Scenario& sc, const World& w) const override { return open_sites(sc, w); }
  [[nodiscard]] const LocalSites* local_sites() const override { return this; }
  [[nodiscard]] bool is_site(const Scenario& sc, const World& w, Cell c) const override {
    return !w.has_block(c) && sc.target.contains(c) && attachable(look(sc, w, c, false));
  }
  /// With no site left where Fig. 2 allows a block, nothing can ever be attached again.
  [[nodiscard]] bool may_progress(const Scenario& sc, const World& w) const override {
    for (const Cell c : w.structure_cells())
      for (const Dir d : lattice::kAllDirs) {
        const Cell site = lattice::neighbour(c, d);
        if (!w.has_block(site) && sc.target.contains(site) && attachable(look(sc, w, site, false))) return true;
      }
    return false;
  }
};

}  // namespace

const Algorithm& algorithm() {
  static const Baseline kBaseline;
  return kBaseline;
}

}  // namespace swarmbuild::algorithms::baseline
