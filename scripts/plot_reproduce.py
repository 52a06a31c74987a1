#!/usr/bin/python3
"""Draws the four figures of the paper's §6 from the CSVs that `swarmbuild reproduce` writes.

Usage: plot_reproduce.py DIR   (reads DIR/{dn,large_n,robots,sites}.csv and DIR/summary.json,
writes DIR/fig8_dn.png, fig9_large_n.png, fig10_robots.png, fig11_sites.png)

Laid out like the paper's figures: Fig. 8 and Fig. 10 on log-log axes, grey for inert blocks and
black (dark grey) for communicative ones, dashed lines for the fits and the ideal t(1)/N.
"""

import csv
import json
import os
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

INERT = "#9a9a9a"
COMM = "#202020"
COLOURS = {"inert": INERT, "communicative": COMM}


def rows(path):
    with open(path, newline="") as f:
        yield from csv.DictReader(f)


# Fig. 8 draws every n while there are at most this many; beyond, n log-spaced at DN_PER_DECADE a decade
# (the statistics at each drawn n are exact; the fit and the local exponents are summary.json's, over every n)
DN_EVERY_N_UP_TO = 2000
DN_PER_DECADE = 200


def dn_plotted_n(max_n, every_n_up_to=DN_EVERY_N_UP_TO, per_decade=DN_PER_DECADE):
    """The n Fig. 8 draws: 1..max_n when max_n <= every_n_up_to, else the whole numbers nearest
    10^(k/per_decade) (every n at the start, where those are closer than 1), max_n included."""
    if max_n <= every_n_up_to:
        return np.arange(1, max_n + 1)
    k = np.arange(0, int(np.ceil(np.log10(max_n) * per_decade)) + 1)
    ns = np.unique(np.clip(np.rint(10.0 ** (k / per_decade)).astype(np.int64), 1, max_n))
    return np.union1d(ns, [max_n])


def dn_curve(path, every_n_up_to=DN_EVERY_N_UP_TO, per_decade=DN_PER_DECADE):
    """Per algorithm, at the n dn_plotted_n picks: (n, mean, q1, median, q3) of D over the runs that
    reached n. Reads the CSV once into one array a run (8 bytes a row), not one object a row."""
    from array import array

    cols = defaultdict(lambda: (array("q"), array("q"), array("d")))
    with open(path, newline="") as f:
        reader = csv.reader(f)
        header = next(reader)
        ia, ir, i_n, i_d = (header.index(k) for k in ("algorithm", "run", "n", "d"))
        for r in reader:
            runs, ns, ds = cols[r[ia]]
            runs.append(int(r[ir]))
            ns.append(int(r[i_n]))
            ds.append(float(r[i_d]))
    out = {}
    for alg, (runs, ns, ds) in cols.items():
        runs = np.frombuffer(runs, dtype=np.int64)
        ns = np.frombuffer(ns, dtype=np.int64)
        ds = np.frombuffer(ds, dtype=np.float64)
        if len(ns) == 0:
            continue
        run_ids, run_index = np.unique(runs, return_inverse=True)
        pick = dn_plotted_n(int(ns.max()), every_n_up_to, per_decade)
        col = np.searchsorted(pick, ns)
        keep = (col < len(pick)) & (pick[np.minimum(col, len(pick) - 1)] == ns)
        # D by run and drawn n (NaN where a run stopped short: a finite target)
        grid = np.full((len(run_ids), len(pick)), np.nan)
        grid[run_index[keep], col[keep]] = ds[keep]
        reached = ~np.all(np.isnan(grid), axis=0)
        grid = grid[:, reached]
        q1, med, q3 = np.nanpercentile(grid, [25, 50, 75], axis=0)
        out[alg] = (pick[reached], np.nanmean(grid, axis=0), q1, med, q3)
    return out


