#pragma once
// Checks the command line applies to an option's text before it is converted, so that what
// CLI11's conversions would take silently (a seed of -1 wrapping to 2^64-1, NaN passing every
// range, an empty file name meaning "no file") is refused with the option's name.

#include <CLI/CLI.hpp>
#include <string>
#include <utility>
#include <vector>

namespace swarmbuild::app {

/// A decimal number in 0..2^64-1: digits only, no sign, no spaces, nothing beyond the range.
[[nodiscard]] CLI::Validator decimal_u64();

/// A finite number (not NaN, not infinite) in lo..hi.
[[nodiscard]] CLI::Validator finite_range(double lo, double hi);

/// Not the empty string (a file or folder name).
[[nodiscard]] CLI::Validator non_empty();

/// The first of `outputs` that names one of `inputs`, both (option, path) pairs, as "OPTION:
/// PATH is the file INPUT reads (PATH); an output may not overwrite an input", or "" when none
/// does. Paths are compared resolved (relative paths, `..`, symbolic links, and hard links of
/// an existing file); empty paths and "-" are skipped.
[[nodiscard]] std::string output_overwrites_input(const std::vector<std::pair<std::string, std::string>>& outputs,
                                                  const std::vector<std::pair<std::string, std::string>>& inputs);

/// Makes every option of `app` and its subcommands that takes a value, however it was added,
/// read its text the one way: never the next option (CLI11 takes the argument after an option
/// as its value even when it is "--quiet": a value beginning with "--" is refused, write
/// ./--name for such a file); an integer option takes decimal digits only (a '-' first for a
/// signed one), with leading zeros dropped before CLI11 converts it, since CLI11 reads "021" as
/// octal 17 and "0x1f" as 31; a floating option takes a finite decimal number (no NaN, no
/// infinity, no hex). Call it once every option is added.
void check_every_value(CLI::App& app);

}  // namespace swarmbuild::app

namespace swarmbuild::app {

/// Bad input: one line on stderr, "error: " and `message` with every control character (a newline
/// or an escape byte in a file name) written as \n, \t or \xHH, so the report stays one line;
/// returns exit status 2.
int fail(const std::string& message);

}  // namespace swarmbuild::app
