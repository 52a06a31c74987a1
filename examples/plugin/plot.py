#!/usr/bin/env python3
"""Mean completion time of the hesitant rule against the number of robots, one line for each p,
from a sweep's results.csv (sweep.toml). Usage: plot.py RESULTS.csv OUT.png"""
import csv
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main(argv):
    if len(argv) != 3:
        sys.exit("usage: plot.py RESULTS.csv OUT.png")
    with open(argv[1], newline="") as f:
        runs = list(csv.DictReader(f))
    steps = defaultdict(list)  # (p, robots) -> steps of the runs that completed
    for r in runs:
        if r["completed"] == "1":
            steps[(float(r["hesitant.p"]), int(r["robots"]))].append(int(r["steps"]))
    if not steps:
        sys.exit(f"error: {argv[1]}: no run completed")
    fig, ax = plt.subplots(figsize=(6, 4))
    for p in sorted({p for p, _ in steps}):
        robots = sorted(n for q, n in steps if q == p)
        means = [sum(steps[(p, n)]) / len(steps[(p, n)]) for n in robots]
        ax.plot(robots, means, marker="o", label=f"p = {p:g}")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("robots")
    ax.set_ylabel("mean steps to complete")
    ax.set_title("Algorithm 1, hesitant: the 21x21 square")
    ax.legend()
    fig.tight_layout()
    fig.savefig(argv[2], dpi=120)
    done = sum(len(v) for v in steps.values())
    print(f"{argv[2]}: {done} of {len(runs)} runs completed")


if __name__ == "__main__":
    main(sys.argv)
