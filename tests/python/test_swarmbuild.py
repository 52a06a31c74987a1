"""The Python module (docs/python.md) under CTest: run with /usr/bin/python3, PYTHONPATH=build/python,
SWARMBUILD_BINARY the CLI and SWARMBUILD_SOURCE_DIR the source tree (tests/CMakeLists.txt)."""
import csv
import json
import os
import re
import subprocess
import sys
import tempfile
import threading
import time
import unittest

import numpy as np

import swarmbuild

BINARY = os.environ["SWARMBUILD_BINARY"]
SOURCE = os.environ["SWARMBUILD_SOURCE_DIR"]
RESULTS = ["completed", "stuck", "steps", "structure_blocks", "target_blocks", "refused_attachments",
           "messages_sent", "give_ups", "robot_moves", "robot_steps", "mean_perimeter_distance"]


def cli_json(*args):
    r = subprocess.run([BINARY, "run", *args, "--json", "-"], capture_output=True, text=True, check=True)
    return json.loads(r.stdout)


def part_b(view):
    """Algorithm 2's robot rule (part B) in Python: attach where every touching block says yes,
    wait while one consults its row, else move on."""
    a = view.answers.values()
    if not view.answers or any(x in ("no", "unasked") for x in a):
        return "follow"
    return "wait" if "wait" in a else "attach"


def fig2_rule(view):
    """The baseline in Python: attach wherever Fig. 2 allows it in the target."""
    return "attach" if view.attachable else "follow"


class Run(unittest.TestCase):
    def test_run_returns_what_the_cli_writes_as_json(self):
        py = swarmbuild.run(square=9, robots=5, seed=3, message_delay=2)
        self.assertEqual(py, cli_json("--square", "9", "--robots", "5", "--seed", "3", "--message-delay", "2"))
        self.assertTrue(py["completed"])

    def test_every_parameter_of_the_table_is_a_keyword(self):
        names = [p["name"] for p in swarmbuild.parameters()]
        self.assertIn("message_jitter", names)
        s = swarmbuild.run(blocks=30, robots=3, **{"give_up_steps": 20.0, "literal_rules": False, "max_steps": 5000})
        for n in names:
            self.assertIn(n, s)
        self.assertEqual(s["give_up_steps"], 20.0)

    def test_a_shape_file_is_a_target(self):
        shape = os.path.join(SOURCE, "examples", "shapes", "u.txt")
        self.assertEqual(swarmbuild.run(shape=shape, robots=4), cli_json("--shape", shape, "--robots", "4"))

    def test_one_run_through_the_cli_the_sweep_engine_and_python_gives_one_summary(self):
        rows = swarmbuild.sweep({"runs": 1, "seed": 9, "target": {"square": 9},
                                 "params": {"robots": 4, "algorithm": "inert"}}, threads=1)
        self.assertEqual(len(rows), 1)
        seed = rows[0]["seed"]
        py = swarmbuild.run(square=9, robots=4, algorithm="inert", seed=seed)
        cli = cli_json("--square", "9", "--robots", "4", "--algorithm", "inert", "--seed", str(seed))
        self.assertEqual(py, cli)
        for k in RESULTS:
            if k == "mean_perimeter_distance":
                self.assertAlmostEqual(rows[0][k], py[k], places=6)
            else:
                self.assertEqual(rows[0][k], py[k], k)

    def test_bad_values_raise_value_error_with_the_librarys_message(self):
        cases = [
            (dict(square=9, robots=0), "robots: 0 is out of range 1..100000"),
            (dict(square=9, robots="many"), "robots"),
            (dict(square=9, algorithm="nope"), "unknown algorithm 'nope'"),
            (dict(square=9, lose_robots="half"), "lose_robots"),
            (dict(square=9, message_loss=0.95), "message_loss"),
            (dict(square=0), "square: 0 is out of range"),
            (dict(square=9, blocks=10), "exactly one"),
            (dict(robots=3), "exactly one"),
            (dict(square=9, colour="red"), "unknown keyword 'colour'"),
            (dict(shape="/nonexistent/shape.txt"), "/nonexistent/shape.txt"),
            (dict(square=9, robots=[1, 2]), "robots"),
            (dict(square=9, algorithm="python"), "controller"),
        ]
        for kw, needle in cases:
            with self.subTest(kw=kw):
                with self.assertRaises(ValueError) as e:
                    swarmbuild.run(**kw)
                self.assertIn(needle, str(e.exception))
                self.assertNotIn("\n", str(e.exception))

    def test_the_message_is_the_clis(self):
        r = subprocess.run([BINARY, "run", "--square", "9", "--lose-robots", "half"], capture_output=True, text=True)
        self.assertEqual(r.returncode, 2)
        with self.assertRaises(ValueError) as e:
            swarmbuild.run(square=9, lose_robots="half")
        # the CLI names the option, Python the keyword; the message after it is the same
        self.assertIn(str(e.exception).split(": ", 1)[1], r.stderr)

    def test_long_calls_release_the_gil(self):
        done = []
        # a run of about a third of a second: a thread holding the GIL through it would let the
        # main thread tick once or twice at most
        t = threading.Thread(target=lambda: done.append(swarmbuild.run(square=201, robots=3000)))
        ticks = 0
        t.start()
        while t.is_alive():
            ticks += 1
            time.sleep(0.001)
        t.join()
        self.assertTrue(done and done[0]["steps"] > 0)
        self.assertGreater(ticks, 10)


