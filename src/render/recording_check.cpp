#include "swarmbuild/render/recording_check.hpp"

#include <fmt/format.h>

#include <cstdio>
#include <filesystem>
#include <memory>

#include "swarmbuild/algorithms/registry.hpp"
#include "swarmbuild/experiments/invariants.hpp"
#include "swarmbuild/experiments/series.hpp"
#include "swarmbuild/io/shape_file.hpp"
#include "swarmbuild/render/frame_check.hpp"
#include "swarmbuild/render/terminal.hpp"
#include "swarmbuild/render/trace_player.hpp"
#include "swarmbuild/render/trace_recorder.hpp"
#include "swarmbuild/render/trace_series.hpp"
#include "swarmbuild/render/video.hpp"
#include "swarmbuild/sim/step.hpp"

namespace swarmbuild::render {

namespace {

/// A terminal view written to an anonymous temporary file, read back at the end.
class WatchFile {
 public:
  WatchFile() : f_(std::tmpfile(), &std::fclose) {}
  [[nodiscard]] std::FILE* get() const { return f_.get(); }
  [[nodiscard]] std::string text() const {
    std::string out;
    if (!f_) return out;
    std::fflush(f_.get());
    std::rewind(f_.get());
    char buf[4096];
    for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, f_.get())) > 0;) out.append(buf, n);
    return out;
  }

 private:
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> f_;
};

void check_pictures(const Trace& t, const RecordingCheck& what, std::vector<std::string>& problems) {
  namespace fs = std::filesystem;
  RenderOptions o;
  const fs::path dir(what.folder);
  if (what.snapshots) o.snapshots_dir = (dir / "snapshots").string();
  if (what.panel) o.panel_file = (dir / "panel.png").string();
  if (what.html) o.html_file = (dir / "replay.html").string();
  if (what.video && !find_program("ffmpeg").empty()) o.video_file = (dir / "run.mp4").string();
  o.trace_file = (dir / "run.swbtrace").string();
  o.side_states = t.has_sides;
  try {
    check_outputs(o, t.has_sides);
    write_outputs(t, o, true);
  } catch (const std::exception& e) {
    problems.push_back(std::string("pictures: ") + e.what());
    return;
  }
  // each file asked for is there and not empty; the trace file reads back as the trace
  std::error_code ec;
  for (const std::string& f : {o.panel_file, o.html_file, o.video_file, o.trace_file})
    if (!f.empty() && (!fs::is_regular_file(f, ec) || fs::file_size(f, ec) == 0))
      problems.push_back("pictures: " + f + " was not written");
  if (what.snapshots) {
    const std::size_t expected = snapshot_steps(t.last_step(), 0).size();
    std::size_t found = 0;
    for (const auto& e : fs::directory_iterator(o.snapshots_dir, ec)) found += e.path().extension() == ".png" ? 1 : 0;
    if (found != expected)
      problems.push_back(fmt::format("pictures: {} snapshots written, {} expected", found, expected));
  }
  try {
    const Trace back = read_trace_file(o.trace_file);
    if (back.blocks != t.blocks || back.frames != t.frames || back.retargets.size() != t.retargets.size())
      problems.push_back("pictures: the trace file does not read back as the trace");
  } catch (const TraceError& e) {
    problems.push_back(std::string("pictures: ") + e.what());
  }
}

}  // namespace

RecordingResult check_recordings(const world::Scenario& sc, const RecordingCheck& what) {
  RecordingResult r;
  world::World w = sim::make_world(sc);
  TraceRecorder trace;
  experiments::SeriesRecorder series(1);
  FrameTape tape;
  WatchFile watch_file;
  // no pacing: a frame as fast as the run makes them
  TerminalWatch watch(watch_file.get(), 1e12, false);
  // the segments' contiguity only where the rule promises it (not the baseline's control)
  experiments::InvariantChecker invariants(
      1, algorithms::algorithm_named(sc.params.algorithm).keeps_construction_invariants());
  std::vector<sim::Observer*> observers = {&trace, &series, &tape};
  if (watch_file.get() != nullptr) observers.push_back(&watch);
  // a target that takes over leaves blocks outside it until they are cleared (docs/reuse.md): the
  // construction invariants hold of a run with one target
  const bool check_invariants = what.invariants && !sc.disassemble && sc.then.empty();
  if (check_invariants) observers.push_back(&invariants);
  r.summary = experiments::run(sc, w, observers);
  std::vector<std::string>& problems = r.problems;
  if (check_invariants)
    for (const std::string& v : invariants.violations()) problems.push_back("invariant: " + v);
  // the trace, through its file bytes, frame by frame against the world
  Trace t;
  try {
    t = decode_trace(encode_trace(trace.finish("check", nlohmann::json::object())));
  } catch (const TraceError& e) {
    problems.push_back(std::string("trace: ") + e.what());
    return r;
  }
  for (std::string& m : trace_mismatches(t, tape.frames())) problems.push_back("trace: " + m);
  // the series a trace gives, row by row against the live series
  const std::vector<experiments::SeriesRow> replayed = series_from_trace(t, 1);
  const std::vector<experiments::SeriesRow>& live = series.rows();
  if (replayed.size() != live.size()) {
    problems.push_back(fmt::format("series: {} rows replayed, {} recorded live", replayed.size(), live.size()));
  } else {
    for (std::size_t i = 0; i < live.size(); ++i)
      if (!(replayed[i] == live[i])) {
        problems.push_back(
            fmt::format("series: row {} (step {}) differs between the trace and the live run", i, live[i].step));
        break;
      }
  }
  // the summary's counts are the world's and the trace's
  const Frame last = [&] {
    TracePlayer p(t);
    p.seek(t.last_step());
    return p.frame();
  }();
  if (static_cast<std::int64_t>(last.in_structure()) != r.summary.structure_blocks)
    problems.push_back(fmt::format("summary: {} blocks in the structure, the trace's last frame shows {}",
                                   r.summary.structure_blocks, last.in_structure()));
  if (t.goal_at(t.last_step()) != r.summary.target_blocks)
    problems.push_back(fmt::format("summary: a target of {} blocks, the trace's last frame draws {}",
                                   r.summary.target_blocks, t.goal_at(t.last_step())));
  if (t.last_step() != r.summary.steps)
    problems.push_back(fmt::format("summary: {} steps, the trace {}", r.summary.steps, t.last_step()));
  // the final grid is the structure
  const std::vector<lattice::Cell> cells = w.structure_cells();
  if (static_cast<std::int64_t>(cells.size()) != r.summary.structure_blocks)
    problems.push_back("final: the structure's cells are not its blocks");
  if (!cells.empty() && io::to_text_grid(cells).empty()) problems.push_back("final: an empty grid of a structure");
  // the terminal view's last frame: the world with the target that holds at the end
  if (watch_file.get() != nullptr) {
    const std::string text = watch_file.text();
    const std::string end = terminal_frame(sim::current(sc, w), w, false);
    if (text.size() < end.size() || text.compare(text.size() - end.size(), end.size(), end) != 0)
      problems.push_back("watch: the last frame drawn is not the world at the end with its target");
  }
  if (!what.folder.empty()) check_pictures(t, what, problems);
  return r;
}

}  // namespace swarmbuild::render
