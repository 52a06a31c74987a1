#!/usr/bin/env python3
"""Checks that the code keeps the layers of docs/architecture.md: a module includes only modules
of its own layer or below, and the public headers of swarmbuild::core include nothing but the
standard library. Prints each breach as FILE:LINE: message and exits 1 if there is any."""
import pathlib
import re
import sys

# rank of each module: a file may include a module of the same or a lower rank
RANK = {
    "lattice": 0, "output": 0,
    "shape": 1,
    "world": 2,
    "algorithms": 3,
    "sim": 4,
    "experiments": 5,
    "io": 6,
    "render": 7,
    "python": 8,  # the Python module (python/), above render like the CLI
}
CORE_RANK = RANK["sim"]
TOP_LEVEL = {"swarmbuild.hpp": CORE_RANK, "version.hpp": 0}
INCLUDE = re.compile(r'^\s*#\s*include\s*([<"])([^>"]+)[>"]')


def module_of(path: pathlib.Path, root: pathlib.Path):
    rel = path.relative_to(root)
    parts = rel.parts
    if parts[0] == "include" and parts[1] == "swarmbuild":
        if len(parts) == 3:
            return "(top)", TOP_LEVEL.get(parts[2], CORE_RANK)
        return parts[2], RANK.get(parts[2])
    if parts[0] == "src" and len(parts) > 2:
        return parts[1], RANK.get(parts[1])
    if parts[0] == "python":
        return "python", RANK["python"]
    return None, None


def main() -> int:
    root = pathlib.Path(__file__).resolve().parent.parent
    problems = []
    files = [p for d in ("include/swarmbuild", "src", "python") for p in (root / d).rglob("*") if p.suffix in (".hpp", ".cpp", ".inc")]
    for path in sorted(files):
        module, rank = module_of(path, root)
        if module is None:
            continue
        if rank is None:
            problems.append(f"{path.relative_to(root)}:1: module '{module}' has no layer in scripts/check-layers.py")
            continue
        public_core = path.parts[-3 if module != "(top)" else -2] == "swarmbuild" and rank <= CORE_RANK and path.suffix == ".hpp"
        for n, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
            m = INCLUDE.match(line)
            if not m:
                continue
            kind, name = m.groups()
            where = f"{path.relative_to(root)}:{n}"
            if kind == '"' and name.startswith("swarmbuild/"):
                parts = name.split("/")
                target = parts[1] if len(parts) > 2 else "(top)"
                target_rank = RANK.get(target) if target != "(top)" else TOP_LEVEL.get(parts[1], CORE_RANK)
                if target_rank is None:
                    problems.append(f"{where}: includes unknown module '{target}'")
                elif target_rank > rank:
                    problems.append(f"{where}: {module} (layer {rank}) includes {name} (layer {target_rank}), a higher layer")
            elif kind == "<" and public_core and ("/" in name or name.endswith(".h")):
                problems.append(f"{where}: a public header of swarmbuild::core includes <{name}>: core needs only the standard library")
    for p in problems:
        print(p)
    if problems:
        print(f"{len(problems)} layering problems (docs/architecture.md)", file=sys.stderr)
        return 1
    print(f"layers kept: {len(files)} files checked")
    return 0


if __name__ == "__main__":
    sys.exit(main())
