"""numpy arguments, shapes from Python, the World's data (robots, target, side states), DataFrames,
reporters, pickle and did-you-mean (docs/python.md). Run as tests/python/test_swarmbuild.py is."""
import os
import pathlib
import pickle
import subprocess
import sys
import tempfile
import threading
import unittest

import numpy as np

import swarmbuild

BINARY = os.environ["SWARMBUILD_BINARY"]
SOURCE = os.environ["SWARMBUILD_SOURCE_DIR"]
U_SHAPE = os.path.join(SOURCE, "examples", "shapes", "u.txt")
RESULTS = ["completed", "stuck", "steps", "structure_blocks", "target_blocks", "refused_attachments",
           "messages_sent", "give_ups", "robot_moves", "robot_steps"]


def results(summary):
    return {k: summary[k] for k in RESULTS}


def grid_cells(text):
    """The cells of a text grid, (x, y) relative to its 'M', and the marker's own (column, -line)."""
    cells, marker = [], None
    for line, row in enumerate(text.splitlines()):
        for col, c in enumerate(row):
            if c in "#M":
                cells.append((col, -line))
            if c == "M":
                marker = (col, -line)
    return cells, marker


def cli_error(shape_text, args=()):
    """The CLI's one line for a shape file named `shape` holding `shape_text` (as Python names a
    shape given in memory)."""
    with tempfile.TemporaryDirectory() as d:
        pathlib.Path(d, "shape").write_text(shape_text)
        r = subprocess.run([BINARY, "run", "--shape", "shape", *args], capture_output=True, text=True, cwd=d)
    assert r.returncode == 2, r
    return r.stderr.strip().removeprefix("error: ")


def shape_check(shape_text):
    """`swarmbuild shape check` of a file named `shape` holding `shape_text`, one line a problem."""
    with tempfile.TemporaryDirectory() as d:
        pathlib.Path(d, "shape").write_text(shape_text)
        r = subprocess.run([BINARY, "shape", "check", "shape"], capture_output=True, text=True, cwd=d)
    lines = [line.removeprefix("error: ") for line in r.stdout.splitlines() + r.stderr.splitlines()]
    return [line for line in lines if line.startswith("shape")]


