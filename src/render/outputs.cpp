#include "swarmbuild/render/outputs.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "swarmbuild/output/files.hpp"
#include "swarmbuild/render/html.hpp"
#include "swarmbuild/render/image.hpp"
#include "swarmbuild/render/trace_player.hpp"
#include "swarmbuild/render/video.hpp"
#include "swarmbuild/world/faults.hpp"
#include "swarmbuild/world/reuse.hpp"

namespace swarmbuild::render {

namespace fs = std::filesystem;

namespace {

/// cairo's image surfaces stop at 32767 pixels a side; stay well inside.
constexpr int kMaxImageSide = 16384;
/// When --cell-px is not given, a huge view is drawn smaller to stay within this.
constexpr int kAutoImageSide = 4096;
/// Automatic video length: at most this many seconds of frames, then the end held one second.
constexpr double kAutoVideoSeconds = 20.0;

std::string lower_extension(const std::string& path) {
  std::string e = fs::path(path).extension().string();
  for (char& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return e;
}

[[noreturn]] void bad(const std::string& message) { throw output::OutputError(message); }

/// A file output must be writable; the message names its option. A video must be a regular
/// file: ffmpeg seeks back in an mp4 to write its index, which a FIFO or a device cannot take.
void check_file(const std::string& option, const std::string& path) {
  if (path == "-") bad(option + ": cannot write to standard output; give a file name");
  try {
    if (option == "--video")
      output::check_seekable_writable(path);
    else
      output::check_writable(path);
  } catch (const output::OutputError& e) {
    bad(option + ": " + e.what());
  }
}

/// The snapshot folder must exist and be writable, or be creatable in a writable folder.
void check_folder(const std::string& option, const std::string& dir) {
  std::error_code ec;
  if (fs::exists(dir, ec)) {
    if (!fs::is_directory(dir, ec)) bad(option + ": " + dir + ": cannot write: not a folder");
    if (::access(dir.c_str(), W_OK) != 0) bad(option + ": " + dir + ": cannot write: " + std::strerror(errno));
    return;
  }
  fs::path parent = fs::path(dir).parent_path();
  if (parent.empty()) parent = ".";
  if (!fs::is_directory(parent, ec))
    bad(option + ": " + dir + ": cannot create: folder " + parent.string() + " does not exist");
  if (::access(parent.c_str(), W_OK) != 0) bad(option + ": " + dir + ": cannot create: " + std::strerror(errno));
}

/// The style for `t`: the given cell size, or 16 px shrunk so a huge view stays drawable.
ImageStyle style_for(const Trace& t, const RenderOptions& o, const std::string& option) {
  ImageStyle s;
  s.side_states = o.side_states;
  const std::int64_t side = std::max<std::int64_t>({t.view.width(), t.view.height(), 1});
  if (o.cell_px > 0) {
    s.cell_px = o.cell_px;
    if (side * s.cell_px > kMaxImageSide)
      bad(fmt::format("{}: a {}-cell view at --cell-px {} would be {} pixels wide; use --cell-px {} or less", option,
                      side, o.cell_px, side * o.cell_px, std::max<std::int64_t>(1, kMaxImageSide / side)));
  } else {
    s.cell_px = static_cast<int>(std::clamp<std::int64_t>(kAutoImageSide / side, 1, kDefaultCellPx));
  }
  return s;
}

}  // namespace

void check_image_size(const RenderOptions& o, lattice::Box view) {
  Trace t;
  t.view = view;
  if (!o.snapshots_dir.empty()) (void)style_for(t, o, "--snapshots");
  if (!o.panel_file.empty()) (void)style_for(t, o, "--panel");
  if (!o.video_file.empty()) (void)style_for(t, o, "--video");
}

namespace {

/// Every frame at `steps` (increasing), played once through the trace.
std::vector<Frame> frames_at(const Trace& t, const std::vector<std::int64_t>& steps) {
  TracePlayer player(t);
  std::vector<Frame> out;
  out.reserve(steps.size());
  for (const std::int64_t s : steps) {
    player.seek(s);
    out.push_back(player.frame());
  }
  return out;
}

void write_snapshots(const Trace& t, const RenderOptions& o, const std::vector<std::int64_t>& steps) {
  const ImageStyle style = style_for(t, o, "--snapshots");
  std::error_code ec;
  const bool existed = fs::exists(o.snapshots_dir, ec);
  fs::create_directories(o.snapshots_dir, ec);
  if (ec) bad("--snapshots: " + o.snapshots_dir + ": cannot create: " + ec.message());
  // a folder made for this command goes again if the command fails
  if (!existed && output::Transaction::current() != nullptr)
    output::Transaction::current()->made_folder(o.snapshots_dir);
  TracePlayer player(t);
  for (const std::int64_t s : steps) {
    player.seek(s);
    const fs::path dir(o.snapshots_dir);
    output::write_file_atomic((dir / snapshot_name(s, t.last_step(), "png")).string(),
                              snapshot_image(t, player.frame(), style, ImageFormat::png));
    if (o.svg)
      output::write_file_atomic((dir / snapshot_name(s, t.last_step(), "svg")).string(),
                                snapshot_image(t, player.frame(), style, ImageFormat::svg));
  }
}

void write_panel(const Trace& t, const RenderOptions& o, std::vector<std::int64_t> steps, bool quiet) {
  const ImageStyle style = style_for(t, o, "--panel");
  const std::size_t max = static_cast<std::size_t>(o.panel_max > 0 ? o.panel_max : kDefaultPanelMax);
  if (steps.size() > max) {
    // thin evenly, keeping the first and the last snapshot
    std::vector<std::int64_t> kept;
    for (std::size_t i = 0; i < max; ++i)
      kept.push_back(steps[max == 1 ? steps.size() - 1 : (i * (steps.size() - 1) + (max - 1) / 2) / (max - 1)]);
    kept.erase(std::unique(kept.begin(), kept.end()), kept.end());
    if (!quiet)
      std::fprintf(stderr, "note: --panel: %zu snapshots, showing %zu evenly spaced (raise --panel-max or --every)\n",
                   steps.size(), kept.size());
    steps = std::move(kept);
  }
  const std::vector<Frame> frames = frames_at(t, steps);
  const ImageFormat format = lower_extension(o.panel_file) == ".svg" ? ImageFormat::svg : ImageFormat::png;
  const PanelLayout layout = panel_layout(t, frames.size(), o.panel_columns, style);
  if (layout.width > kMaxImageSide || layout.height > kMaxImageSide)
    bad(fmt::format(
        "--panel: {} tiles would make a {}x{} image; use a larger --every, --panel-max or a smaller --cell-px",
        frames.size(), layout.width, layout.height));
  output::write_file_atomic(o.panel_file, panel_image(t, frames, o.panel_columns, style, format));
}

void write_video(const Trace& t, const RenderOptions& o) {
  const ImageStyle style = style_for(t, o, "--video");
  const double fps = o.video_fps > 0 ? o.video_fps : kDefaultVideoFps;
  const std::int64_t last = t.last_step();
  const std::int64_t every =
      o.video_every > 0
          ? o.video_every
          : std::max<std::int64_t>(
                1, static_cast<std::int64_t>(std::ceil(static_cast<double>(last) / (fps * kAutoVideoSeconds))));
  TracePlayer player(t);
  Raster first = snapshot_raster(t, player.frame(), style);
  VideoWriter video(o.video_file, first.width, first.height, fps);
  video.write(first);
  for (std::int64_t s = every; s < last + every; s += every) {
    player.seek(std::min(s, last));
    video.write(snapshot_raster(t, player.frame(), style));
  }
  // hold the finished structure for a second
  const Raster end = snapshot_raster(t, player.frame(), style);
  for (int i = 0; i < static_cast<int>(fps); ++i) video.write(end);
  video.close();
}

}  // namespace

std::vector<std::int64_t> snapshot_steps(std::int64_t last_step, std::int64_t every) {
  if (last_step <= 0) return {0};
  if (every <= 0) every = std::max<std::int64_t>(1, (last_step + kDefaultSnapshots - 1) / kDefaultSnapshots);
  // from step 0 on: the marker alone, or the whole structure a disassembly starts from
  std::vector<std::int64_t> out = {0};
  for (std::int64_t s = every; s <= last_step; s += every) out.push_back(s);
  if (out.empty() || out.back() != last_step) out.push_back(last_step);
  return out;
}

std::string snapshot_name(std::int64_t step, std::int64_t last_step, const char* extension) {
  const int digits = std::max(6, static_cast<int>(std::to_string(std::max<std::int64_t>(last_step, 0)).size()));
  return fmt::format("step-{:0{}}.{}", step, digits, extension);
}

void check_outputs(const RenderOptions& o, bool has_sides) {
  const bool images = !o.snapshots_dir.empty() || !o.panel_file.empty() || !o.video_file.empty();
  // options that refine an output need that output
  if (o.every > 0 && o.snapshots_dir.empty() && o.panel_file.empty())
    bad("--every: needs --snapshots DIR or --panel FILE");
  if (o.svg && o.snapshots_dir.empty()) bad("--svg: needs --snapshots DIR (a panel's format follows its file name)");
  if (o.panel_columns > 0 && o.panel_file.empty()) bad("--panel-columns: needs --panel FILE");
  if (o.panel_max > 0 && o.panel_file.empty()) bad("--panel-max: needs --panel FILE");
  if (o.cell_px > 0 && !images) bad("--cell-px: needs --snapshots, --panel or --video");
  if (o.video_fps > 0 && o.video_file.empty()) bad("--video-fps: needs --video FILE");
  if (o.video_every > 0 && o.video_file.empty()) bad("--video-every: needs --video FILE");
  if (o.side_states && !images && o.html_file.empty())
    bad("--side-states: needs --snapshots, --panel, --video or --html");
  if (o.side_states && !has_sides)
    bad("--side-states: this algorithm's blocks keep no side states (only communicative blocks do, Algorithm 2)");
  // formats the file names ask for
  if (!o.panel_file.empty()) {
    const std::string e = lower_extension(o.panel_file);
    if (e != ".png" && e != ".svg") bad("--panel: " + o.panel_file + ": the file name must end in .png or .svg");
  }
  if (!o.video_file.empty() && !video_extension_supported(o.video_file))
    bad("--video: " + o.video_file + ": the file name must end in .mp4, .mkv, .mov or .webm");
  if (!o.video_file.empty() && find_program("ffmpeg").empty()) bad("--video needs ffmpeg, which is not installed");
  // no two outputs in one file
  const std::vector<std::pair<const char*, const std::string*>> files = {
      {"--html", &o.html_file}, {"--trace", &o.trace_file}, {"--panel", &o.panel_file}, {"--video", &o.video_file}};
  for (std::size_t i = 0; i < files.size(); ++i)
    for (std::size_t j = i + 1; j < files.size(); ++j)
      if (!files[i].second->empty() && *files[i].second == *files[j].second)
        bad(std::string(files[j].first) + ": " + *files[j].second + " is also the " + files[i].first + " file");
  // and every one of them writable
  for (const auto& [option, path] : files)
    if (!path->empty()) check_file(option, *path);
  if (!o.snapshots_dir.empty()) check_folder("--snapshots", o.snapshots_dir);
}

void write_outputs(const Trace& t, const RenderOptions& o, bool quiet) {
  try {
    if (!o.trace_file.empty() || !o.html_file.empty()) {
      const std::string bytes = encode_trace(t);
      if (!o.trace_file.empty()) output::write_file_atomic(o.trace_file, bytes);
      if (!o.html_file.empty()) output::write_file_atomic(o.html_file, replay_html(bytes, HtmlOptions{o.side_states}));
    }
    const std::vector<std::int64_t> steps = snapshot_steps(t.last_step(), o.every);
    if (!o.snapshots_dir.empty()) write_snapshots(t, o, steps);
    if (!o.panel_file.empty()) write_panel(t, o, steps, quiet);
    if (!o.video_file.empty()) write_video(t, o);
  } catch (const output::OutputError&) {
    throw;
  } catch (const std::exception& e) {
    // a corrupt trace or a drawing failure is reported like any other output problem
    throw output::OutputError(std::string("render: ") + e.what());
  }
}

std::string run_title(const std::string& name, const world::Params& p) {
  std::vector<world::ThenShapeAt> later;
  if (p.then_shape.empty() || !world::parse_then_shapes(p.then_shape, &later).empty()) return name;
  std::stable_sort(later.begin(), later.end(), [](const auto& a, const auto& b) { return a.step < b.step; });
  std::string out = name;
  for (const world::ThenShapeAt& at : later) out += fmt::format(" then {} at {}", at.file, at.step);
  return out;
}

}  // namespace swarmbuild::render
