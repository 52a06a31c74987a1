// The parameters an algorithm declares itself: set by full name with the table's own checks and
// messages, never held at their default, read by a rule with or without a value held, hashed
// into sweep seeds only when held, and refused at registration when ill-declared.

#include "swarmbuild/algorithms/parameters.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

#include "support/param_algorithm.hpp"
#include "swarmbuild/algorithms/registry.hpp"
#include "swarmbuild/experiments/run.hpp"
#include "swarmbuild/sim/scenarios.hpp"
#include "swarmbuild/sim/step.hpp"

namespace swarmbuild::algorithms {
namespace {

using world::ParamValue;

class AlgorithmParams : public ::testing::Test {
 protected:
  void SetUp() override { testing::register_hesitant(); }
  const Algorithm& hesitant() { return algorithm_named("hesitant"); }
};

TEST_F(AlgorithmParams, AValueIsHeldUnderItsFullNameAndADefaultIsNot) {
  world::Params p;
  EXPECT_EQ(set_algorithm_param(p, "hesitant.p", ParamValue{0.25}), "");
  ASSERT_NE(p.algorithm_params.find("hesitant.p"), nullptr);
  EXPECT_EQ(*p.algorithm_params.find("hesitant.p"), ParamValue{0.25});
  // an integer where a number is wanted becomes a number
  EXPECT_EQ(set_algorithm_param(p, "hesitant.threshold", ParamValue{std::int64_t{0}}), "");
  EXPECT_EQ(*p.algorithm_params.find("hesitant.threshold"), ParamValue{0.0});
  // setting the default drops the value: absent is default, and two ways to say it are equal
  EXPECT_EQ(set_algorithm_param(p, "hesitant.p", ParamValue{std::int64_t{1}}), "");
  EXPECT_EQ(p.algorithm_params.find("hesitant.p"), nullptr);
  world::Params q;
  EXPECT_EQ(set_algorithm_param(q, "hesitant.threshold", ParamValue{0.0}), "");
  EXPECT_EQ(p, q);
  EXPECT_EQ(set_algorithm_param(q, "hesitant.tries", ParamValue{std::int64_t{3}}), "") << "the default";
  EXPECT_EQ(p, q);
  EXPECT_EQ(set_algorithm_param(q, "hesitant.label", ParamValue{std::string("loud")}), "");
  EXPECT_NE(p, q);
}

TEST_F(AlgorithmParams, BadValuesGetTheTablesOneLineMessagesUnderTheFullName) {
  world::Params p;
  EXPECT_EQ(set_algorithm_param(p, "hesitant.p", ParamValue{2.0}), "hesitant.p: 2 is out of range 0..1");
  EXPECT_EQ(set_algorithm_param(p, "hesitant.tries", ParamValue{std::int64_t{0}}),
            "hesitant.tries: 0 is out of range 1..10");
  EXPECT_EQ(set_algorithm_param(p, "hesitant.tries", ParamValue{2.5}), "hesitant.tries: expected an integer");
  EXPECT_EQ(set_algorithm_param(p, "hesitant.loud", ParamValue{std::int64_t{1}}),
            "hesitant.loud: expected true or false");
  EXPECT_EQ(set_algorithm_param(p, "hesitant.label", ParamValue{1.0}), "hesitant.label: expected a string");
  EXPECT_EQ(set_algorithm_param(p, "hesitant.q", ParamValue{1.0}),
            "hesitant.q: unknown parameter 'q' of hesitant; did you mean hesitant.p?");
  EXPECT_EQ(set_algorithm_param(p, "hesitant.nonsense", ParamValue{1.0}),
            "hesitant.nonsense: unknown parameter 'nonsense' of hesitant (known: p, threshold, tries, label, loud)");
  EXPECT_EQ(set_algorithm_param(p, "inert.p", ParamValue{1.0}),
            "inert.p: unknown parameter 'p' of inert (it declares none)");
  EXPECT_EQ(set_algorithm_param(p, "hesitnt.p", ParamValue{1.0}),
            "hesitnt.p: unknown algorithm 'hesitnt'; did you mean hesitant.p?");
  EXPECT_EQ(set_algorithm_param(p, "zzz.p", ParamValue{1.0}).rfind("zzz.p: unknown algorithm 'zzz' (known: ", 0), 0U);
  EXPECT_EQ(set_algorithm_param(p, "p", ParamValue{1.0}),
            "p: an algorithm's parameter is named ALGORITHM.KEY, like hesitant.p");
  EXPECT_EQ(set_algorithm_param(p, "robots", ParamValue{std::int64_t{3}}),
            "robots: a run parameter, not an algorithm's (give it as --robots)");
  EXPECT_TRUE(p.algorithm_params.empty()) << "nothing is held after a problem";
}

TEST_F(AlgorithmParams, TextAssignmentsAreReadAsTheParametersKind) {
  world::Params p;
  EXPECT_EQ(set_algorithm_param_text(p, "hesitant.p=0.5"), "");
  EXPECT_EQ(set_algorithm_param_text(p, "hesitant.tries=7"), "");
  EXPECT_EQ(set_algorithm_param_text(p, "hesitant.loud=true"), "");
  EXPECT_EQ(set_algorithm_param_text(p, "hesitant.label=a=b"), "") << "the value runs to the end";
  EXPECT_EQ(*p.algorithm_params.find("hesitant.label"), ParamValue{std::string("a=b")});
  EXPECT_EQ(*p.algorithm_params.find("hesitant.tries"), ParamValue{std::int64_t{7}});
  EXPECT_EQ(set_algorithm_param_text(p, "hesitant.p=half"), "hesitant.p: expected a number, not 'half'");
  EXPECT_EQ(set_algorithm_param_text(p, "hesitant.p=nan"), "hesitant.p: expected a number, not 'nan'");
  EXPECT_EQ(set_algorithm_param_text(p, "hesitant.tries=1e3"), "hesitant.tries: expected an integer, not '1e3'");
  EXPECT_EQ(set_algorithm_param_text(p, "hesitant.tries=99999999999999999999"),
            "hesitant.tries: 99999999999999999999 is beyond a 64-bit integer");
  EXPECT_EQ(set_algorithm_param_text(p, "hesitant.loud=yes"), "hesitant.loud: expected true or false, not 'yes'");
  EXPECT_EQ(set_algorithm_param_text(p, "hesitant.p"), "hesitant.p: expected ALGORITHM.KEY=VALUE, like hesitant.p=0.5");
  EXPECT_EQ(set_algorithm_param_text(p, "=1"), "=1: expected ALGORITHM.KEY=VALUE, like hesitant.p=0.5");
}

TEST_F(AlgorithmParams, ARuleReadsTheValueHeldOrTheDeclaredDefault) {
  const Algorithm& a = hesitant();
  world::Params p;
  EXPECT_EQ(real_param(a, p, "p"), 1.0);
  EXPECT_EQ(real_param(a, p, "threshold"), 0.5);
  EXPECT_EQ(integer_param(a, p, "tries"), 3);
  EXPECT_EQ(text_param(a, p, "label"), "plain");
  EXPECT_FALSE(boolean_param(a, p, "loud"));
  ASSERT_EQ(set_algorithm_param_text(p, "hesitant.p=0.125"), "");
  ASSERT_EQ(set_algorithm_param_text(p, "hesitant.tries=9"), "");
  ASSERT_EQ(set_algorithm_param_text(p, "hesitant.label=odd"), "");
  ASSERT_EQ(set_algorithm_param_text(p, "hesitant.loud=true"), "");
  EXPECT_EQ(real_param(a, p, "p"), 0.125);
  EXPECT_EQ(integer_param(a, p, "tries"), 9);
  EXPECT_EQ(text_param(a, p, "label"), "odd");
  EXPECT_TRUE(boolean_param(a, p, "loud"));
  EXPECT_EQ(algorithm_param_value(a, p, *find_algorithm_param(a, "threshold")), ParamValue{0.5});
  // a rule asking for what it did not declare, or as another kind, is told so
  EXPECT_THROW((void)real_param(a, p, "q"), std::invalid_argument);
  EXPECT_THROW((void)integer_param(a, p, "p"), std::invalid_argument);
  EXPECT_THROW((void)unsigned_param(a, p, "tries"), std::invalid_argument);
}

TEST_F(AlgorithmParams, CanonicalTextGainsOnlyTheValuesHeldInNameOrder) {
  world::Params p;
  p.algorithm = "hesitant";
  const std::string plain = world::canonical_text(p);
  ASSERT_EQ(set_algorithm_param_text(p, "hesitant.p=1"), "") << "the default";
  EXPECT_EQ(world::canonical_text(p), plain) << "a default changes no seed";
  ASSERT_EQ(set_algorithm_param_text(p, "hesitant.tries=4"), "");
  ASSERT_EQ(set_algorithm_param_text(p, "hesitant.p=0.5"), "");
  EXPECT_EQ(world::canonical_text(p), plain + "hesitant.p=0.5;hesitant.tries=4;");
}

TEST_F(AlgorithmParams, ARunTakesOnlyItsOwnAlgorithmsParameters) {
  world::Params p;
  ASSERT_EQ(set_algorithm_param_text(p, "hesitant.p=0.5"), "");
  p.algorithm = "inert";
  EXPECT_EQ(foreign_param_problem(p), "hesitant.p: a parameter of hesitant, but the algorithm is inert");
  world::Params kept = p;
  keep_own_algorithm_params(kept);
  EXPECT_TRUE(kept.algorithm_params.empty());
  p.algorithm = "hesitant";
  EXPECT_EQ(foreign_param_problem(p), "");
  keep_own_algorithm_params(p);
  EXPECT_EQ(p.algorithm_params.size(), 1U);
}

TEST_F(AlgorithmParams, TheRuleSeesTheRunsValue) {
  // at p = 1 (its default) hesitant is Algorithm 1 run for run; below the threshold it never attaches
  world::Params p;
  p.robots = 8;
  p.seed = 3;
  p.algorithm = "inert";
  const world::Scenario inert = sim::square_scenario(7, p);
  p.algorithm = "hesitant";
  const world::Scenario same = sim::square_scenario(7, p);
  ASSERT_EQ(set_algorithm_param_text(p, "hesitant.p=0.25"), "");
  p.stall_steps = 300;
  const world::Scenario shy = sim::square_scenario(7, p);
  world::World wi = sim::make_world(inert);
  world::World ws = sim::make_world(same);
  world::World wh = sim::make_world(shy);
  const experiments::Summary si = experiments::run(inert, wi);
  const experiments::Summary ss = experiments::run(same, ws);
  const experiments::Summary sh = experiments::run(shy, wh);
  ASSERT_TRUE(si.completed);
  EXPECT_EQ(si.steps, ss.steps);
  EXPECT_EQ(wi.block_cells(), ws.block_cells());
  EXPECT_FALSE(sh.completed);
  EXPECT_EQ(sh.structure_blocks, 1) << "the marker alone";
}

/// Declares what the test gives it.
class Declaring final : public Algorithm {
 public:
  Declaring(std::string name, std::vector<world::ParamInfo> params)
      : name_(std::move(name)), params_(std::move(params)) {}
  [[nodiscard]] std::string_view name() const override { return name_; }
  [[nodiscard]] std::string_view description() const override { return "declares parameters"; }
  [[nodiscard]] std::span<const world::ParamInfo> parameters() const override { return params_; }
  [[nodiscard]] Action at_perimeter(RobotTurn&) const override { return Action::follow; }
  [[nodiscard]] std::vector<Cell> sites(const Scenario&, const World&) const override { return {}; }

