#!/usr/bin/env bash
# examples/plugin, as a user would take it: installs this build into a scratch prefix, builds the
# hesitant plug-in against it with find_package(swarmbuild), runs the example's sweep through the
# installed CLI with --plugin, plots it, and checks that p = 1 is Algorithm 1 run for run: a sweep
# over algorithm = [inert, hesitant] at p = 1 gives the same rows for both (the same seeds, the
# same steps), and the example sweep's p = 1 rows are those rows. Usage: example_plugin.sh BUILD SCRATCH
set -euo pipefail
build="$1"
scratch="$2"
here="$(cd "$(dirname "$0")/../.." && pwd)"
rm -rf "$scratch"
mkdir -p "$scratch"
cmake --install "$build" --prefix "$scratch/prefix" > "$scratch/install.log"
# the example as a user copies it: its own folder, built in build/ beside its config
cp -r "$here/examples/plugin" "$scratch/hesitant"
cmake -S "$scratch/hesitant" -B "$scratch/hesitant/build" -G Ninja -DCMAKE_PREFIX_PATH="$scratch/prefix" \
  > "$scratch/configure.log"
cmake --build "$scratch/hesitant/build" > "$scratch/build.log"
cli="$scratch/prefix/bin/swarmbuild"
so="$scratch/hesitant/build/hesitant.so"
"$cli" --plugin "$so" algorithms | grep -q '^hesitant ' || { echo "the installed CLI does not list hesitant" >&2; exit 1; }
"$cli" --plugin "$so" params --algorithm hesitant | grep -q 'hesitant.p' || { echo "params --algorithm hesitant lists no hesitant.p" >&2; exit 1; }
# a bad value is refused in one line, naming the parameter and its range
if "$cli" --plugin "$so" run --square 9 --algorithm hesitant --param hesitant.p=2 --quiet 2> "$scratch/bad.err"; then
  echo "hesitant.p=2 was taken" >&2; exit 1
fi
grep -q '^error: .*hesitant.p: 2 is out of range 0..1' "$scratch/bad.err" || { cat "$scratch/bad.err" >&2; exit 1; }
# the example's sweep, made smaller, through the installed CLI
cd "$scratch/hesitant"
"$cli" --plugin "$so" sweep sweep.toml --out "$scratch/example" --set runs=4 --set 'robots=[1,10]' \
  --param 'hesitant.p=[0.25,1]' --quiet
/usr/bin/python3 plot.py "$scratch/example/results.csv" "$scratch/hesitant.png"
/usr/bin/python3 -c "import sys; d=open(sys.argv[1],'rb').read(8); sys.exit(d != b'\x89PNG\r\n\x1a\n')" "$scratch/hesitant.png"
# inert and hesitant at p = 1, paired: the same rows
"$cli" --plugin "$so" sweep sweep.toml --out "$scratch/paired" --set runs=4 --set 'robots=[1,10]' \
  --set 'algorithm=["inert","hesitant"]' --param hesitant.p=1 --quiet
/usr/bin/python3 - "$scratch/paired/results.csv" "$scratch/example/results.csv" "$scratch/paired/sweep.json" "$so" <<'PY'
import csv, hashlib, json, sys
paired = list(csv.DictReader(open(sys.argv[1])))
example = list(csv.DictReader(open(sys.argv[2])))
sweep = json.load(open(sys.argv[3]))
keep = ("robots", "run", "seed", "completed", "steps", "structure_blocks", "robot_moves", "give_ups")
def rows(rs, **match):
    return sorted(tuple(r[k] for k in keep) for r in rs if all(r[k] == v for k, v in match.items()))
inert, hesitant = rows(paired, algorithm="inert"), rows(paired, algorithm="hesitant")
if not inert or inert != hesitant:
    sys.exit("hesitant at p = 1 is not inert run for run:\n%s\n%s" % (inert, hesitant))
if rows(example, **{"hesitant.p": "1"}) != inert:
    sys.exit("the example sweep's p = 1 rows are not inert's")
if not all(r["completed"] == "1" for r in example):
    sys.exit("a hesitant run did not complete: a declined site must count as a corner passed")
if len({r["seed"] for r in example if r["run"] == "0" and r["robots"] == "10"}) != 1:
    sys.exit("the example sweep's values of p do not share their seeds")
digest = hashlib.sha256(open(sys.argv[4], "rb").read()).hexdigest()
if {"path": sys.argv[4], "sha256": digest} not in sweep.get("plugins", []):
    sys.exit("sweep.json records %s" % sweep.get("plugins"))
print("hesitant at p = 1 is inert run for run over", len(inert), "runs; the sweep plotted")
PY
