"""Runs you can see, and disassembly, repair, reuse and faults from Python (docs/python.md): a
World's save_* methods write the files `swarmbuild run` writes for the same run, a Python rule's
run is drawn and replayed by the CLI, and run()/World/disassemble() take every parameter `run`
and `disassemble` take, with the CLI's summaries and refusals."""
import base64
import html
import json
import os
import re
import shutil
import subprocess
import tempfile
import unittest
import warnings

import swarmbuild

BINARY = os.environ["SWARMBUILD_BINARY"]
SOURCE = os.environ["SWARMBUILD_SOURCE_DIR"]
SHAPES = os.path.join(SOURCE, "examples", "shapes")
PNG = b"\x89PNG\r\n\x1a\n"


def cli(*args, check=True):
    return subprocess.run([BINARY, *args], capture_output=True, text=True, check=check)


def cli_json(*args):
    return json.loads(cli(*args, "--json", "-").stdout)


def cli_error(*args):
    """The CLI's one-line refusal, its options named as Python's keywords ("--max-steps" as
    "max_steps")."""
    r = cli(*args, check=False)
    assert r.returncode == 2, r
    line = r.stderr.strip()
    assert line.startswith("error: ") and "\n" not in line, line
    return re.sub(r"--([a-z][a-z-]*)", lambda m: m.group(1).replace("-", "_"), line[len("error: "):])


def read(path, mode="rb"):
    with open(path, mode) as f:
        return f.read()


def write(path, text):
    with open(path, "w") as f:
        f.write(text)


def trace_parts(data):
    """A trace file as (header JSON, body bytes): "SWBTRACE", version, header length, header, body."""
    assert data[:8] == b"SWBTRACE", data[:16]
    n = int.from_bytes(data[12:16], "little")
    return json.loads(data[16:16 + n]), data[16 + n:]


def python_rule(view):
    return "attach" if view.attachable else "follow"


