"""Ctrl-C inside the module's long calls (docs/python.md, "Interrupts"): a child Python starts
World.step, run() or sweep(), says so, and this test sends it SIGINT 0.5 s later and reads when
the child caught KeyboardInterrupt (both read the same monotonic clock). Run with
PYTHONPATH=build/python and SWARMBUILD_BINARY the CLI (tests/CMakeLists.txt)."""
import csv
import json
import os
import signal
import subprocess
import sys
import tempfile
import textwrap
import time
import unittest

import swarmbuild

BINARY = os.environ["SWARMBUILD_BINARY"]
# the promise is 0.2 s beyond the module's check interval (25 ms); the rest is slack for a
# machine whose two cores are busy with other builds. A Ctrl-C that is ignored takes seconds.
LIMIT = 0.2 + 0.025 + 0.3
# runs of about half a second each, so that runs are in flight when the signal comes
SWEEP = {"runs": 8, "seed": 5, "target": {"square": 201}, "params": {"algorithm": "inert", "robots": 40}}
SWEEP_TOML = 'runs = 8\nseed = 5\n[target]\nsquare = 201\n[params]\nalgorithm = "inert"\nrobots = 40\n'

PRELUDE = """
import json, os, sys, time
import swarmbuild
def threads():
    return len(os.listdir("/proc/self/task"))
def ready():
    print("ready", flush=True)
def caught(at, **more):
    print(json.dumps(dict(at=at, **more)), flush=True)
"""


def interrupt(body, delay=0.5):
    """Runs `body` (after PRELUDE) in a child Python, sends it SIGINT `delay` seconds after it
    prints "ready", and returns (seconds from the signal to the child's KeyboardInterrupt, the
    JSON the child printed on catching it, its exit status)."""
    child = subprocess.Popen([sys.executable, "-c", PRELUDE + textwrap.dedent(body)], stdout=subprocess.PIPE,
                             stderr=subprocess.PIPE, text=True)
    try:
        line = child.stdout.readline()
        if line.strip() != "ready":
            raise AssertionError(f"the child did not start: {line!r} {child.stderr.read()}")
        time.sleep(delay)
        sent = time.monotonic()
        child.send_signal(signal.SIGINT)
        out, err = child.communicate(timeout=30)
    finally:
        if child.poll() is None:
            child.kill()
            child.wait()
    if not out.strip():
        raise AssertionError(f"the child caught nothing (status {child.returncode}): {err}")
    report = json.loads(out.strip().splitlines()[-1])
    return report["at"] - sent, report, child.returncode


class WorldStep(unittest.TestCase):
    def test_ctrl_c_inside_a_python_rule_stops_the_step_between_two_steps(self):
        # Python runs the handler in the rule's own code: the call is made again, the step ends,
        # and KeyboardInterrupt comes between two steps; the world steps on as if never stopped
        for batched in (False, True):
            with self.subTest(batched=batched):
                took, report, status = interrupt(f"""
                    sys.path.insert(0, os.path.join(os.environ["SWARMBUILD_SOURCE_DIR"], "examples", "python"))
                    import inert_rule
                    kw = dict(square=301, robots=300, seed=4, algorithm="inert", series_every=10**9,
                              controller=inert_rule.rule_batch if {batched} else inert_rule.rule, batched={batched})
                    w = swarmbuild.World(**kw)
                    ready()
                    try:
                        w.step(10**9)
                    except KeyboardInterrupt:
                        at = time.monotonic()
                        stopped = w.steps
                        w.step(50)
                        other = swarmbuild.World(**kw)
                        other.step(stopped + 50)
                        caught(at, steps=stopped, same=w.summary() == other.summary(),
                               blocks=w.blocks().tolist() == other.blocks().tolist())
                """)
                self.assertEqual(status, 0)
                self.assertLess(took, LIMIT, f"KeyboardInterrupt came {took:.3f} s after SIGINT")
                self.assertGreater(report["steps"], 0)
                self.assertTrue(report["same"] and report["blocks"], report)

    def test_ctrl_c_stops_a_long_step_at_once_and_leaves_the_world_steppable(self):
        took, report, status = interrupt("""
            w = swarmbuild.World(blocks=1000000, robots=2000, seed=4)
            ready()
            try:
                w.step(10**9)
            except KeyboardInterrupt:
                at = time.monotonic()
                stopped = w.steps
                caught(at, steps=stopped, more=w.step(100), after=w.steps,
                       # stepped on, it is the world that was never interrupted
                       same=w.summary() == (lambda f: (f.step(stopped + 100), f.summary())[1])(
                           swarmbuild.World(blocks=1000000, robots=2000, seed=4)))
        """)
        self.assertEqual(status, 0)
        self.assertLess(took, LIMIT, f"KeyboardInterrupt came {took:.3f} s after SIGINT")
        self.assertGreater(report["steps"], 0)
        self.assertFalse(report["more"])
        self.assertEqual(report["after"], report["steps"] + 100)
        self.assertTrue(report["same"])

    def test_a_python_controller_is_interrupted_too(self):
        took, report, status = interrupt("""
            w = swarmbuild.World(square=201, robots=50, seed=2,
                                 controller=lambda view: "attach" if view.attachable else "follow")
            ready()
            try:
                w.step(10**9)
            except KeyboardInterrupt:
                caught(time.monotonic(), steps=w.steps)
        """)
        self.assertEqual(status, 0)
        self.assertLess(took, LIMIT, f"KeyboardInterrupt came {took:.3f} s after SIGINT")
        self.assertGreater(report["steps"], 0)