 private:
  std::string name_;
  std::vector<world::ParamInfo> params_;
};

TEST_F(AlgorithmParams, AnIllDeclaredParameterIsRefusedAtRegistration) {
  using world::ParamKind;
  const auto problem = [](std::vector<world::ParamInfo> params) {
    return declaration_problem(Declaring("test-declaring", std::move(params)));
  };
  EXPECT_EQ(problem({{"p", ParamKind::real, "0.5", 0, 1, "", ""}}), "");
  EXPECT_EQ(problem({{"p", ParamKind::real, "2", 0, 1, "", ""}}),
            "test-declaring.p: 2 is out of range 0..1 (its declared default)");
  EXPECT_EQ(problem({{"p", ParamKind::integer, "x", 0, 0, "", ""}}),
            "test-declaring.p: expected an integer, not 'x' (its declared default)");
  EXPECT_EQ(problem({{"a.b", ParamKind::real, "0", 0, 0, "", ""}}),
            "algorithm test-declaring: parameter 'a.b': a key is a non-empty name without '.', '=' or blanks");
  EXPECT_EQ(problem({{"p", ParamKind::real, "0", 0, 0, "", ""}, {"p", ParamKind::real, "0", 0, 0, "", ""}}),
            "test-declaring.p: declared twice");
  EXPECT_EQ(problem({{"on", ParamKind::boolean, "true", 0, 1, "", ""}}),
            "test-declaring.on: a boolean or text parameter has no range");
  EXPECT_THROW(register_algorithm(std::make_shared<Declaring>(
                   "test-ill-declared", std::vector<world::ParamInfo>{{"p", ParamKind::real, "2", 0, 1, "", ""}})),
               std::invalid_argument);
  EXPECT_EQ(find_algorithm("test-ill-declared"), nullptr);
  // a number without a range is any finite one, an integer any 64-bit one
  world::ParamValue out;
  const world::ParamInfo free_real{"x", ParamKind::real, "0", 0, 0, "", ""};
  EXPECT_EQ(world::check_param_value(free_real, "t.x", ParamValue{-1e300}, out), "");
  EXPECT_EQ(world::param_value_from_text(free_real, "t.x", "inf", out), "t.x: expected a number, not 'inf'");
  const world::ParamInfo free_int{"n", ParamKind::unsigned_integer, "0", 0, 0, "", ""};
  EXPECT_EQ(world::check_param_value(free_int, "t.n", ParamValue{std::uint64_t{18446744073709551615ULL}}, out), "");
  EXPECT_EQ(world::check_param_value(free_int, "t.n", ParamValue{std::int64_t{-1}}, out),
            "t.n: -1 is beyond a non-negative 64-bit integer");
}

TEST_F(AlgorithmParams, BuiltInAlgorithmsDeclareNone) {
  for (const char* name : {"communicative", "inert", "baseline"})
    EXPECT_TRUE(algorithm_named(name).parameters().empty()) << name;
}

}  // namespace
}  // namespace swarmbuild::algorithms