class AlgorithmParams(unittest.TestCase):
    """params={"NAME.KEY": value}: the built-in algorithms declare none, so every value is refused
    with the library's message (a test algorithm that declares some is tested in C++)."""

    def test_bad_params_raise_value_error_with_the_librarys_message(self):
        cases = [
            (dict(square=5, params={"inert.nope": 1}), "inert.nope: unknown parameter 'nope' of inert (it declares none)"),
            (dict(square=5, params={"nope.p": 1}), "nope.p: unknown algorithm 'nope' (known: communicative, inert"),
            (dict(square=5, params={"inrt.p": 1}), "inrt.p: unknown algorithm 'inrt'; did you mean inert.p?"),
            (dict(square=5, params={"robots": 3}), "robots: a run parameter, not an algorithm's"),
            (dict(square=5, params={"p": 3}), "p: an algorithm's parameter is named ALGORITHM.KEY"),
            (dict(square=5, params="inert.x=1"), "params: expected a dict"),
            (dict(square=5, params={1: 2}), "params: a key must be text"),
        ]
        for kw, needle in cases:
            with self.subTest(kw=kw):
                for call in (swarmbuild.run, swarmbuild.World):
                    with self.assertRaises(ValueError) as e:
                        call(**kw)
                    self.assertIn(needle, str(e.exception))
                    self.assertNotIn("\n", str(e.exception))

    def test_no_params_and_empty_params_are_the_same_run(self):
        self.assertEqual(swarmbuild.run(square=5, seed=2), swarmbuild.run(square=5, seed=2, params={}))
        self.assertNotIn("params", swarmbuild.run(square=5, seed=2))

    def test_the_message_is_the_clis(self):
        r = subprocess.run([BINARY, "run", "--square", "5", "--param", "inert.nope=1"], capture_output=True, text=True)
        self.assertEqual(r.returncode, 2)
        with self.assertRaises(ValueError) as e:
            swarmbuild.run(square=5, params={"inert.nope": 1})
        self.assertEqual(r.stderr, "error: --param " + str(e.exception) + "\n")

    def test_a_sweep_dict_takes_an_algorithms_table_and_dotted_grid_keys(self):
        for config, needle in [
            ({"target": {"square": 5}, "params": {"inert": {"x": 1}}}, "inert.x: unknown parameter 'x' of inert"),
            ({"target": {"square": 5}, "params": {"inert.x": 1}}, "inert.x: unknown parameter 'x' of inert"),
            ({"target": {"square": 5}, "grid": {"inert.x": [1, 2]}}, "inert.x: unknown parameter 'x' of inert"),
        ]:
            with self.subTest(config=config), self.assertRaises(ValueError) as e:
                swarmbuild.sweep(config)
            self.assertIn(needle, str(e.exception))
            self.assertTrue(str(e.exception).startswith("config:"), str(e.exception))


