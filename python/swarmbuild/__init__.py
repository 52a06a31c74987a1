"""swarmbuild from Python: robot swarms building structures (Werfel, Bar-Yam & Nagpal 2005).

    import swarmbuild
    summary = swarmbuild.run(square=21, robots=10, seed=1)     # the dict `run --json` writes
    w = swarmbuild.World(square=21, robots=10)                # stepped from Python
    rows = swarmbuild.sweep({"runs": 2, "target": {"square": 9}, "grid": {"robots": [1, 5]}})
    swarmbuild.load_plugin("build/hesitant.so")               # a plug-in's algorithms (docs/plugins.md)

See docs/python.md.
"""
import json
import math
import os
import re
import shutil
import tempfile

from . import _core, _keywords, _signatures
from ._core import Replay, View, __version__, algorithms, check_shape, parameters
from ._core import HEADINGS, OFF_GRID, PHASES, SIDE_STATES
from ._core import _integer_parameter, _load_plugin, _nearest, _sweep
from ._rules import Action, Answer, Views, rule

__all__ = ["Action", "Answer", "HEADINGS", "OFF_GRID", "PHASES", "Replay", "SIDE_STATES", "View", "Views", "World",
           "__version__", "algorithms", "check_shape", "disassemble", "load_plugin", "parameters", "rule", "run",
           "sweep"]

# a sweep config's own keys, and those of its target table
_CONFIG_KEYS = ["runs", "seed", "series", "series_every", "pair", "plugins", "target", "params", "grid"]
_TARGET_KEYS = ["square", "blocks", "shape", "scale"]
_INTEGER_CONFIG_KEYS = {"runs", "seed", "series_every"}

# --- the calls that take keywords, with their real signatures (_signatures.py) ---------------

run = _signatures.wrap(_core.run, "run", _keywords.RUN, """\
    Runs to the end and returns the summary `swarmbuild run --json` writes (same keys, same values).
    Give exactly one of square, blocks and shape.""", returns=dict)


class World(_core.World):
    __slots__ = ()

    def __init__(self, **keywords):
        super().__init__(**keywords)


_signatures.sign_class(World, _keywords.WORLD, """A run stepped from Python: w = World(square=21, robots=10), then w.step(n).

    The same steps, stop conditions and summary as run(), however the steps are split; Ctrl-C
    inside step() stops it between two steps (docs/python.md, "Interrupts").""")

if hasattr(_core, "disassemble"):
    disassemble = _signatures.wrap(_core.disassemble, "disassemble", _keywords.DISASSEMBLE_CALL, """\
    A swarm taking a completed structure apart (§7.1), as `swarmbuild disassemble` runs it; returns
    its summary. Give square or shape.""", returns=dict)


def load_plugin(path: str | os.PathLike) -> dict:
    """Loads a plug-in (a shared library built against this swarmbuild, docs/plugins.md) and
    registers its algorithms for run(), World and sweep(); loading the same file again does
    nothing. Returns {"path": absolute path, "sha256": its digest, "algorithms": [names]}, as
    summaries record it. ValueError names the file and what is wrong with it."""
    if not isinstance(path, (str, os.PathLike)):
        raise ValueError(f"load_plugin: expected a file's path, not {type(path).__name__}")
    text = os.fspath(path)
    if isinstance(text, bytes) or "\0" in text:
        raise ValueError(f"load_plugin: {text!r} is not a file's path")
    return _load_plugin(text)


def _plain(v):
    """A numpy scalar or 0-d array as the Python value it holds, an array as a list; the rest as it is."""
    if type(v).__module__ == "numpy":
        if hasattr(v, "ndim") and v.ndim > 0:
            return v.tolist()
        if hasattr(v, "item"):
            return v.item()
    return v


def _type_name(v):
    t = type(v)
    return t.__name__ if t.__module__ == "builtins" else f"{t.__module__}.{t.__name__}"


def _toml_value(key, v, integer=False):
    """`v` as a TOML value; `integer`: the key is an integer parameter, which refuses floats and
    bools as the CLI refuses --robots 10.0 (numpy scalars and arrays are their Python values)."""
    given, v = v, _plain(v)
    if integer and (isinstance(v, (bool, float))):
        raise ValueError(f"{key}: expected an integer, not {v!r} ({_type_name(given)})")
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        if not math.isfinite(v):
            raise ValueError(f"{key}: {v} is not a finite number")
        return repr(v)
    if isinstance(v, (str, os.PathLike)):
        text = os.fspath(v)
        if isinstance(text, bytes):
            raise ValueError(f"{key}: expected text, not bytes {text!r}")
        # the system would cut a file name at a NUL byte and open another file
        if "\0" in text:
            raise ValueError(f"{key}: {text!r} holds a NUL byte")
        # a JSON string is a TOML basic string
        return json.dumps(text)
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(_toml_value(key, e, integer) for e in v) + "]"
    raise ValueError(f"{key}: expected a number, a boolean, text or a list of them, not {_type_name(given)}")


