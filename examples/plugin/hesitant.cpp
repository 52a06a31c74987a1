// A complete out-of-tree rule: Algorithm 1 (§4.1), hesitant. At a site Algorithm 1 allows (a right
// corner, or a left corner after passing a left corner) a robot attaches only with probability p,
// and otherwise follows on as if it had passed that corner. With p = 1 it never draws a random number
// and is Algorithm 1 exactly, run for run. Its robots remember, besides Algorithm 1's flag, how
// many sites they have declined on this trip (`hesitant.patience` caps it: past that many they
// attach at the next site whatever the draw).
//
// Build against an installed swarmbuild (README.md in this folder), then:
//   swarmbuild --plugin build/hesitant.so run --square 21 --robots 10 --algorithm hesitant --param hesitant.p=0.5
//   swarmbuild --plugin build/hesitant.so sweep sweep.toml --out hesitant-sweep

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "swarmbuild/algorithms/engine.hpp"
#include "swarmbuild/algorithms/inert.hpp"
#include "swarmbuild/algorithms/parameters.hpp"
#include "swarmbuild/algorithms/perimeter.hpp"
#include "swarmbuild/algorithms/plugin.hpp"

namespace {

using namespace swarmbuild;
using namespace swarmbuild::algorithms;

/// What each robot remembers between its turns (zeroed by the engine as it sets out).
struct HesitantMemory {
  inert::Memory corner;       ///< Algorithm 1's: a left corner passed, the cell last judged
  std::int32_t declined = 0;  ///< sites declined on this trip
};

/// Its parameters, in the run parameter table's form: `--param hesitant.p=0.5`,
/// `[params.hesitant]` in a config, `"hesitant.p" = [...]` in a sweep's [grid].
const world::ParamInfo kParams[] = {
    {"p", world::ParamKind::real, "1", 0, 1, "", "Probability of attaching at a site Algorithm 1 allows"},
    {"patience", world::ParamKind::integer, "0", 0, 1'000'000, "sites",
     "Sites a robot may decline on one trip before it attaches at the next whatever the draw; 0: no limit"},
};

class Hesitant final : public Algorithm {
 public:
  // the engine inlined into this class's rules (a final class)
  void step(const Scenario& sc, World& w, std::span<world::Observer* const> observers) const override {
    engine_step(*this, sc, w, observers);
  }
  [[nodiscard]] std::string_view name() const override { return "hesitant"; }
  [[nodiscard]] std::string_view description() const override {
    return "Algorithm 1, hesitant: at a site it allows, attach with probability hesitant.p (examples/plugin)";
  }
  [[nodiscard]] std::span<const world::ParamInfo> parameters() const override { return kParams; }
  [[nodiscard]] MemoryLayout robot_memory() const override { return memory_layout<HesitantMemory>(); }
  // as Algorithm 1: robots sense the fenced square's edge, and build sheets and the square only
  [[nodiscard]] bool senses_target() const override { return true; }
  [[nodiscard]] bool builds_shapes() const override { return false; }

  [[nodiscard]] Action at_perimeter(RobotTurn& turn) const override {
    HesitantMemory& mem = turn.memory<HesitantMemory>();
    // Algorithm 1's corner rule, once per cell visited
    const std::int64_t here = turn.robot.perimeter_moves + 1;
    if (mem.corner.evaluated_at == here) return Action::follow;
    mem.corner.evaluated_at = here;
    const inert::Decision d = inert::decide(turn.view, turn.robot.heading, mem.corner, turn.world.rules.inert_fence);
    if (d != inert::Decision::attach) return Action::follow;
    // a site: attach with probability p (no draw at all when p = 1), or when out of patience
    const double p = real_param(*this, turn.scenario.params, "p");
    const std::int64_t patience = integer_param(*this, turn.scenario.params, "patience");
    if (p >= 1.0 || (patience > 0 && mem.declined >= patience) || turn.world.rng.uniform() < p) return Action::attach;
    // declined: the corner counts as passed. Algorithm 1's flag means "the last corner passed
    // was a left one" only because its robots never pass a right corner; kept set past a
    // declined right corner, the robot would attach at the next left corner and leave a gap
    ++mem.declined;
    mem.corner.passed_left_corner = corner_at(turn.view, turn.robot.heading) == Corner::left;
    return Action::follow;
  }

  /// Algorithm 1's signal (§4.1): robots following within two cells forget their left corner.
  void signal_attach(const Scenario& /*sc*/, World& w, const world::Robot& robot) const override {
    for (std::uint32_t i = 0; i < w.robots.size(); ++i) {
      const world::Robot& o = w.robots[i];
      if (&o != &robot && o.phase == world::RobotPhase::follow && lattice::manhattan(o.pos, robot.pos) <= 2)
        w.memory_of<HesitantMemory>(world::RobotId{i}).corner.passed_left_corner = false;
    }
  }

  /// Fig. 11's sites are Algorithm 1's: where it may attach, whatever the draw.
  [[nodiscard]] std::vector<lattice::Cell> sites(const Scenario& sc, const World& w) const override {
    return inert::permissible_sites(sc, w);
  }
};

}  // namespace

SWARMBUILD_PLUGIN(registrar) { registrar.add(std::make_shared<Hesitant>()); }
