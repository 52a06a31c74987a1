#pragma once
/// \file
/// The render outputs a user can ask of `swarmbuild run` and `swarmbuild replay`
/// (docs/visualisation.md): snapshots, a panel, a browser replay, a trace file and a video, all
/// drawn from one recorded Trace after the run.

#include <cstdint>
#include <string>
#include <vector>

#include "swarmbuild/render/trace.hpp"
#include "swarmbuild/world/params.hpp"

namespace swarmbuild::render {

/// What to draw and where. Zero means "not given" (a default applies); the CLI checks ranges.
struct RenderOptions {
  std::string snapshots_dir;     ///< --snapshots DIR: PNG (and SVG) snapshots every K steps and at the end
  std::int64_t every = 0;        ///< --every K (0: about 12 snapshots over the run)
  bool svg = false;              ///< --svg: SVG snapshots beside the PNGs
  std::string panel_file;        ///< --panel FILE.png|.svg: one contact sheet of the snapshots
  int panel_columns = 0;         ///< --panel-columns N (0: about square)
  int panel_max = 0;             ///< --panel-max N tiles (0: 36); more snapshots are thinned evenly
  bool side_states = false;      ///< --side-states: colour block sides as in Fig. 6
  int cell_px = 0;               ///< --cell-px N pixels per cell (0: 16, smaller for huge views)
  std::string html_file;         ///< --html FILE: self-contained browser replay
  std::string trace_file;        ///< --trace FILE (run only): the compact trace, for `replay`
  std::string video_file;        ///< --video FILE.mp4|.mkv|.mov|.webm through ffmpeg
  double video_fps = 0;          ///< --video-fps F (0: 30)
  std::int64_t video_every = 0;  ///< --video-every K steps per frame (0: the run in at most 20 s)

  /// True when any output is asked for (and so the run must be recorded).
  [[nodiscard]] bool any() const {
    return !snapshots_dir.empty() || !panel_file.empty() || !html_file.empty() || !trace_file.empty() ||
           !video_file.empty();
  }
};

inline constexpr int kDefaultCellPx = 16;
inline constexpr int kDefaultPanelMax = 36;
inline constexpr double kDefaultVideoFps = 30.0;
/// Snapshots taken when --every is not given.
inline constexpr std::int64_t kDefaultSnapshots = 12;

/// Checks, before a run starts, that the options make sense together and that every output can
/// be written. `has_sides`: the run's blocks keep side states (communicative). Throws
/// output::OutputError whose what() names the option ("--panel: ...") for an "error:" line.
void check_outputs(const RenderOptions& o, bool has_sides);

/// Checks, once the world is built, that the pictures asked for can be drawn for a view of
/// `view` (a finite target's: its box, the caches and the margin), so that a run is not made
/// for a picture refused afterwards. Throws output::OutputError naming the option.
void check_image_size(const RenderOptions& o, lattice::Box view);

/// Writes every output asked for in `o`, drawn from `t`. Notes (a thinned panel) go to stderr
/// unless `quiet`. Throws output::OutputError; each file is written whole or not at all.
void write_outputs(const Trace& t, const RenderOptions& o, bool quiet);

/// The steps snapshots are taken at: step 0 (the marker alone, or the structure a disassembly
/// starts from), every `every` steps (0: about kDefaultSnapshots over the run) and the last step.
[[nodiscard]] std::vector<std::int64_t> snapshot_steps(std::int64_t last_step, std::int64_t every);

/// What a run's pictures and report line call it: the target's name, then each target that
/// takes over, in the order they do ("mit.txt then u.txt at 300").
[[nodiscard]] std::string run_title(const std::string& name, const world::Params& p);

/// The file name of the snapshot at `step` ("step-000120.png"), padded for `last_step`.
[[nodiscard]] std::string snapshot_name(std::int64_t step, std::int64_t last_step, const char* extension);

}  // namespace swarmbuild::render