def _toml_key(key):
    """A dict key as a quoted TOML key: a name, never TOML of its own (a key holding a newline or
    '=' would otherwise add keys to the config)."""
    if not isinstance(key, str):
        raise ValueError(f"config: a key must be text, not {type(key).__name__} {key!r}")
    if key == "" or any(ord(c) < 0x20 or ord(c) == 0x7f for c in key):
        raise ValueError(f"config: {key!r} is not a key (empty, or holding a newline or another control character)")
    return json.dumps(key)


def _rule_keys(config, name):
    """A dict config with a Python rule's own names ("NAME.KEY" in grid, a "NAME" table in
    params) as its algorithm's, "python:NAME"."""
    def key(k):
        return "python:" + k if isinstance(k, str) and k.startswith(name + ".") else k

    out = dict(config)
    if isinstance(out.get("grid"), dict):
        out["grid"] = {key(k): v for k, v in out["grid"].items()}
    if isinstance(out.get("params"), dict):
        out["params"] = {("python:" + k if k == name else key(k)): v for k, v in out["params"].items()}
    return out


def _integer_key(name):
    return isinstance(name, str) and _integer_parameter(name)


def _shape_files(value):
    """A sweep's shape (one or a list): files, made absolute. The text grids and cells run() and
    World take are not sweep targets: a sweep records its shapes by file."""
    many = isinstance(value, (list, tuple))
    for e in value if many else [value]:
        if not isinstance(e, (str, os.PathLike)) or (isinstance(e, str) and "\n" in e):
            raise ValueError("shape: a sweep's target is a shape file's path (write a text grid or cells to a file "
                             f"first), not {e!r:.40}")
    return [os.path.abspath(os.fspath(e)) for e in value] if many else os.path.abspath(os.fspath(value))


def _suggest(message):
    """The loader's "unknown key 'X'" or "unknown parameter 'X'" with the nearest name suggested."""
    m = re.search(r"unknown (key|parameter) '([^']*)'", message)
    if not m:
        return message
    names = _CONFIG_KEYS if m.group(1) == "key" else [p["name"] for p in parameters()] + _TARGET_KEYS
    near = _nearest(m.group(2), names)
    if not near or "did you mean" in message:
        return message
    return message[:m.end()] + f"; did you mean '{near}'?" + message[m.end():]


def _config_text(config):
    """A sweep config given as a dict, as the TOML text of a sweep config file."""
    lines, tables = [], []
    for key, value in config.items():
        if isinstance(value, dict):
            tables.append((key, value))
        else:
            # plug-ins, like shapes, are relative to the current folder, not to the temporary file's
            if key == "plugins" and isinstance(value, (list, tuple)):
                value = [os.path.abspath(os.fspath(e)) if isinstance(e, (str, os.PathLike)) else e for e in value]
            lines.append(f"{_toml_key(key)} = {_toml_value(key, value, key in _INTEGER_CONFIG_KEYS)}")
    for name, table in tables:
        lines.append(f"[{_toml_key(name)}]")
        # a table inside it (params: {"hesitant": {"p": 0.5}}) after its own keys
        inner = [(k, v) for k, v in table.items() if isinstance(v, dict)]
        for key, value in table.items():
            if isinstance(value, dict):
                continue
            # a shape file is relative to the current folder, not to the temporary file's
            if key == "shape":
                value = _shape_files(value)
            lines.append(f"{_toml_key(key)} = {_toml_value(key, value, _integer_key(key))}")
        for key, value in inner:
            lines.append(f"[{_toml_key(name)}.{_toml_key(key)}]")
            for k, v in value.items():
                lines.append(f"{_toml_key(k)} = {_toml_value(k, v, _integer_key(f'{key}.{k}'))}")
    return "\n".join(lines) + "\n"