class WorldTest(unittest.TestCase):
    def test_stepped_to_the_end_it_gives_runs_summary(self):
        w = swarmbuild.World(square=9, robots=5, seed=3)
        self.assertEqual(w.steps, 0)
        self.assertFalse(w.completed)
        self.assertFalse(w.step())
        self.assertEqual(w.steps, 1)
        while not w.step(37):
            pass
        self.assertTrue(w.completed)
        self.assertFalse(w.stuck)
        self.assertEqual(w.summary(), swarmbuild.run(square=9, robots=5, seed=3))

    def test_blocks_and_robots_are_numpy_arrays(self):
        w = swarmbuild.World(square=9, robots=5, seed=3)
        b = w.blocks()
        self.assertEqual(b.shape, (1, 2))
        self.assertEqual(b.tolist(), [[0, 0]])
        w.step(150)
        b = w.blocks()
        self.assertEqual(b.dtype, np.int64)
        self.assertEqual(b.shape[1], 2)
        self.assertEqual(len(b), w.summary()["structure_blocks"])
        self.assertTrue((np.abs(b) <= 4).all())  # a 9x9 square around the marker
        self.assertEqual(len({tuple(c) for c in b.tolist()}), len(b))
        r = w.robots()
        self.assertEqual(r.shape, (5,))
        self.assertTrue(set(r["carrying"].tolist()) <= {False, True})

    def test_series_holds_every_column_to_the_last_step(self):
        w = swarmbuild.World(square=9, robots=5, seed=3, series_every=10)
        w.step(10_000)
        s = w.series()
        self.assertEqual(list(s), ["step", "blocks", "sites", "robots_carrying", "robots_waiting",
                                   "messages_in_flight", "give_ups"])
        self.assertEqual(s["step"][0], 0)
        self.assertEqual(s["step"][1], 10)
        self.assertEqual(s["step"][-1], w.steps)
        self.assertEqual(s["blocks"][-1], 81)
        self.assertTrue((np.diff(s["blocks"]) >= 0).all())

    def test_the_cli_series_is_the_worlds(self):
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "s.csv")
            subprocess.run([BINARY, "run", "--square", "9", "--robots", "5", "--seed", "3", "--series", path,
                            "--series-every", "10", "--quiet"], check=True)
            with open(path, newline="") as f:
                rows = list(csv.DictReader(f))
        w = swarmbuild.World(square=9, robots=5, seed=3, series_every=10)
        w.step(10_000)
        s = w.series()
        for k in s:
            self.assertEqual([int(r[k]) for r in rows], s[k].tolist(), k)

    def test_a_traces_replayed_series_is_the_worlds_stepped_in_pieces(self):
        # all seven columns, messages in flight and give-ups too (trace format version 3)
        with tempfile.TemporaryDirectory() as d:
            trace, path = os.path.join(d, "t.swbtrace"), os.path.join(d, "s.csv")
            subprocess.run([BINARY, "run", "--square", "11", "--robots", "40", "--seed", "4", "--give-up-steps", "8",
                            "--trace", trace, "--quiet"], check=True)
            subprocess.run([BINARY, "replay", trace, "--series", path, "--series-every", "7", "--quiet"], check=True)
            with open(path, newline="") as f:
                rows = list(csv.DictReader(f))
        w = swarmbuild.World(square=11, robots=40, seed=4, give_up_steps=8, series_every=7)
        while not w.step(5):
            pass
        s = w.series()
        self.assertEqual(list(rows[0]), list(s))
        for k in s:
            self.assertEqual([int(r[k]) for r in rows], s[k].tolist(), k)
        self.assertGreater(s["give_ups"][-1], 0)
        self.assertGreater(s["messages_in_flight"].max(), 0)

    def test_bad_world_keywords(self):
        for kw, needle in [(dict(square=9, series_every=0), "series_every"),
                           (dict(square=9, controller=3), "controller"),
                           (dict(square=9, algorithm="python:fig2_rule", controller=fig2_rule), "controller"),
                           (dict(square=9, batched=True), "batched"),
                           (dict(square=9, robots=-1), "robots")]:
            with self.subTest(kw=kw), self.assertRaises(ValueError) as e:
                swarmbuild.World(**kw)
            self.assertIn(needle, str(e.exception))
        with self.assertRaises(ValueError):
            swarmbuild.World(square=9).step(-1)


