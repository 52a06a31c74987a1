"""Robot rules written in Python: swarmbuild.rule, swarmbuild.Action, swarmbuild.Answer (docs/python.md)."""
import enum as _enum
import re as _re

import numpy as _np


class Action(_enum.IntEnum):
    """What a robot at the perimeter does this turn; a rule returns one (or its name, 'attach')."""
    FOLLOW = 0           # one cell counter-clockwise along the perimeter
    ATTACH = 1           # attach its block here (the world refuses what Fig. 2 or the target forbid)
    WAIT = 2             # stay put this turn
    LEAVE = 3            # leave, block in hand, and come back later from the entry circle
    LEAVE_TO_REMOVE = 4  # (repair, §7.2) leave, put the block down, come back to take blocks away


class Answer(_enum.IntEnum):
    """A block's answer in Views.answers (one column a side: east, north, west, south)."""
    NONE = 0     # no block on that side
    YES = 1
    NO = 2
    WAIT = 3     # its row is being consulted
    UNASKED = 4  # another block refused first, so this one was not asked


SENSES = ("blocks", "robots", "fence", "answers")

_BIT = _np.arange(9, dtype=_np.uint16)


def _grid(bits):
    """(n,) 9-bit masks as an (n, 3, 3) bool array, north row first, west column first."""
    return ((bits[:, None] >> _BIT) & 1).astype(bool).reshape(-1, 3, 3)


class Views:
    """What the robots deciding in a step sense, one row each, as numpy arrays: the argument of a
    batched controller (World(..., controller=f, batched=True)). Arrays of length len(views):
    id, x, y, heading (0 east, 1 north, 2 west, 3 south), moves (cells moved along the perimeter
    this trip), carrying, at_structure, attachable, signalled (§4.1's signal reached it since its
    last turn), switch_role (blocks that keep side states: a repair asks it to switch roles), random (a number in [0, 1) of the seed, the robot and the step), block_bits (the
    3x3 view's blocks as 9 bits, bit 3 * (1 - oy) + (1 + ox) for offset (ox, oy)), robot_bits and
    fence_bits (if the rule senses "robots" and "fence"), answers ((n, 4) swarmbuild.Answer codes,
    east, north, west, south, for blocks that keep side states); blocks, robots and fenced as
    (n, 3, 3) bool arrays made from the bits on first use; step, the step; memory, a structured
    array of the declared fields (written back after the call; None without fields); params,
    {key: value}. The rule returns one action a robot: swarmbuild.Action codes, their names, or
    booleans (True: attach, False: follow)."""

    def __init__(self, **arrays):
        self.__dict__.update(arrays)

    def __len__(self):
        return len(self.id)

    def __repr__(self):
        return f"Views(n={len(self)}, step={self.step})"

    @property
    def blocks(self):
        return _grid(self.block_bits)

    @property
    def robots(self):
        if "robot_bits" not in self.__dict__:
            raise AttributeError("Views.robots: this rule does not sense other robots (swarmbuild.rule(senses=...))")
        return _grid(self.robot_bits)

    @property
    def fenced(self):
        if "fence_bits" not in self.__dict__:
            raise AttributeError("Views.fenced: this rule does not sense the fence (swarmbuild.rule(senses=...))")
        return _grid(self.fence_bits)
_NAME = _re.compile(r"^[A-Za-z0-9][A-Za-z0-9_-]*$")


def _memory_dtype(memory):
    if memory is None:
        return None
    try:
        if isinstance(memory, dict):
            dtype = _np.dtype(list(memory.items()))
        elif isinstance(memory, (list, tuple)):
            dtype = _np.dtype(list(memory))
        else:
            dtype = _np.dtype(memory)
    except (TypeError, ValueError) as e:
        raise ValueError(f"memory: {memory!r} is not a set of numpy fields ({e})") from None
    if dtype.names is None:
        raise ValueError(f"memory: expected named fields, like {{'passed_left_corner': bool}}, not {dtype}")
    if dtype.hasobject:
        raise ValueError(f"memory: fields are numbers, booleans or fixed-size arrays of them, not objects ({dtype})")
    return dtype


def _param_rows(params):
    rows = []
    if params is None:
        return rows
    if not isinstance(params, dict):
        raise ValueError(f"params: expected a dict {{key: default}} or {{key: {{'default': ..., 'range': (lo, hi), "
                         f"'help': ...}}}}, not {type(params).__name__}")
    for key, spec in params.items():
        if not isinstance(key, str) or not _NAME.match(key):
            raise ValueError(f"params: {key!r} is not a parameter name (letters, digits, '_' and '-')")
        row = {"key": key, "range": None, "help": "", "unit": ""}
        if isinstance(spec, dict):
            unknown = set(spec) - {"default", "range", "help", "unit"}
            if unknown or "default" not in spec:
                raise ValueError(f"params: {key}: expected 'default' and optionally 'range', 'help', 'unit', "
                                 f"not {sorted(spec)}")
            row["default"] = spec["default"]
            if spec.get("range") is not None:
                lo, hi = spec["range"]
                row["range"] = (float(lo), float(hi))
            row["help"] = str(spec.get("help", ""))
            row["unit"] = str(spec.get("unit", ""))
        else:
            row["default"] = spec
        if isinstance(row["default"], _np.generic):
            row["default"] = row["default"].item()
        if not isinstance(row["default"], (bool, int, float, str)):
            raise ValueError(f"params: {key}: a default is a number, a boolean or text, not {row['default']!r}")
        rows.append(row)
    return rows


def rule(function=None, *, name=None, memory=None, params=None, senses=SENSES):
    """Declares a robot rule for World(..., controller=f): its name (its algorithm is
    "python:NAME" and its parameters "NAME.KEY"), its robots' memory as numpy fields
    ({"passed_left_corner": bool, "evaluated_at": "i8"}: view.memory is then a numpy record, and
    in a batched rule views.memory a structured array; without it a dict), its parameters
    ({"p": 0.5} or {"p": {"default": 0.5, "range": (0, 1), "help": "..."}}, read as view.params["p"])
    and what its robots sense beside the blocks ("robots", "fence", "answers"; leaving out what a
    rule does not read lets a batched rule keep more of its guesses). Used as @swarmbuild.rule or
    @swarmbuild.rule(name=..., ...); returns the function itself."""
    if isinstance(senses, str):
        senses = (senses,)
    senses = tuple(senses)
    for s in senses:
        if s not in SENSES:
            raise ValueError(f"senses: {s!r} is not one of {', '.join(SENSES)}")
    if "blocks" not in senses:
        raise ValueError("senses: a rule always senses the blocks around it ('blocks')")
    dtype = _memory_dtype(memory)
    rows = _param_rows(params)
    if name is not None and (not isinstance(name, str) or not _NAME.match(name)):
        raise ValueError(f"name: {name!r} is not a rule name (letters, digits, '_' and '-', starting with a letter "
                         f"or digit)")

    def declare(f):
        if not callable(f):
            raise TypeError(f"swarmbuild.rule: expected a function, not {type(f).__name__}")
        rule_name = name if name is not None else getattr(f, "__name__", "rule")
        if not isinstance(rule_name, str) or not _NAME.match(rule_name):
            raise ValueError(f"name: {rule_name!r} is not a rule name (letters, digits, '_' and '-', "
                             f"starting with a letter or digit)")
        try:
            f._swarmbuild_rule = {"name": rule_name, "memory": dtype, "params": rows, "senses": senses}
        except AttributeError:
            raise TypeError(f"swarmbuild.rule: cannot declare {f!r} (it takes no attributes); wrap it in a def") \
                from None
        return f

    return declare(function) if function is not None else declare
