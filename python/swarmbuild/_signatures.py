"""Real signatures and docstrings for the calls that take keywords (run, World, disassemble):
the compiled calls take **kwargs, so help() and inspect.signature would show nothing; here
each gets the signature of every keyword it takes, keyword-only, with its default, and a
docstring with each keyword's default, range, unit and help. Made at import from the two
lists that define the keywords: the run parameters' table (swarmbuild.parameters(), from
world/params.hpp) and _keywords.py. The stub (__init__.pyi, _stubs.py) reads the same."""
import inspect
import re
import textwrap
from typing import Any, NamedTuple

from . import _core, _keywords


class Entry(NamedTuple):
    """One keyword of a call, from either list."""
    name: str
    default: Any
    annotation: str  # as the stub writes it
    help: str  # with the range and unit, for docstrings


_INTEGER = re.compile(r"-?[0-9]+\Z")
_REAL = re.compile(r"-?[0-9]+\.[0-9]*([eE][-+]?[0-9]+)?\Z")


def _typed(text):
    """A default as the table writes it ("10", "0.0", "false", "line"), as its Python value and
    type: the table writes an integer's default without a point and a real's with one."""
    if text in ("true", "false"):
        return text == "true", "bool"
    if _INTEGER.match(text):
        return int(text), "int"
    if _REAL.match(text):
        return float(text), "float"
    return text, "str"


def table_entries():
    """The run parameters of the table, in its order."""
    out = []
    for p in _core.parameters():
        default, kind = _typed(p["default"])
        extra = ", ".join(x for x in (p["range"], p["unit"]) if x)
        out.append(Entry(p["name"], default, kind, p["help"] + (f" [{extra}]" if extra else "")))
    return out


def entries(group):
    """The keywords of a call that takes `group` (a list of _keywords.Keyword): the target's
    keywords first, then the table's run parameters, then the call's own."""
    def entry(k):
        return Entry(k.name, k.default, k.annotation, k.help)

    head = [entry(k) for k in group if k in _keywords.TARGET]
    tail = [entry(k) for k in group if k not in _keywords.TARGET]
    return head + table_entries() + tail


def annotations():
    """The stub's type of every keyword, by name (a keyword has one type in every call)."""
    out = {}
    for group in (_keywords.RUN, _keywords.WORLD, _keywords.DISASSEMBLE_CALL):
        out.update((e.name, e.annotation) for e in entries(group))
    return out


def signature(group, returns=inspect.Signature.empty, self_name=None):
    """The signature of a call taking `group`: every keyword keyword-only, with its default
    (and `self` first for a method)."""
    params = [inspect.Parameter(self_name, inspect.Parameter.POSITIONAL_OR_KEYWORD)] if self_name else []
    params += [inspect.Parameter(e.name, inspect.Parameter.KEYWORD_ONLY, default=e.default) for e in entries(group)]
    return inspect.Signature(params, return_annotation=returns)


def document(summary, group):
    """A docstring: `summary`, then each keyword with its default and help."""
    lines = [inspect.cleandoc(summary), "", "Keywords (each optional; a keyword given as None is not given)",
             "-" * 62]
    for e in entries(group):
        lines.append(f"{e.name} : {e.annotation} = {e.default!r}")
        lines.extend(textwrap.wrap(e.help, 96, initial_indent="    ", subsequent_indent="    "))
    return "\n".join(lines) + "\n"


def wrap(call, name, group, summary, returns=inspect.Signature.empty):
    """A function calling the compiled `call` with the keywords it is given (only those: a
    default shown is the default the library applies, not one passed), under its signature."""
    def function(**keywords):
        return call(**keywords)

    function.__name__ = function.__qualname__ = name
    function.__module__ = "swarmbuild"
    function.__doc__ = document(summary, group)
    function.__signature__ = signature(group, returns)
    return function


def sign_class(cls, group, summary):
    """Gives a class whose __init__ takes **keywords the signature and docstring of `group`."""
    cls.__doc__ = document(summary, group)
    cls.__init__.__signature__ = signature(group, self_name="self")
    cls.__init__.__doc__ = f"Builds the world; see help({cls.__name__}) for every keyword."
    return cls
