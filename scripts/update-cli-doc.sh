#!/usr/bin/env bash
# Rewrites the generated tables of docs/cli.md (between the params and results markers) from the
# program's own tables: run after changing include/swarmbuild/world/params.hpp or the results list.
set -euo pipefail
cd "$(dirname "$0")/.."
bin="${1:-build/bin/swarmbuild}"
/usr/bin/python3 - "$bin" <<'PY'
import subprocess, sys
bin = sys.argv[1]
path = "docs/cli.md"
text = open(path, encoding="utf-8").read()
for name, args in (("params", ["params", "--markdown"]), ("results", ["params", "--markdown", "--results"])):
    table = subprocess.run([bin] + args, check=True, capture_output=True, text=True).stdout
    begin, end = f"<!-- {name}:begin -->\n", f"<!-- {name}:end -->"
    i, j = text.index(begin) + len(begin), text.index(end)
    text = text[:i] + table + text[j:]
open(path, "w", encoding="utf-8").write(text)
PY
