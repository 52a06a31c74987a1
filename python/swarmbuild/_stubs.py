"""Writes the stub of the swarmbuild module (__init__.pyi), for editors and type checkers, from
the module itself: the signatures _signatures.py gives run, World and disassemble (so from the
parameter table and _keywords.py), the Python functions' own, and the compiled functions,
classes, methods and properties as pybind11 describes them. A name the module gains appears
when the stub is made again:

    python3 -m swarmbuild._stubs -o python/swarmbuild/__init__.pyi    # write it
    python3 -m swarmbuild._stubs --check python/swarmbuild/__init__.pyi  # exit 1 if it differs
    python3 -m swarmbuild._stubs                                       # print it
"""
import argparse
import ast
import builtins
import enum
import inspect
import re
import sys
import textwrap
import typing

HEADER = ("# The stub of the swarmbuild module, made from the module by `python3 -m swarmbuild._stubs -o FILE`\n"
          "# (python/swarmbuild/_stubs.py); tests/python/test_introspection.py checks it is current.\n")

# the names a type may use: builtins, typing's, numpy's and os's
_TYPING = {n for n in dir(typing) if not n.startswith("_")}
_SKIP = {"__module__", "__doc__", "__dict__", "__weakref__", "__qualname__", "__signature__", "__new__",
         "__annotations__", "__slots__"}


def _literal(text):
    """`text` if it is a literal a stub may keep as a default, else '...'."""
    try:
        ast.literal_eval(text)
        return text
    except (ValueError, SyntaxError):
        return "..."


def _default(value):
    if value is None or isinstance(value, (bool, int, float, str)):
        return repr(value)
    return "..."


def _names_in(expr):
    return {n.id for n in ast.walk(expr) if isinstance(n, ast.Name)}


def _type(text):
    """A type as pybind11 writes it, as a stub writes it: the module's own classes by their
    names, numpy arrays as numpy.ndarray, Python objects as Any; anything unknown is Any."""
    text = text.strip()
    text = re.sub(r"\bswarmbuild\._core\.", "", text)
    text = re.sub(r"\bnumpy\.ndarray\[[^\]]*\]", "numpy.ndarray", text)
    text = re.sub(r"\b(handle|object|kwargs|args)\b", "Any", text)
    # pybind11 writes typing's generics (List[str]); a stub writes the builtins'
    text = re.sub(r"\b(List|Dict|Tuple|Set)\[", lambda m: m.group(1).lower() + "[", text)
    try:
        expr = ast.parse(text, mode="eval")
    except SyntaxError:
        return "Any"
    known = set(dir(builtins)) | _TYPING | {"numpy", "os"} | _Stub.classes
    return text if _names_in(expr) <= known else "Any"


def _split_args(text):
    """Splits an argument list at its top-level commas."""
    out, depth, start = [], 0, 0
    for i, c in enumerate(text):
        if c in "([{":
            depth += 1
        elif c in ")]}":
            depth -= 1
        elif c == "," and depth == 0:
            out.append(text[start:i])
            start = i + 1
    if text[start:].strip():
        out.append(text[start:])
    return [a.strip() for a in out]


def _pybind_signature(line, method):
    """'(args) -> ret' of a pybind11 signature line, as the stub's argument list and return."""
    m = re.match(r"^\w*\((.*)\)(?:\s*->\s*(.+))?$", line.strip())
    if m is None:
        return ("self, *args: Any, **kwargs: Any" if method else "*args: Any, **kwargs: Any"), "Any"
    args = []
    for i, a in enumerate(_split_args(m.group(1))):
        if method and i == 0:
            args.append("self")
            continue
        if a in ("*", "/"):
            args.append(a)
            continue
        name, _, rest = a.partition(":")
        annotation, _, default = rest.partition("=")
        star = re.match(r"^(\*{1,2})", name)
        text = name.strip()
        if annotation.strip():
            text += ": " + ("Any" if star else _type(annotation))
        if default.strip():
            text += " = " + _literal(default.strip())
        args.append(text)
    return ", ".join(args), _type(m.group(2) or "None")


