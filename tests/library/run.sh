#!/usr/bin/env bash
# Installs this build into a scratch prefix, builds examples/library (a separate project that
# finds swarmbuild with find_package and links swarmbuild::core) against it, runs it, and checks
# that the installed CLI gives the same run. Usage: run.sh BUILD_DIR SCRATCH_DIR
set -euo pipefail
build="$1"
scratch="$2"
here="$(cd "$(dirname "$0")/../.." && pwd)"
rm -rf "$scratch"
mkdir -p "$scratch"
cmake --install "$build" --prefix "$scratch/prefix" > "$scratch/install.log"
# the installed tree has the umbrella header, the package, the CLI and the plotting script
for f in include/swarmbuild/swarmbuild.hpp lib/cmake/swarmbuild/swarmbuildConfig.cmake bin/swarmbuild \
         share/swarmbuild/scripts/plot_reproduce.py share/swarmbuild/scripts/plot_faults.py; do
  [[ -e "$scratch/prefix/$f" ]] || { echo "not installed: $f" >&2; exit 1; }
done
cmake -S "$here/examples/library" -B "$scratch/app" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$scratch/prefix" > "$scratch/configure.log"
cmake --build "$scratch/app" > "$scratch/build.log"
"$scratch/app/app" > "$scratch/app.json"
"$scratch/prefix/bin/swarmbuild" run --shape "$here/examples/library/plus.txt" --robots 10 --seed 1 \
  --json "$scratch/cli.json" --quiet
/usr/bin/python3 - "$scratch/app.json" "$scratch/cli.json" <<'PY'
import json, sys
app = json.load(open(sys.argv[1]))
cli = json.load(open(sys.argv[2]))
bad = [k for k in app if app[k] != cli.get(k)]
if bad or not app["completed"]:
    sys.exit("the library example and the CLI differ on %s: %s vs %s" % (bad, app, {k: cli.get(k) for k in app}))
print("library example and CLI agree:", app)
PY
