"""The keywords of run(), World and disassemble() besides the run parameters of the table
(swarmbuild.parameters()): one list of name, default, help and type, from which their
signatures, docstrings and the stub (__init__.pyi) are made. A keyword added to the module is
added here, to the groups of the calls that take it; the order here is the order help() shows."""
from typing import Any, NamedTuple


class Keyword(NamedTuple):
    name: str
    default: Any
    help: str
    annotation: str  # as the stub writes it


# the target: exactly one of square, blocks and shape; marker and params go with any of them
SQUARE = Keyword("square", None, "An N x N square target, marker at its centre (fenced square for inert blocks)",
                 "int | None")
BLOCKS = Keyword("blocks", None, "Unbounded growth until N blocks (marker included) are placed", "int | None")
SHAPE = Keyword("shape", None,
                "The target: a shape file (text grid, rectangles or PNG; docs/shape-files.md), a text grid, "
                "a list of (x, y) cells or a (k, 2) array", "Any")
MARKER = Keyword("marker", None, "The marker's cell (x, y) of a shape given as cells or a grid without one",
                 "Any")
PARAMS = Keyword("params", None,
                 "An algorithm's own parameters by full name, like {\"hesitant.p\": 0.5} "
                 "(swarmbuild algorithms; docs/plugins.md)", "dict[str, Any] | None")

# a World's own
CONTROLLER = Keyword("controller", None,
                     "A robot rule in Python: a function of a View returning an action (docs/python.md); "
                     "runs as algorithm python or python_communicative", "Any")
BATCHED = Keyword("batched", False,
                  "The controller takes every robot that decides this step at once (arrays of their views) "
                  "and returns their actions as an array", "bool")
SERIES_EVERY = Keyword("series_every", 1, "A row of series() every K steps (and at step 0 and the last step)",
                       "int")
REPORTERS = Keyword("reporters", None,
                    "Per-step columns of your own for series(): {\"name\": f}, f(world) giving a number",
                    "dict[str, Any] | None")
RECORD = Keyword("record", True, "Keep what the pictures, the trace and the replay of the run need as it runs "
                 "(False: less memory, and no save_* but the current picture)", "bool")
DISASSEMBLE = Keyword("disassemble", False,
                      "Take the completed target structure apart instead of building it (§7.1)", "bool")

# the groups: the keywords each call takes besides the table's, in the order its signature shows
TARGET = [SQUARE, BLOCKS, SHAPE, MARKER, PARAMS]
RUN = TARGET
WORLD = TARGET + [CONTROLLER, BATCHED, SERIES_EVERY, REPORTERS, RECORD, DISASSEMBLE]
# `swarmbuild disassemble` takes a completed structure: a square or a shape, not an unbounded target
DISASSEMBLE_CALL = [SQUARE, SHAPE, MARKER, PARAMS]