class NumpyArguments(unittest.TestCase):
    def test_numpy_scalars_are_the_python_values_they_hold(self):
        want = swarmbuild.run(square=9, robots=4, seed=3, message_delay=2, give_up_steps=30.0, literal_rules=False)
        for kw in [dict(square=np.int64(9), robots=np.int32(4), seed=np.uint64(3), message_delay=np.int16(2),
                        give_up_steps=np.float64(30), literal_rules=np.bool_(False)),
                   dict(square=np.array(9), robots=np.array(4, dtype=np.uint8), seed=np.array(3),
                        message_delay=np.uint32(2), give_up_steps=np.float32(30.0), literal_rules=np.array(False))]:
            with self.subTest(kw=kw):
                self.assertEqual(swarmbuild.run(**kw), want)

    def test_a_numpy_seed_reaches_two_to_the_64_less_one(self):
        top = np.iinfo(np.uint64).max
        self.assertEqual(swarmbuild.run(square=5, robots=2, seed=np.uint64(top))["seed"], int(top))

    def test_world_and_step_take_numpy_integers(self):
        a = swarmbuild.World(square=np.int64(9), robots=np.int64(5), seed=np.uint64(2), series_every=np.int32(7))
        b = swarmbuild.World(square=9, robots=5, seed=2, series_every=7)
        a.step(np.int64(40))
        a.step(np.array(60))
        b.step(100)
        self.assertEqual(a.steps, 100)
        self.assertEqual(a.blocks().tolist(), b.blocks().tolist())
        self.assertEqual(a.summary(), b.summary())

    def test_a_float_for_an_integer_parameter_is_refused_as_the_cli_refuses_it(self):
        r = subprocess.run([BINARY, "run", "--square", "9", "--robots", "10.0"], capture_output=True, text=True)
        self.assertEqual(r.returncode, 2)
        self.assertIn("--robots: expected a decimal number", r.stderr)
        for value, shown in [(10.0, "10.0"), (np.float64(10), "10.0"), (np.float32(3), "3.0")]:
            for call in (swarmbuild.run, swarmbuild.World):
                with self.subTest(value=value, call=call), self.assertRaises(ValueError) as e:
                    call(square=9, robots=value)
                self.assertIn(f"robots: expected an integer, not {shown}", str(e.exception))
        with self.assertRaisesRegex(ValueError, r"^robots: expected an integer, not 10\.0 \(float\), as the CLI "
                                                r"refuses --robots 10\.0$"):
            swarmbuild.run(square=9, robots=10.0)
        with self.assertRaisesRegex(ValueError, r"as the CLI refuses --message-delay 2\.0$"):
            swarmbuild.World(square=9, message_delay=2.0)
        with self.assertRaisesRegex(ValueError, r"^seed: expected an integer, not 3\.0"):
            swarmbuild.run(square=9, seed=3.0)
        with self.assertRaisesRegex(ValueError, r"^square: expected an integer"):
            swarmbuild.run(square=9.0)

    def test_a_bool_for_an_integer_is_refused(self):
        for value in (True, np.bool_(True)):
            with self.subTest(value=value), self.assertRaisesRegex(ValueError, "^robots: expected an integer, not True"):
                swarmbuild.run(square=9, robots=value)
        with self.assertRaisesRegex(ValueError, "^step\\(n\\)"):
            swarmbuild.World(square=5).step(True)

    def test_bad_values_are_refused_naming_their_argument(self):
        w = swarmbuild.World(square=5, robots=2)
        cases = [
            (lambda: swarmbuild.run(square=9, robots=np.arange(3)), ValueError, "robots: expected one value"),
            (lambda: swarmbuild.run(square=9, robots=1 + 2j), ValueError, "robots: expected a number"),
            (lambda: swarmbuild.run(square=9, message_loss=np.float64("nan")), ValueError, "message_loss"),
            (lambda: swarmbuild.World(square=5, series_every=2.0), ValueError, "series_every: expected a whole"),
            (lambda: swarmbuild.World(square=5, series_every=np.int64(0)), ValueError, "series_every"),
            (lambda: swarmbuild.World(square=5, series_every="3"), TypeError, "series_every"),
            (lambda: w.step(1.0), ValueError, "step(n)"),
            (lambda: w.step(np.float64(2)), ValueError, "step(n)"),
            (lambda: w.step(-1), ValueError, "step(n)"),
            (lambda: w.step("3"), TypeError, "step(n)"),
            (lambda: w.step(np.arange(2)), TypeError, "step(n)"),
        ]
        for call, kind, needle in cases:
            with self.subTest(needle=needle), self.assertRaises(kind) as e:
                call()
            self.assertIn(needle, str(e.exception))
        self.assertEqual(w.steps, 0)

    def test_sweep_dicts_take_numpy_values_and_arrays(self):
        plain = swarmbuild.sweep({"runs": 2, "seed": 3, "target": {"square": 7}, "grid": {"robots": [1, 2, 3]},
                                  "params": {"give_up_steps": 40.0}}, threads=1)
        numpy = swarmbuild.sweep({"runs": np.int64(2), "seed": np.uint64(3), "target": {"square": np.int32(7)},
                                  "grid": {"robots": np.arange(1, 4)},
                                  "params": {"give_up_steps": np.float32(40)}}, threads=np.int64(1))
        self.assertEqual(numpy, plain)
        self.assertEqual([r["robots"] for r in numpy], [1, 1, 2, 2, 3, 3])

    def test_sweep_dicts_refuse_floats_for_integers(self):
        base = {"runs": 1, "target": {"square": 5}}
        cases = [({**base, "grid": {"robots": [1.0, 2.0]}}, "robots: expected an integer, not 1.0"),
                 ({**base, "grid": {"robots": np.array([1.5])}}, "robots: expected an integer, not 1.5"),
                 ({**base, "params": {"robots": np.float64(3)}}, "robots: expected an integer, not 3.0"),
                 ({**base, "runs": 2.0}, "runs: expected an integer, not 2.0"),
                 ({**base, "target": {"square": 5.0}}, "square: expected an integer, not 5.0"),
                 ({**base, "params": {"robots": True}}, "robots: expected an integer, not True")]
        for config, needle in cases:
            with self.subTest(needle=needle), self.assertRaises(ValueError) as e:
                swarmbuild.sweep(config)
            self.assertIn(needle, str(e.exception))
        for threads in (True, np.bool_(False), 1.0, "2"):
            with self.subTest(threads=threads), self.assertRaisesRegex(ValueError, "^threads"):
                swarmbuild.sweep(base, threads=threads)


