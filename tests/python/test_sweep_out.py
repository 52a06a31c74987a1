"""sweep(config, out=D) and another sweep's results in D (docs/python.md, "Where a sweep
writes"): refused unless resume=True or force=True, as `swarmbuild sweep --out D` refuses them
without --resume or --force. Run with PYTHONPATH=build/python and SWARMBUILD_BINARY the CLI."""
import os
import subprocess
import tempfile
import unittest

import swarmbuild

BINARY = os.environ["SWARMBUILD_BINARY"]
A = {"runs": 3, "seed": 2, "series": True, "target": {"square": 9}, "grid": {"robots": [2, 4]}}
B = {"runs": 2, "seed": 7, "target": {"square": 7}, "params": {"robots": 3}}
B_TOML = "runs = 2\nseed = 7\n[target]\nsquare = 7\n[params]\nrobots = 3\n"


def contents(folder):
    """Every file of `folder` by name, with its bytes."""
    out = {}
    for name in sorted(os.listdir(folder)):
        with open(os.path.join(folder, name), "rb") as f:
            out[name] = f.read()
    return out


def cli_sweep(*args):
    return subprocess.run([BINARY, "sweep", *args, "--quiet"], capture_output=True, text=True)


class Refusal(unittest.TestCase):
    def test_another_sweeps_folder_is_refused_with_the_clis_message_and_left_alone(self):
        with tempfile.TemporaryDirectory() as d:
            out = os.path.join(d, "out")
            swarmbuild.sweep(A, out=out)
            before = contents(out)
            with self.assertRaises(ValueError) as e:
                swarmbuild.sweep(B, out=out)
            self.assertEqual(contents(out), before)
            # the CLI's words, with Python's names for its options
            config = os.path.join(d, "b.toml")
            with open(config, "w") as f:
                f.write(B_TOML)
            cli = cli_sweep(config, "--out", out)
            self.assertEqual(cli.returncode, 2)
            self.assertEqual(cli.stderr, "error: " + str(e.exception).replace("out: ", "--out: ", 1)
                             .replace("resume=True", "--resume").replace("force=True", "--force") + "\n")
            self.assertEqual(str(e.exception), f"out: {out} already holds a sweep's results (results.csv); "
                                               "resume=True finishes that sweep (same config), force=True replaces it")
            self.assertEqual(contents(out), before)

    def test_an_empty_or_new_folder_is_used(self):
        with tempfile.TemporaryDirectory() as d:
            swarmbuild.sweep(B, out=d)
            self.assertIn("results.csv", os.listdir(d))
            new = os.path.join(d, "new", "deeper")
            self.assertEqual(swarmbuild.sweep(B, out=new), swarmbuild.sweep(B, out=os.path.join(d, "other")))

    def test_a_results_file_that_is_not_a_regular_file_is_refused(self):
        with tempfile.TemporaryDirectory() as d:
            os.mkdir(os.path.join(d, "results.csv"))
            with self.assertRaises(ValueError) as e:
                swarmbuild.sweep(B, out=d)
            self.assertIn("results.csv: cannot write: not a regular file", str(e.exception))

    def test_a_refused_or_failed_sweep_leaves_no_folder_it_made(self):
        with tempfile.TemporaryDirectory() as d:
            new = os.path.join(d, "a", "b")
            with self.assertRaises(ValueError):
                swarmbuild.sweep({"runs": 1, "target": {"square": 9}, "params": {"robots": 0}}, out=new)
            self.assertEqual(os.listdir(d), [])

    def test_resume_and_force_take_booleans_and_a_folder(self):
        for bad in ("yes", 1, None):
            with self.assertRaises(ValueError) as e:
                swarmbuild.sweep(B, out=".", resume=bad)
            self.assertIn("resume", str(e.exception))
            with self.assertRaises(ValueError) as e:
                swarmbuild.sweep(B, out=".", force=bad)
            self.assertIn("force", str(e.exception))
        for name in ("resume", "force"):
            with self.assertRaises(ValueError) as e:
                swarmbuild.sweep(B, **{name: True})
            self.assertIn(f"{name}=True: needs out=", str(e.exception))
        with self.assertRaises(TypeError):
            swarmbuild.sweep(B, None, ".", True)  # resume and force are keyword-only


class ForceAndResume(unittest.TestCase):
    def test_force_replaces_another_sweep_as_the_clis_force_does(self):
        with tempfile.TemporaryDirectory() as d:
            py, cli, fresh = (os.path.join(d, n) for n in ("py", "cli", "fresh"))
            config = os.path.join(d, "b.toml")
            with open(config, "w") as f:
                f.write(B_TOML)
            swarmbuild.sweep(A, out=py)
            swarmbuild.sweep(A, out=cli)
            self.assertIn("series-1-2.csv", os.listdir(py))
            rows = swarmbuild.sweep(config, out=py, force=True)
            self.assertEqual(cli_sweep(config, "--out", cli, "--force").returncode, 0)
            swarmbuild.sweep(config, out=fresh)
            self.assertEqual(rows, swarmbuild.sweep(config, out=os.path.join(d, "again")))
            # the replaced sweep's series files are gone; results.csv is B's, byte for byte
            self.assertEqual(sorted(os.listdir(py)), ["results.csv", "sweep.json"])
            self.assertEqual(contents(py)["results.csv"], contents(fresh)["results.csv"])
            self.assertEqual(sorted(contents(py)), sorted(contents(cli)))
            self.assertEqual(contents(py)["results.csv"], contents(cli)["results.csv"])

    def test_resume_finishes_the_sweep_the_folder_holds(self):
        with tempfile.TemporaryDirectory() as d:
            out, whole = os.path.join(d, "out"), os.path.join(d, "whole")
            rows = swarmbuild.sweep(A, out=whole)
            swarmbuild.sweep(A, out=out)
            # a sweep killed after two runs: the header and two whole rows
            path = os.path.join(out, "results.csv")
            with open(path) as f:
                lines = f.readlines()
            with open(path, "w") as f:
                f.writelines(lines[:3])
            self.assertEqual(swarmbuild.sweep(A, out=out, resume=True), rows)
            # (sweep.json names the temporary file the dict was written to)
            done, expected = contents(out), contents(whole)
            self.assertEqual(sorted(done), sorted(expected))
            for name in expected:
                if name != "sweep.json":
                    self.assertEqual(done[name], expected[name], name)

    def test_resume_refuses_a_folder_of_another_sweep(self):
        with tempfile.TemporaryDirectory() as d:
            swarmbuild.sweep(A, out=d)
            before = contents(d)
            with self.assertRaises(RuntimeError) as e:
                swarmbuild.sweep(B, out=d, resume=True)
            self.assertIn("holds another sweep", str(e.exception))
            self.assertEqual(contents(d), before)


if __name__ == "__main__":
    unittest.main()
