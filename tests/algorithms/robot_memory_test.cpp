// An algorithm's own robot memory through the engine: kept from turn to turn, zeroed each time
// a robot sets out for the structure, apart for each robot, and the same run whether the
// engine inlines the rule or calls it through the interface.

#include <gtest/gtest.h>

#include <cstdint>
#include <memory>

#include "support/test_support.hpp"
#include "swarmbuild/algorithms/baseline.hpp"
#include "swarmbuild/algorithms/engine.hpp"
#include "swarmbuild/algorithms/registry.hpp"

namespace swarmbuild::algorithms {
namespace {

/// Follows the perimeter for `patience` turns of a trip, then attaches where the baseline would.
class Patient : public Algorithm {
 public:
  struct Memory {
    std::int64_t turns;       ///< turns at the perimeter this trip
    std::int64_t first_step;  ///< the step of its first turn this trip, plus one
    std::uint32_t robot;      ///< which robot, plus one, as it saw itself
  };
  Patient(std::string name, int patience) : name_(std::move(name)), patience_(patience) {}
  [[nodiscard]] std::string_view name() const override { return name_; }
  [[nodiscard]] std::string_view description() const override { return "test: waits its turns"; }
  [[nodiscard]] MemoryLayout robot_memory() const override { return memory_layout<Memory>(); }
  [[nodiscard]] bool senses_target() const override { return true; }
  [[nodiscard]] bool keeps_construction_invariants() const override { return false; }
  [[nodiscard]] Action at_perimeter(RobotTurn& turn) const override {
    Memory& m = turn.memory<Memory>();
    if (m.turns == 0) m.first_step = turn.world.step + 1;
    if (m.robot != 0 && m.robot != turn.id.value + 1) ++crossed_;
    m.robot = turn.id.value + 1;
    ++m.turns;
    if (m.turns < patience_ || turn.view.here_fenced_out() || !baseline::attachable(turn.view)) return Action::follow;
    return Action::attach;
  }
  [[nodiscard]] std::vector<Cell> sites(const Scenario& sc, const World& w) const override {
    return baseline::open_sites(sc, w);
  }
  mutable int crossed_ = 0;  ///< turns that found another robot's memory

 private:
  std::string name_;
  int patience_;
};

/// The same rule as a final class with the engine inlined.
class PatientInlined final : public Patient {
 public:
  using Patient::Patient;
  void step(const Scenario& sc, World& w, std::span<world::Observer* const> observers) const override {
    engine_step(*this, sc, w, observers);
  }
};

/// Checks after every step that no robot on its way to the structure remembers anything.
struct FreshOnTheWay : sim::Observer {
  int checked = 0;
  int violations = 0;
  void on_step(const world::Scenario&, const world::World& w) override {
    auto& mem = const_cast<world::World&>(w);
    for (std::uint32_t i = 0; i < w.robots.size(); ++i) {
      if (w.robots[i].phase != world::RobotPhase::approach) continue;
      ++checked;
      const auto& m = mem.memory_of<Patient::Memory>(world::RobotId{i});
      if (m.turns != 0 || m.first_step != 0 || m.robot != 0) ++violations;
    }
  }
};

TEST(RobotMemory, IsKeptBetweenTurnsAndZeroedAsARobotSetsOut) {
  auto patient = std::make_shared<Patient>("test-patient", 3);
  register_algorithm(patient);
  for (const int caches : {0, 2}) {
    world::Params p;
    p.algorithm = "test-patient";
    p.robots = 12;
    p.seed = 4;
    p.caches = caches;
    p.stall_steps = 2000;
    const world::Scenario sc = sim::square_scenario(9, p);
    world::World w = sim::make_world(sc);
    FreshOnTheWay fresh;
    sim::Observer* obs[] = {&fresh};
    const experiments::Summary s = experiments::run(sc, w, obs);
    EXPECT_GT(s.structure_blocks, 10) << "caches " << caches;
    EXPECT_GT(fresh.checked, 100) << "caches " << caches;
    EXPECT_EQ(fresh.violations, 0) << "caches " << caches << ": a robot set out remembering its last trip";
    EXPECT_EQ(patient->crossed_, 0) << "a robot read another's memory";
    EXPECT_EQ(w.memory.robots(), w.robots.size());
    EXPECT_EQ(w.memory.size(), sizeof(Patient::Memory));
  }
}

TEST(RobotMemory, TheInlinedAndTheVirtualEngineGiveTheSameRun) {
  register_algorithm(std::make_shared<Patient>("test-patient-virtual", 4));
  register_algorithm(std::make_shared<PatientInlined>("test-patient-inlined", 4));
  experiments::Summary runs[2];
  std::vector<Cell> cells[2];
  int k = 0;
  for (const char* name : {"test-patient-virtual", "test-patient-inlined"}) {
    world::Params p;
    p.algorithm = name;
    p.robots = 15;
    p.seed = 9;
    p.stall_steps = 2000;
    const world::Scenario sc = sim::square_scenario(11, p);
    world::World w = sim::make_world(sc);
    runs[k] = experiments::run(sc, w);
    cells[k++] = w.block_cells();
  }
  EXPECT_EQ(runs[0].steps, runs[1].steps);
  EXPECT_EQ(runs[0].robot_moves, runs[1].robot_moves);
  EXPECT_EQ(cells[0], cells[1]);
}

/// Reads a memory struct it never declared.
class Forgetful final : public Algorithm {
 public:
  [[nodiscard]] std::string_view name() const override { return "test-forgetful"; }
  [[nodiscard]] std::string_view description() const override { return "test: declares no memory"; }
  [[nodiscard]] Action at_perimeter(RobotTurn& turn) const override {
    ++turn.memory<std::int64_t>();
    return Action::follow;
  }
  [[nodiscard]] std::vector<Cell> sites(const Scenario&, const World&) const override { return {}; }
};

TEST(RobotMemory, ARuleThatReadsUndeclaredMemoryFailsAtItsFirstTurn) {
  register_algorithm(std::make_shared<Forgetful>());
  world::Params p;
  p.algorithm = "test-forgetful";
  p.robots = 2;
  const world::Scenario sc = sim::square_scenario(5, p);
  world::World w = sim::make_world(sc);
  EXPECT_THROW(experiments::run(sc, w), std::logic_error);
}

}  // namespace
}  // namespace swarmbuild::algorithms
