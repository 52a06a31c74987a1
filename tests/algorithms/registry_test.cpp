// Algorithms by name: the built-in ones, a program's own, and the engine's two paths (inlined
// for a final class, through the interface otherwise) giving the same run.

#include <gtest/gtest.h>

#include <stdexcept>

#include "support/test_support.hpp"
#include "swarmbuild/algorithms/baseline.hpp"
#include "swarmbuild/algorithms/inert.hpp"
#include "swarmbuild/algorithms/registry.hpp"
#include "swarmbuild/experiments/invariants.hpp"
#include "swarmbuild/experiments/run.hpp"

namespace swarmbuild::algorithms {
namespace {

TEST(Registry, ListsTheBuiltInAlgorithmsInOrder) {
  const auto all = all_algorithms();
  ASSERT_GE(all.size(), 3U);
  EXPECT_EQ(all[0]->name(), "communicative");
  EXPECT_EQ(all[1]->name(), "inert");
  EXPECT_EQ(all[2]->name(), "baseline");
  EXPECT_EQ(find_algorithm("inert"), all[1]);
  EXPECT_EQ(find_algorithm("lazy"), nullptr);
  EXPECT_TRUE(has_side_states(*all[0]));
  EXPECT_FALSE(has_side_states(*all[1]));
  EXPECT_NE(all[0]->repair(), nullptr);
  EXPECT_EQ(all[1]->repair(), nullptr);
  EXPECT_NE(all[1]->disassembly(), nullptr);
  EXPECT_EQ(all[2]->disassembly(), nullptr);
  EXPECT_EQ(all[1]->robot_memory(), memory_layout<inert::Memory>());
  EXPECT_EQ(all[0]->robot_memory().size, 0U);
  EXPECT_FALSE(all[1]->builds_shapes());
  EXPECT_TRUE(all[1]->senses_target());
}

TEST(Registry, AnUnknownNameIsRefusedNamingTheKnownOnes) {
  try {
    (void)algorithm_named("lazy");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(
        std::string(e.what()).rfind("algorithm: unknown algorithm 'lazy' (known: communicative, inert, baseline", 0),
        0U)
        << e.what();
  }
}

/// Forwards every rule to a built-in algorithm but is not final and does not override step(),
/// so the engine runs it through the interface.
class Forwarding : public Algorithm {
 public:
  Forwarding(const Algorithm& inner, std::string name) : inner_(inner), name_(std::move(name)) {}
  [[nodiscard]] std::string_view name() const override { return name_; }
  [[nodiscard]] std::string_view description() const override { return "forwards to a built-in algorithm"; }
  [[nodiscard]] bool senses_target() const override { return inner_.senses_target(); }
  [[nodiscard]] bool builds_shapes() const override { return inner_.builds_shapes(); }
  [[nodiscard]] MemoryLayout robot_memory() const override { return inner_.robot_memory(); }
  [[nodiscard]] Action at_perimeter(RobotTurn& turn) const override { return inner_.at_perimeter(turn); }
  void signal_attach(const Scenario& sc, World& w, const Robot& r) const override { inner_.signal_attach(sc, w, r); }
  // the inner algorithm's capabilities, handed out as they are (a capability need not be
  // implemented by the algorithm object itself)
  [[nodiscard]] const BlockRule* blocks() const override { return inner_.blocks(); }
  [[nodiscard]] const Disassembly* disassembly() const override { return inner_.disassembly(); }
  [[nodiscard]] const Repair* repair() const override { return inner_.repair(); }
  [[nodiscard]] const Reuse* reuse() const override { return inner_.reuse(); }
  [[nodiscard]] const LocalSites* local_sites() const override { return inner_.local_sites(); }
  [[nodiscard]] std::vector<Cell> sites(const Scenario& sc, const World& w) const override {
    return inner_.sites(sc, w);
  }
  [[nodiscard]] bool may_progress(const Scenario& sc, const World& w) const override {
    return inner_.may_progress(sc, w);
  }

 private:
  const Algorithm& inner_;
  std::string name_;
};

/// Attaches at every perimeter cell, whatever Fig. 2 says: the world must refuse. It tries each
/// cell once, remembering in its robots' memory where it last tried.
class Reckless final : public Algorithm {
 public:
  struct Memory {
    std::int64_t tried_at = 0;  ///< one more than perimeter_moves at the last try
  };
  [[nodiscard]] std::string_view name() const override { return "test-reckless"; }
  [[nodiscard]] std::string_view description() const override { return "attaches everywhere"; }
  [[nodiscard]] MemoryLayout robot_memory() const override { return memory_layout<Memory>(); }
  [[nodiscard]] Action at_perimeter(RobotTurn& turn) const override {
    Memory& m = turn.memory<Memory>();
    if (m.tried_at == turn.robot.perimeter_moves + 1) return Action::follow;
    m.tried_at = turn.robot.perimeter_moves + 1;
    return Action::attach;
  }
  [[nodiscard]] std::vector<Cell> sites(const Scenario&, const World&) const override { return {}; }
};

TEST(Registry, AProgramsOwnAlgorithmRunsThroughTheSameEngineAsTheBuiltInOnes) {
  register_algorithm(std::make_shared<Forwarding>(algorithm_named("communicative"), "test-forward-communicative"));
  register_algorithm(std::make_shared<Forwarding>(algorithm_named("inert"), "test-forward-inert"));
  EXPECT_THROW(register_algorithm(std::make_shared<Forwarding>(algorithm_named("inert"), "inert")),
               std::invalid_argument);
  for (const auto& [builtin, forward] :
       {std::pair{"communicative", "test-forward-communicative"}, std::pair{"inert", "test-forward-inert"}}) {
    world::Params p;
    p.robots = 20;
    p.seed = 5;
    p.algorithm = builtin;
    const world::Scenario a = sim::square_scenario(15, p);
    p.algorithm = forward;
    const world::Scenario b = sim::square_scenario(15, p);
    world::World wa = sim::make_world(a);
    world::World wb = sim::make_world(b);
    const experiments::Summary sa = experiments::run(a, wa);
    const experiments::Summary sb = experiments::run(b, wb);
    EXPECT_TRUE(sa.completed) << builtin;
    EXPECT_EQ(sa.steps, sb.steps) << builtin;
    EXPECT_EQ(wa.block_cells(), wb.block_cells()) << builtin << ": the inlined and the virtual engine differ";
    EXPECT_EQ(sa.messages_sent, sb.messages_sent);
    EXPECT_EQ(sa.robot_moves, sb.robot_moves);
  }
}

TEST(Registry, TheWorldRefusesWhatAnAlgorithmGetsWrong) {
  register_algorithm(std::make_shared<Reckless>());
  world::Params p;
  p.algorithm = "test-reckless";
  p.robots = 10;
  p.stall_steps = 500;
  const world::Scenario sc = sim::square_scenario(9, p);
  world::World w = sim::make_world(sc);
  experiments::InvariantChecker checker;
  sim::Observer* obs[] = {&checker};
  const experiments::Summary s = experiments::run(sc, w, obs);
  EXPECT_GT(s.refused_attachments, 0);
  // every block the world let in obeyed Fig. 2 and lies in the target, and the structure is whole
  for (const lattice::Cell c : w.block_cells()) EXPECT_TRUE(sc.target.contains(c));
  for (const std::string& v : experiments::check_invariants(sc, w))
    EXPECT_TRUE(v.find("connected") == std::string::npos && v.find("outside") == std::string::npos) << v;
}

}  // namespace
}  // namespace swarmbuild::algorithms