class Controller(unittest.TestCase):
    def test_algorithm_2s_robot_rule_in_python_builds_as_the_built_in_one(self):
        built_in = swarmbuild.run(square=9, robots=6, seed=4)
        w = swarmbuild.World(square=9, robots=6, seed=4, algorithm="python-communicative", controller=part_b)
        w.step(100_000)
        s = w.summary()
        self.assertTrue(s["completed"])
        self.assertEqual(s["algorithm"], "python:part_b")
        self.assertEqual(s["controller"], {"name": "part_b", "base": "communicative", "batched": False})
        for k in RESULTS:
            self.assertEqual(s[k], built_in[k], k)

    def test_the_baseline_in_python_runs_as_the_built_in_baseline(self):
        shape = os.path.join(SOURCE, "examples", "shapes", "u.txt")
        built_in = swarmbuild.run(shape=shape, robots=3, seed=2, algorithm="baseline", stall_steps=2000)
        w = swarmbuild.World(shape=shape, robots=3, seed=2, controller=fig2_rule, stall_steps=2000)
        w.step(1_000_000)
        s = w.summary()
        self.assertEqual(s["algorithm"], "python:fig2_rule")
        self.assertEqual(s["controller"]["base"], "baseline")
        for k in RESULTS:
            self.assertEqual(s[k], built_in[k], k)

    def test_attaching_everywhere_is_refused_and_counted_never_done(self):
        seen = []

        def reckless(view):
            seen.append((view.attachable, view.at_structure, view.blocks.shape, view.carrying))
            return "attach"

        w = swarmbuild.World(square=9, robots=5, seed=3, controller=reckless, max_steps=400)
        w.step(400)
        s = w.summary()
        self.assertGreater(s["refused_attachments"], 0)
        self.assertGreater(s["structure_blocks"], 1)
        # every block placed is in the target and was legal when placed: the structure stays in
        # the square, and a refused attach placed nothing
        b = w.blocks()
        self.assertTrue((np.abs(b) <= 4).all())
        self.assertTrue(any(not a for a, _, _, _ in seen))
        self.assertTrue(all(shape == (3, 3) and carrying for _, _, shape, carrying in seen))

    def test_communicative_blocks_answer_the_python_rule(self):
        answers = []

        def rule(view):
            answers.extend(view.answers.items())
            return part_b(view)

        w = swarmbuild.World(square=9, robots=4, seed=2, algorithm="python-communicative", controller=rule)
        w.step(300)
        sides = {k for k, _ in answers}
        said = {v for _, v in answers}
        self.assertTrue(sides <= {"east", "north", "west", "south"})
        self.assertIn("yes", said)
        self.assertIn("no", said)
        # blocks that say nothing give no answers
        quiet = []
        w2 = swarmbuild.World(square=9, robots=4, seed=2, controller=lambda v: quiet.append(v.answers) or "follow",
                              max_steps=50)
        w2.step(50)
        self.assertTrue(quiet and all(a == {} for a in quiet))

    def test_a_controller_that_fails_stops_the_world(self):
        def broken(view):
            raise KeyError("oops")

        w = swarmbuild.World(square=9, robots=3, controller=broken)
        with self.assertRaises(KeyError):
            w.step(1000)
        with self.assertRaises(RuntimeError):
            w.step()
        bad = swarmbuild.World(square=9, robots=3, controller=lambda v: "jump")
        with self.assertRaises(ValueError) as e:
            bad.step(1000)
        self.assertIn("'jump'", str(e.exception))

    def test_a_controller_may_not_step_its_own_world(self):
        box = {}

        def rule(view):
            box["w"].step()
            return "follow"

        box["w"] = swarmbuild.World(square=9, robots=3, controller=rule)
        with self.assertRaises(RuntimeError) as e:
            box["w"].step(1000)
        self.assertIn("already running", str(e.exception))

    def test_python_and_built_in_worlds_step_side_by_side(self):
        a = swarmbuild.World(square=9, robots=6, seed=4)
        b = swarmbuild.World(square=9, robots=6, seed=4, algorithm="python-communicative", controller=part_b)
        while not (a.ended and b.ended):
            a.step(25)
            b.step(25)
            self.assertEqual(a.blocks().tolist(), b.blocks().tolist())


def run_threads(targets, timeout=60):
    """Starts a daemon thread per function and joins each with a timeout: a deadlock fails the
    test instead of hanging it. Returns the exceptions the functions raised."""
    errors = []

    def guarded(f):
        try:
            f()
        except BaseException as e:  # noqa: B902 - reported by the test
            errors.append(e)

    threads = [threading.Thread(target=guarded, args=(f,), daemon=True) for f in targets]
    for t in threads:
        t.start()
    for t in threads:
        t.join(timeout)
    if any(t.is_alive() for t in threads):
        raise AssertionError(f"threads still running after {timeout} s: a deadlock")
    return errors


# Two threads step their own worlds with Python rules, in a fresh interpreter (numpy not yet
# imported, nothing of the module used yet): the first arrays the rules' views make must not
# deadlock the GIL against a static's initialisation guard.
FRESH_THREADS = """
import sys, threading
import swarmbuild
def rule(view):
    return "attach" if view.attachable else "follow"
done = {}
def go(i):
    w = swarmbuild.World(square=11, robots=6, seed=i, controller=rule)
    w.step(100_000)
    done[i] = w.ended
threads = [threading.Thread(target=go, args=(i,), daemon=True) for i in range(2)]
for t in threads:
    t.start()
for t in threads:
    t.join(30)
print(sorted(done.items()))
sys.stdout.flush()
"""