class Shapes(unittest.TestCase):
    GRID = pathlib.Path(U_SHAPE).read_text()

    def test_a_text_grid_a_path_cells_and_an_array_build_the_same_run(self):
        cells, marker = grid_cells(self.GRID)
        want = results(swarmbuild.run(shape=U_SHAPE, robots=4, seed=2))
        for shape, kw in [(self.GRID, {}), (pathlib.Path(U_SHAPE), {}), (cells, dict(marker=marker)),
                          (np.array(cells), dict(marker=np.array(marker))),
                          (np.array(cells, dtype=np.int16), dict(marker=marker)),
                          (tuple(cells), dict(marker=marker))]:
            with self.subTest(kind=type(shape).__name__):
                self.assertEqual(results(swarmbuild.run(shape=shape, robots=4, seed=2, **kw)), want)
                w = swarmbuild.World(shape=shape, robots=4, seed=2, **kw)
                w.step(100_000)
                self.assertEqual(results(w.summary()), want)

    def test_a_shape_from_python_is_named_in_the_summary_without_a_file(self):
        s = swarmbuild.run(shape=[(0, 0), (1, 0), (2, 0)], robots=2)
        self.assertEqual(s["target"], "shape from Python, 3 cells")
        self.assertNotIn("shape", s)
        self.assertNotIn("shape_sha256", s)
        self.assertTrue(s["completed"])

    def test_the_first_cell_is_the_default_marker(self):
        w = swarmbuild.World(shape=[(5, 7), (4, 7), (6, 7)], robots=2)
        self.assertEqual(w.target().tolist(), [[-1, 0], [0, 0], [1, 0]])
        w = swarmbuild.World(shape=[(5, 7), (4, 7), (6, 7)], marker=(4, 7), robots=2)
        self.assertEqual(w.target().tolist(), [[0, 0], [1, 0], [2, 0]])

    def test_validation_says_what_the_cli_says(self):
        ring = "###\n#.#\n#M#\n"
        apart = "#M#.#\n"
        bad_char = "#M\n#x\n"
        for text in (ring, apart, bad_char, "##\n##\n"):
            with self.subTest(text=text), self.assertRaises(ValueError) as e:
                swarmbuild.run(shape=text)
            cli = cli_error(text)
            # a single problem is the CLI's line; several: the first, then how many more
            self.assertEqual(str(e.exception).split(" (and ")[0], cli.split(" (and ")[0])
        self.assertEqual(swarmbuild.check_shape(ring), shape_check(ring))
        self.assertEqual(len(swarmbuild.check_shape(ring)), 2)
        self.assertEqual(swarmbuild.check_shape(self.GRID), [])

    def test_cells_are_placed_as_a_rectangles_file_names_them(self):
        # a ring of cells around (1, 1): the hole, at the cells' own coordinates
        ring = [(x, y) for x in range(3) for y in range(3) if (x, y) != (1, 1)]
        rects = "marker 0 0\n" + "".join(f"rect {x} {y} 1 1\n" for x, y in ring)
        self.assertEqual(swarmbuild.check_shape(ring, marker=(0, 0)), shape_check(rects))
        with self.assertRaisesRegex(ValueError, r"^shape:cell 1,1: hole"):
            swarmbuild.run(shape=ring, marker=(0, 0))

    def test_bad_shapes_and_markers_are_refused_naming_the_argument(self):
        cases = [
            (dict(shape=5), TypeError, "shape: expected a shape file's path, a text grid"),
            (dict(shape=b"#M\n"), TypeError, "shape: expected text"),
            (dict(shape=[]), ValueError, "shape: no cells"),
            (dict(shape=[(0, 0.5)]), TypeError, "shape: a cell's x and y are integers"),
            (dict(shape=[(0, True)]), TypeError, "shape: a cell's x and y are integers"),
            (dict(shape=[(0, 0, 0)]), TypeError, "shape: expected a cell (x, y)"),
            (dict(shape=np.zeros((3, 2))), TypeError, "shape: a cell array holds integers, not float64"),
            (dict(shape=np.zeros((3, 3), dtype=int)), ValueError, "shape: a cell array has shape (k, 2)"),
            (dict(shape=[(0, 0), (5000, 0)]), ValueError,
             "shape:cell 5000,0: the cells' bounding box grows to 5001 by 1 cells, more than the limit of 4096"),
            (dict(shape=[(0, 0), (2**62, -2**62)]), ValueError, "bounding box grows"),
            (dict(shape=[(0, 0)], marker=(1, 1)), ValueError, "marker: (1, 1) is not one of the shape's cells"),
            (dict(shape=[(0, 0)], marker=(1,)), TypeError, "marker: expected a cell (x, y)"),
            (dict(shape="#M\n", marker=(0, 0)), ValueError, "marker: a text grid places its marker itself"),
            (dict(shape=U_SHAPE, marker=(0, 0)), ValueError, "marker: a shape file places its marker itself"),
            (dict(square=5, marker=(0, 0)), ValueError, "marker: places the marker of shape= cells"),
            (dict(shape=[(0, 0)], square=5), ValueError, "give exactly one of shape="),
            (dict(shape="no-such-file.txt"), ValueError, "no-such-file.txt: cannot read"),
        ]
        for kw, kind, needle in cases:
            with self.subTest(kw=kw), self.assertRaises(kind) as e:
                swarmbuild.World(**kw)
            self.assertIn(needle, str(e.exception))

    def test_a_sweep_target_stays_a_file(self):
        with self.assertRaisesRegex(ValueError, "^shape: a sweep's target is a shape file's path"):
            swarmbuild.sweep({"runs": 1, "target": {"shape": "#M\n"}})
        with self.assertRaisesRegex(ValueError, "^shape: a sweep's target is a shape file's path"):
            swarmbuild.sweep({"runs": 1, "target": {"shape": [(0, 0), (1, 0)]}})


