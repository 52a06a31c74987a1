"""Robot rules written in Python (docs/python.md, "A robot rule in Python"): the ports of Algorithm 1
and of Algorithm 2's robot rule in examples/python give exactly the built-in runs in both forms, a
rule's memory, parameters and randomness, and the refusals."""
import json
import os
import subprocess
import sys
import tempfile
import unittest

import numpy as np

import swarmbuild

SOURCE = os.environ.get("SWARMBUILD_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
BINARY = os.environ.get("SWARMBUILD_BINARY")
sys.path.insert(0, os.path.join(SOURCE, "examples", "python"))

import communicative_rule  # noqa: E402
import inert_rule  # noqa: E402

# robots for each seed: 1 to 30
ROBOTS = (1, 2, 3, 5, 8, 13, 21, 30)
TARGETS = ({"square": 21}, {"blocks": 120})


def finished(**kw):
    w = swarmbuild.World(series_every=10**9, **kw)
    w.step(10**8)
    return w


def same_run(test, built_in, other, label, ignore=()):
    """The same run: every summary value but the rule's name, and the blocks in placement order."""
    a, b = built_in.summary(), other.summary()
    for k in a.keys() | b.keys():
        if k not in ("algorithm", "controller") + tuple(ignore):
            test.assertEqual(a[k], b[k], f"{label}: {k}")
    test.assertEqual(built_in.blocks().tolist(), other.blocks().tolist(), label)


class Ports(unittest.TestCase):
    def check_port(self, algorithm, module):
        for seed in range(20):
            robots = ROBOTS[seed % len(ROBOTS)]
            for target in TARGETS:
                kw = dict(robots=robots, seed=seed, algorithm=algorithm, **target)
                built_in = finished(**kw)
                self.assertTrue(built_in.completed)
                per_robot = finished(controller=module.rule, **kw)
                batched = finished(controller=module.rule_batch, batched=True, **kw)
                label = f"{algorithm} seed={seed} robots={robots} {target}"
                same_run(self, built_in, per_robot, label + " per robot")
                same_run(self, built_in, batched, label + " batched")
                self.assertEqual(batched.summary()["algorithm"], "python:" + module.__name__)

    def test_algorithm_1_in_python_gives_the_built_in_inert_runs(self):
        self.check_port("inert", inert_rule)

    def test_algorithm_2s_robot_rule_in_python_gives_the_built_in_communicative_runs(self):
        self.check_port("communicative", communicative_rule)

    def test_the_ports_hold_with_delays_attach_time_caches_and_the_synchronous_update(self):
        for kw in (dict(algorithm="communicative", message_delay=3, message_jitter=2),
                   dict(algorithm="communicative", attach_time=3, caches=2),
                   dict(algorithm="inert", attach_time=2, update_order="synchronous"),
                   dict(algorithm="inert", caches=3, give_up_steps=5),
                   dict(algorithm="communicative", update_order="synchronous", message_loss=0.2)):
            module = inert_rule if kw["algorithm"] == "inert" else communicative_rule
            for seed in (1, 2):
                base = dict(square=13, robots=12, seed=seed, **kw)
                built_in = finished(**base)
                same_run(self, built_in, finished(controller=module.rule, **base), f"{kw} per robot")
                same_run(self, built_in, finished(controller=module.rule_batch, batched=True, **base), f"{kw} batched")

    def test_the_ports_hold_under_every_fault_with_every_recorder(self):
        u = os.path.join(SOURCE, "examples", "shapes", "u.txt")
        robot_faults = (dict(lose_robots="0.3@100"), dict(freeze_robots="0.2@150"), dict(robot_failure_rate=2e-4))
        block_faults = (dict(message_loss=0.3, message_jitter=2), dict(replace="1,0@100;0,1@150"),
                        dict(block_failure_rate=2e-5), dict(then_shape=u + "@300"),
                        dict(replace="2,2@80", caches=2, attach_time=2))
        cases = [("inert", inert_rule, f) for f in robot_faults] + \
                [("communicative", communicative_rule, f) for f in robot_faults + block_faults]
        with tempfile.TemporaryDirectory() as d:
            for algorithm, module, fault in cases:
                base = dict(square=9, robots=6, seed=2, algorithm=algorithm, **fault)
                built_in = swarmbuild.World(series_every=5, **base)
                built_in.step(10**7)
                built_in.save_trace(os.path.join(d, "built_in.trace"))
                for rule, batched in ((module.rule, False), (module.rule_batch, True)):
                    label = f"{algorithm} {fault} batched={batched}"
                    w = swarmbuild.World(series_every=5, controller=rule, batched=batched, **base)
                    w.step(10**7)
                    same_run(self, built_in, w, label)
                    for column, values in built_in.series().items():
                        self.assertEqual(values.tolist(), w.series()[column].tolist(), f"{label}: {column}")
                    if BINARY:
                        # the trace records the world, not the rule: replayed, the same series
                        w.save_trace(os.path.join(d, "rule.trace"))
                        series = []
                        for trace in ("built_in.trace", "rule.trace"):
                            out = os.path.join(d, trace + ".csv")
                            subprocess.run([BINARY, "replay", os.path.join(d, trace), "--series", out, "--quiet"],
                                           check=True, capture_output=True)
                            with open(out) as f:
                                series.append(f.read())
                        self.assertEqual(series[0], series[1], label)

    def test_a_dict_memory_is_kept_between_turns_and_cleared_when_the_robot_sets_out(self):
        # Algorithm 1 with its two fields in a dict: the same runs only if the dict lasts a trip,
        # and no longer
        @swarmbuild.rule(name="inert_dict", senses=("blocks", "fence"))
        def rule(view):
            m = view.memory
            if not m:
                m.update(passed=False, evaluated_at=0)
            if view.signalled:
                m["passed"] = False
            if m["evaluated_at"] == view.moves + 1:
                return "follow"
            m["evaluated_at"] = view.moves + 1
            c = inert_rule.corner(inert_rule.HEADING[view.heading], view.blocks)
            if not view.fenced[1, 1] and (c == "right" or (c == "left" and m["passed"])):
                return "attach"
            if c == "left":
                m["passed"] = True
            return "follow"

        for seed, robots in ((3, 10), (4, 25)):
            kw = dict(square=15, robots=robots, seed=seed, algorithm="inert")
            same_run(self, finished(**kw), finished(controller=rule, **kw), f"dict memory seed={seed}")


@swarmbuild.rule(name="hesitant_py", params={"p": {"default": 1.0, "range": (0, 1), "help": "attach odds"}},
                 memory={"declined": np.int64})
def hesitant(view):
    """Algorithm 2's robot rule, attaching at a granted site with probability p only."""
    said = view.answers.values()
    if not view.answers or any(a in ("no", "unasked") for a in said):
        return swarmbuild.Action.FOLLOW
    if "wait" in said:
        return swarmbuild.Action.WAIT
    if view.random < view.params["p"]:
        return swarmbuild.Action.ATTACH
    view.memory.declined += 1
    return swarmbuild.Action.FOLLOW


@swarmbuild.rule(name="hesitant_py", params={"p": {"default": 1.0, "range": (0, 1), "help": "attach odds"}},
                 memory={"declined": np.int64})
def hesitant_batch(views):
    a = views.answers
    refused = ((a == swarmbuild.Answer.NO) | (a == swarmbuild.Answer.UNASKED)).any(1) | (a == 0).all(1)
    waiting = ~refused & (a == swarmbuild.Answer.WAIT).any(1)
    granted = ~refused & ~waiting
    attach = granted & (views.random < views.params["p"])
    views.memory["declined"] += granted & ~attach
    return np.where(attach, swarmbuild.Action.ATTACH, np.where(waiting, swarmbuild.Action.WAIT, swarmbuild.Action.FOLLOW))


class Forms(unittest.TestCase):
    def test_both_forms_of_a_rule_with_parameters_memory_and_random_numbers_give_the_same_runs(self):
        for p in (0.2, 0.7):
            for seed in range(4):
                kw = dict(shape=os.path.join(SOURCE, "examples", "shapes", "u.txt"), robots=7, seed=seed,
                          algorithm="communicative", params={"hesitant_py.p": p})
                one = finished(controller=hesitant, **kw)
                many = finished(controller=hesitant_batch, batched=True, **kw)
                self.assertTrue(one.completed)
                same_run(self, one, many, f"p={p} seed={seed}")
                self.assertEqual(one.summary()["params"], {"python:hesitant_py": {"p": p}})

    def test_a_parameter_changes_the_run_and_its_default_does_not(self):
        kw = dict(square=11, robots=5, seed=2, algorithm="communicative")
        default = finished(controller=hesitant, **kw)
        same_run(self, default, finished(controller=hesitant, params={"hesitant_py.p": 1.0}, **kw), "p=1")
        same_run(self, default, finished(**kw), "p=1 is the built-in rule", ignore=("params",))
        slow = finished(controller=hesitant, params={"python:hesitant_py.p": 0.1}, **kw)
        self.assertGreater(slow.steps, default.steps)

    def test_bad_parameters_are_refused_naming_them(self):
        for params, needle in (({"hesitant_py.p": 2.0}, "out of range"), ({"hesitant_py.q": 0.5}, "q"),
                               ({"hesitant_py.p": "x"}, "hesitant_py.p")):
            with self.subTest(params=params), self.assertRaises(ValueError) as e:
                swarmbuild.World(square=9, controller=hesitant, algorithm="communicative", params=params)
            self.assertIn(needle, str(e.exception))


class Declarations(unittest.TestCase):
    def test_a_rule_senses_only_what_it_declares(self):
        seen = []

        @swarmbuild.rule(name="blind", senses=("blocks",))
        def blind(view):
            with self.assertRaises(AttributeError):
                view.robots
            seen.append(view.blocks.shape)
            return "attach" if view.attachable else "follow"

        w = swarmbuild.World(square=5, robots=2, controller=blind)
        w.step(50)
        self.assertTrue(seen)

    def test_the_view_says_who_and_where_the_robot_is(self):
        seen = []

        def look(view):
            seen.append((view.id, view.cell, view.heading, view.step, view.carrying, view.moves))
            return "attach" if view.attachable else "follow"

        w = swarmbuild.World(square=7, robots=3, seed=1, controller=look)
        w.step(1000)
        ids = {s[0] for s in seen}
        self.assertEqual(ids, {0, 1, 2})
        self.assertTrue(all(s[2] in ("east", "north", "west", "south") and s[4] for s in seen))
        self.assertEqual([s[3] for s in seen], sorted(s[3] for s in seen))

    def test_bad_rules_are_refused(self):
        with self.assertRaises(ValueError):
            swarmbuild.rule(memory={"x": object})
        with self.assertRaises(ValueError):
            swarmbuild.rule(name="a.b")
        with self.assertRaises(ValueError):
            swarmbuild.rule(senses=("robots",))
        with self.assertRaises(ValueError):
            swarmbuild.rule(params={"p": [1, 2]})
        with self.assertRaises(ValueError) as e:
            swarmbuild.World(square=9, controller=lambda v: "jump").step(100)
        self.assertIn("'jump'", str(e.exception))
        with self.assertRaises(ValueError) as e:
            swarmbuild.World(square=9, robots=3, controller=lambda vs: [0], batched=True).step(200)
        self.assertIn("one action a robot", str(e.exception))
        with self.assertRaises(ValueError) as e:
            swarmbuild.World(square=9, robots=3, controller=lambda vs: np.full(len(vs), 9), batched=True).step(200)
        self.assertIn("0..4", str(e.exception))
        with self.assertRaises(ValueError):
            swarmbuild.World(square=9, controller=hesitant, algorithm="python:hesitant_py")

    def test_a_name_declared_again_otherwise_runs_under_a_name_of_its_own(self):
        @swarmbuild.rule(name="twice", memory={"a": np.int8})
        def first(view):
            return "attach" if view.attachable else "follow"

        @swarmbuild.rule(name="twice", memory={"a": np.int64, "b": np.int64})
        def second(view):
            return "attach" if view.attachable else "follow"

        a = swarmbuild.World(square=7, robots=2, controller=first)
        b = swarmbuild.World(square=7, robots=2, controller=second)
        a.step(10**6)
        b.step(10**6)
        self.assertEqual(a.summary()["algorithm"], "python:twice")
        self.assertEqual(b.summary()["algorithm"], "python:twice~2")
        self.assertEqual(a.summary()["steps"], b.summary()["steps"])

    @unittest.skipUnless(BINARY, "needs SWARMBUILD_BINARY")
    def test_the_cli_refuses_a_python_rules_summary_saying_why(self):
        w = finished(square=7, robots=2, algorithm="inert", controller=inert_rule.rule)
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "summary.json")
            with open(path, "w") as f:
                json.dump(w.summary(), f)
            r = subprocess.run([BINARY, "run", "--config", path], capture_output=True, text=True)
        self.assertEqual(r.returncode, 2)
        self.assertIn("python:inert_rule is a robot rule written in Python", r.stderr)
        self.assertEqual(r.stderr.count("\n"), 1)