class Threads(unittest.TestCase):
    def test_two_threads_step_worlds_with_python_rules_without_deadlock(self):
        for attempt in range(3):
            try:
                r = subprocess.run([sys.executable, "-c", FRESH_THREADS], capture_output=True, text=True,
                                   timeout=40, env=os.environ)
            except subprocess.TimeoutExpired:
                self.fail(f"attempt {attempt}: two worlds with Python rules on two threads deadlocked")
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertEqual(r.stdout.strip(), "[(0, True), (1, True)]", r.stderr)

    def test_two_threads_step_worlds_with_python_rules_in_one_interpreter(self):
        done = {}

        def go(i):
            w = swarmbuild.World(square=11, robots=6, seed=i, controller=fig2_rule)
            w.step(100_000)
            done[i] = w.summary()

        self.assertEqual(run_threads([lambda i=i: go(i) for i in range(3)]), [])
        for i in range(3):
            alone = swarmbuild.World(square=11, robots=6, seed=i, controller=fig2_rule)
            alone.step(100_000)
            self.assertEqual(done[i], alone.summary())

    def test_two_threads_step_worlds_with_built_in_rules(self):
        done = {}

        def go(i):
            w = swarmbuild.World(square=31, robots=40, seed=i)
            while not w.step(100):
                pass
            done[i] = w.summary()

        self.assertEqual(run_threads([lambda i=i: go(i) for i in range(2)]), [])
        for i in range(2):
            self.assertEqual(done[i], swarmbuild.run(square=31, robots=40, seed=i))

    def test_a_reader_thread_sees_the_world_only_between_steps(self):
        # the stepper steps in pieces of 37 while a Python rule hands the GIL back and forth; the
        # reader hammers every reader: each sees a world between two steps, never one half-way
        w = swarmbuild.World(square=21, robots=20, seed=5, controller=fig2_rule, series_every=1)
        stop = threading.Event()
        seen = []

        def step():
            try:
                while not w.step(37):
                    pass
            finally:
                stop.set()

        def read():
            while not stop.is_set():
                b = w.blocks()
                n = w.steps
                r = w.robots()
                s = w.summary()
                ser = w.series()
                seen.append((n, b.tolist(), r.shape, s["steps"], int(ser["step"][-1]), w.ended))

        self.assertEqual(run_threads([step, read]), [])
        final = w.blocks().tolist()
        last = w.steps
        self.assertTrue(w.ended)
        self.assertTrue(seen)
        for n, b, r_shape, s_steps, series_last, ended in seen:
            self.assertTrue(n % 37 == 0 or n == last, n)
            self.assertEqual(b, final[:len(b)])  # a prefix of the structure: placement order
            self.assertEqual(r_shape, (20,))
            # each read is of a world between two steps; two reads in a row may straddle a step
            # that ran between them, so each is checked on its own
            for steps in (s_steps, series_last):
                self.assertTrue(steps % 37 == 0 or steps == last, steps)
            self.assertLessEqual(n, s_steps)
            self.assertLessEqual(s_steps, series_last)

    def test_a_reader_waits_for_a_step_running_on_another_thread(self):
        started = threading.Event()
        calls = []

        def slow(view):
            if not calls:
                started.set()
                time.sleep(0.2)  # sleeps with the GIL released, half-way through step()
            calls.append(1)
            return fig2_rule(view)

        w = swarmbuild.World(square=11, robots=6, seed=1, controller=slow)
        read = {}

        def reader():
            started.wait(30)
            read["steps"], read["blocks"] = w.steps, len(w.blocks())

        self.assertEqual(run_threads([lambda: w.step(100_000), reader]), [])
        self.assertTrue(w.ended)
        self.assertEqual(read, {"steps": w.steps, "blocks": len(w.blocks())})

    def test_a_second_step_on_another_thread_is_refused_and_corrupts_nothing(self):
        started = threading.Event()
        calls = []

        def slow(view):
            if not calls:
                started.set()
                time.sleep(0.2)
            calls.append(1)
            return fig2_rule(view)

        w = swarmbuild.World(square=11, robots=6, seed=1, controller=slow)

        def second():
            started.wait(30)
            w.step(100_000)

        errors = run_threads([lambda: w.step(100_000), second])
        self.assertEqual(len(errors), 1)
        self.assertIsInstance(errors[0], RuntimeError)
        self.assertIn("already running", str(errors[0]))
        same = swarmbuild.World(square=11, robots=6, seed=1, controller=fig2_rule)
        same.step(100_000)
        # the same run, under the other rule's name
        self.assertEqual({k: v for k, v in w.summary().items() if k not in ("algorithm", "controller")},
                         {k: v for k, v in same.summary().items() if k not in ("algorithm", "controller")})
        self.assertEqual(w.blocks().tolist(), same.blocks().tolist())

    def test_a_controller_may_not_read_its_own_stepping_world(self):
        box = {}

        def rule(view):
            box["w"].blocks()
            return "follow"

        box["w"] = swarmbuild.World(square=9, robots=3, controller=rule)
        with self.assertRaises(RuntimeError) as e:
            box["w"].step(1000)
        self.assertIn("World.blocks", str(e.exception))


