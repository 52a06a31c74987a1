#include "commands_render.hpp"

#include "validators.hpp"

#include <unistd.h>

#include <cstdio>

#include "swarmbuild/experiments/series.hpp"
#include "swarmbuild/output/files.hpp"
#include "swarmbuild/render/trace.hpp"
#include "swarmbuild/render/trace_series.hpp"

namespace swarmbuild::app {

void add_render_options(CLI::App& cmd, render::RenderOptions& o, bool with_trace) {
  cmd.add_option("--snapshots", o.snapshots_dir,
                 "Write PNG snapshots of the world to DIR every --every steps and at the end")
      ->check(non_empty());
  cmd.add_option("--every", o.every, "Steps between snapshots (default: about 12 over the run)")
      ->check(CLI::Range(std::int64_t{1}, std::int64_t{1'000'000'000'000}));
  cmd.add_flag("--svg", o.svg, "Also write each snapshot as SVG");
  cmd.add_option("--panel", o.panel_file,
                 "Write one contact sheet of the snapshots (FILE.png or FILE.svg), like Figs. 5 and 7")
      ->check(non_empty());
  cmd.add_option("--panel-columns", o.panel_columns, "Tiles per row in the panel (default: about square)")
      ->check(CLI::Range(1, 100));
  cmd.add_option("--panel-max", o.panel_max, "Most tiles in the panel; more snapshots are thinned evenly (default: 36)")
      ->check(CLI::Range(1, 400));
  cmd.add_flag("--side-states", o.side_states,
               "Colour each block side by its state, as in Fig. 6 (communicative blocks)");
  cmd.add_option("--cell-px", o.cell_px, "Pixels per lattice cell in images and video (default: 16)")
      ->check(CLI::Range(1, 256));
  cmd.add_option("--html", o.html_file, "Write a self-contained replay of the run to open in a browser")
      ->check(non_empty());
  if (with_trace)
    cmd.add_option("--trace", o.trace_file,
                   "Record the run's compact trace to FILE (for `swarmbuild replay` or the viewer)")
        ->check(non_empty());
  cmd.add_option("--video", o.video_file, "Encode a video (FILE.mp4, .mkv, .mov or .webm) with ffmpeg")
      ->check(non_empty());
  cmd.add_option("--video-fps", o.video_fps, "Frames a second in the video (default: 30)")
      ->check(finite_range(1.0, 240.0));
  cmd.add_option("--video-every", o.video_every, "Steps per video frame (default: the run in at most 20 seconds)")
      ->check(CLI::Range(std::int64_t{1}, std::int64_t{1'000'000'000'000}));
}

RenderCommands::RenderCommands(CLI::App& app)
    : replay_(
          app.add_subcommand("replay", "Draw snapshots, a panel, a browser replay or a video from a recorded trace")) {
  replay_->add_option("TRACE", trace_file_, "Trace file written by `swarmbuild run --trace FILE`")->required();
  add_render_options(*replay_, options_, false);
  CLI::Option* series =
      replay_
          ->add_option("--series", series_file_,
                       "Write per-step data as CSV from the trace, the columns of `run --series` (a trace of format "
                       "version 1 or 2 holds no messages_in_flight or give_ups: they are left empty)")
          ->check(non_empty());
  replay_->add_option("--series-every", series_every_, "A --series row every K steps (and at the last step)")
      ->check(CLI::Range(std::int64_t{1}, std::int64_t{1'000'000'000'000}))
      ->capture_default_str()
      ->needs(series);
  replay_->add_flag("--quiet", quiet_, "Print nothing on success");
}

int RenderCommands::run() const {
  if (const std::string problem = problem_without_files(); !problem.empty()) return fail(problem);
  render::Trace trace;
  try {
    trace = render::read_trace_file(trace_file_);
  } catch (const render::TraceError& e) {
    return fail(std::string("TRACE: ") + e.what());
  }
  try {
    render::check_outputs(options_, trace.has_sides);
    if (!series_file_.empty()) output::check_writable(series_file_);
    // all the outputs or none: each is staged beside its target, then all are renamed into place
    output::Transaction outputs;
    if (!series_file_.empty()) {
      // the seven columns of `run --series`; those an older trace lacks are left empty
      const std::vector<std::string_view> missing = render::missing_series_columns(trace);
      output::write_file_atomic(series_file_,
                                experiments::series_csv(render::series_from_trace(trace, series_every_), {}, missing));
    }
    if (options_.any()) render::write_outputs(trace, options_, quiet_);
    outputs.commit();
  } catch (const output::OutputError& e) {
    return fail(e.what());
  } catch (const render::TraceError& e) {
    return fail(std::string("TRACE: ") + e.what());
  }
  // said once everything is written (a failing output's error stays the only line)
  if (!series_file_.empty() && !trace.has_counts() && !quiet_)
    std::fprintf(stderr,
                 "note: --series: %s is a trace of format version 1 or 2, which holds no messages or give-ups: "
                 "messages_in_flight and give_ups are left empty\n",
                 trace_file_.c_str());
  if (!quiet_ && output::own_descriptor(series_file_) != STDOUT_FILENO) {
    // the blocks in the structure at the end, as the run's report counts them (not those ever placed)
    std::size_t blocks = 0;
    for (std::size_t b = 0; b < trace.blocks.size(); ++b) blocks += trace.shows(b, trace.last_step()) ? 1 : 0;
    std::printf("replayed %s: %lld steps, %zu of %lld blocks, %d robots\n",
                trace.info.value("name", std::string("trace")).c_str(), static_cast<long long>(trace.last_step()),
                blocks, static_cast<long long>(trace.goal_at(trace.last_step())), trace.robot_count);
  }
  return 0;
}

std::string RenderCommands::problem_without_files() const {
  if (!options_.any() && series_file_.empty())
    return "replay: give at least one of --html, --snapshots, --panel, --video or --series";
  // an output may not overwrite the trace it is made from
  if (std::string problem = output_overwrites_input({{"--series", series_file_},
                                                     {"--html", options_.html_file},
                                                     {"--panel", options_.panel_file},
                                                     {"--video", options_.video_file}},
                                                    {{"TRACE", trace_file_}});
      !problem.empty())
    return problem;
  try {
    output::check_distinct({{"TRACE", trace_file_},
                            {"--series", series_file_},
                            {"--html", options_.html_file},
                            {"--panel", options_.panel_file},
                            {"--video", options_.video_file},
                            {"--snapshots", options_.snapshots_dir}});
    // whether the trace holds side states is known once it is read: allow them here
    render::check_outputs(options_, true);
  } catch (const output::OutputError& e) {
    return e.what();
  }
  return {};
}

std::unique_ptr<RenderCommands> register_render_commands(CLI::App& app) {
  return std::make_unique<RenderCommands>(app);
}

}  // namespace swarmbuild::app
