#!/usr/bin/python3
"""Draws one figure per fault from what `swarmbuild faults` writes (docs/faults.md).

Usage: plot_faults.py DIR   (reads DIR/summary.json, whose points summarise DIR/faults.csv;
writes DIR/fig_<fault>.png for each fault)

Each figure has two panels against the fault's rate: the fraction of runs that completed (with
its binomial standard error) and the mean completion time of the runs that completed (with its
standard error), one line per target.
"""

import json
import math
import os
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

LABELS = {
    "lose_robots": "fraction of robots lost mid-build (lose_robots F@T)",
    "freeze_robots": "fraction of robots frozen mid-build (freeze_robots F@T)",
    "robot_failure_rate": "robot failure rate (per robot and step)",
    "message_loss": "message loss (per transmission)",
    "message_jitter": "message jitter (extra steps per hop, at most)",
    "block_failure_rate": "block failure rate (per block and step; silent blocks replaced)",
}
STYLES = [("#202020", "o", "-"), ("#7a7a7a", "s", "--")]


def main():
    if len(sys.argv) != 2:
        sys.stderr.write("usage: plot_faults.py DIR\n")
        return 2
    d = sys.argv[1]
    with open(os.path.join(d, "summary.json")) as f:
        summary = json.load(f)
    curves = defaultdict(lambda: defaultdict(list))
    for p in summary["points"]:
        curves[p["fault"]][p["shape"]].append(p)
    for fault, shapes in curves.items():
        fig, (top, bottom) = plt.subplots(2, 1, figsize=(5.6, 6.0), sharex=True)
        log_x = fault in ("robot_failure_rate", "block_failure_rate")
        # the square first, then the compound shape
        ordered = sorted(shapes.items(), key=lambda kv: not kv[0].startswith("square"))
        for (shape, points), (colour, marker, line) in zip(ordered, STYLES):
            points.sort(key=lambda p: p["rate"])
            x = [p["rate"] for p in points]
            top.errorbar(x, [p["completion_rate"] for p in points], yerr=[p["completion_rate_stderr"] for p in points],
                         color=colour, marker=marker, linestyle=line, capsize=3, label=shape)
            done = [p for p in points if p["mean_steps"] is not None]
            bottom.errorbar([p["rate"] for p in done], [p["mean_steps"] for p in done],
                            yerr=[p["mean_steps_stderr"] or 0.0 for p in done], color=colour, marker=marker,
                            linestyle=line, capsize=3, label=shape)
        if log_x:
            # 0 and the powers of ten among the rates
            rates = [p["rate"] for p in next(iter(shapes.values()))]
            ticks = [0.0] + [t for t in rates if t > 0 and abs(math.log10(t) - round(math.log10(t))) < 1e-9]
            # linear from 0 up to the smallest rate measured, logarithmic beyond
            smallest = min(t for t in rates if t > 0)
            for ax in (top, bottom):
                ax.set_xscale("symlog", linthresh=smallest)
                ax.set_xticks(ticks, ["0" if t == 0 else f"{t:g}" for t in ticks])
        top.set_ylabel("runs completed")
        top.set_ylim(-0.05, 1.05)
        top.legend(frameon=False)
        top.set_title(fault)
        bottom.set_ylabel("mean completion time (steps)")
        bottom.set_xlabel(LABELS.get(fault, fault))
        bottom.set_ylim(bottom=0)
        fig.tight_layout()
        fig.savefig(os.path.join(d, f"fig_{fault}.png"), dpi=120)
        plt.close(fig)
    return 0


if __name__ == "__main__":
    sys.exit(main())