class Data(unittest.TestCase):
    def test_robots_are_records_and_off_grid_robots_have_no_cell(self):
        w = swarmbuild.World(square=9, robots=6, seed=3)
        r = w.robots()
        self.assertEqual(r.dtype.names, ("id", "x", "y", "heading", "phase", "carrying", "on_grid"))
        self.assertEqual(r["id"].tolist(), list(range(6)))
        self.assertFalse(r["on_grid"].any())  # every robot starts on the entry circle, off the grid
        self.assertTrue((r["x"] == swarmbuild.OFF_GRID).all() and (r["y"] == swarmbuild.OFF_GRID).all())
        self.assertEqual(set(r["phase"].tolist()), {"outside"})
        seen_on, seen_off = False, False
        for _ in range(60):
            w.step(5)
            r = w.robots()
            on = r[r["on_grid"]]
            seen_on |= len(on) > 0
            seen_off |= len(on) < len(r)
            self.assertTrue((r[~r["on_grid"]]["x"] == swarmbuild.OFF_GRID).all())
            blocks = {tuple(c) for c in w.blocks().tolist()}
            cells = [(int(x), int(y)) for x, y in zip(on["x"], on["y"])]
            self.assertEqual(len(set(cells)), len(cells))  # one robot a cell
            self.assertFalse(blocks & set(cells))  # never on a block
            self.assertTrue(set(r["heading"].tolist()) <= {0, 1, 2, 3})
            self.assertTrue(set(r["phase"].tolist()) <= set(swarmbuild.PHASES))
            series = w.series()
            self.assertEqual(int(series["step"][-1]), w.steps)
            # the series counts the working robots holding a block: not the idle ones
            working = r["carrying"] & (r["phase"] != "idle")
            self.assertEqual(int(working.sum()), int(series["robots_carrying"][-1]))
        self.assertTrue(seen_on and seen_off)
        self.assertEqual(swarmbuild.HEADINGS, ("east", "north", "west", "south"))
        self.assertEqual(swarmbuild.PHASES[:3], ("outside", "approach", "follow"))

    def test_target_gives_the_cells_or_none_for_unbounded_growth(self):
        t = swarmbuild.World(square=5).target()
        self.assertEqual(t.dtype, np.int64)
        self.assertEqual(t.shape, (25, 2))
        self.assertEqual(sorted(map(tuple, t.tolist())), [(x, y) for x in range(-2, 3) for y in range(-2, 3)])
        self.assertEqual(t.tolist(), sorted(t.tolist(), key=lambda c: (c[1], c[0])))
        self.assertIsNone(swarmbuild.World(blocks=20).target())
        w = swarmbuild.World(shape=U_SHAPE, robots=3)
        w.step(100_000)
        self.assertEqual(sorted(map(tuple, w.target().tolist())), sorted(map(tuple, w.blocks().tolist())))

    def test_side_states_follow_the_blocks(self):
        w = swarmbuild.World(square=9, robots=6, seed=1)
        w.step(80)
        s = w.side_states()
        self.assertEqual(s.dtype.names, ("x", "y", "east", "north", "west", "south"))
        self.assertEqual(np.stack([s["x"], s["y"]], axis=1).tolist(), w.blocks().tolist())
        for side in swarmbuild.HEADINGS:
            self.assertTrue(set(s[side].tolist()) <= set(swarmbuild.SIDE_STATES))
        self.assertEqual(swarmbuild.SIDE_STATES, ("open", "closed", "corner", "done"))
        w.step(100_000)
        self.assertTrue(w.completed)
        s = w.side_states()
        self.assertGreater(len(s), 1)
        # the square's outer sides, facing no target cell, are closed to attachment
        west = s[s["x"] == -4]
        self.assertTrue((west["west"] != "open").all())

    def test_side_states_are_refused_for_blocks_that_keep_none(self):
        with self.assertRaisesRegex(ValueError, "algorithm inert's blocks keep no side states"):
            swarmbuild.World(square=5, algorithm="inert").side_states()


