#!/usr/bin/python3
"""Fig. 10 of the paper from Python: mean completion time against the number of robots N, inert
and communicative blocks, on log-log axes with standard errors and the ideal t(1)/N, run through
swarmbuild.sweep (docs/python.md).

Usage: PYTHONPATH=build/python examples/python/fig10.py [--runs R] [--robots 1,2,5,...] [--side S]
                                                       [--config SWEEP.toml] [--threads T] [--out DIR]
Without --config the sweep is the paper's: a 21x21 square (fenced for inert blocks), N in
{1, 2, 3, 5, 7, 10, 15, 20, 30, 50, 70, 84, 100}, R runs per point (default 5; the paper averaged 100).
A run with no attachment for 12000 steps is gridlocked and left out of the means, as the paper did. Writes DIR/fig10.png and DIR/fig10.csv (default: .).
"""
import argparse
import csv
import math
import os
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import swarmbuild  # noqa: E402

PAPER_ROBOTS = [1, 2, 3, 5, 7, 10, 15, 20, 30, 50, 70, 84, 100]
COLOURS = {"inert": "#9a9a9a", "communicative": "#202020"}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--robots", default=",".join(map(str, PAPER_ROBOTS)))
    ap.add_argument("--side", type=int, default=21)
    ap.add_argument("--config", help="a sweep config to run instead (its grid must hold algorithm and robots)")
    ap.add_argument("--threads", type=int, default=None)
    ap.add_argument("--out", default=".")
    a = ap.parse_args()
    config = a.config or {
        "runs": a.runs,
        "seed": 1,
        "target": {"square": a.side},
        "params": {"stall_steps": 12000},
        "grid": {"algorithm": ["inert", "communicative"], "robots": [int(n) for n in a.robots.split(",")]},
    }
    rows = swarmbuild.sweep(config, threads=a.threads)

    # mean and standard error of the completion time of the completed runs, per algorithm and N
    times = defaultdict(list)
    gridlocked = defaultdict(int)
    for r in rows:
        key = (r["algorithm"], r["robots"])
        if r["completed"]:
            times[key].append(r["steps"])
        else:
            gridlocked[key] += 1
    os.makedirs(a.out, exist_ok=True)
    table = os.path.join(a.out, "fig10.csv")
    with open(table, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["algorithm", "robots", "runs", "gridlocked", "mean_steps", "stderr"])
        for (alg, n) in sorted(set(times) | set(gridlocked)):
            t = times[(alg, n)]
            mean = sum(t) / len(t) if t else float("nan")
            se = math.sqrt(sum((x - mean) ** 2 for x in t) / (len(t) - 1) / len(t)) if len(t) > 1 else 0.0
            w.writerow([alg, n, len(t) + gridlocked[(alg, n)], gridlocked[(alg, n)], f"{mean:.1f}", f"{se:.1f}"])

    fig, ax = plt.subplots(figsize=(5.2, 4.2))
    for alg in ("inert", "communicative"):
        ns = sorted(n for (g, n) in times if g == alg and times[(g, n)])
        if not ns:
            continue
        means = [sum(times[(alg, n)]) / len(times[(alg, n)]) for n in ns]
        ses = []
        for n, m in zip(ns, means):
            t = times[(alg, n)]
            ses.append(math.sqrt(sum((x - m) ** 2 for x in t) / (len(t) - 1) / len(t)) if len(t) > 1 else 0.0)
        ax.errorbar(ns, means, yerr=ses, fmt="o-", ms=3, lw=1.2, capsize=2, color=COLOURS[alg],
                    label=f"{alg} blocks")
        if ns[0] == 1:
            ax.plot(ns, [means[0] / n for n in ns], "--", lw=1, color=COLOURS[alg], label=f"t(1)/N, {alg}")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("number of robots, N")
    ax.set_ylabel("mean time to completion (steps)")
    ax.set_title("Fig. 10: completion time against the number of robots", fontsize=9)
    ax.legend(fontsize=8, frameon=False)
    fig.tight_layout()
    picture = os.path.join(a.out, "fig10.png")
    fig.savefig(picture, dpi=150)
    print(f"wrote {picture} and {table} ({len(rows)} runs)")


if __name__ == "__main__":
    main()
