#pragma once
/// \file
/// Runs a scenario with every recorder attached at once and checks that each recording agrees
/// with the world it came from (docs/testing.md, "Every recorder with every feature"): the trace
/// (through its file bytes and back) frame by frame against the world (frame_check.hpp), the
/// trace's series against the live series row by row, the invariants of the construction after
/// every step, the final grid against the structure, the terminal view's last frame against the
/// target that holds at the end, and, when a folder is given, every picture written. The
/// combination tests and the run fuzzer share it.

#include <string>
#include <vector>

#include "swarmbuild/experiments/run.hpp"
#include "swarmbuild/render/outputs.hpp"
#include "swarmbuild/world/scenario.hpp"

namespace swarmbuild::render {

/// What to record beside the trace and the series.
struct RecordingCheck {
  /// A folder to write the pictures of `outputs` into (empty: no pictures).
  std::string folder;
  /// The pictures, written into `folder` (file names are made there: see check_recordings()).
  bool snapshots = false;
  bool panel = false;
  bool html = false;
  bool video = false;
  /// Check the invariants of the construction after every step (not for a disassembly).
  bool invariants = true;
};

/// What a checked run did and every disagreement found.
struct RecordingResult {
  experiments::Summary summary;
  /// One line each; empty when every recording agrees with the world.
  std::vector<std::string> problems;
};

/// Builds the world of `sc`, runs it with the trace, series, terminal-view and frame-tape
/// observers, and checks every recording (see the file comment). Never throws for a recording
/// that disagrees: it is reported in `problems`. Throws std::invalid_argument when `sc` cannot be
/// built (sim::make_world's errors).
[[nodiscard]] RecordingResult check_recordings(const world::Scenario& sc, const RecordingCheck& what = {});

}  // namespace swarmbuild::render