class Uninitialised(unittest.TestCase):
    def test_a_world_made_by_new_raises_from_every_method(self):
        w = swarmbuild.World.__new__(swarmbuild.World)
        calls = [lambda: w.step(5), lambda: w.step(), lambda: w.steps, lambda: w.completed, lambda: w.stuck,
                 lambda: w.ended, w.blocks, w.robots, w.summary, w.series]
        for call in calls:
            with self.assertRaises(TypeError) as e:
                call()
            self.assertIn("not initialised", str(e.exception))
        # __init__ afterwards builds it
        w.__init__(square=9, robots=3, seed=1)
        w.step(100_000)
        self.assertEqual(w.summary(), swarmbuild.run(square=9, robots=3, seed=1))

    def test_a_view_made_by_new_raises_from_every_attribute(self):
        v = swarmbuild.View.__new__(swarmbuild.View)
        for name in ["carrying", "at_structure", "attachable", "blocks", "robots", "answers"]:
            with self.assertRaises(TypeError):
                getattr(v, name)
        with self.assertRaises(TypeError):
            repr(v)

    def test_unbound_methods_refuse_other_objects(self):
        with self.assertRaises(TypeError):
            swarmbuild.World.step(object(), 5)
        with self.assertRaises(TypeError):
            swarmbuild.World.blocks(swarmbuild.View.__new__(swarmbuild.View))
        with self.assertRaises(TypeError):
            swarmbuild.View.carrying.fget(swarmbuild.World(square=9))


class Sweep(unittest.TestCase):
    CONFIG = {"runs": 2, "seed": 3, "target": {"square": 7}, "grid": {"robots": [1, 4]}}

    def test_rows_are_dicts_with_typed_values_whatever_the_threads(self):
        one = swarmbuild.sweep(self.CONFIG, threads=1)
        two = swarmbuild.sweep(self.CONFIG, threads=2)
        self.assertEqual(one, two)
        self.assertEqual(len(one), 4)
        self.assertEqual([(r["point"], r["robots"], r["run"]) for r in one], [(0, 1, 0), (0, 1, 1), (1, 4, 0), (1, 4, 1)])
        self.assertIs(one[0]["completed"], True)
        self.assertIsInstance(one[0]["mean_perimeter_distance"], float)

    def test_a_toml_file_gives_the_rows_of_the_same_dict(self):
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "c.toml")
            with open(path, "w") as f:
                f.write("runs = 2\nseed = 3\n[target]\nsquare = 7\n[grid]\nrobots = [1, 4]\n")
            self.assertEqual(swarmbuild.sweep(path), swarmbuild.sweep(self.CONFIG))
            # and the CLI's results.csv holds the same rows
            subprocess.run([BINARY, "sweep", path, "--out", os.path.join(d, "out"), "--quiet"], check=True)
            with open(os.path.join(d, "out", "results.csv"), newline="") as f:
                cli = list(csv.DictReader(f))
            py = swarmbuild.sweep(path)
            self.assertEqual([r["steps"] for r in py], [int(r["steps"]) for r in cli])
            self.assertEqual([r["seed"] for r in py], [int(r["seed"]) for r in cli])

    def test_a_key_is_a_name_never_toml_of_its_own(self):
        # unquoted, this key would set runs = 3 and a seed of 1
        with self.assertRaises(ValueError) as e:
            swarmbuild.sweep({"runs = 3\nseed": 1, "runs": 1, "target": {"square": 5}})
        self.assertIn("not a key", str(e.exception))
        for bad in ({"runs": 1, "target": {"square": 5}, "params": {"robots = 2\n[grid]\nrobots": 1}},
                    {"runs": 1, "target": {"square": 5}, "params\n[grid]": {"robots": [1, 2]}},
                    {"runs": 1, 7: 1, "target": {"square": 5}}):
            with self.assertRaises(ValueError):
                swarmbuild.sweep(bad)
        # a key holding '=' or a space is quoted, so it is only an unknown key
        with self.assertRaises(ValueError) as e:
            swarmbuild.sweep({"runs = 3 #": 1, "target": {"square": 5}})
        self.assertIn("unknown", str(e.exception))

    def test_a_name_with_a_nul_byte_is_refused_not_cut(self):
        with tempfile.TemporaryDirectory() as d:
            shape = os.path.join(d, "m.txt")
            with open(shape, "w") as f:
                f.write("M#\n")
            # the name cut at the NUL is a good shape file: it must not be the one read
            for call in (lambda: swarmbuild.run(shape=shape + "\0junk"),
                         lambda: swarmbuild.World(shape=shape + "\0junk"),
                         lambda: swarmbuild.sweep({"runs": 1, "target": {"shape": shape + "\0junk"}}),
                         lambda: swarmbuild.sweep(os.path.join(d, "c.toml") + "\0x")):
                with self.assertRaises(ValueError) as e:
                    call()
                self.assertIn("NUL", str(e.exception))

    def test_series_files_land_in_out(self):
        with tempfile.TemporaryDirectory() as d:
            rows = swarmbuild.sweep(dict(self.CONFIG, series=True, series_every=5), out=d)
            self.assertTrue(os.path.exists(os.path.join(d, "results.csv")))
            for r in rows:
                with open(os.path.join(d, f"series-{r['point']}-{r['run']}.csv"), newline="") as f:
                    series = list(csv.DictReader(f))
                self.assertEqual(int(series[-1]["step"]), r["steps"])

    def test_bad_configs_raise_value_error(self):
        for config, needle in [({"runs": 0, "target": {"square": 7}}, "runs"),
                               ({"target": {"square": 7}, "grid": {"robots": [0]}}, "robots"),
                               ({"target": {"square": 7}, "colour": 1}, "colour"),
                               ({"params": {"robots": 2}}, "no target"),
                               ({"target": {"square": 7}, "params": {"algorithm": "python"}}, "controller")]:
            with self.subTest(config=config), self.assertRaises(ValueError) as e:
                swarmbuild.sweep(config)
            self.assertIn(needle, str(e.exception))
            self.assertNotIn("swarmbuild-sweep-", str(e.exception))
        with self.assertRaises(ValueError):
            swarmbuild.sweep(42)