class Frames(unittest.TestCase):
    def test_series_and_sweep_as_data_frames(self):
        import pandas
        w = swarmbuild.World(square=7, robots=3, seed=1, series_every=5)
        w.step(100_000)
        f = w.series(as_frame=True)
        self.assertIsInstance(f, pandas.DataFrame)
        d = w.series()
        self.assertEqual(list(f.columns), list(d))
        for c in d:
            self.assertEqual(f[c].tolist(), d[c].tolist())
        self.assertIsInstance(w.series(as_frame=False), dict)
        config = {"runs": 2, "target": {"square": 5}, "grid": {"robots": [1, 2]}}
        rows = swarmbuild.sweep(config, threads=1)
        frame = swarmbuild.sweep(config, threads=1, as_frame=True)
        self.assertIsInstance(frame, pandas.DataFrame)
        self.assertEqual(frame.to_dict("records"), rows)

    def test_as_frame_is_true_or_false(self):
        w = swarmbuild.World(square=5)
        with self.assertRaisesRegex(TypeError, "^as_frame: expected True or False"):
            w.series(as_frame="yes")
        with self.assertRaisesRegex(TypeError, "^as_frame: expected True or False"):
            swarmbuild.sweep({"runs": 1, "target": {"square": 5}}, as_frame=1)

    def test_without_pandas_as_frame_names_the_debian_package(self):
        code = ("import sys; sys.modules['pandas'] = None\n"
                "import swarmbuild\n"
                "w = swarmbuild.World(square=5)\n"
                "print(type(w.series()).__name__)\n"
                "for f in (lambda: w.series(as_frame=True),\n"
                "          lambda: swarmbuild.sweep({'runs': 1, 'target': {'square': 5}}, as_frame=True)):\n"
                "    try:\n"
                "        f()\n"
                "    except ImportError as e:\n"
                "        print(e)\n")
        r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
        lines = r.stdout.splitlines()
        self.assertEqual(lines[0], "dict")
        self.assertEqual(len(lines), 3)
        self.assertTrue(lines[1].startswith("World.series(as_frame=True): needs pandas"))
        self.assertTrue(lines[2].startswith("sweep(as_frame=True): needs pandas"))
        for line in lines[1:]:
            self.assertIn("python3-pandas", line)


