#pragma once
// The CLI side of render/ (docs/visualisation.md): the image, replay, trace and video options
// of `run`, and the `replay` command that draws the same outputs from a recorded trace.

#include <CLI/CLI.hpp>
#include <memory>
#include <string>

#include "swarmbuild/render/outputs.hpp"
#include "swarmbuild/render/trace_recorder.hpp"

namespace swarmbuild::app {

/// Adds --snapshots, --every, --svg, --panel, --panel-columns, --panel-max, --side-states,
/// --cell-px, --html, --video, --video-fps, --video-every to `cmd`, and --trace when `with_trace`.
void add_render_options(CLI::App& cmd, render::RenderOptions& o, bool with_trace = true);

/// The `replay` command: options bound at registration, run after parsing.
class RenderCommands {
 public:
  explicit RenderCommands(CLI::App& app);
  /// True when the command line chose `replay`.
  [[nodiscard]] bool parsed() const { return replay_->parsed(); }
  /// Runs it; returns the exit status (0 done, 2 bad input).
  [[nodiscard]] int run() const;
  /// What `replay` refuses in its options before it reads the trace (no output asked for, an
  /// output option without its output, two outputs in one file), or "" (fuzz/cli_fuzz.cpp).
  [[nodiscard]] std::string problem_without_files() const;

 private:
  CLI::App* replay_;
  std::string trace_file_;
  render::RenderOptions options_;
  std::string series_file_;
  std::int64_t series_every_ = 1;
  bool quiet_ = false;
};

/// Registers `swarmbuild replay TRACE ...` on `app`. Keep the result alive until dispatch.
[[nodiscard]] std::unique_ptr<RenderCommands> register_render_commands(CLI::App& app);

}  // namespace swarmbuild::app
