#pragma once
/// \file
/// Writing output files whole or not at all: content goes to a temporary file beside the
/// target and is renamed into place, so a failed run never leaves a partial file behind.

#include <stdexcept>
#include <string>
#include <string_view>

namespace swarmbuild::output {

/// Thrown when an output file cannot be written; what() is "FILE: cannot write: <reason>".
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Writes `content` to `path` atomically ("-" writes to standard output).
void write_file_atomic(const std::string& path, std::string_view content);

/// Checks up front that `path` could be written (its folder exists and is writable), so a long
/// run does not end in a write error. "-" always passes.
void check_writable(const std::string& path);

}  // namespace swarmbuild::output