class Install(unittest.TestCase):
    def test_cmake_install_puts_an_importable_package_under_the_prefix(self):
        with tempfile.TemporaryDirectory() as prefix:
            subprocess.run(["cmake", "--install", os.environ["SWARMBUILD_BUILD_DIR"], "--prefix", prefix],
                           check=True, capture_output=True)
            site = os.path.join(prefix, "lib", "python3", "dist-packages")
            env = dict(os.environ, PYTHONPATH=site)
            r = subprocess.run([sys.executable, "-c", "import swarmbuild; print(swarmbuild.__file__); "
                                "print(swarmbuild.run(square=5, robots=2)['completed'])"],
                               env=env, capture_output=True, text=True, check=True, cwd=prefix)
            where, completed = r.stdout.split()
            self.assertTrue(where.startswith(site), where)
            self.assertEqual(completed, "True")


class Docs(unittest.TestCase):
    def test_the_examples_of_docs_python_md_run(self):
        with open(os.path.join(SOURCE, "docs", "python.md"), encoding="utf-8") as f:
            blocks = re.findall(r"```python\n(.*?)```", f.read(), re.S)
        self.assertGreaterEqual(len(blocks), 5)
        with tempfile.TemporaryDirectory() as d:
            old = os.getcwd()
            os.chdir(d)
            # the examples import examples/python's rules as from the repository's folder
            sys.path.insert(0, os.path.join(SOURCE, "examples", "python"))
            try:
                scope = {"SOURCE": SOURCE}
                for code in blocks:
                    exec(compile(code, "docs/python.md", "exec"), scope)
            finally:
                sys.path.remove(os.path.join(SOURCE, "examples", "python"))
                os.chdir(old)

    def test_fig10_example_draws_a_small_sweep(self):
        with tempfile.TemporaryDirectory() as d:
            config = os.path.join(d, "tiny.toml")
            with open(config, "w") as f:
                f.write("runs = 2\nseed = 1\n[target]\nsquare = 7\n"
                        "[grid]\nalgorithm = [\"inert\", \"communicative\"]\nrobots = [1, 2, 4]\n")
            out = os.path.join(d, "fig")
            subprocess.run([sys.executable, os.path.join(SOURCE, "examples", "python", "fig10.py"),
                            "--config", config, "--out", out], check=True, capture_output=True)
            with open(os.path.join(out, "fig10.png"), "rb") as f:
                self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n")
            with open(os.path.join(out, "fig10.csv"), newline="") as f:
                table = list(csv.DictReader(f))
            self.assertEqual(len(table), 6)
            self.assertTrue(all(int(r["runs"]) == 2 for r in table))