class Sweeps(unittest.TestCase):
    CONFIG = {"runs": 3, "seed": 1, "target": {"square": 11}, "params": {"algorithm": "inert"},
              "grid": {"robots": [1, 4, 9]}}

    def test_a_rule_sweeps_in_worker_processes_with_the_same_rows_whatever_their_number(self):
        built_in = swarmbuild.sweep(self.CONFIG, threads=1)
        for processes in (None, 1, 2, 3):
            for rule, batched in ((inert_rule.rule, False), (inert_rule.rule_batch, True)):
                with self.subTest(processes=processes, batched=batched):
                    rows = swarmbuild.sweep(self.CONFIG, rule=rule, batched=batched, processes=processes)
                    self.assertEqual(rows, built_in)

    def test_the_rules_points_pair_with_the_built_in_ones_and_take_its_parameters(self):
        config = {"runs": 2, "seed": 1, "target": {"square": 9}, "params": {"robots": 4},
                  "grid": {"algorithm": ["communicative", "python:hesitant_py"], "hesitant_py.p": [0.3, 1.0]}}
        with tempfile.TemporaryDirectory() as d:
            rows = swarmbuild.sweep(config, rule=hesitant, base="communicative", processes=2, out=d)
            with open(os.path.join(d, "results.csv")) as f:
                self.assertIn("python:hesitant_py", f.read())
        by = {(r["algorithm"], r["python:hesitant_py.p"], r["run"]): r for r in rows}
        for run in (0, 1):
            # at p = 1 the rule is Algorithm 2's, on the same seeds
            self.assertEqual(by[("python:hesitant_py", 1.0, run)]["seed"], by[("communicative", 1.0, run)]["seed"])
            self.assertEqual(by[("python:hesitant_py", 1.0, run)]["steps"], by[("communicative", 1.0, run)]["steps"])
            self.assertGreater(by[("python:hesitant_py", 0.3, run)]["steps"], by[("communicative", 0.3, run)]["steps"])

    def test_a_failing_rule_stops_the_sweep_naming_its_error(self):
        def broken(view):
            raise KeyError("no such corner")

        for processes in (None, 2):
            with self.subTest(processes=processes), self.assertRaises(Exception) as e:
                swarmbuild.sweep({"runs": 2, "target": {"square": 7}}, rule=broken, processes=processes)
            self.assertIn("no such corner", str(e.exception))
            self.assertNotIn("\n", str(e.exception).strip())

    def test_bad_sweep_arguments_are_refused(self):
        for kw, needle in ((dict(processes=0), "processes"), (dict(batched=True), "batched"),
                           (dict(base="inert"), "base")):
            with self.subTest(kw=kw), self.assertRaises(ValueError) as e:
                swarmbuild.sweep(self.CONFIG, **kw)
            self.assertIn(needle, str(e.exception))
        with self.assertRaises(ValueError) as e:
            swarmbuild.sweep(dict(self.CONFIG, params={}, grid={"algorithm": ["inert", "communicative"]}),
                             rule=inert_rule.rule)
        self.assertIn("several algorithms", str(e.exception))


if __name__ == "__main__":
    unittest.main()