class Folder(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.mkdtemp()
        self.addCleanup(shutil.rmtree, self.dir)

    def path(self, name):
        return os.path.join(self.dir, name)

    def assert_same_as_cli_file(self, mine, theirs):
        """Byte for byte, or, when this module and the CLI were built at different commits (the
        one difference their files can then have: the summary's git_commit in the trace), byte
        for byte once the module's commit is the CLI's."""
        a = read(mine)
        b = read(theirs)
        if a == b:
            return
        ours = swarmbuild.run(square=1, robots=1)["git_commit"]
        cli_commit = cli_json("run", "--square", "1", "--robots", "1")["git_commit"]
        self.assertNotEqual(ours, cli_commit, "the files differ though the module and the CLI share a commit")
        if a.startswith(b"SWBTRACE"):
            self.assert_same_trace(a, b, ours, cli_commit)
            return
        # a replay page: the same page around the embedded trace, and the same trace
        traces = [max(re.findall(rb"[A-Za-z0-9+/=]{200,}", x), key=len) for x in (a, b)]
        self.assertEqual(a.replace(traces[0], b""), b.replace(traces[1], b""))
        self.assert_same_trace(*[base64.b64decode(t) for t in traces], ours, cli_commit)

    def assert_same_trace(self, a, b, ours, cli_commit):
        ha, ba = trace_parts(a)
        hb, bb = trace_parts(b)
        self.assertEqual(ba, bb)
        self.assertEqual(ha["info"]["summary"]["git_commit"], ours)
        ha["info"]["summary"]["git_commit"] = cli_commit
        self.assertEqual(ha, hb)


class SavedFiles(Folder):
    ARGS = ["--square", "9", "--robots", "4", "--seed", "3"]

    def world(self, **kw):
        w = swarmbuild.World(square=9, robots=4, seed=3, **kw)
        w.step(10**9)
        return w

    def test_save_trace_writes_the_trace_run_writes_byte_for_byte(self):
        w = self.world()
        w.save_trace(self.path("py.trace"))
        cli("run", *self.ARGS, "--trace", self.path("cli.trace"), "--quiet")
        self.assert_same_as_cli_file(self.path("py.trace"), self.path("cli.trace"))
        # and replay draws it
        r = cli("replay", self.path("py.trace"), "--panel", self.path("replayed.png"))
        self.assertIn(f"{w.steps} steps, 81 of 81 blocks, 4 robots", r.stdout)
        self.assertEqual(read(self.path("replayed.png"))[:8], PNG)

    def test_save_html_writes_the_replay_run_writes_byte_for_byte(self):
        self.world().save_html(self.path("py.html"), side_states=True)
        cli("run", *self.ARGS, "--html", self.path("cli.html"), "--side-states", "--quiet")
        self.assert_same_as_cli_file(self.path("py.html"), self.path("cli.html"))

    def test_the_html_holds_every_frame_of_the_trace(self):
        w = self.world()
        w.save_html(self.path("r.html"))
        w.save_trace(self.path("r.trace"))
        page = read(self.path("r.html"), "r")
        trace = read(self.path("r.trace"))
        self.assertIn(base64.b64encode(trace).decode(), page)
        self.assertEqual(trace_parts(trace)[0]["frames"], w.steps + 1)

    def test_save_snapshots_and_save_panel_write_what_run_writes(self):
        w = self.world()
        w.save_snapshots(self.path("py"), every=50, svg=True, cell_px=8)
        w.save_panel(self.path("py.png"), every=50, panel_columns=3, cell_px=8)  # run's --cell-px is for both
        w.save_panel(self.path("py.svg"), every=50)
        cli("run", *self.ARGS, "--snapshots", self.path("cli"), "--every", "50", "--svg", "--cell-px", "8",
            "--panel", self.path("cli.png"), "--panel-columns", "3", "--quiet")
        names = sorted(os.listdir(self.path("py")))
        self.assertEqual(names, sorted(os.listdir(self.path("cli"))))
        self.assertIn("step-000000.png", names)
        self.assertIn("step-000050.svg", names)
        for name in names:
            mine = read(os.path.join(self.path("py"), name))
            theirs = read(os.path.join(self.path("cli"), name))
            if name.endswith(".png"):
                self.assertEqual(mine[:8], PNG)
            else:
                # cairo numbers its SVG surfaces by how many the process has made: the one difference
                mine, theirs = (re.sub(rb"surface\d+", b"surface", x) for x in (mine, theirs))
            self.assertEqual(mine, theirs, name)
        self.assertEqual(read(self.path("py.png")), read(self.path("cli.png")))
        self.assertIn(b"<svg", read(self.path("py.svg"))[:400])

    @unittest.skipIf(shutil.which("ffmpeg") is None, "ffmpeg is not installed (scripts/apt-packages.txt)")
    def test_save_video_writes_an_mp4(self):
        self.world().save_video(self.path("run.mp4"), video_fps=10, video_every=20, cell_px=4)
        self.assertEqual(read(self.path("run.mp4"))[:12][4:8], b"ftyp")

    def test_a_panel_of_more_snapshots_than_tiles_warns_as_run_notes(self):
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            self.world().save_panel(self.path("p.png"), every=1, panel_max=4)
        self.assertEqual(len(caught), 1)
        self.assertIn("showing 4 evenly spaced", str(caught[0].message))


class PythonRule(Folder):
    def test_a_python_rules_run_is_drawn_and_replayed_by_the_cli(self):
        w = swarmbuild.World(square=9, robots=4, controller=python_rule)
        w.step(60)
        self.assertEqual(w.summary()["algorithm"], "python:python_rule")
        w.save_trace(self.path("rule.trace"))
        w.save_html(self.path("rule.html"))
        w.save_panel(self.path("rule.png"))
        w.save_snapshots(self.path("snaps"))
        self.assertEqual(read(self.path("rule.png"))[:8], PNG)
        self.assertIn("step-000060.png", os.listdir(self.path("snaps")))
        self.assertIn(base64.b64encode(read(self.path("rule.trace"))).decode(),
                      read(self.path("rule.html"), "r"))
        # a trace records the world, not the rule: the CLI, which has no Python rule, draws it
        r = cli("replay", self.path("rule.trace"), "--html", self.path("again.html"), "--snapshots",
                self.path("again"))
        blocks = len(w.blocks())
        self.assertIn(f"replayed square 9: 60 steps, {blocks} of 81 blocks, 4 robots", r.stdout)
        self.assertEqual(read(self.path("again.html")), read(self.path("rule.html")))
        self.assertEqual(sorted(os.listdir(self.path("again"))), sorted(os.listdir(self.path("snaps"))))

    def test_a_trace_taken_part_way_leaves_the_recording_going(self):
        w = swarmbuild.World(square=9, robots=4, seed=3)
        w.step(40)
        w.save_trace(self.path("part.trace"))
        self.assertEqual(trace_parts(read(self.path("part.trace")))[0]["frames"], 41)
        self.assertIn("40 steps", cli("replay", self.path("part.trace"), "--panel", self.path("p.png")).stdout)
        w.step(10**9)
        w.save_trace(self.path("whole.trace"))
        cli("run", "--square", "9", "--robots", "4", "--seed", "3", "--trace", self.path("cli.trace"), "--quiet")
        self.assert_same_as_cli_file(self.path("whole.trace"), self.path("cli.trace"))


class Notebook(Folder):
    def test_repr_html_is_an_inline_png_of_the_current_state(self):
        w = swarmbuild.World(square=9, robots=4, seed=3)
        w.step(30)
        text = w._repr_html_()
        m = re.fullmatch(r'<img src="data:image/png;base64,([A-Za-z0-9+/=]+)" alt="([^"]*)">', text)
        self.assertIsNotNone(m, text[:200])
        self.assertEqual(base64.b64decode(m.group(1))[:8], PNG)
        self.assertIn("step 30", m.group(2))
        self.assertLess(len(text), 100_000)

    def test_show_embeds_the_replay_run_writes(self):
        w = swarmbuild.World(square=9, robots=4, seed=3)
        w.step(25)
        r = w.show()
        self.assertIsInstance(r, swarmbuild.Replay)
        self.assertIsInstance(r.html, str)
        self.assertEqual(r._repr_html_(), r.html)
        m = re.fullmatch(r'<iframe srcdoc="([^"]*)" [^>]*></iframe>', r.html, re.S)
        self.assertIsNotNone(m)
        self.assertEqual(html.unescape(m.group(1)), r.page)
        w.save_html(self.path("now.html"))
        self.assertEqual(read(self.path("now.html"), "r"), r.page)

    def test_without_a_recording_the_picture_is_the_text_view_and_history_is_refused(self):
        w = swarmbuild.World(square=9, robots=4, seed=3, record=False)
        w.step(30)
        self.assertTrue(w._repr_html_().startswith("<pre"))
        self.assertIn("step 30", w._repr_html_())
        for save in (lambda: w.save_html(self.path("x.html")), lambda: w.save_trace(self.path("x.trace")),
                     lambda: w.save_panel(self.path("x.png")), lambda: w.save_snapshots(self.path("s")),
                     lambda: w.save_video(self.path("x.mp4")), w.show):
            with self.assertRaisesRegex(ValueError, r"record=False.*record=True"):
                save()
        self.assertEqual(os.listdir(self.dir), [])
        with self.assertRaisesRegex(ValueError, "record: expected True or False"):
            swarmbuild.World(square=9, record=1)


class BadOutputs(Folder):
    def setUp(self):
        super().setUp()
        self.w = swarmbuild.World(square=9, robots=4, seed=3, algorithm="inert")
        self.w.step(100)

    def test_a_bad_path_is_refused_naming_the_argument_and_the_path(self):
        w = self.w
        missing = self.path("no/such/p.png")
        cases = [
            (lambda: w.save_panel(missing), f"save_panel: path: {missing}: cannot write"),
            (lambda: w.save_panel(self.path("p.gif")), "save_panel: path: .*p.gif: the file name must end in .png"),
            (lambda: w.save_html("-"), "save_html: path: cannot write to standard output"),
            (lambda: w.save_trace(self.dir), f"save_trace: path: {self.dir}: cannot write"),
            (lambda: w.save_video(self.path("v.avi")), "save_video: path: .*v.avi: the file name must end in .mp4"),
            (lambda: w.save_snapshots(self.path("no/such/dir")), "save_snapshots: folder: .*: cannot create"),
            (lambda: w.save_html(""), "save_html: path: empty file name"),
        ]
        for call, message in cases:
            with self.assertRaisesRegex(ValueError, message):
                call()
        self.assertEqual(os.listdir(self.dir), [])

    def test_nothing_is_clobbered_when_a_save_is_refused(self):
        # a file where the folder would go stays as it was
        write(self.path("taken"), "mine\n")
        with self.assertRaisesRegex(ValueError, "save_snapshots: folder: .*taken: cannot write: not a folder"):
            self.w.save_snapshots(self.path("taken"))
        self.assertEqual(read(self.path("taken"), "r"), "mine\n")
        # a panel refused while it is drawn (too large) leaves neither it nor a staged file behind
        write(self.path("p.png"), "old\n")
        with self.assertRaisesRegex(ValueError, "save_panel: .*tiles would make a .* image; use a larger every"):
            self.w.save_panel(self.path("p.png"), every=1, panel_max=400, cell_px=256)
        self.assertEqual(read(self.path("p.png"), "r"), "old\n")
        self.assertEqual(sorted(os.listdir(self.dir)), ["p.png", "taken"])

    def test_an_output_may_not_overwrite_the_worlds_shape_file(self):
        shape = self.path("u.txt")
        shutil.copy(os.path.join(SHAPES, "u.txt"), shape)
        w = swarmbuild.World(shape=shape, robots=3)
        with self.assertRaisesRegex(ValueError, "save_html: path: .*u.txt is a file this World read"):
            w.save_html(shape)
        self.assertEqual(read(shape, "r"), read(os.path.join(SHAPES, "u.txt"), "r"))

    def test_options_are_checked_as_the_cli_checks_its_flags(self):
        w = self.w
        with self.assertRaisesRegex(ValueError, "save_panel: panel_max: 0 is out of range 1..400"):
            w.save_panel(self.path("p.png"), panel_max=0)
        with self.assertRaisesRegex(ValueError, "save_snapshots: cell_px: 257 is out of range 1..256"):
            w.save_snapshots(self.path("s"), cell_px=257)
        with self.assertRaisesRegex(ValueError, "save_video: video_fps: 0.5 is out of range 1..240"):
            w.save_video(self.path("v.mp4"), video_fps=0.5)
        with self.assertRaisesRegex(TypeError, "save_panel: every: expected a whole number"):
            w.save_panel(self.path("p.png"), every=2.5)
        with self.assertRaisesRegex(TypeError, "save_panel: cell_px: expected a whole number"):
            w.save_panel(self.path("p.png"), cell_px=True)
        with self.assertRaisesRegex(TypeError, "save_html: path: expected a str or an os.PathLike, not int"):
            w.save_html(3)
        with self.assertRaisesRegex(TypeError, "svg: expected True or False"):
            w.save_snapshots(self.path("s"), svg="yes")
        # inert blocks keep no side states, as run says of --side-states
        with self.assertRaisesRegex(ValueError, "save_html: side_states: this algorithm's blocks keep no side states"):
            w.save_html(self.path("x.html"), side_states=True)
        with self.assertRaisesRegex(ValueError, "show: side_states: this algorithm's blocks keep no side states"):
            w.show(side_states=True)
        self.assertEqual(os.listdir(self.dir), [])


class Disassembly(Folder):
    def test_disassemble_returns_the_summary_disassemble_writes(self):
        want = cli_json("disassemble", "--square", "9", "--robots", "4", "--seed", "3")
        self.assertTrue(want["completed"])
        self.assertEqual(swarmbuild.disassemble(square=9, robots=4, seed=3), want)
        self.assertEqual(swarmbuild.run(square=9, robots=4, seed=3, disassemble=True), want)
        shape = os.path.join(SHAPES, "u.txt")
        self.assertEqual(swarmbuild.disassemble(shape=shape, robots=5, seed=2, algorithm="inert"),
                         cli_json("disassemble", "--shape", shape, "--robots", "5", "--seed", "2", "--algorithm",
                                  "inert"))

    def test_a_world_steps_a_disassembly_and_draws_it(self):
        w = swarmbuild.World(square=9, robots=4, seed=3, disassemble=True)
        self.assertEqual(len(w.blocks()), 81)
        while not w.step(37):
            pass
        self.assertTrue(w.completed)
        self.assertEqual(len(w.blocks()), 0)
        self.assertEqual(w.summary(), cli_json("disassemble", "--square", "9", "--robots", "4", "--seed", "3"))
        w.save_trace(self.path("py.trace"))
        cli("disassemble", "--square", "9", "--robots", "4", "--seed", "3", "--trace", self.path("cli.trace"),
            "--quiet")
        self.assert_same_as_cli_file(self.path("py.trace"), self.path("cli.trace"))

    def test_refusals_are_the_clis(self):
        cases = [
            (dict(algorithm="baseline"), ["--algorithm", "baseline"]),
            (dict(replace="1,0@5"), ["--replace", "1,0@5"]),
            (dict(block_failure_rate=0.01), ["--block-failure-rate", "0.01"]),
        ]
        for kw, args in cases:
            with self.assertRaises(ValueError) as e:
                swarmbuild.disassemble(square=9, **kw)
            self.assertEqual(str(e.exception), cli_error("disassemble", "--square", "9", *args))
        with self.assertRaisesRegex(ValueError, "disassemble: give exactly one of shape= or square=N"):
            swarmbuild.disassemble(robots=3)
        with self.assertRaisesRegex(ValueError, "give exactly one structure to take apart"):
            swarmbuild.World(blocks=20, disassemble=True)
        with self.assertRaisesRegex(ValueError, "unknown keyword 'disassemble'"):
            swarmbuild.disassemble(square=9, disassemble=True)
        with self.assertRaisesRegex(ValueError, "algorithm python:python_rule: its robots cannot take a structure apart"):
            swarmbuild.World(square=9, controller=python_rule, disassemble=True)


class RepairReuseFaults(Folder):
    def setUp(self):
        super().setUp()
        self.small = self.path("small.txt")
        write(self.small, "###\n#M#\n###\n")

    def test_then_shape_is_read_as_run_reads_it(self):
        cross = os.path.join(SHAPES, "cross.rects")
        then = f"{self.small}@200;{cross}@400"
        want = cli_json("run", "--square", "9", "--robots", "6", "--seed", "4", "--then-shape", f"{self.small}@200",
                        "--then-shape", f"{cross}@400")
        got = swarmbuild.run(square=9, robots=6, seed=4, then_shape=then)
        self.assertEqual(got, want)
        self.assertGreater(got["then_shape_removed_blocks"], 0)
        w = swarmbuild.World(square=9, robots=6, seed=4, then_shape=then)
        w.step(10**9)
        self.assertEqual(w.summary(), want)
        # its pictures carry the targets that took over, as run titles them
        w.save_trace(self.path("py.trace"))
        cli("run", "--square", "9", "--robots", "6", "--seed", "4", "--then-shape", f"{self.small}@200",
            "--then-shape", f"{cross}@400", "--trace", self.path("cli.trace"), "--quiet")
        self.assert_same_as_cli_file(self.path("py.trace"), self.path("cli.trace"))

    def test_then_shape_refusals_are_the_clis(self):
        holed = self.path("holed.txt")
        write(holed, "###\n#.#\n#M#\n")
        cases = [
            (dict(square=9, then_shape=self.path("none.txt") + "@5"),
             ["--square", "9", "--then-shape", self.path("none.txt") + "@5"]),
            (dict(square=9, then_shape=holed + "@5"), ["--square", "9", "--then-shape", holed + "@5"]),
            (dict(square=9, then_shape=self.small + "@500", max_steps=100),
             ["--square", "9", "--then-shape", self.small + "@500", "--max-steps", "100"]),
            (dict(square=9, then_shape=self.small + "@99999999"), ["--square", "9", "--then-shape",
                                                                   self.small + "@99999999"]),
            (dict(blocks=20, then_shape=self.small + "@5"), ["--blocks", "20", "--then-shape", self.small + "@5"]),
            (dict(square=9, algorithm="inert", then_shape=self.small + "@5"),
             ["--square", "9", "--algorithm", "inert", "--then-shape", self.small + "@5"]),
        ]
        for kw, args in cases:
            with self.assertRaises(ValueError) as e:
                swarmbuild.run(**kw)
            self.assertEqual(str(e.exception), cli_error("run", *args), kw)
            with self.assertRaises(ValueError):
                swarmbuild.World(**kw)

    def test_replace_is_runs(self):
        want = cli_json("run", "--square", "9", "--robots", "6", "--seed", "4", "--replace", "1,0@100",
                        "--replace", "0,1@150")
        self.assertEqual(want["replaced_blocks"], 2)
        self.assertEqual(swarmbuild.run(square=9, robots=6, seed=4, replace="1,0@100;0,1@150"), want)
        w = swarmbuild.World(square=9, robots=6, seed=4, replace="1,0@100;0,1@150")
        w.step(10**9)
        self.assertEqual(w.summary(), want)

    def test_faults_are_runs(self):
        kw = dict(robot_failure_rate=0.001, message_loss=0.2, message_jitter=2, lose_robots="0.3@100",
                  freeze_robots="0.2@50", block_failure_rate=0.0005)
        args = ["--robot-failure-rate", "0.001", "--message-loss", "0.2", "--message-jitter", "2", "--lose-robots",
                "0.3@100", "--freeze-robots", "0.2@50", "--block-failure-rate", "0.0005"]
        want = cli_json("run", "--square", "11", "--robots", "8", "--seed", "5", *args)
        self.assertGreater(want["faults"]["messages_lost"], 0)
        self.assertEqual(swarmbuild.run(square=11, robots=8, seed=5, **kw), want)
        w = swarmbuild.World(square=11, robots=8, seed=5, **kw)
        w.step(10**9)
        self.assertEqual(w.summary(), want)


if __name__ == "__main__":
    unittest.main()
