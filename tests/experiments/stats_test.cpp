// The statistics of §6: means with standard errors, least-squares lines and power-law fits.

#include <gtest/gtest.h>

#include <cmath>

#include "swarmbuild/experiments/seeds.hpp"
#include "swarmbuild/experiments/stats.hpp"

namespace swarmbuild {
namespace {

TEST(Stats, MeanAndStandardErrorOfASmallSample) {
  const std::vector<double> v = {1.0, 2.0, 3.0, 4.0};
  const auto m = experiments::mean_error(v);
  EXPECT_DOUBLE_EQ(m.mean, 2.5);
  EXPECT_NEAR(m.stderr_, std::sqrt(5.0 / 3.0 / 4.0), 1e-12);
  EXPECT_EQ(m.count, 4U);
}

TEST(Stats, AnExactLineHasItsSlopeAndNoStandardError) {
  const std::vector<double> x = {1, 2, 3, 4, 5};
  const std::vector<double> y = {3, 5, 7, 9, 11};
  const auto f = experiments::fit_line(x, y);
  EXPECT_NEAR(f.slope, 2.0, 1e-12);
  EXPECT_NEAR(f.intercept, 1.0, 1e-12);
  EXPECT_NEAR(f.slope_stderr, 0.0, 1e-12);
  EXPECT_NEAR(f.r_squared, 1.0, 1e-12);
}

TEST(Stats, TheSlopesStandardErrorMatchesTheTextbookFormula) {
  const std::vector<double> x = {0, 1, 2, 3};
  const std::vector<double> y = {0, 2, 1, 3};
  // by hand: Sxx = 5, Sxy = 4, Syy = 5, so slope 0.8, RSS = 5 - 0.8 * 4 = 1.8 on 2 degrees of freedom
  const auto f = experiments::fit_line(x, y);
  EXPECT_NEAR(f.slope, 0.8, 1e-12);
  EXPECT_NEAR(f.slope_stderr, std::sqrt(1.8 / 2.0 / 5.0), 1e-12);
}

TEST(Stats, APowerLawFitRecoversTheExponentAndSkipsNonPositivePoints) {
  std::vector<double> x;
  std::vector<double> y;
  for (int n = 0; n <= 100; ++n) {
    x.push_back(n);
    y.push_back(3.0 * std::pow(static_cast<double>(n), 0.61));
  }
  const auto f = experiments::fit_power_law(x, y);
  EXPECT_NEAR(f.slope, 0.61, 1e-9);
  EXPECT_EQ(f.points, 100U);
}

TEST(Seeds, ARunsSeedDependsOnTheExperimentTheParametersAndTheRunOnly) {
  using experiments::run_seed;
  const auto s = run_seed(1, "robots", "algorithm=inert;robots=5", 3);
  EXPECT_EQ(s, run_seed(1, "robots", "algorithm=inert;robots=5", 3));
  EXPECT_NE(s, run_seed(2, "robots", "algorithm=inert;robots=5", 3));
  EXPECT_NE(s, run_seed(1, "sites", "algorithm=inert;robots=5", 3));
  EXPECT_NE(s, run_seed(1, "robots", "algorithm=inert;robots=50", 3));
  EXPECT_NE(s, run_seed(1, "robots", "algorithm=inert;robots=5", 4));
}

}  // namespace
}  // namespace swarmbuild
