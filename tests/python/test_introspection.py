"""What help(), inspect.signature, dir() and the stub say of the module (docs/python.md,
"Signatures, help and the stub"): every keyword by name, from the parameter table and
_keywords.py, with its default and help; the stub as the module makes it; no stray names. Run
with PYTHONPATH=build/python and SWARMBUILD_SOURCE_DIR the source tree (tests/CMakeLists.txt)."""
import ast
import inspect
import os
import pydoc
import re
import subprocess
import sys
import types
import unittest

import swarmbuild
from swarmbuild import _keywords, _stubs

SOURCE = os.environ["SWARMBUILD_SOURCE_DIR"]
STUB = os.path.join(SOURCE, "python", "swarmbuild", "__init__.pyi")
KW = inspect.Parameter.KEYWORD_ONLY


def table_default(text):
    """A table default ("10", "0.0", "false", "line") as the Python value a signature shows."""
    if text in ("true", "false"):
        return text == "true"
    for kind in (int, float):
        try:
            return kind(text)
        except ValueError:
            pass
    return text


def expected(group):
    """(name, default, help) of every keyword of a call taking `group`, in signature order."""
    table = [(p["name"], table_default(p["default"]), p["help"]) for p in swarmbuild.parameters()]
    head = [(k.name, k.default, k.help) for k in group if k in _keywords.TARGET]
    tail = [(k.name, k.default, k.help) for k in group if k not in _keywords.TARGET]
    return head + table + tail


class Signatures(unittest.TestCase):
    def check(self, call, group, doc, skip_self=False):
        params = list(inspect.signature(call).parameters.values())
        if skip_self:
            self.assertEqual(params[0].name, "self")
            params = params[1:]
        want = expected(group)
        self.assertEqual([p.name for p in params], [n for n, _, _ in want])
        for p, (name, default, help_text) in zip(params, want):
            self.assertEqual(p.kind, KW, name)
            self.assertEqual(p.default, default, name)
            self.assertEqual(type(p.default), type(default), name)
            # the docstring gives each keyword, its default and its help
            self.assertIn(f"{name} : ", doc)
            self.assertIn(f"= {default!r}\n", doc.split(f"{name} : ", 1)[1].split("\n", 1)[0] + "\n")
            self.assertIn(" ".join(help_text.split()[:6]), " ".join(doc.split()))

    def test_run_shows_every_keyword_it_takes(self):
        self.check(swarmbuild.run, _keywords.RUN, swarmbuild.run.__doc__)
        self.assertIs(inspect.signature(swarmbuild.run).return_annotation, dict)

    def test_world_shows_every_keyword_it_takes(self):
        self.check(swarmbuild.World, _keywords.WORLD, swarmbuild.World.__doc__)
        self.check(swarmbuild.World.__init__, _keywords.WORLD, swarmbuild.World.__doc__, skip_self=True)
        for name in ("controller", "series_every", "reporters", "record", "batched", "disassemble"):
            self.assertIn(name, inspect.signature(swarmbuild.World).parameters)
        self.assertNotIn("controller", inspect.signature(swarmbuild.run).parameters)

    def test_disassemble_shows_its_keywords_when_the_module_has_it(self):
        if not hasattr(swarmbuild, "disassemble"):
            self.assertNotIn("disassemble", swarmbuild.__all__)
            self.skipTest("this module has no disassemble()")
        self.check(swarmbuild.disassemble, _keywords.DISASSEMBLE_CALL, swarmbuild.disassemble.__doc__)

    def test_sweep_shows_its_arguments(self):
        sig = inspect.signature(swarmbuild.sweep)
        self.assertEqual(list(sig.parameters)[:3], ["config", "threads", "out"])
        for name in ("resume", "force"):
            self.assertEqual(sig.parameters[name].kind, KW)
            self.assertIs(sig.parameters[name].default, False)
            self.assertIn(f"{name} : bool = False", swarmbuild.sweep.__doc__)

    def test_help_shows_the_signatures_not_kwargs(self):
        for call, samples in ((swarmbuild.World, ["World(*, square=None", "robots=10", "__init__(self, *, square"]),
                              (swarmbuild.run, ["run(*, square=None", "message_delay=1"]),
                              (swarmbuild.sweep, ["resume: bool = False"])):
            text = pydoc.render_doc(call, renderer=pydoc.plaintext)
            for sample in samples:
                self.assertTrue(sample in text, f"help({call.__name__}) lacks {sample!r}")
            # (pybind11's own __new__ says *args, **kwargs; nothing of swarmbuild's does)
            self.assertIsNone(re.search(r"(World|__init__|run|sweep)\([^)]*\*\*kwargs", text), call.__name__)

    def test_the_defaults_shown_are_the_librarys(self):
        # every table parameter given its shown default runs as if none were given
        defaults = {n: d for n, d, _ in expected(_keywords.RUN) if d is not None}
        self.assertEqual(swarmbuild.run(square=9, robots=3, **{k: v for k, v in defaults.items() if k != "robots"}),
                         swarmbuild.run(square=9, robots=3))
        # (a World's own keywords with a default other than None are the rules' and the pictures')
        table = {p["name"] for p in swarmbuild.parameters()}
        w = swarmbuild.World(blocks=20, series_every=1, **{k: v for k, v in defaults.items() if k in table})
        w.step(50)
        v = swarmbuild.World(blocks=20)
        v.step(50)
        self.assertEqual(w.summary(), v.summary())

    def test_world_is_the_compiled_world_with_its_methods(self):
        w = swarmbuild.World(square=9, robots=3, seed=2)
        self.assertIsInstance(w, swarmbuild._core.World)
        self.assertEqual(type(w).__module__, "swarmbuild")
        # no attributes of its own, as the compiled World takes none
        with self.assertRaises(AttributeError):
            w.robtos = 3
        for name in ("step", "steps", "summary", "series", "blocks", "robots"):
            self.assertTrue(hasattr(w, name), name)
        self.assertTrue(w.step(10**6))
        self.assertEqual(w.summary(), swarmbuild.run(square=9, robots=3, seed=2))
        with self.assertRaises(TypeError):
            swarmbuild.World(9)
        with self.assertRaises(TypeError):
            swarmbuild.run(9)
        with self.assertRaises(ValueError) as e:
            swarmbuild.World(square=9, robtos=3)
        self.assertIn("robtos", str(e.exception))