class Reporters(unittest.TestCase):
    def test_reporters_add_columns_at_every_series_row(self):
        seen = []

        def steps(w):
            seen.append(w.steps)
            return w.steps

        w = swarmbuild.World(square=9, robots=5, seed=3, series_every=10, reporters={
            "n_blocks": lambda w: len(w.blocks()),
            "carrying": lambda w: int((w.robots()["carrying"] & (w.robots()["phase"] != "idle")).sum()),
            "at": steps,
            "done": lambda w: w.completed,
        })
        w.step(100_000)
        s = w.series()
        self.assertEqual(list(s)[-4:], ["n_blocks", "carrying", "at", "done"])
        self.assertEqual(s["n_blocks"].tolist(), s["blocks"].tolist())
        self.assertEqual(s["at"].tolist(), s["step"].tolist())
        self.assertEqual(s["carrying"].tolist(), s["robots_carrying"].tolist())
        self.assertEqual(s["done"].dtype, np.bool_)
        self.assertTrue(s["done"][-1])
        self.assertFalse(s["done"][0])
        # the last row is sampled again at the run's end: the reporters too
        self.assertEqual(sorted(set(seen)), s["step"].tolist())
        self.assertEqual(w.series(as_frame=True)["n_blocks"].tolist(), s["n_blocks"].tolist())

    def test_the_series_reads_a_reporter_at_step_0_before_any_step(self):
        w = swarmbuild.World(square=5, reporters={"steps": lambda w: w.steps})
        self.assertEqual(w.series()["steps"].tolist(), [0])
        w.step(3)
        self.assertEqual(w.series()["steps"].tolist(), [0, 1, 2, 3])

    def test_a_reporters_exception_propagates_from_step_and_stops_the_world(self):
        def fails(w):
            if w.steps >= 20:
                raise KeyError("reporter failed")
            return 0

        w = swarmbuild.World(square=9, robots=5, reporters={"x": fails})
        w.step(19)
        with self.assertRaisesRegex(KeyError, "reporter failed"):
            w.step(10)
        self.assertEqual(w.steps, 20)
        with self.assertRaisesRegex(RuntimeError, "a step failed half-way"):
            w.step(1)

    def test_a_thread_reading_a_world_with_reporters_sees_whole_rows(self):
        w = swarmbuild.World(square=11, robots=8, seed=2, series_every=3,
                             reporters={"n": lambda w: len(w.blocks()), "standing": lambda w: int(w.robots()["on_grid"].sum())})
        stop = threading.Event()
        seen, errors = [], []

        def read():
            try:
                while not stop.is_set():
                    s = w.series()
                    r = w.robots()
                    seen.append((len(s["step"]), len(s["n"]), len(s["standing"]), s["n"].tolist() == s["blocks"].tolist(),
                                 len(r)))
            except Exception as e:  # noqa: BLE001 - reported below
                errors.append(e)

        reader = threading.Thread(target=read)
        reader.start()
        try:
            while not w.step(13):
                pass
        finally:
            stop.set()
            reader.join()
        self.assertEqual(errors, [])
        self.assertTrue(seen)
        for rows, n, standing, same, robots in seen:
            self.assertEqual((n, standing, same, robots), (rows, rows, True, 8))

    def test_a_reporter_cannot_step_its_world(self):
        w = swarmbuild.World(square=9, robots=5, reporters={"x": lambda w: w.step(1)})
        with self.assertRaisesRegex(RuntimeError, "step\\(\\) called from one of its own reporters"):
            w.step(5)

    def test_bad_reporters_are_refused(self):
        cases = [([("a", len)], "reporters: expected a dict"),
                 ({"a": 3}, "reporters: 'a' must be a function of the World"),
                 ({"blocks": len}, "reporters: 'blocks' is a column of series() already"),
                 ({"": len}, "reporters: a name must be a non-empty str"),
                 ({1: len}, "reporters: a name must be a non-empty str")]
        for reporters, needle in cases:
            with self.subTest(needle=needle), self.assertRaises(ValueError) as e:
                swarmbuild.World(square=5, reporters=reporters)
            self.assertIn(needle, str(e.exception))
        with self.assertRaisesRegex(ValueError, "unknown keyword 'reporters'"):
            swarmbuild.run(square=5, reporters={})