class Run(unittest.TestCase):
    def test_ctrl_c_stops_run_at_once(self):
        took, report, status = interrupt("""
            before = threads()
            ready()
            try:
                swarmbuild.run(blocks=1000000, robots=2000, seed=4)
            except KeyboardInterrupt:
                at = time.monotonic()
                caught(at, threads=threads() - before, again=swarmbuild.run(square=9, robots=3)["completed"])
        """)
        self.assertEqual(status, 0)
        self.assertLess(took, LIMIT, f"KeyboardInterrupt came {took:.3f} s after SIGINT")
        self.assertEqual(report["threads"], 0)
        self.assertTrue(report["again"])


def listing(folder):
    return sorted(os.listdir(folder))


def rows_of(folder):
    with open(os.path.join(folder, "results.csv"), newline="") as f:
        text = f.read()
    # every row streamed whole
    assert text.endswith("\n"), text[-80:]
    return list(csv.DictReader(text.splitlines()))


class Sweep(unittest.TestCase):
    def test_ctrl_c_stops_the_sweep_and_its_threads_at_once(self):
        with tempfile.TemporaryDirectory() as d:
            out = os.path.join(d, "out")
            took, report, status = interrupt(f"""
                before = threads()
                ready()
                try:
                    swarmbuild.sweep({SWEEP!r}, threads=2, out={out!r})
                except KeyboardInterrupt:
                    caught(time.monotonic(), threads=threads() - before)
            """)
            self.assertEqual(status, 0)
            self.assertLess(took, LIMIT, f"KeyboardInterrupt came {took:.3f} s after SIGINT")
            self.assertEqual(report["threads"], 0, "the sweep's threads were left running")
            # cut short: not every run is in
            self.assertLess(len(rows_of(out)), SWEEP["runs"])

    def test_ctrl_c_stops_a_sweep_in_worker_processes_and_leaves_none_behind(self):
        with tempfile.TemporaryDirectory() as d:
            out = os.path.join(d, "out")
            took, report, status = interrupt(f"""
                def children():
                    return [p for p in os.listdir("/proc") if p.isdigit() and
                            open(f"/proc/{{p}}/stat").read().split(")")[1].split()[1] == str(os.getpid())]
                ready()
                try:
                    swarmbuild.sweep({SWEEP!r}, processes=2, out={out!r})
                except KeyboardInterrupt:
                    caught(time.monotonic(), children=len(children()))
            """)
            self.assertEqual(status, 0)
            self.assertLess(took, LIMIT, f"KeyboardInterrupt came {took:.3f} s after SIGINT")
            self.assertEqual(report["children"], 0, "worker processes were left behind")
            partial = rows_of(out)
            self.assertLess(len(partial), SWEEP["runs"])
            # the rows it kept are whole, and resume=True finishes the sweep as one never stopped
            rows = swarmbuild.sweep(SWEEP, processes=2, out=out, resume=True)
            self.assertEqual(rows, swarmbuild.sweep(SWEEP, threads=2, out=os.path.join(d, "whole")))

    def test_an_interrupted_sweep_leaves_its_folder_as_the_cli_does_and_resumes(self):
        with tempfile.TemporaryDirectory() as d:
            py_out, cli_out, whole = (os.path.join(d, n) for n in ("py", "cli", "whole"))
            config = os.path.join(d, "sweep.toml")
            with open(config, "w") as f:
                f.write(SWEEP_TOML)
            _, _, status = interrupt(f"""
                ready()
                try:
                    swarmbuild.sweep({config!r}, threads=2, out={py_out!r})
                except KeyboardInterrupt:
                    caught(time.monotonic())
            """)
            self.assertEqual(status, 0)
            cli = subprocess.Popen([BINARY, "sweep", config, "--out", cli_out, "--threads", "2", "--quiet"],
                                   stderr=subprocess.PIPE)
            time.sleep(1.0)
            cli.send_signal(signal.SIGINT)
            cli.communicate(timeout=60)
            self.assertEqual(cli.returncode, -signal.SIGINT)
            # the same files, no temporary among them, every row whole
            self.assertEqual(listing(py_out), listing(cli_out))
            self.assertEqual(listing(py_out), ["results.csv", "sweep.json"])
            with open(os.path.join(py_out, "sweep.json")) as a, open(os.path.join(cli_out, "sweep.json")) as b:
                self.assertEqual(json.load(a), json.load(b))
            partial = rows_of(py_out)
            self.assertLess(len(partial), SWEEP["runs"])
            # resume=True finishes it: the rows of a sweep never interrupted, and those it had kept
            rows = swarmbuild.sweep(config, threads=2, out=py_out, resume=True)
            self.assertEqual(rows, swarmbuild.sweep(config, threads=2, out=whole))
            with open(os.path.join(py_out, "results.csv"), "rb") as a, open(os.path.join(whole, "results.csv"), "rb") as b:
                self.assertEqual(a.read(), b.read())
            kept = {(r["point"], r["run"]): r for r in partial}
            for r in rows_of(py_out):
                if (r["point"], r["run"]) in kept:
                    self.assertEqual(r, kept[(r["point"], r["run"])])


if __name__ == "__main__":
    unittest.main()
