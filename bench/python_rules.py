"""The cost of a robot rule written in Python against the built-in rule it ports, side by side.

    PYTHONPATH=build/python /usr/bin/python3 bench/python_rules.py [--repeats 5] [--robots 10 100]

For Algorithm 1 (examples/python/inert_rule.py) and Algorithm 2's robot rule
(examples/python/communicative_rule.py) on the 21x21 square, seed 3: the built-in rule, the
per-robot form and the batched form run in turn, `repeats` times each, and the table gives each
form's median processor time (time.process_time, which a shared machine's other work disturbs
less than the clock on the wall) and its ratio to the built-in rule, with the batched form's calls
of the rule a step and the share of its time spent inside the rule. The runs are checked to be
the built-in run first. docs/python.md quotes it.
"""
import argparse
import os
import statistics
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "examples", "python"))

import swarmbuild  # noqa: E402
import communicative_rule  # noqa: E402
import inert_rule  # noqa: E402


def world(algorithm, robots, **kw):
    # no per-step rows (the series' Fig. 11 sites would cost more than the rule) and no recording
    return swarmbuild.World(square=21, robots=robots, seed=3, algorithm=algorithm, series_every=10**9, record=False,
                            **kw)


def timed(make):
    w = make()
    start = time.process_time()
    w.step(10**8)
    return time.process_time() - start, w


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--robots", type=int, nargs="+", default=[10, 100])
    args = ap.parse_args()
    print("| rule | robots | steps | built-in (ms) | per robot (ms) | ratio | batched (ms) | ratio "
          "| batched calls a step | in the rule |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for algorithm, module in (("inert", inert_rule), ("communicative", communicative_rule)):
        for robots in args.robots:
            inside = [0.0, 0]

            @swarmbuild.rule(**{k: v for k, v in module.rule_batch._swarmbuild_rule.items() if k != "params"})
            def counted(views, f=module.rule_batch):
                start = time.thread_time()
                out = f(views)
                inside[0] += time.thread_time() - start
                inside[1] += 1
                return out

            forms = {"built-in": lambda: world(algorithm, robots),
                     "per robot": lambda: world(algorithm, robots, controller=module.rule),
                     "batched": lambda: world(algorithm, robots, controller=module.rule_batch, batched=True)}
            times = {k: [] for k in forms}
            steps = None
            for _ in range(args.repeats):
                for name, make in forms.items():  # in turn
                    t, w = timed(make)
                    times[name].append(t)
                    if steps is None:
                        steps = w.steps
                    assert w.steps == steps, (name, w.steps, steps)
            t, w = timed(lambda: world(algorithm, robots, controller=counted, batched=True))
            med = {k: statistics.median(v) for k, v in times.items()}
            print(f"| {algorithm} | {robots} | {steps} | {med['built-in'] * 1e3:.1f} | {med['per robot'] * 1e3:.1f} "
                  f"| {med['per robot'] / med['built-in']:.1f} | {med['batched'] * 1e3:.1f} "
                  f"| {med['batched'] / med['built-in']:.1f} | {inside[1] / steps:.2f} | {inside[0] / t:.0%} |")


if __name__ == "__main__":
    main()
