#!/usr/bin/env bash
# `pip install .` as docs/python.md gives it: the tree's files (git ls-files) copied to a fresh
# folder, a virtual environment made with --system-site-packages, Debian's pip installing the
# module offline (--no-build-isolation --no-index; setup.py builds the extension with CMake),
# then swarmbuild imported from outside the tree and a 9x9 square built.
# Usage: pip_install.sh SOURCE_DIR WORK_DIR
set -euo pipefail
source_dir=$(cd "$1" && pwd)
work=$2
rm -rf "$work"
mkdir -p "$work/tree" "$work/elsewhere"
work=$(cd "$work" && pwd)
millis() { echo $(($(date +%s%N) / 1000000)); }
start=$(millis)

# the tree as git knows it (new files not yet committed too), nothing built
# (a file deleted but not yet committed is skipped)
git -C "$source_dir" ls-files -z --cached --others --exclude-standard |
  tar -C "$source_dir" --null --files-from=- --ignore-failed-read -cf - 2>/dev/null | tar -C "$work/tree" -xf -
[[ -f "$work/tree/pyproject.toml" ]] || { echo "error: $source_dir: no pyproject.toml copied" >&2; exit 1; }

/usr/bin/python3 -m venv --system-site-packages "$work/venv"
# ccache sees paths relative to the work folder, so that a second run of this test hits its cache
export CCACHE_BASEDIR=$work
copied=$(millis)
(cd "$work/tree" && "$work/venv/bin/python" -m pip install --no-build-isolation --no-index -v . >"$work/pip.log" 2>&1) || {
  tail -n 60 "$work/pip.log" >&2
  echo "error: pip install failed (the whole log: $work/pip.log)" >&2
  exit 1
}
installed=$(millis)

# imported from outside the tree: the installed module, its stub beside it
cd "$work/elsewhere"
"$work/venv/bin/python" - "$work/venv" <<'PY'
import inspect
import os
import sys

import swarmbuild

venv = sys.argv[1]
where = os.path.dirname(swarmbuild.__file__)
assert where.startswith(os.path.join(venv, "lib")), f"imported {swarmbuild.__file__}, not the installed module"
assert os.path.isfile(os.path.join(where, "__init__.pyi")), "the stub was not installed"
assert os.path.isfile(os.path.join(where, "py.typed")), "py.typed was not installed"
s = swarmbuild.run(square=9, robots=4, seed=3)
assert s["completed"] and s["structure_blocks"] == 81, s
w = swarmbuild.World(square=9, robots=4, seed=3)
w.step(10**6)
assert w.summary() == s
assert "robots" in inspect.signature(swarmbuild.World).parameters
print(f"swarmbuild {swarmbuild.__version__} from {where}: a 9x9 square in {s['steps']} steps")
PY
done=$(millis)
tenths() { echo "$((($1) / 1000)).$(((($1) % 1000) / 100))"; }
echo "pip_install: copy and venv $(tenths "copied - start") s, pip install $(tenths "installed - copied") s," \
  "import and run $(tenths "done - installed") s"
