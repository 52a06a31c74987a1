#pragma once
// Checks the command line applies to an option's text before it is converted, so that what
// CLI11's conversions would take silently (a seed of -1 wrapping to 2^64-1, NaN passing every
// range, an empty file name meaning "no file") is refused with the option's name.

#include <CLI/CLI.hpp>

namespace swarmbuild::app {

/// A decimal number in 0..2^64-1: digits only, no sign, no spaces, nothing beyond the range.
[[nodiscard]] CLI::Validator decimal_u64();

/// A finite number (not NaN, not infinite) in lo..hi.
[[nodiscard]] CLI::Validator finite_range(double lo, double hi);

/// Not the empty string (a file or folder name).
[[nodiscard]] CLI::Validator non_empty();

}  // namespace swarmbuild::app

namespace swarmbuild::app {

/// Bad input: one line on stderr, "error: " and `message` with every control character (a newline
/// or an escape byte in a file name) written as \n, \t or \xHH, so the report stays one line;
/// returns exit status 2.
int fail(const std::string& message);

}  // namespace swarmbuild::app
