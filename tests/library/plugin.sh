#!/usr/bin/env bash
# Installs this build into a scratch prefix, builds the smallest plug-in project
# (tests/library/plugin, find_package(swarmbuild) and swarmbuild_add_plugin) against it, and
# runs its algorithm through the installed CLI: the same run as the built-in rule it hands
# every call to, and a summary recording the plug-in. Usage: plugin.sh BUILD_DIR SCRATCH_DIR
set -euo pipefail
build="$1"
scratch="$2"
here="$(cd "$(dirname "$0")" && pwd)"
rm -rf "$scratch"
mkdir -p "$scratch"
cmake --install "$build" --prefix "$scratch/prefix" > "$scratch/install.log"
for f in include/swarmbuild/algorithms/plugin.hpp lib/cmake/swarmbuild/swarmbuildPlugin.cmake bin/swarmbuild; do
  [[ -e "$scratch/prefix/$f" ]] || { echo "not installed: $f" >&2; exit 1; }
done
cmake -S "$here/plugin" -B "$scratch/plugin" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$scratch/prefix" > "$scratch/configure.log"
cmake --build "$scratch/plugin" > "$scratch/build.log"
cli="$scratch/prefix/bin/swarmbuild"
# a plug-in links nothing of swarmbuild: the program provides the core
if ldd "$scratch/plugin/minimal.so" | grep -q swarmbuild; then
  echo "the plug-in links a swarmbuild library" >&2
  exit 1
fi
"$cli" --plugin "$scratch/plugin/minimal.so" algorithms | grep -q '^minimal-inert ' || {
  echo "the installed CLI does not list minimal-inert" >&2
  exit 1
}
"$cli" run --square 11 --robots 6 --seed 2 --algorithm inert --json "$scratch/inert.json" --quiet
"$cli" run --square 11 --robots 6 --seed 2 --algorithm minimal-inert --plugin "$scratch/plugin/minimal.so" \
  --json "$scratch/plugin.json" --quiet
/usr/bin/python3 - "$scratch/inert.json" "$scratch/plugin.json" "$scratch/plugin/minimal.so" <<'PY'
import hashlib, json, sys
inert = json.load(open(sys.argv[1]))
mine = json.load(open(sys.argv[2]))
digest = hashlib.sha256(open(sys.argv[3], "rb").read()).hexdigest()
if mine["steps"] != inert["steps"] or not mine["completed"]:
    sys.exit("the plug-in's run differs from inert's: %s vs %s steps" % (mine["steps"], inert["steps"]))
if mine.get("plugins") != [{"path": sys.argv[3], "sha256": digest}] or "plugins" in inert:
    sys.exit("the summaries record %s and %s" % (mine.get("plugins"), inert.get("plugins")))
print("installed plug-in project builds and runs as inert:", mine["steps"], "steps")
PY
