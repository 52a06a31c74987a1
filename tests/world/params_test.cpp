// The parameter table: every member of Params once, with its default, range and kind; values
// set through it are checked; the canonical text that sweeps hash into seeds is stable.

#include <gtest/gtest.h>

#include <set>
#include <string>

#include "swarmbuild/world/params.hpp"

namespace swarmbuild::world {
namespace {

TEST(ParamTable, ListsEveryParameterOnceWithTheDefaultTheStructHolds) {
  const Params defaults;
  std::set<std::string_view> names;
  std::size_t visited = 0;
  for_each_param(defaults, [&](const ParamInfo& info, const auto& member) {
    ++visited;
    EXPECT_TRUE(names.insert(info.name).second) << info.name;
    EXPECT_EQ(find_param(info.name), &info);
    // the default as the table shows it is the struct's default
    const std::string shown = value_text(get_param(defaults, info.name));
    if (info.kind == ParamKind::real)
      EXPECT_DOUBLE_EQ(std::stod(std::string(info.default_text)), std::stod(shown)) << info.name;
    else
      EXPECT_EQ(std::string(info.default_text), shown) << info.name;
    (void)member;
  });
  EXPECT_EQ(visited, param_table().size());
  EXPECT_EQ(param_table().front().name, "algorithm");
  EXPECT_EQ(find_param("message_delay")->option(), "--message-delay");
  EXPECT_EQ(find_param("nonsense"), nullptr);
}

TEST(ParamTable, DefaultsAreThePapersSection6Setting) {
  const Params p;
  EXPECT_EQ(p.algorithm, "communicative");
  EXPECT_EQ(p.robots, 10);
  EXPECT_EQ(p.attach_time, 1);
  EXPECT_EQ(p.message_delay, 1);
  EXPECT_EQ(p.caches, 0);
  EXPECT_EQ(p.stall_steps, 12000);
  EXPECT_DOUBLE_EQ(p.give_up_steps, 50.0);
  EXPECT_EQ(find_param("robots")->default_text, "10");
  EXPECT_EQ(find_param("give_up_steps")->default_text, "50.0");
  EXPECT_EQ(find_param("algorithm")->default_text, "communicative");
}

TEST(ParamTable, SettingAValueChecksItsKindAndRange) {
  Params p;
  EXPECT_EQ(set_param(p, "robots", ParamValue{std::int64_t{5}}), "");
  EXPECT_EQ(p.robots, 5);
  EXPECT_EQ(set_param(p, "robots", ParamValue{std::int64_t{0}}), "robots: 0 is out of range 1..100000");
  EXPECT_EQ(set_param(p, "robots", ParamValue{std::string("ten")}), "robots: expected an integer");
  EXPECT_EQ(set_param(p, "robots", ParamValue{2.5}), "robots: expected an integer");
  EXPECT_EQ(p.robots, 5) << "a refused value leaves the parameter as it was";
  EXPECT_EQ(set_param(p, "robots", ParamValue{7.0}), "") << "an integer written as 7.0";
  EXPECT_EQ(p.robots, 7);
  EXPECT_EQ(set_param(p, "entry_radius", ParamValue{std::int64_t{30}}), "");
  EXPECT_DOUBLE_EQ(p.entry_radius, 30.0);
  EXPECT_EQ(set_param(p, "give_up_steps", ParamValue{-1.0}), "give_up_steps: -1 is out of range 0..1000000000000");
  EXPECT_EQ(set_param(p, "seed", ParamValue{std::uint64_t{18446744073709551615ULL}}), "");
  EXPECT_EQ(p.seed, 18446744073709551615ULL);
  EXPECT_EQ(set_param(p, "seed", ParamValue{std::int64_t{-3}}), "seed: -3 is out of range 0..18446744073709551615");
  EXPECT_EQ(set_param(p, "literal_rules", ParamValue{std::int64_t{1}}), "literal_rules: expected true or false");
  EXPECT_EQ(set_param(p, "literal_rules", ParamValue{true}), "");
  EXPECT_TRUE(p.literal_rules);
  EXPECT_EQ(set_param(p, "robts", ParamValue{std::int64_t{1}}), "unknown parameter 'robts'");
  EXPECT_EQ(set_param(p, "max_steps", ParamValue{1e300}), "max_steps: expected an integer");
}

TEST(ParamTable, CanonicalTextKeepsTheSeedsOfEarlierSweeps) {
  // the text a sweep hashes into each run's seed, exactly as versions before the table wrote it
  EXPECT_EQ(canonical_text(Params{}),
            "algorithm=communicative;robots=10;max_steps=0;message_delay=1;attach_time=1;pickup_time=1;"
            "entry_radius=0;entry_margin=4;caches=0;give_up_steps=50;stall_steps=12000;literal_rules=false;");
  Params p;
  p.give_up_steps = 5000.0;
  p.algorithm = "inert";
  EXPECT_NE(canonical_text(p).find("algorithm=inert;"), std::string::npos);
  EXPECT_NE(canonical_text(p).find("give_up_steps=5000;"), std::string::npos);
  p.seed = 99;
  EXPECT_EQ(canonical_text(p).find("seed"), std::string::npos) << "the seed is not part of a point";
}

TEST(ParamTable, TheUnstatedRulesTakeOnlyTheirNamedOptionsAndDefaultToTodaysBehaviour) {
  Params p;
  EXPECT_EQ(p.approach_path, "line");
  EXPECT_EQ(p.give_up_rule, "linear");
  EXPECT_EQ(p.inert_fence, "passed");
  // the defaults stay out of the canonical text, so earlier sweeps keep their seeds
  EXPECT_EQ(canonical_text(p).find("approach_path"), std::string::npos);
  EXPECT_EQ(set_param(p, "approach_path", ParamValue{std::string("random_manhattan")}), "");
  EXPECT_EQ(p.approach_path, "random_manhattan");
  EXPECT_NE(canonical_text(p).find("approach_path=random_manhattan;"), std::string::npos);
  EXPECT_EQ(set_param(p, "approach_path", ParamValue{std::string("zigzag")}),
            "approach_path: unknown rule 'zigzag' (known: line, axis_first, larger_first, random_manhattan)");
  EXPECT_EQ(set_param(p, "give_up_rule", ParamValue{std::string("ahead_blocked")}), "");
  EXPECT_EQ(set_param(p, "give_up_rule", ParamValue{std::string("never")}),
            "give_up_rule: unknown rule 'never' (known: linear, fixed, ahead_blocked)");
  EXPECT_EQ(set_param(p, "inert_fence", ParamValue{std::string("ignored")}), "");
  EXPECT_EQ(set_param(p, "inert_fence", ParamValue{std::string("")}),
            "inert_fence: unknown rule '' (known: passed, ignored)");
}

TEST(ParamTable, ReentryAndUpdateOrderTakeOnlyTheirNamedOptionsAndDefaultToTodaysBehaviour) {
  Params p;
  EXPECT_EQ(p.reenter, "new_point");
  EXPECT_EQ(p.update_order, "sequential_random");
  EXPECT_EQ(canonical_text(p).find("reenter"), std::string::npos);
  EXPECT_EQ(canonical_text(p).find("update_order"), std::string::npos);
  EXPECT_EQ(set_param(p, "reenter", ParamValue{std::string("same_point")}), "");
  EXPECT_NE(canonical_text(p).find("reenter=same_point;"), std::string::npos);
  EXPECT_EQ(set_param(p, "reenter", ParamValue{std::string("anywhere")}),
            "reenter: unknown rule 'anywhere' (known: new_point, same_point)");
  EXPECT_EQ(p.reenter, "same_point");
  EXPECT_EQ(set_param(p, "update_order", ParamValue{std::string("synchronous")}), "");
  EXPECT_NE(canonical_text(p).find("update_order=synchronous;"), std::string::npos);
  EXPECT_EQ(set_param(p, "update_order", ParamValue{std::string("parallel")}),
            "update_order: unknown rule 'parallel' (known: sequential_random, synchronous)");
}

TEST(ParamTable, RangesPrintExactly) {
  EXPECT_EQ(find_param("robots")->range_text(), "1..100000");
  EXPECT_EQ(find_param("seed")->range_text(), "0..18446744073709551615");
  EXPECT_EQ(find_param("algorithm")->range_text(), "");
}

}  // namespace
}  // namespace swarmbuild::world
