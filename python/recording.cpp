// Pictures of a World's run (docs/python.md, "Runs you can see"): World.save_html, save_panel,
// save_snapshots, save_trace and save_video write the files `swarmbuild run --html/--panel/
// --snapshots/--trace/--video` writes, from the same recording (render::TraceRecorder, attached
// from step 0 unless record=False) through the same writer (render::write_outputs) inside the
// same output transaction; World._repr_html_ and World.show() put the picture and the replay in
// a notebook.

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "swarmbuild/output/files.hpp"
#include "swarmbuild/render/html.hpp"
#include "swarmbuild/render/image.hpp"
#include "swarmbuild/render/outputs.hpp"
#include "swarmbuild/render/terminal.hpp"
#include "swarmbuild/render/trace.hpp"
#include "swarmbuild/render/trace_player.hpp"
#include "swarmbuild/world/reuse.hpp"
#include "world.hpp"

namespace swarmbuild::python {

namespace {

namespace fs = std::filesystem;

/// The longest side, in pixels, of the picture a notebook shows (`_repr_html_`).
constexpr int kPictureSide = 480;

/// `text` safe inside HTML text and a double-quoted attribute.
std::string html_escape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

}  // namespace

render::Trace PyWorld::recorded_trace(const char* what) const {
  wait_for_step(what);
  if (!recorder_)
    throw py::value_error(std::string(what) +
                          ": this World keeps no recording (made with record=False), and this output draws the run's "
                          "history; make the World with record=True (the default)");
  const nlohmann::json summary = io::summary_to_json(loop_->summary(), target_.name(), &target_);
  const std::string title = render::run_title(target_.name(), sc_.params);
  if (loop_->ended()) return recorder_->finish(title, summary);
  // a run under way: the trace it would leave if it ended now, while the recorder goes on
  render::TraceRecorder now = *recorder_;
  now.on_finish(sim::current(sc_, w_), w_);
  return now.finish(title, summary);
}

std::string PyWorld::picture_html(const char* what) const {
  if (!recorder_) {
    // no recording to draw a frame from: the text view `swarmbuild run --watch` shows
    wait_for_step(what);
    return "<pre style=\"line-height:1.0\">" + html_escape(render::terminal_frame(sim::current(sc_, w_), w_, false)) +
           "</pre>";
  }
  const render::Trace t = recorded_trace(what);
  std::string png;
  std::string status;
  {
    py::gil_scoped_release release;
    render::TracePlayer player(t);
    player.seek(t.last_step());
    // the snapshot `--snapshots` draws, at a cell size that keeps it small
    render::ImageStyle style;
    const std::int64_t side = std::max<std::int64_t>({t.view.width(), t.view.height(), 1});
    style.cell_px = static_cast<int>(std::clamp<std::int64_t>(kPictureSide / side, 1, render::kDefaultCellPx));
    png = render::snapshot_image(t, player.frame(), style, render::ImageFormat::png);
    status = fmt::format("{}: step {}, {} blocks", t.info.value("name", std::string()), t.last_step(),
                         player.frame().in_structure());
  }
  return "<img src=\"data:image/png;base64," + render::base64(png) + "\" alt=\"" + html_escape(status) + "\">";
}

namespace {

/// What World.show() returns: the replay page `swarmbuild run --html` writes, embedded.
struct Replay {
  std::string page;  ///< the whole self-contained page
  std::string html;  ///< the page in an <iframe srcdoc=...>, for a notebook or any HTML page
};

/// One of the save_* methods: its name, the CLI option its file is, and its argument's name.
struct Saver {
  const char* method;
  const char* option;
  const char* argument;
};

/// The CLI option names in `message` ("--panel-max") as the method's arguments ("panel_max");
/// the method's own file option as its path argument, another output's as its method.
std::string python_names(const Saver& s, const std::string& message) {
  static const std::vector<std::pair<std::string, std::string>> kOutputs = {{"--snapshots", "save_snapshots"},
                                                                            {"--panel", "save_panel"},
                                                                            {"--html", "save_html"},
                                                                            {"--trace", "save_trace"},
                                                                            {"--video", "save_video"}};
  std::string out;
  std::size_t i = 0;
  while (i < message.size()) {
    const bool option = message.compare(i, 2, "--") == 0 && i + 2 < message.size() &&
                        std::islower(static_cast<unsigned char>(message[i + 2])) != 0;
    if (!option) {
      out += message[i++];
      continue;
    }
    std::size_t end = i + 2;
    while (end < message.size() && (std::islower(static_cast<unsigned char>(message[end])) != 0 || message[end] == '-'))
      ++end;
    const std::string name = message.substr(i, end - i);
    std::string as = name.substr(2);
    std::replace(as.begin(), as.end(), '-', '_');
    if (name == s.option) {
      as = s.argument;
    } else {
      for (const auto& [cli, method] : kOutputs)
        if (name == cli) as = method;
    }
    out += as;
    i = end;
  }
  return out;
}

/// The ValueError of an output problem, named by the method and its arguments:
/// "save_panel: path: /no/such/p.png: cannot write: ...".
py::value_error refusal(const Saver& s, const std::string& message) {
  // "--video needs ffmpeg...": the method needs it
  const std::string own = std::string(s.option) + " ";
  if (message.rfind(own, 0) == 0) return py::value_error(std::string(s.method) + ": " + message.substr(own.size()));
  return py::value_error(std::string(s.method) + ": " + python_names(s, message));
}

/// A path argument: a str or an os.PathLike, not empty.
std::string path_argument(const Saver& s, py::handle v) {
  std::string path;
  if (py::isinstance<py::str>(v))
    path = v.cast<std::string>();
  else if (py::hasattr(v, "__fspath__") && py::isinstance<py::str>(v.attr("__fspath__")()))
    path = v.attr("__fspath__")().cast<std::string>();
  else
    throw py::type_error(std::string(s.method) + ": " + s.argument + ": expected a str or an os.PathLike, not " +
                         py::str(py::type::of(v).attr("__name__")).cast<std::string>());
  if (path.empty()) throw py::value_error(std::string(s.method) + ": " + s.argument + ": empty file name");
  return path;
}

/// A whole-number option in lo..hi as the CLI's flag takes it; None (0: not given) for the default.
std::int64_t count_argument(const Saver& s, const char* name, py::handle v, std::int64_t lo, std::int64_t hi) {
  if (v.is_none()) return 0;
  if (py::isinstance<py::bool_>(v) || !py::hasattr(v, "__index__"))
    throw py::type_error(std::string(s.method) + ": " + name + ": expected a whole number, not " +
                         py::repr(v).cast<std::string>());
  const py::int_ i = py::module_::import("operator").attr("index")(v);
  if (i < py::int_(lo) || i > py::int_(hi))
    throw py::value_error(
        fmt::format("{}: {}: {} is out of range {}..{}", s.method, name, py::repr(i).cast<std::string>(), lo, hi));
  return i.cast<std::int64_t>();
}

/// A number option in lo..hi (finite); None (0: not given) for the default.
double number_argument(const Saver& s, const char* name, py::handle v, double lo, double hi) {
  if (v.is_none()) return 0;
  if (py::isinstance<py::bool_>(v) || py::isinstance<py::str>(v) || !py::hasattr(v, "__float__"))
    throw py::type_error(std::string(s.method) + ": " + name + ": expected a number, not " +
                         py::repr(v).cast<std::string>());
  const double d = py::reinterpret_borrow<py::object>(v).attr("__float__")().cast<double>();
  if (!(d >= lo && d <= hi))
    throw py::value_error(fmt::format("{}: {}: {} is out of range {}..{}", s.method, name, d, lo, hi));
  return d;
}

/// A True/False option.
bool flag_argument(const Saver& s, const char* name, py::handle v) {
  if (!py::isinstance<py::bool_>(v))
    throw py::type_error(std::string(s.method) + ": " + name + ": expected True or False, not " +
                         py::repr(v).cast<std::string>());
  return v.cast<bool>();
}

/// An output must not overwrite a file the World read (its shape, a then_shape's), as `run`
/// refuses.
void refuse_inputs(const Saver& s, const std::string& out, const std::vector<std::string>& inputs) {
  std::error_code ec;
  const fs::path out_real = fs::weakly_canonical(out, ec);
  for (const std::string& in : inputs) {
    std::error_code in_ec;
    if ((!ec && fs::weakly_canonical(in, in_ec) == out_real && !in_ec) || fs::equivalent(in, out, in_ec))
      throw py::value_error(fmt::format("{}: {}: {} is a file this World read; an output may not overwrite an input",
                                        s.method, s.argument, out));
  }
}

/// Writes the outputs of `o` from the World's recording, all or none (output::Transaction),
/// as `swarmbuild run` writes them after its run.
void save(const PyWorld& world, const Saver& s, const render::RenderOptions& o) {
  const render::Trace trace = world.recorded_trace(s.method);
  const std::string path = !o.snapshots_dir.empty() ? o.snapshots_dir
                           : !o.panel_file.empty()  ? o.panel_file
                           : !o.html_file.empty()   ? o.html_file
                           : !o.trace_file.empty()  ? o.trace_file
                                                    : o.video_file;
  refuse_inputs(s, path, world.input_files());
  std::string problem;
  {
    py::gil_scoped_release release;
    try {
      render::check_outputs(o, trace.has_sides);
      output::Transaction outputs;
      render::write_outputs(trace, o, true);
      outputs.commit();
    } catch (const output::OutputError& e) {
      problem = e.what();
    }
  }
  if (!problem.empty()) throw refusal(s, problem);
  // what `run` notes on stderr when a panel shows fewer tiles than snapshots
  if (!o.panel_file.empty()) {
    const std::size_t steps = render::snapshot_steps(trace.last_step(), o.every).size();
    const std::size_t max = static_cast<std::size_t>(o.panel_max > 0 ? o.panel_max : render::kDefaultPanelMax);
    const std::string note =
        fmt::format("save_panel: {} snapshots, showing {} evenly spaced (raise panel_max or every)", steps, max);
    if (steps > max && PyErr_WarnEx(PyExc_UserWarning, note.c_str(), 1) < 0) throw py::error_already_set();
  }
}

}  // namespace

std::vector<std::string> PyWorld::input_files() const {
  std::vector<std::string> out;
  if (!target_.shape.empty()) out.push_back(target_.shape);
  std::vector<world::ThenShapeAt> later;
  if (world::parse_then_shapes(sc_.params.then_shape, &later).empty())
    for (const world::ThenShapeAt& at : later) out.push_back(at.file);
  return out;
}

void bind_pictures(py::module_& m) {
  auto cls = py::reinterpret_borrow<py::class_<PyWorld>>(m.attr("World"));

  py::class_<Replay>(m, "Replay",
                     "The browser replay of a World's run so far (World.show()): `html` embeds it in an iframe "
                     "(a notebook shows it), `page` is the self-contained page `swarmbuild run --html` writes")
      .def_readonly("html", &Replay::html, "an <iframe srcdoc=...> holding the page, for any HTML document")
      .def_readonly("page", &Replay::page, "the replay page itself")
      .def("_repr_html_", [](const Replay& r) { return r.html; })
      .def("__repr__",
           [](const Replay& r) { return fmt::format("<swarmbuild.Replay: {} bytes of HTML>", r.page.size()); });

  cls.def(
         "save_html",
         [](py::handle self, py::handle path, py::handle side_states) {
           const Saver s{"save_html", "--html", "path"};
           render::RenderOptions o;
           o.html_file = path_argument(s, path);
           o.side_states = flag_argument(s, "side_states", side_states);
           save(world_of(self), s, o);
         },
         py::arg("path"), py::kw_only(), py::arg("side_states") = false,
         "Writes the browser replay of the run so far, as `swarmbuild run --html PATH [--side-states]` writes it")
      .def(
          "save_trace",
          [](py::handle self, py::handle path) {
            const Saver s{"save_trace", "--trace", "path"};
            render::RenderOptions o;
            o.trace_file = path_argument(s, path);
            save(world_of(self), s, o);
          },
          py::arg("path"),
          "Writes the run's compact trace so far, as `swarmbuild run --trace PATH` writes it (`swarmbuild replay` "
          "draws it, whatever rule ran)")
      .def(
          "save_snapshots",
          [](py::handle self, py::handle folder, py::handle every, py::handle svg, py::handle side_states,
             py::handle cell_px) {
            const Saver s{"save_snapshots", "--snapshots", "folder"};
            render::RenderOptions o;
            o.snapshots_dir = path_argument(s, folder);
            o.every = count_argument(s, "every", every, 1, 1'000'000'000'000);
            o.svg = flag_argument(s, "svg", svg);
            o.side_states = flag_argument(s, "side_states", side_states);
            o.cell_px = static_cast<int>(count_argument(s, "cell_px", cell_px, 1, 256));
            save(world_of(self), s, o);
          },
          py::arg("folder"), py::kw_only(), py::arg("every") = py::none(), py::arg("svg") = false,
          py::arg("side_states") = false, py::arg("cell_px") = py::none(),
          "Writes PNG (and with svg=True SVG) snapshots every `every` steps (None: about 12) and at the end into "
          "`folder`, as `swarmbuild run --snapshots FOLDER` does")
      .def(
          "save_panel",
          [](py::handle self, py::handle path, py::handle every, py::handle panel_columns, py::handle panel_max,
             py::handle side_states, py::handle cell_px) {
            const Saver s{"save_panel", "--panel", "path"};
            render::RenderOptions o;
            o.panel_file = path_argument(s, path);
            o.every = count_argument(s, "every", every, 1, 1'000'000'000'000);
            o.panel_columns = static_cast<int>(count_argument(s, "panel_columns", panel_columns, 1, 100));
            o.panel_max = static_cast<int>(count_argument(s, "panel_max", panel_max, 1, 400));
            o.side_states = flag_argument(s, "side_states", side_states);
            o.cell_px = static_cast<int>(count_argument(s, "cell_px", cell_px, 1, 256));
            save(world_of(self), s, o);
          },
          py::arg("path"), py::kw_only(), py::arg("every") = py::none(), py::arg("panel_columns") = py::none(),
          py::arg("panel_max") = py::none(), py::arg("side_states") = false, py::arg("cell_px") = py::none(),
          "Writes one contact sheet of the snapshots (PATH.png or PATH.svg, like Figs. 5 and 7), as `swarmbuild run "
          "--panel PATH` does")
      .def(
          "save_video",
          [](py::handle self, py::handle path, py::handle video_fps, py::handle video_every, py::handle side_states,
             py::handle cell_px) {
            const Saver s{"save_video", "--video", "path"};
            render::RenderOptions o;
            o.video_file = path_argument(s, path);
            o.video_fps = number_argument(s, "video_fps", video_fps, 1.0, 240.0);
            o.video_every = count_argument(s, "video_every", video_every, 1, 1'000'000'000'000);
            o.side_states = flag_argument(s, "side_states", side_states);
            o.cell_px = static_cast<int>(count_argument(s, "cell_px", cell_px, 1, 256));
            save(world_of(self), s, o);
          },
          py::arg("path"), py::kw_only(), py::arg("video_fps") = py::none(), py::arg("video_every") = py::none(),
          py::arg("side_states") = false, py::arg("cell_px") = py::none(),
          "Encodes a video of the run so far (PATH.mp4, .mkv, .mov or .webm) with ffmpeg, as `swarmbuild run --video "
          "PATH` does")
      .def(
          "_repr_html_", [](py::handle self) { return world_of(self).picture_html("_repr_html_"); },
          "the current state as a small inline PNG (a notebook shows it)")
      .def(
          "show",
          [](py::handle self, py::handle side_states) {
            const Saver s{"show", "--html", "path"};
            const bool sides = flag_argument(s, "side_states", side_states);
            const render::Trace trace = world_of(self).recorded_trace("show");
            if (sides && !trace.has_sides)
              throw py::value_error(
                  "show: side_states: this algorithm's blocks keep no side states (only communicative blocks do, "
                  "Algorithm 2)");
            Replay r;
            {
              py::gil_scoped_release release;
              r.page = render::replay_html(render::encode_trace(trace), render::HtmlOptions{sides});
              r.html = "<iframe srcdoc=\"" + html_escape(r.page) +
                       "\" style=\"width:100%;height:640px;border:0\" title=\"swarmbuild replay\"></iframe>";
            }
            return r;
          },
          py::kw_only(), py::arg("side_states") = false,
          "the browser replay of the run so far (`swarmbuild run --html`'s page), embedded: a notebook shows it; "
          ".html is its HTML text, .page the page");
}

}  // namespace swarmbuild::python
