#pragma once
/// \file
/// Reading an input file (a shape file, a run config, a sweep config) whole, for every reader of
/// the program: only a regular file is read, and nothing ever waits on one that is not (a FIFO
/// or a device is opened without blocking and refused), so a bad name cannot hang a command.

#include <cstdint>
#include <string>

namespace swarmbuild::output {

/// A file's whole content, or what stopped it being read.
struct InputText {
  std::string text;     ///< the bytes, when `problem` is empty
  std::string problem;  ///< "" or "cannot read: Is a directory" ("FILE: " is the caller's)
};

/// Reads the regular file at `path` (a symbolic link is followed), at most `max_bytes`. Refused,
/// in `problem`: a name holding a NUL byte (which the system would cut there), a name that does
/// not open ("cannot read: No such file or directory"), a folder ("cannot read: Is a directory"),
/// anything else that is not a regular file ("cannot read: not a regular file (a FIFO, a device
/// or a socket)"), and a file over the bound ("file is larger than the limit of N bytes").
[[nodiscard]] InputText read_input_file(const std::string& path, std::uint64_t max_bytes);

}  // namespace swarmbuild::output