class Plugin(unittest.TestCase):
    """A plug-in stays loaded for the process: each test loads them in a Python of its own, so
    that the other tests' summaries hold no plugins key."""

    PLUGINS = os.path.join(os.environ.get("SWARMBUILD_BUILD_DIR", ""), "test-plugins")

    def python(self, code, env=None):
        return subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                              env=dict(os.environ, **(env or {})))

    def test_load_plugin_registers_its_algorithms_for_run_world_and_sweep(self):
        good = os.path.join(self.PLUGINS, "good", "plugin_inert.so")
        code = f"""
import json, os, swarmbuild
rec = swarmbuild.load_plugin({good!r})
assert swarmbuild.load_plugin({good!r}) == rec, "loaded once"
builtin = swarmbuild.run(square=9, robots=4, seed=2, algorithm="inert")
mine = swarmbuild.run(square=9, robots=4, seed=2, algorithm="plugin-inert")
w = swarmbuild.World(square=9, robots=4, seed=2, algorithm="plugin-inert")
while not w.step(100):
    pass
rows = swarmbuild.sweep({{"runs": 1, "plugins": [os.path.relpath({good!r})], "target": {{"square": 7}},
                         "params": {{"algorithm": "plugin-inert"}}}})
print(json.dumps({{"rec": rec, "names": swarmbuild.algorithms(), "builtin": builtin["steps"],
                  "mine": mine["steps"], "world": w.summary()["steps"], "plugins": mine["plugins"],
                  "rows": len(rows), "builtin_records": "plugins" in builtin}}))
"""
        r = self.python(code)
        self.assertEqual(r.returncode, 0, r.stderr)
        out = json.loads(r.stdout)
        self.assertEqual(out["rec"]["path"], os.path.abspath(good))
        self.assertEqual(len(out["rec"]["sha256"]), 64)
        self.assertEqual(out["rec"]["algorithms"], ["plugin-inert"])
        self.assertIn("plugin-inert", out["names"])
        self.assertEqual(out["mine"], out["builtin"])
        self.assertEqual(out["world"], out["mine"])
        self.assertEqual(out["plugins"], [{"path": out["rec"]["path"], "sha256": out["rec"]["sha256"]}])
        self.assertEqual(out["rows"], 1)
        # once a plug-in is loaded every summary records it, a built-in algorithm's too
        self.assertTrue(out["builtin_records"])

    def test_a_plugins_own_parameters_and_memory_work_from_python(self):
        hesitant = os.path.join(self.PLUGINS, "example", "hesitant.so")
        code = f"""
import json, swarmbuild
swarmbuild.load_plugin({hesitant!r})
inert = swarmbuild.run(square=11, robots=5, seed=3, algorithm="inert")
at_one = swarmbuild.run(square=11, robots=5, seed=3, algorithm="hesitant", params={{"hesitant.p": 1.0}})
slow = swarmbuild.run(square=11, robots=5, seed=3, algorithm="hesitant", params={{"hesitant.p": 0.3}})
w = swarmbuild.World(square=11, robots=5, seed=3, algorithm="hesitant", params={{"hesitant.p": 0.3}})
while not w.step(500):
    pass
errors = []
for bad in ({{"hesitant.p": 2}}, {{"hesitant.q": 0.5}}, {{"hesitant.p": "x"}}):
    try:
        swarmbuild.run(square=11, robots=5, algorithm="hesitant", params=bad)
    except ValueError as e:
        errors.append(str(e))
print(json.dumps({{"inert": inert["steps"], "at_one": at_one["steps"], "slow": slow["steps"],
                  "world": w.summary()["steps"], "done": slow["completed"], "params": slow["params"],
                  "errors": errors}}))
"""
        r = self.python(code)
        self.assertEqual(r.returncode, 0, r.stderr)
        out = json.loads(r.stdout)
        self.assertEqual(out["at_one"], out["inert"])
        self.assertTrue(out["done"])
        self.assertNotEqual(out["slow"], out["inert"])
        self.assertEqual(out["world"], out["slow"])
        self.assertEqual(out["params"], {"hesitant": {"p": 0.3, "patience": 0}})
        self.assertEqual(len(out["errors"]), 3, out["errors"])
        self.assertIn("hesitant.p: 2 is out of range 0..1", out["errors"][0])
        self.assertIn("hesitant.p", out["errors"][1])

    def test_a_broken_plugin_raises_value_error_naming_it(self):
        for name, says in (("aborts", "died while loading (signal 6, SIGABRT)"), ("clash", "already registered"),
                           ("wrong_abi", "was built against plug-in ABI")):
            path = os.path.join(self.PLUGINS, "broken", f"broken_{name}.so")
            r = self.python(f"import swarmbuild\ntry:\n    swarmbuild.load_plugin({path!r})\n"
                            f"except ValueError as e:\n    print(e)\n")
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertTrue(r.stdout.startswith(path + ": "), r.stdout)
            self.assertIn(says, r.stdout)
        with self.assertRaises(ValueError):
            swarmbuild.load_plugin(42)

    def test_the_plugin_path_is_loaded_at_import(self):
        r = self.python("import swarmbuild; print(swarmbuild.algorithms())",
                        {"SWARMBUILD_PLUGIN_PATH": os.path.join(self.PLUGINS, "good")})
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("plugin-communicative", r.stdout)
        self.assertIn("plugin-inert", r.stdout)
        r = self.python("import swarmbuild", {"SWARMBUILD_PLUGIN_PATH": "/nowhere"})
        self.assertNotEqual(r.returncode, 0)
        self.assertIn("SWARMBUILD_PLUGIN_PATH: /nowhere: no such folder", r.stderr)


if __name__ == "__main__":
    unittest.main()
