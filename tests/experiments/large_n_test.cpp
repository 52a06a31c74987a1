// The large-N limit of §6.1 (Fig. 9, Table 1) at small sizes, with the invariants checked.

#include <gtest/gtest.h>

#include "swarmbuild/experiments/invariants.hpp"
#include "swarmbuild/experiments/large_n.hpp"
#include "swarmbuild/experiments/stats.hpp"

namespace swarmbuild {
namespace {

using experiments::LargeNStep;

TEST(LargeN, UnboundedInertGrowthAttachesExactlyFourBlocksAStepOncePastTheFirstSteps) {
  experiments::InvariantChecker checker(1);
  const auto steps = experiments::large_n_growth("inert", 800, 1, &checker);
  ASSERT_GE(steps.size(), 150U);
  for (const LargeNStep& s : steps) {
    if (s.step <= 5) continue;
    EXPECT_EQ(s.attached, 4) << "step " << s.step;
  }
  EXPECT_TRUE(checker.violations().empty()) << checker.violations().front();
}

TEST(LargeN, CommunicativeGrowthAttachesMoreBlocksEveryStepAndBreaksNoInvariant) {
  experiments::InvariantChecker checker(1);
  const auto steps = experiments::large_n_growth("communicative", 3000, 7, &checker);
  ASSERT_GE(steps.size(), 10U);
  for (std::size_t i = 1; i < steps.size(); ++i)
    EXPECT_GT(steps[i].attached, steps[i - 1].attached) << "step " << i + 1;
  EXPECT_TRUE(checker.violations().empty()) << checker.violations().front();
}

TEST(LargeN, TimeGrowsLinearlyWithSizeForInertBlocksAndAsItsSquareRootForCommunicativeOnes) {
  for (const auto& [a, max, expected] : {std::tuple{"inert", 1200, 1.0}, std::tuple{"communicative", 8000, 0.5}}) {
    std::vector<double> t;
    std::vector<double> n;
    for (const LargeNStep& s : experiments::large_n_growth(a, max, 3)) {
      if (s.step < 10) continue;
      t.push_back(static_cast<double>(s.step));
      n.push_back(static_cast<double>(s.blocks));
    }
    EXPECT_NEAR(experiments::fit_power_law(n, t).slope, expected, 0.05) << a;
  }
}

TEST(LargeN, AnOpenRowTakesOnlyOneFirstBlockAStep) {
  // step 1 from the lone marker: its four sides face four different rows, one block each
  const auto steps = experiments::large_n_growth("communicative", 6, 1);
  ASSERT_FALSE(steps.empty());
  EXPECT_EQ(steps.front().attached, 4);
  EXPECT_EQ(steps.front().blocks, 5);
}

TEST(LargeN, TheSameSeedGivesTheSameGrowth) {
  const auto a = experiments::large_n_growth("communicative", 2000, 11);
  const auto b = experiments::large_n_growth("communicative", 2000, 11);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].blocks, b[i].blocks);
}

}  // namespace
}  // namespace swarmbuild