class Names(unittest.TestCase):
    def test_dir_shows_the_public_names_and_dunders_only(self):
        names = dir(swarmbuild)
        for stray in ("json", "math", "os", "shutil", "tempfile", "_core", "_keywords", "_signatures"):
            self.assertNotIn(stray, names)
        dunder = lambda n: n.startswith("__") and n.endswith("__")  # noqa: E731
        self.assertEqual(sorted(n for n in names if not dunder(n)), sorted(n for n in swarmbuild.__all__ if not dunder(n)))
        self.assertTrue(set(swarmbuild.__all__) <= set(names))

    def test_all_names_what_the_module_offers(self):
        for name in swarmbuild.__all__:
            self.assertTrue(hasattr(swarmbuild, name), name)
            self.assertNotIsInstance(getattr(swarmbuild, name), types.ModuleType)
        # every public name the module defines (the modules it imports aside) is in __all__
        own = [n for n, v in vars(swarmbuild).items()
               if not n.startswith("_") and not isinstance(v, types.ModuleType)]
        self.assertEqual(sorted(own), sorted(n for n in swarmbuild.__all__ if not n.startswith("_")))
        self.assertEqual(len(swarmbuild.__all__), len(set(swarmbuild.__all__)))
        namespace = {}
        exec("from swarmbuild import *", namespace)
        self.assertEqual(sorted(k for k in namespace if k != "__builtins__"), sorted(swarmbuild.__all__))


class Stub(unittest.TestCase):
    def test_the_committed_stub_is_the_one_the_module_makes(self):
        with open(STUB, encoding="utf-8") as f:
            committed = f.read()
        self.assertEqual(committed, _stubs.generate(),
                         "python/swarmbuild/__init__.pyi is stale: python3 -m swarmbuild._stubs -o "
                         "python/swarmbuild/__init__.pyi")
        r = subprocess.run([sys.executable, "-m", "swarmbuild._stubs", "--check", STUB], capture_output=True, text=True)
        self.assertEqual(r.returncode, 0, r.stderr)

    def test_the_stub_parses_and_its_names_resolve(self):
        text = _stubs.generate()
        tree = ast.parse(text)
        # run as Python, every annotation and default is evaluated: an unknown name fails here
        exec(compile(tree, "__init__.pyi", "exec"), {})
        defined = {n.name for n in tree.body if isinstance(n, (ast.FunctionDef, ast.ClassDef))}
        annotated = {n.target.id for n in tree.body if isinstance(n, ast.AnnAssign)}
        self.assertEqual(defined | annotated, set(swarmbuild.__all__))
        run = next(n for n in tree.body if isinstance(n, ast.FunctionDef) and n.name == "run")
        stub_names = [a.arg for a in run.args.kwonlyargs]
        self.assertEqual(stub_names, list(inspect.signature(swarmbuild.run).parameters))
        types_of = {a.arg: ast.unparse(a.annotation) for a in run.args.kwonlyargs}
        self.assertEqual(types_of["robots"], "int")
        self.assertEqual(types_of["give_up_steps"], "float")
        self.assertEqual(types_of["literal_rules"], "bool")
        self.assertEqual(types_of["algorithm"], "str")

    def test_a_method_the_module_gains_appears_in_the_stub(self):
        # a compiled method added later (pybind11 writes its signature first in its docstring)
        core_world = swarmbuild._core.World
        text = _stubs.generate()
        self.assertIn("    def step(self, n: Any = 1) -> bool:", text)
        self.assertIn("    def steps(self) -> int:", text)
        fake = types.SimpleNamespace(__all__=["World"], __doc__="x", World=type("World", (core_world,), {
            "extra": lambda self, k=3: k}))
        self.assertIn("def extra(self, k=3) -> Any:", _stubs.generate(fake))


if __name__ == "__main__":
    unittest.main()
