"""Writes the three example notebooks (outputs stripped) from the cells below:

    /usr/bin/python3 examples/notebooks/make_notebooks.py

first_build.ipynb (a first build and its pictures), python_rule.ipynb (a rule written in Python,
its parameter swept against inert) and fig10.ipynb (§6's Fig. 10). tests/python/test_notebooks.py
runs each with nbclient and checks the committed files are what this script writes.
"""
import os
import sys

import nbformat

HERE = os.path.dirname(os.path.abspath(__file__))

SETUP = '''\
# swarmbuild from a notebook: PYTHONPATH=build/python (or `pip install .`), Debian's /usr/bin/python3
import os
import sys
import numpy as np
import matplotlib
import matplotlib.pyplot as plt
import swarmbuild
print(swarmbuild.__version__)'''

FIRST_BUILD = [
    ("markdown", """# A first build and its pictures

Ten robots build the 21×21 square with communicative blocks (Algorithm 2, Werfel, Bar-Yam & Nagpal
2005, §5). We step the world from Python, look at it, draw its growth, and save the pictures the
command line draws (`swarmbuild run --html --panel --trace`)."""),
    ("code", SETUP),
    ("code", """w = swarmbuild.World(square=21, robots=10, seed=1, series_every=10)
w.step(300)          # the first 300 steps
w                    # a World shows itself as a picture of its current state"""),
    ("code", """while not w.step(500):
    pass
print(w.completed, w.steps, "steps")
w.summary()["structure_blocks"], w.summary()["give_ups"]"""),
    ("markdown", "The per-step data as a pandas DataFrame: blocks placed, Fig. 11's sites, robots waiting."),
    ("code", """series = w.series(as_frame=True)
series.tail()"""),
    ("code", """fig, ax = plt.subplots(figsize=(6, 3.5))
ax.plot(series["step"], series["blocks"], label="blocks")
ax.plot(series["step"], series["sites"], label="sites (Fig. 11)")
ax.plot(series["step"], series["robots_waiting"], label="robots waiting")
ax.set_xlabel("step"); ax.legend(); fig.tight_layout()"""),
    ("markdown", "Where the robots are, one row a robot (a robot off the grid is marked, not left at a stale cell):"),
    ("code", """robots = w.robots()
robots[["id", "x", "y", "phase", "carrying", "on_grid"]][:5]"""),
    ("markdown", "The pictures `swarmbuild run` draws, for this run: a replay in one HTML file, a panel, a trace that `swarmbuild replay` draws again."),
    ("code", """os.makedirs("out", exist_ok=True)
w.save_html("out/first_build.html")
w.save_panel("out/first_build.png")
w.save_trace("out/first_build.trace")
sorted(os.listdir("out"))"""),
    ("code", """w.show()   # the replay of the run so far, embedded"""),
]

