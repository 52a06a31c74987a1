#!/usr/bin/python3
"""Draws docs/images/scaling.png from bench/scaling-amd-epyc-2core.csv: the cost of a square build
(communicative blocks) as the structure grows from 10^2 to 10^7 blocks, on log-log axes: CPU time per
step and per robot-step, and memory (max RSS) per block and per robot (docs/performance.md, "Worlds of
ten million blocks").

usage: scripts/plot_scaling.py [CSV [PNG]]
The CSV has one row per run: build,side,robots,blocks,completed,steps,robot_steps,cpu_s,wall_s,max_rss_kb
(the rows of the build named "after" are drawn, and those of "before" as open markers where present).
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def load(path):
    with open(path, encoding="utf-8") as f:
        rows = list(csv.DictReader(f))
    for r in rows:
        for k in ("side", "robots", "blocks", "steps", "robot_steps", "max_rss_kb"):
            r[k] = int(r[k])
        for k in ("cpu_s", "wall_s"):
            r[k] = float(r[k])
    return rows


def main() -> int:
    src = sys.argv[1] if len(sys.argv) > 1 else "bench/scaling-amd-epyc-2core.csv"
    dst = sys.argv[2] if len(sys.argv) > 2 else "docs/images/scaling.png"
    try:
        rows = load(src)
    except (OSError, KeyError, ValueError) as e:
        print(f"error: {src}: {e}", file=sys.stderr)
        return 2
    fig, (left, right) = plt.subplots(1, 2, figsize=(11, 4.2))
    for build, marker, style in (("before", "s", ":"), ("after", "o", "-")):
        # completed runs joined by a line; runs stopped after their first steps (completed false)
        # as open markers, placed at the target's size, in the time panel only
        for done in (True, False):
            sel = sorted((r for r in rows if r["build"] == build and (r["completed"] == "true") == done),
                         key=lambda r: r["side"])
            if not sel:
                continue
            size = [r["side"] ** 2 for r in sel]
            kw = {"marker": marker, "linestyle": style if done else "none"}
            if not done:
                kw["markerfacecolor"] = "none"
            what = build if done else f"{build}, first steps only"
            left.plot(size, [r["cpu_s"] / r["steps"] * 1e6 for r in sel], color="C0",
                      label=f"µs per step ({what})", **kw)
            left.plot(size, [r["cpu_s"] / r["robot_steps"] * 1e9 for r in sel], color="C1",
                      label=f"ns per robot-step ({what})", **kw)
            if not done:
                continue
            right.plot(size, [r["max_rss_kb"] * 1024 / r["blocks"] for r in sel], color="C2",
                       label=f"bytes per block ({what})", **kw)
            right.plot(size, [r["max_rss_kb"] * 1024 / r["robots"] for r in sel], color="C3",
                       label=f"bytes per robot ({what})", **kw)
    for ax, title in ((left, "CPU time"), (right, "memory (max RSS)")):
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("blocks in the target square (robots about 1 % of them)")
        ax.set_title(title)
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8)
    fig.suptitle("Square builds, communicative blocks, 2-core AMD EPYC VM (bench/scaling-amd-epyc-2core.csv)",
                 fontsize=10)
    fig.tight_layout()
    fig.savefig(dst, dpi=110)
    return 0


if __name__ == "__main__":
    sys.exit(main())