class Pickle(unittest.TestCase):
    def test_a_pickled_world_continues_identically(self):
        for kw in [dict(square=9, robots=5, seed=2, series_every=3, params={}),
                   dict(shape=[(0, 0), (1, 0), (2, 0), (2, 1)], marker=(1, 0), robots=3, seed=4),
                   dict(blocks=40, robots=np.int64(4), seed=np.uint64(1), algorithm="inert")]:
            with self.subTest(kw=kw):
                a = swarmbuild.World(**kw)
                a.step(30)
                b = pickle.loads(pickle.dumps(a))
                self.assertEqual(b.steps, a.steps)
                self.assertEqual(b.robots().tolist(), a.robots().tolist())
                a.step(100_000)
                b.step(100_000)
                self.assertEqual(b.summary(), a.summary())
                self.assertEqual(b.blocks().tolist(), a.blocks().tolist())
                self.assertEqual({k: v.tolist() for k, v in b.series().items()},
                                 {k: v.tolist() for k, v in a.series().items()})

    def test_a_world_of_python_functions_refuses_pickle(self):
        for kw, needle in [(dict(controller=lambda v: "follow"), "with a controller cannot be pickled"),
                           (dict(reporters={"n": lambda w: 1}), "with reporters cannot be pickled")]:
            with self.subTest(needle=needle), self.assertRaises(TypeError) as e:
                pickle.dumps(swarmbuild.World(square=5, **kw))
            self.assertIn(needle, str(e.exception))
        w = swarmbuild.World(square=5, controller=lambda v: 1 / 0)
        with self.assertRaises(ZeroDivisionError):
            w.step(100)
        with self.assertRaises(TypeError):
            pickle.dumps(w)


class DidYouMean(unittest.TestCase):
    def test_an_unknown_keyword_suggests_the_nearest(self):
        for call in (swarmbuild.run, swarmbuild.World):
            with self.subTest(call=call), self.assertRaisesRegex(
                    ValueError, r"^unknown keyword 'robot'; did you mean 'robots'\? \(known: "):
                call(square=5, robot=3)
        with self.assertRaisesRegex(ValueError, "did you mean 'series_every'"):
            swarmbuild.World(square=5, series_evry=3)
        with self.assertRaisesRegex(ValueError, "did you mean 'marker'"):
            swarmbuild.World(square=5, markr=(0, 0))
        with self.assertRaises(ValueError) as e:
            swarmbuild.run(square=5, colour="red")
        self.assertNotIn("did you mean", str(e.exception))

    def test_sweep_dict_keys_suggest_the_nearest(self):
        with self.assertRaisesRegex(ValueError, r"unknown parameter 'robot'; did you mean 'robots'\?"):
            swarmbuild.sweep({"runs": 1, "target": {"square": 5}, "params": {"robot": 3}})
        with self.assertRaisesRegex(ValueError, r"unknown key 'run'; did you mean 'runs'\?"):
            swarmbuild.sweep({"run": 1, "target": {"square": 5}})
        with self.assertRaisesRegex(ValueError, r"unknown parameter 'robot'; did you mean 'robots'\?"):
            swarmbuild.sweep({"runs": 1, "target": {"square": 5}, "grid": {"robot": [1, 2]}})


if __name__ == "__main__":
    unittest.main()