def sweep(config: dict | str | os.PathLike, threads: int | None = None, out: str | os.PathLike | None = None, *,
          resume: bool = False, force: bool = False, rule=None, batched: bool = False, base: str | None = None,
          processes: int | None = None, as_frame: bool = False):
    """Runs a sweep config through the sweep engine, as `swarmbuild sweep` does, and returns
    results.csv's rows as a list of dicts (typed values), or with as_frame=True as a pandas DataFrame.

    Parameters
    ----------
    config : dict | str | os.PathLike
        A TOML file's path, or a dict of the same shape: runs, seed, series, series_every, pair,
        plugins, target, params (an algorithm's own as {"hesitant": {"p": 0.5}} or
        {"hesitant.p": 0.5}), grid ({"hesitant.p": [0.1, 1.0]} sweeps one). Numbers may be numpy
        scalars, lists numpy arrays.
    threads : int | None = None
        Worker threads; None or 0 uses every core.
    out : str | os.PathLike | None = None
        A folder to keep results.csv, sweep.json (and with series = true the series files) in;
        None: a temporary one. A folder holding another sweep's results is refused (ValueError,
        as the CLI refuses it) unless resume or force is given.
    resume : bool = False
        Keep the runs already recorded in out and run only the missing ones (the same config:
        its sweep.json must agree), as `swarmbuild sweep --resume`.
    force : bool = False
        Replace the results out holds, as `swarmbuild sweep --force`.
    rule : a function, or None
        A robot rule in Python (as World's controller) for the points whose algorithm is
        "python:NAME" (on the blocks of algorithm `base`, the baseline's by default), or, when no
        point names it, for every point, on the blocks of the points' algorithm.
    batched : bool = False
        The rule is in its batched form (World(..., batched=True)).
    base : str | None = None
        The algorithm whose blocks the rule's points run with.
    processes : int | None = None
        Run the runs in that many worker processes forked from this one (the rows are the same
        whatever the number); a rule's runs otherwise go one at a time in this process.
    as_frame : bool = False
        Return a pandas DataFrame (Debian's python3-pandas).

    Ctrl-C stops the sweep's threads (or worker processes) and raises KeyboardInterrupt; out is
    left as a killed `swarmbuild sweep` leaves it (the finished runs' rows, for resume=True; no
    temporary file).
    """
    if threads is not None:
        plain = _plain(threads)
        if isinstance(plain, bool) or not isinstance(plain, int):
            raise ValueError(f"threads: expected a whole number or None, not {threads!r}")
        threads = plain
    if processes is not None:
        plain = _plain(processes)
        if isinstance(plain, bool) or not isinstance(plain, int):
            raise ValueError(f"processes: expected a whole number or None, not {processes!r}")
        processes = plain
    for name, flag in (("resume", resume), ("force", force), ("batched", batched)):
        if not isinstance(_plain(flag), bool):
            raise ValueError(f"{name}: expected True or False, not {flag!r}")
    resume, force, batched = bool(resume), bool(force), bool(batched)
    for name, flag in (("resume", resume), ("force", force)):
        if flag and out is None:
            raise ValueError(f"{name}=True: needs out=, the folder of the sweep")
    as_frame = _plain(as_frame)
    if not isinstance(as_frame, bool):
        raise TypeError(f"as_frame: expected True or False, not {as_frame!r}")
    if as_frame:
        try:
            import pandas
        except ImportError:
            raise ImportError("sweep(as_frame=True): needs pandas, which cannot be imported "
                              "(Debian: apt install python3-pandas)") from None
    scratch = tempfile.mkdtemp(prefix="swarmbuild-sweep-")
    try:
        if isinstance(config, dict):
            if rule is not None:
                name = getattr(rule, "_swarmbuild_rule", {}).get("name") or getattr(rule, "__name__", "")
                config = _rule_keys(config, name)
            path = os.path.join(scratch, "config.toml")
            with open(path, "w", encoding="utf-8") as f:
                f.write(_config_text(config))
        elif isinstance(config, (str, os.PathLike)):
            path = os.fspath(config)
        else:
            raise ValueError(f"config: expected a TOML file's path or a dict, not {type(config).__name__}")
        folder = os.path.join(scratch, "out") if out is None else os.fspath(out)
        made = _make_folder(folder)
        try:
            rows = _sweep(path, threads, folder, resume, force, rule, batched, base, processes)
        except ValueError as e:
            # a dict has no file to point at: name its keys instead of the temporary file
            _unmake_folder(made)
            raise ValueError(_suggest(str(e).replace(os.path.join(scratch, "config.toml"), "config"))) from None
        except Exception:
            _unmake_folder(made)
            raise
        return pandas.DataFrame(rows) if as_frame else rows
    finally:
        shutil.rmtree(scratch, ignore_errors=True)


def _make_folder(folder):
    """Makes `folder` and its missing parents; returns those it made, deepest first."""
    made, at = [], os.path.abspath(folder)
    while not os.path.lexists(at) and os.path.dirname(at) != at:
        made.append(at)
        at = os.path.dirname(at)
    os.makedirs(folder, exist_ok=True)
    return made


def _unmake_folder(made):
    """Removes the folders _make_folder made that are still empty: a refused or failed sweep
    leaves none behind, as the CLI's leaves none (an interrupted one keeps its folder)."""
    for d in made:
        try:
            os.rmdir(d)
        except OSError:
            break


def __dir__():
    # the public names and the module's own dunders, not the modules it imports (json, os, ...)
    return sorted(set(__all__) | {n for n in globals() if n.startswith("__") and n.endswith("__")})
