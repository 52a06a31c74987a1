#pragma once
/// \file
/// The statistics §6 reports: means with standard errors, and least-squares lines (the dashed
/// fits of Fig. 8, the exponents of Table 1) with the standard error of their slope.

#include <cstdint>
#include <span>
#include <vector>

namespace swarmbuild::experiments {

/// A sample's mean and the standard error of that mean (0 for fewer than two values).
struct MeanError {
  double mean = 0.0;
  double stderr_ = 0.0;
  std::size_t count = 0;
};
[[nodiscard]] MeanError mean_error(std::span<const double> values);

/// An ordinary least-squares line y = intercept + slope * x.
struct LineFit {
  double slope = 0.0;
  double intercept = 0.0;
  /// Standard error of the slope from the residuals (n - 2 degrees of freedom).
  double slope_stderr = 0.0;
  double r_squared = 0.0;
  std::size_t points = 0;
};
/// Fits a line through (x[i], y[i]). Precondition: x.size() == y.size().
[[nodiscard]] LineFit fit_line(std::span<const double> x, std::span<const double> y);

/// Fits log y against log x (base 10) over the points with x > 0 and y > 0: the slope is the
/// exponent of a power law y ~ x^slope, as on the log-log plots of Fig. 8 and Fig. 9.
[[nodiscard]] LineFit fit_power_law(std::span<const double> x, std::span<const double> y);

}  // namespace swarmbuild::experiments