def fig8(d, summary):
    """Mean D against n, log-log, with the least-squares fits, the median and quartile band of D over
    runs, and the local exponent over each octave of n (the curvature of D(n)) beside it (Fig. 8)."""
    curves = dn_curve(os.path.join(d, "dn.csv"))
    fig, (ax, lx) = plt.subplots(1, 2, figsize=(9.6, 4.2), gridspec_kw={"width_ratios": [1.4, 1]})
    for alg in ("inert", "communicative"):
        if alg not in curves:
            continue
        ns, mean, q1, med, q3 = curves[alg]
        keep = mean > 0
        ax.plot(ns[keep], mean[keep], ".", ms=2.5, color=COLOURS[alg], label=f"{alg} blocks, mean")
        band = q3 > 0
        ax.fill_between(ns[band], np.maximum(q1[band], 0.5), q3[band], color=COLOURS[alg], alpha=0.15, lw=0,
                        label=f"{alg}: quartiles over runs")
        mk = med > 0
        ax.plot(ns[mk], med[mk], "-", lw=0.8, color=COLOURS[alg], alpha=0.7, label=f"{alg}: median")
        slope = summary["dn_exponent"][alg]
        se = summary["dn_exponent_stderr"][alg]
        intercept = summary["dn_fit_intercept_log10"][alg]
        ax.plot(ns, 10 ** intercept * ns ** slope, "--", lw=1.2, color=COLOURS[alg],
                label=f"fit $n^{{{slope:.3f}\\pm{se:.3f}}}$")
        local = summary.get("dn_local_exponent", {}).get(alg, {})
        if local:
            octaves = sorted(local, key=lambda k: int(k.split("-")[0]))
            mids = [np.sqrt(float(k.split("-")[0]) * float(k.split("-")[1])) for k in octaves]
            lx.plot(mids, [local[k] for k in octaves], "o-", ms=3, lw=1, color=COLOURS[alg], label=f"{alg} blocks")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("blocks in the structure, n")
    ax.set_ylabel("perimeter distance D")
    runs = summary["conditions"]["runs"]
    ax.set_title(f"Fig. 8: D(n), {runs} runs (paper: $n^{{0.994}}$, $n^{{0.61}}$)", fontsize=9)
    ax.legend(fontsize=6.5, frameon=False)
    for level, label in ((0.994, "paper, inert"), (0.61, "paper, communicative")):
        lx.axhline(level, ls=":", lw=0.8, color="#707070")
        lx.text(1.1, level + 0.02, label, fontsize=7, color="#505050")
    lx.set_xscale("log")
    lx.set_xlabel("n (middle of each octave)")
    lx.set_ylabel("local exponent: slope of log D over the octave")
    lx.set_title("Curvature of D(n)", fontsize=9)
    lx.legend(fontsize=7, frameon=False)
    fig.tight_layout()
    fig.savefig(os.path.join(d, "fig8_dn.png"), dpi=150)
    plt.close(fig)


def fig9(d, summary):
    """The large-N limit: blocks attached per step, and the structure size against time (Fig. 9)."""
    per = defaultdict(lambda: defaultdict(float))
    size = defaultdict(lambda: defaultdict(float))
    count = defaultdict(lambda: defaultdict(int))
    for r in rows(os.path.join(d, "large_n.csv")):
        step = int(r["step"])
        per[r["algorithm"]][step] += float(r["attached"])
        size[r["algorithm"]][step] += float(r["blocks"])
        count[r["algorithm"]][step] += 1
    fig, axes = plt.subplots(1, 4, figsize=(15.0, 3.8), gridspec_kw={"width_ratios": [1, 1, 1.25, 1.25]})
    d1, d2, a1, a2 = axes
    # the paper's diagrams: blocks attached at successive steps successively lighter
    cells = defaultdict(list)
    path = os.path.join(d, "large_n_cells.csv")
    if os.path.exists(path):
        for r in rows(path):
            cells[r["algorithm"]].append((int(r["x"]), int(r["y"]), int(r["step"])))
    for ax, alg in ((d1, "inert"), (d2, "communicative")):
        pts = cells.get(alg, [])
        if pts:
            last = max(p[2] for p in pts)
            for x, y, s in pts:
                shade = 0.15 + 0.8 * s / max(1, last)
                ax.add_patch(plt.Rectangle((x - 0.5, y - 0.5), 1, 1, facecolor=str(shade), edgecolor="black", lw=0.3))
            ext = max(max(abs(p[0]), abs(p[1])) for p in pts) + 1
            ax.set_xlim(-ext, ext)
            ax.set_ylim(-ext, ext)
        ax.set_aspect("equal")
        ax.set_xticks([])
        ax.set_yticks([])
        ax.set_title(f"Fig. 9, {alg}: first {max((p[2] for p in pts), default=0)} steps", fontsize=9)
    for alg in ("inert", "communicative"):
        steps = np.array(sorted(per[alg]))
        if len(steps) == 0:
            continue
        a1.plot(steps, [per[alg][s] / count[alg][s] for s in steps], "-", color=COLOURS[alg], label=f"{alg} blocks")
        blocks = np.array([size[alg][s] / count[alg][s] for s in steps])
        a2.plot(blocks, steps, "-", color=COLOURS[alg],
                label=f"{alg}: t ~ n^{summary['large_n_exponent'][alg]:.3f}")
    a1.set_xlabel("step (of length A)")
    a1.set_ylabel("blocks attached in the step")
    a1.set_yscale("log")
    a1.set_xscale("log")
    a1.set_title("Fig. 9: every legal site filled each step", fontsize=9)
    a1.legend(fontsize=8, frameon=False)
    a2.set_xscale("log")
    a2.set_yscale("log")
    a2.set_xlabel("blocks in the structure, n")
    a2.set_ylabel("steps, t")
    a2.set_title("Table 1, N → ∞: t(n) (paper: n and √n)", fontsize=9)
    a2.legend(fontsize=8, frameon=False)
    fig.tight_layout()
    fig.savefig(os.path.join(d, "fig9_large_n.png"), dpi=150)
    plt.close(fig)


