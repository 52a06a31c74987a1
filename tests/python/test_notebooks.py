"""examples/notebooks: each notebook runs from start to end through Debian's nbclient (a real
kernel), draws its figures, and is committed with its outputs stripped, as
examples/notebooks/make_notebooks.py writes it."""
import importlib.util
import os
import tempfile
import unittest

SOURCE = os.environ.get("SWARMBUILD_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
FOLDER = os.path.join(SOURCE, "examples", "notebooks")

try:
    import nbclient
    import nbformat
except ImportError:  # pragma: no cover - the README's install step installs both
    nbclient = nbformat = None


def maker():
    spec = importlib.util.spec_from_file_location("make_notebooks", os.path.join(FOLDER, "make_notebooks.py"))
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


@unittest.skipIf(nbclient is None, "needs python3-nbclient and python3-nbformat")
class Notebooks(unittest.TestCase):
    def run_notebook(self, name):
        with open(os.path.join(FOLDER, name), encoding="utf-8") as f:
            nb = nbformat.read(f, as_version=4)
        with tempfile.TemporaryDirectory() as d:
            env = dict(os.environ, NOTEBOOK_RUNS="2", NOTEBOOK_SQUARE="9", MPLBACKEND="module://matplotlib_inline.backend_inline")
            old = dict(os.environ)
            os.environ.update(env)
            try:
                nbclient.NotebookClient(nb, timeout=300, kernel_name="python3", resources={"metadata": {"path": d}}).execute()
            finally:
                os.environ.clear()
                os.environ.update(old)
            files = sorted(os.listdir(os.path.join(d, "out"))) if os.path.isdir(os.path.join(d, "out")) else []
        outputs = [o for c in nb.cells if c.cell_type == "code" for o in c.get("outputs", [])]
        self.assertFalse([o for o in outputs if o.output_type == "error"])
        return nb, outputs, files

    def test_the_committed_notebooks_are_the_generated_ones_without_outputs(self):
        for name, text in maker().texts().items():
            with self.subTest(name=name), open(os.path.join(FOLDER, name), encoding="utf-8") as f:
                committed = f.read()
            self.assertEqual(committed, text, f"{name}: run /usr/bin/python3 examples/notebooks/make_notebooks.py")
            nb = nbformat.reads(committed, as_version=4)
            self.assertTrue(all(not c.get("outputs") for c in nb.cells if c.cell_type == "code"))

    def test_a_first_build_shows_its_pictures_and_saves_the_clis_files(self):
        nb, outputs, files = self.run_notebook("first_build.ipynb")
        self.assertEqual(files, ["first_build.html", "first_build.png", "first_build.trace"])
        html = [o for o in outputs if "text/html" in o.get("data", {})]
        self.assertGreaterEqual(len(html), 3)  # the World, the DataFrame, the replay
        self.assertTrue(any("image/png" in o.get("data", {}) for o in outputs))

    def test_a_python_rule_swept_against_inert(self):
        nb, outputs, _ = self.run_notebook("python_rule.ipynb")
        self.assertTrue(any("image/png" in o.get("data", {}) for o in outputs))
        self.assertTrue(any("python:reluctant" in o.get("data", {}).get("text/plain", "") for o in outputs))

    def test_fig10_from_python(self):
        nb, outputs, _ = self.run_notebook("fig10.ipynb")
        self.assertTrue(any("image/png" in o.get("data", {}) for o in outputs))


if __name__ == "__main__":
    unittest.main()