def _def(indent, name, args, ret):
    """A def line; a long one with an argument a line."""
    line = f"{indent}def {name}({args}) -> {ret}:"
    if len(line) <= 110:
        return line + "\n"
    inner = "".join(f"{indent}    {a},\n" for a in _split_args(args))
    return f"{indent}def {name}(\n{inner}{indent}) -> {ret}:\n"


def _quoted(doc, indent):
    """A docstring, indented, as stub text."""
    doc = inspect.cleandoc(doc or "").replace("\\", "\\\\").replace('"""', '\\"\\"\\"')
    if not doc:
        return ""
    body = textwrap.indent(doc, indent)
    return f'{indent}"""{body[len(indent):]}\n{indent}"""\n'


class _Stub:
    classes = set()

    def __init__(self, module):
        from . import _signatures
        self.module = module
        self.annotations = _signatures.annotations()
        self.uses_numpy = False

    # --- Python functions: their signatures, with the keywords' types ------------------------

    def python_function(self, name, f, indent="", method=False):
        sig = inspect.signature(f)
        parts, kind_before = [], None
        for p in sig.parameters.values():
            if p.kind == p.KEYWORD_ONLY and kind_before not in (p.KEYWORD_ONLY, p.VAR_POSITIONAL):
                parts.append("*")
            kind_before = p.kind
            text = {p.VAR_POSITIONAL: "*", p.VAR_KEYWORD: "**"}.get(p.kind, "") + p.name
            if p.annotation is not p.empty:
                annotation = inspect.formatannotation(p.annotation) if not isinstance(p.annotation, str) \
                    else p.annotation
            else:
                annotation = self.annotations.get(p.name)
            if method and not parts:
                annotation = None  # self
            if annotation:
                text += ": " + annotation
            if p.default is not p.empty:
                text += (" = " if annotation else "=") + _default(p.default)
            parts.append(text)
        ret = sig.return_annotation
        if method and name == "__init__":
            ret = "None"
        elif ret is sig.empty:
            ret = "Any"
        elif not isinstance(ret, str):
            ret = inspect.formatannotation(ret)
        return _def(indent, name, ", ".join(parts), ret) + (_quoted(f.__doc__, indent + "    ") or f"{indent}    ...\n")

    # --- compiled functions and methods: the signature lines pybind11 writes first ----------

    def compiled_function(self, name, f, indent="", method=False):
        doc = f.__doc__ or ""
        lines = doc.splitlines()
        out = []
        if len(lines) > 1 and lines[1].strip() == "Overloaded function.":
            # pybind11: "name(*args, **kwargs)", then "1. name(...)" for each overload
            for m in re.finditer(r"^\d+\. (" + re.escape(name) + r"\(.*)$", doc, re.M):
                args, ret = _pybind_signature(m.group(1), method)
                out.append(f"{indent}@typing.overload\n{indent}def {name}({args}) -> {ret}: ...\n")
            return "".join(out)
        if not (lines and lines[0].startswith(name + "(")):
            if name == "__init__":
                return ""  # no constructor: made by the module only
            lines = [f"{name}(*args, **kwargs) -> Any"] + lines
        args, ret = _pybind_signature(lines[0], method)
        if name == "__init__":
            ret = "None"
        self.uses_numpy |= "numpy." in args + ret
        rest = "\n".join(lines[1:])
        return _def(indent, name, args, ret) + (_quoted(rest, indent + "    ") or f"{indent}    ...\n")

    def compiled_property(self, name, prop, indent):
        getter = getattr(prop.fget, "__doc__", "") or ""
        m = re.search(r"->\s*(.+)$", getter.splitlines()[0]) if getter else None
        ret = _type(m.group(1)) if m else "Any"
        self.uses_numpy |= "numpy." in ret
        doc = prop.__doc__ if prop.__doc__ and prop.__doc__ != getter else "\n".join(getter.splitlines()[1:])
        return f"{indent}@property\n{indent}def {name}(self) -> {ret}:\n" + (_quoted(doc, indent + "    ")
                                                                            or f"{indent}    ...\n")

    # --- classes: every member of the class and its compiled bases --------------------------

    def members(self, cls):
        merged = {}
        for klass in reversed(cls.__mro__):
            if klass is object or klass.__module__ == "pybind11_builtins":
                continue
            merged.update(vars(klass))
        for name in sorted(merged):
            public = not name.startswith("_") or re.match(r"^_repr_\w+_$", name)
            dunder = name.startswith("__") and name.endswith("__") and name not in _SKIP
            if (public or dunder) and not name.startswith("_pybind11"):
                yield name, merged[name]

    def klass(self, name, cls):
        if issubclass(cls, enum.Enum):
            # an enumeration: its members and their values, over the base it extends
            base = "enum.IntEnum" if issubclass(cls, int) else "enum.Enum"
            members = "".join(f"    {m.name} = {m.value!r}\n" for m in cls)
            return f"class {name}({base}):\n" + _quoted(cls.__doc__, "    ") + members
        out = [f"class {name}:\n", _quoted(cls.__doc__, "    ")]
        for member, value in self.members(cls):
            if isinstance(value, property):
                out.append(self.compiled_property(member, value, "    "))
            elif inspect.isfunction(value):
                out.append(self.python_function(member, value, "    ", method=True))
            elif isinstance(value, (staticmethod, classmethod)):
                out.append(f"    {member}: Any\n")
            elif callable(value):
                out.append(self.compiled_function(member, value, "    ", method=True))
            else:
                out.append(f"    {member}: {type(value).__name__}\n")
        return "".join(out) if len(out) > 2 or out[1] else f"class {name}:\n    ...\n"

    def text(self):
        m = self.module
        _Stub.classes = {n for n in m.__all__ if isinstance(getattr(m, n), type)}
        body = []
        for name in sorted(m.__all__):
            value = getattr(m, name)
            if isinstance(value, type):
                body.append(self.klass(name, value))
            elif inspect.isfunction(value):
                body.append(self.python_function(name, value))
            elif callable(value):
                body.append(self.compiled_function(name, value))
            else:
                body.append(f"{name}: {type(value).__name__}\n")
        head = [HEADER, _quoted(m.__doc__, "").rstrip("\n") + "\n", "import enum\nimport os\nimport typing\n"]
        if self.uses_numpy or any("numpy." in b for b in body):
            head.append("import numpy\n")
        head.append("from typing import Any\n\n__all__ = " + repr(sorted(m.__all__)) + "\n")
        return "\n".join(head) + "\n\n" + "\n\n".join(body)


def generate(module=None):
    """The stub's text for `module` (swarmbuild)."""
    if module is None:
        import swarmbuild as module
    return _Stub(module).text()


def main(argv=None):
    parser = argparse.ArgumentParser(prog="python3 -m swarmbuild._stubs", description=__doc__.splitlines()[0])
    group = parser.add_mutually_exclusive_group()
    group.add_argument("-o", "--output", help="write the stub to FILE")
    group.add_argument("--check", metavar="FILE", help="exit 1 if FILE is not the stub made now")
    a = parser.parse_args(argv)
    text = generate()
    ast.parse(text)
    if a.check:
        with open(a.check, encoding="utf-8") as f:
            if f.read() != text:
                print(f"error: {a.check} is not the stub of this module; make it again with "
                      f"python3 -m swarmbuild._stubs -o {a.check}", file=sys.stderr)
                return 1
        return 0
    if a.output:
        with open(a.output, "w", encoding="utf-8") as f:
            f.write(text)
    else:
        sys.stdout.write(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