PYTHON_RULE = [
    ("markdown", """# A rule written in Python, swept against inert

Algorithm 1 (§4.1) attaches at a right corner, or at a left corner after passing one. What if
robots attach at a permissible corner only with probability *p*? We write that rule in Python,
in its batched form (one call a step for every deciding robot), check that at *p* = 1 it is
Algorithm 1 exactly, and sweep *p* against the built-in rule on the same seeds."""),
    ("code", SETUP + '''
sys.path.insert(0, os.path.join(os.environ.get("SWARMBUILD_SOURCE_DIR", "../.."), "examples", "python"))
import inert_rule     # Algorithm 1 in Python: corner() and the CORNERS table'''),
    ("code", '''@swarmbuild.rule(name="reluctant", memory=inert_rule.MEMORY, senses=("blocks", "fence"),
                 params={"p": {"default": 1.0, "range": (0, 1), "help": "odds of attaching at a permissible corner"}})
def reluctant(views):
    memory = views.memory
    passed = memory["passed_left_corner"] & ~views.signalled
    here = views.moves + 1
    fresh = memory["evaluated_at"] != here
    memory["evaluated_at"] = here
    c = inert_rule.CORNERS[views.heading, views.block_bits]
    left = fresh & (c == inert_rule.LEFT_CORNER)
    permissible = fresh & ((views.fence_bits & inert_rule.HERE_BIT) == 0) & ((c == inert_rule.RIGHT_CORNER) | (left & passed))
    attach = permissible & (views.random < views.params["p"])
    memory["passed_left_corner"] = passed | (left & ~attach)
    return attach'''),
    ("code", '''kw = dict(square=15, robots=10, seed=4, algorithm="inert")
built_in = swarmbuild.run(**kw)
mine = swarmbuild.World(controller=reluctant, batched=True, **kw)
mine.step(10**6)
assert mine.summary()["steps"] == built_in["steps"]      # p = 1: Algorithm 1, step for step
mine.summary()["algorithm"], mine.steps'''),
    ("markdown", """A sweep: *p* from 0.1 to 1 for the rule, and the built-in inert rule beside it, paired on
the same seeds; the runs go to two worker processes (the rows are the same whatever their number)."""),
    ("code", '''RUNS = int(os.environ.get("NOTEBOOK_RUNS", "3"))
config = {"runs": RUNS, "seed": 1, "target": {"square": 15}, "params": {"robots": 10},
          "grid": {"algorithm": ["inert", "python:reluctant"], "reluctant.p": [0.1, 0.3, 1.0]}}
rows = swarmbuild.sweep(config, rule=reluctant, batched=True, base="inert", processes=2, as_frame=True)
rows[["algorithm", "python:reluctant.p", "run", "seed", "steps", "completed"]].head(8)'''),
    ("code", '''rule_rows = rows[rows["algorithm"] == "python:reluctant"]
means = rule_rows.groupby("python:reluctant.p")["steps"].agg(["mean", "sem"])
inert_mean = rows[rows["algorithm"] == "inert"]["steps"].mean()
fig, ax = plt.subplots(figsize=(5, 3.5))
ax.errorbar(means.index, means["mean"], yerr=means["sem"], marker="o", label="reluctant (Python)")
ax.axhline(inert_mean, color="grey", ls="--", label="inert (built-in)")
ax.set_xlabel("p"); ax.set_ylabel("steps to complete"); ax.legend(); fig.tight_layout()
means'''),
]

FIG10 = [
    ("markdown", """# §6's Fig. 10 from Python

Mean completion time of the 21×21 square against the number of robots N, for inert and for
communicative blocks, on log-log axes with the ideal t(1)/N (docs/reproduce.md). The defaults
here are small, to run in a minute; the paper's figure is `SQUARE=21`, `RUNS=20` and N up to 100
(`swarmbuild reproduce` runs it from the command line)."""),
    ("code", SETUP),
    ("code", '''SQUARE = int(os.environ.get("NOTEBOOK_SQUARE", "11"))
RUNS = int(os.environ.get("NOTEBOOK_RUNS", "3"))
ROBOTS = [1, 2, 4, 8, 16]
rows = swarmbuild.sweep({"runs": RUNS, "seed": 1, "target": {"square": SQUARE},
                         "grid": {"algorithm": ["inert", "communicative"], "robots": ROBOTS}}, as_frame=True)
assert rows["completed"].all()
stats = rows.groupby(["algorithm", "robots"])["steps"].agg(["mean", "sem"])
stats'''),
    ("code", '''fig, ax = plt.subplots(figsize=(5, 4))
for algorithm, marker in (("inert", "s"), ("communicative", "o")):
    s = stats.loc[algorithm]
    ax.errorbar(s.index, s["mean"], yerr=s["sem"], marker=marker, label=algorithm)
    ax.plot(s.index, s["mean"].iloc[0] / np.array(s.index), ls=":", color="grey")
ax.set_xscale("log"); ax.set_yscale("log")
ax.set_xlabel("robots N"); ax.set_ylabel("steps to complete"); ax.set_title(f"{SQUARE}x{SQUARE} square, {RUNS} runs")
ax.legend(); fig.tight_layout()'''),
]


def notebook(cells):
    nb = nbformat.v4.new_notebook()
    nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3", "language": "python"}
    for kind, text in cells:
        nb.cells.append(nbformat.v4.new_markdown_cell(text) if kind == "markdown" else nbformat.v4.new_code_cell(text))
    for i, cell in enumerate(nb.cells):
        cell["id"] = f"cell-{i}"
    return nb


NOTEBOOKS = {"first_build.ipynb": FIRST_BUILD, "python_rule.ipynb": PYTHON_RULE, "fig10.ipynb": FIG10}


def texts():
    """Each notebook's file name and the text this script writes for it."""
    return {name: nbformat.writes(notebook(cells)) + "\n" for name, cells in NOTEBOOKS.items()}


def main():
    folder = sys.argv[1] if len(sys.argv) > 1 else HERE
    for name, text in texts().items():
        with open(os.path.join(folder, name), "w", encoding="utf-8") as f:
            f.write(text)


if __name__ == "__main__":
    main()