def fig10(d, summary):
    """Mean completion time against N, log-log, with standard errors and the ideal t(1)/N (Fig. 10)."""
    fig, ax = plt.subplots(figsize=(5.2, 4.2))
    for alg in ("inert", "communicative"):
        t = summary["completion_time"][alg]
        se = summary["completion_time_stderr"][alg]
        ns = sorted(int(k) for k in t if t[k] > 0)
        if not ns:
            continue
        ax.errorbar(ns, [t[str(n)] for n in ns], yerr=[se[str(n)] for n in ns], fmt="o-", ms=3, lw=1.2,
                    capsize=2, color=COLOURS[alg], label=f"{alg} blocks")
        if "1" in t and t["1"] > 0:
            ax.plot(ns, [t["1"] / n for n in ns], "--", lw=1, color=COLOURS[alg], label=f"t(1)/N, {alg}")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("number of robots, N")
    ax.set_ylabel("mean time to completion (steps)")
    c = summary["conditions"]
    ax.set_title(f"Fig. 10: {c['side']}×{c['side']} square, {c['runs']} runs per point", fontsize=9)
    ax.legend(fontsize=8, frameon=False)
    fig.tight_layout()
    fig.savefig(os.path.join(d, "fig10_robots.png"), dpi=150)
    plt.close(fig)


def fig11(d, summary):
    """Mean number of available sites against time scaled by N, for 5 and 50 robots (Fig. 11)."""
    # sums over runs at each scaled time; a run that has ended adds 0 (the square is built)
    total = defaultdict(lambda: defaultdict(float))
    runs = defaultdict(set)
    for r in rows(os.path.join(d, "sites.csv")):
        key = (r["algorithm"], int(r["robots"]))
        total[key][int(r["scaled_time"])] += float(r["sites"])
        runs[key].add(int(r["run"]))
    fig, ax = plt.subplots(figsize=(6.0, 4.0))
    fewest = min((k[1] for k in total), default=0)
    for key in sorted(total, key=lambda k: (k[0] != "communicative", k[1])):
        alg, n = key
        times = sorted(total[key])
        mean = [total[key][t] / len(runs[key]) for t in times]
        ax.plot(times, mean, "-" if n == fewest else "--", lw=1.2, color=COLOURS[alg], label=f"{alg}, {n} robots")
    ax.set_xlabel("time × number of robots")
    ax.set_ylabel("mean number of available sites")
    ax.set_title("Fig. 11: sites where attachment is permissible", fontsize=9)
    ax.legend(fontsize=8, frameon=False)
    fig.tight_layout()
    fig.savefig(os.path.join(d, "fig11_sites.png"), dpi=150)
    plt.close(fig)


def main():
    if len(sys.argv) != 2:
        print(__doc__.strip().splitlines()[2], file=sys.stderr)
        return 2
    d = sys.argv[1]
    with open(os.path.join(d, "summary.json")) as f:
        summary = json.load(f)
    fig8(d, summary)
    fig9(d, summary)
    fig10(d, summary)
    fig11(d, summary)
    return 0


if __name__ == "__main__":
    sys.exit(main())
